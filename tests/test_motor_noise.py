"""Motor noise (``simulation.motor_noise``) and start perturbations
(``simulation.initial_state.perturb_*``): reproducible, keyed by the row's start, and exactly
nothing when off."""

import numpy as np
import pytest

from conftest import make_campaign
from reflexctl.config import ConfigError
from reflexctl.controllers import ReflexLayout
from reflexctl.engine import BatchRollout, RolloutSpec, StartState, build_model
from reflexctl.engine.noise import MotorNoise

BASE = make_campaign(simulation={"duration": 0.2})


@pytest.fixture(scope="module")
def layout():
    return ReflexLayout.from_model(build_model(BASE))


def _run(layout, rows, start_ids=None, starts=None, **simulation):
    c = make_campaign(simulation={"duration": 0.2, **simulation})
    spec = RolloutSpec(c, starts) if starts else c
    return BatchRollout(spec, layout).run(rows, start_ids=start_ids)


def _rows(layout, n):
    return np.tile(layout.mean(), (n, 1))


def test_noise_zero_is_bit_identical_to_no_noise_whatever_the_seed(layout):
    x = _rows(layout, 2)
    plain = _run(layout, x)
    zero = _run(layout, x, motor_noise=0.0, motor_noise_seed=123)
    assert np.array_equal(plain["cost"], zero["cost"])
    for t in plain["terms"]:
        assert np.array_equal(plain["terms"][t], zero["terms"][t]), t


def test_noise_is_reproducible_for_a_seed_and_changes_with_it(layout):
    x = _rows(layout, 1)
    plain = _run(layout, x)
    a = _run(layout, x, motor_noise=0.05, motor_noise_seed=1)
    b = _run(layout, x, motor_noise=0.05, motor_noise_seed=1)
    c = _run(layout, x, motor_noise=0.05, motor_noise_seed=2)
    assert np.array_equal(a["cost"], b["cost"])
    assert a["cost"][0] != plain["cost"][0]
    assert a["cost"][0] != c["cost"][0]


def test_a_rows_noise_depends_on_its_start_not_its_batch(layout):
    """Rows from the same start meet the same draws: alone or beside rows from other starts,
    first or last; rows from another start meet other draws."""
    st = BatchRollout(BASE, layout).initial_state(layout.mean(), with_controller=False)
    starts = (StartState(), StartState(st["qpos"], st["qvel"]))  # the same state under two start ids
    noisy = {"motor_noise": 0.05, "motor_noise_seed": 7}
    mixed = _run(layout, _rows(layout, 3), start_ids=np.array([1, 0, 1]), starts=starts, **noisy)
    assert mixed["cost"][0] == mixed["cost"][2] != mixed["cost"][1]
    alone = _run(layout, _rows(layout, 1), start_ids=np.array([1]), starts=starts, **noisy)
    assert alone["cost"][0] == mixed["cost"][0]
    for t in alone["terms"]:
        assert alone["terms"][t][0] == mixed["terms"][t][2], t


def test_noise_is_proportional_and_clipped():
    noise = MotorNoise(0.5, seed=3, start_ids=np.array([0, 0, 4]), muscles=6)
    u = np.full((3, 6), 0.9)
    u[:, 0] = 0.0
    out = noise.apply(u)
    assert out is not u and np.all(u[:, 1:] == 0.9)
    assert np.all(out[:, 0] == 0.0)  # a silent muscle stays silent
    assert np.all((out >= 0.0) & (out <= 1.0))
    assert np.array_equal(out[0], out[1]) and not np.array_equal(out[0], out[2])
    quiet = MotorNoise(0.0, seed=3, start_ids=np.array([0]), muscles=6)
    assert quiet.apply(u[:1]) is u[:1] or np.array_equal(quiet.apply(u[:1]), u[:1])
    with pytest.raises(ValueError, match="sd"):
        MotorNoise(-0.1, seed=0, start_ids=np.array([0]), muscles=6)


def test_noise_draws_are_standard_normal_per_muscle_and_step():
    noise = MotorNoise(0.01, seed=0, start_ids=np.array([0]), muscles=50)
    e = np.concatenate([noise.draw()[0] for _ in range(400)])
    assert abs(e.mean()) < 0.02 and abs(e.std() - 1.0) < 0.02


@pytest.mark.parametrize("key, bad", [("motor_noise", -0.01), ("motor_noise", 1.5), ("motor_noise_seed", -1),
                                      ("motor_noise_seed", 0.5)])
def test_bad_noise_settings_name_the_field(key, bad):
    with pytest.raises(ConfigError, match=f"simulation.{key}"):
        make_campaign(simulation={key: bad})


def test_start_perturbations_apply_on_top_of_optimised_init_parameters(layout):
    """perturb_speed_scale scales the start's forward speed and perturb_pitch adds to its pitch,
    also when init.forward_speed and init.pitch are optimised parameters (which set them first)."""
    m = build_model(BASE)
    vec = layout.mean()
    vec[layout.index("init.forward_speed")] = 1.2
    vec[layout.index("init.pitch")] = 0.03

    def start(**init):
        c = make_campaign(simulation={"duration": 0.2, "initial_state": init})
        return BatchRollout(c, layout).initial_state(vec)

    plain, moved = start(), start(perturb_speed_scale=1.05, perturb_pitch=0.02)
    x_dof = m.jnt_dofadr[m.joint("root_x").id]
    pitch = m.jnt_qposadr[m.joint("root_pitch").id]
    assert moved["qvel"][x_dof] == pytest.approx(plain["qvel"][x_dof] * 1.05)
    assert plain["qvel"][x_dof] == pytest.approx(1.2)
    diff = moved["qpos"] - plain["qpos"]
    assert np.count_nonzero(diff) == 1 and diff[pitch] == pytest.approx(0.02)


@pytest.mark.parametrize("key, bad", [("perturb_speed_scale", -0.5), ("perturb_pitch", 0.6)])
def test_bad_start_perturbations_name_the_field(key, bad):
    with pytest.raises(ConfigError, match=f"simulation.initial_state.{key}"):
        make_campaign(simulation={"initial_state": {key: bad}})
