"""``reflexctl own-start``: a result's recorded start folded into its own init.* parameters, and the
trunk-velocity initial-state parameters it relies on."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import make_campaign
from reflexctl.cli import main
from reflexctl.config import ConfigError, campaign_from_dict
from reflexctl.controllers import layout_from_campaign
from reflexctl.engine import BatchRollout, RolloutSpec, build_model
from reflexctl.own_start import own_start
from reflexctl.runfolder import evaluate_file, load_target, model_names

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"


def _start(params_path, campaign):
    """(qpos, qvel, act, history) of the row's start."""
    layout = layout_from_campaign(campaign)
    row, missing, _ = layout.from_dict(yaml.safe_load(Path(params_path).read_text())["parameters"])
    assert not missing
    st = BatchRollout(RolloutSpec(campaign), layout).initial_state(row)
    return st["qpos"], st["qvel"], st["act"], st["history"]


def test_folded_start_is_the_recorded_start_and_replays_the_same(tmp_path):
    """walk_track87 starts from a state file plus its init.* offsets; folded, it starts from 'stand'
    with the same posture, velocities (trunk included), activations and sensor histories, and its
    replay gives the same measures bit for bit."""
    params, c = load_target(RESULTS / "walk_track87")
    out = own_start(params, c, tmp_path / "own")
    own_params, own_c = load_target(out)
    assert own_c.simulation.initial_state.state_file is None and own_c.controller.optimize_initial_trunk_state
    assert Path(own_c.controller.init_file) == (out / "best.yaml").resolve()
    doc = yaml.safe_load((out / "best.yaml").read_text())
    source = yaml.safe_load(Path(params).read_text())["std"]
    assert doc["std"]["init.l_hip"] == source["init.l_hip"]
    layout = layout_from_campaign(own_c)
    assert set(doc["std"]) == set(layout.names)
    default = dict(zip(layout.names, layout.std()))
    ratio = np.median([source[n] / default[n] for n in layout.names if n in source])
    assert doc["std"]["init.l_vasti.act"] == pytest.approx(ratio * default["init.l_vasti.act"])  # as narrow as the rest
    assert own_c.controller.optimize_initial_activations
    for a, b in zip(_start(params, c), _start(own_params, own_c)):
        assert np.array_equal(a, b)
    short = lambda camp: camp.with_value("simulation.duration", 3.0)  # noqa: E731
    m0, _, _ = evaluate_file(params, short(c), record=False)
    m1, _, _ = evaluate_file(own_params, short(own_c), record=False)
    assert m1["cost"] == m0["cost"] and m1["terms"] == m0["terms"]


def test_trunk_velocity_parameters_move_the_start_and_are_fixed_values_otherwise():
    base = {"optimize_initial_state": True, "optimize_initial_velocities": True}
    free = make_campaign(controller={**base, "optimize_initial_trunk_state": True},
                         simulation={"initial_state": {"vertical_speed": 0.1, "pitch_rate": -0.3}})
    layout = layout_from_campaign(free)
    assert {"init.vertical_speed", "init.pitch_rate"} <= set(layout.names)
    row, _, _ = layout.from_dict({})
    assert row[layout.names.index("init.vertical_speed")] == pytest.approx(0.1)
    fixed = make_campaign(controller=base, simulation={"initial_state": {"vertical_speed": 0.1, "pitch_rate": -0.3}})
    assert "init.vertical_speed" not in layout_from_campaign(fixed).names
    for c in (free, fixed):
        _, v = _start_default(c)[:2]
        model = build_model(c)
        assert v[model.jnt_dofadr[model.joint("root_z").id]] == pytest.approx(0.1)
        assert v[model.jnt_dofadr[model.joint("root_pitch").id]] == pytest.approx(-0.3)


def _start_default(c):
    layout = layout_from_campaign(c)
    row, _, _ = layout.from_dict({})
    st = BatchRollout(RolloutSpec(c), layout).initial_state(row, with_controller=False)
    return st["qpos"], st["qvel"]


def test_trunk_velocities_need_joint_velocities():
    with pytest.raises(ConfigError, match="optimize_initial_trunk_state.*optimize_initial_velocities"):
        make_campaign(controller={"optimize_initial_trunk_state": True})


def test_cli_writes_a_replayable_own_start_and_refuses_bad_input(tmp_path, capsys):
    out = tmp_path / "own"
    assert main(["own-start", str(RESULTS / "walk_track87"), "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {"best.yaml", "campaign.yaml"}
    assert main(["evaluate", str(out), "--duration", "0.6"]) == 0
    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_:
        main(["own-start", str(RESULTS / "walk_track87"), "--out", str(out)])  # not an empty folder
    assert exit_.value.code == 2
    assert "not an empty folder" in capsys.readouterr().err
    stand = tmp_path / "stand"
    assert main(["own-start", str(RESULTS / "stand_upright"), "--out", str(stand)]) == 2
    err = capsys.readouterr().err
    assert "stand_upright" in err and "no simulation.initial_state.state_file" in err and not stand.exists()


def test_initial_activation_parameters_and_fixed_activations_set_the_start():
    c = make_campaign(controller={"optimize_initial_activations": True},
                      simulation={"initial_state": {"activations": {"l_vasti": 0.7}}})
    layout = layout_from_campaign(c)
    row, _, _ = layout.from_dict({"init.r_vasti.act": 0.3})
    act = BatchRollout(RolloutSpec(c), layout).initial_state(row)["act"]
    model = build_model(c)
    assert act[model.actuator("l_vasti").id] == pytest.approx(0.7) and act[model.actuator("r_vasti").id] == 0.3
    fixed = make_campaign(simulation={"initial_state": {"activations": {"l_vasti": 0.7}}})
    layout = layout_from_campaign(fixed)
    assert not any(n.endswith(".act") for n in layout.names)
    row, _, _ = layout.from_dict({})
    assert BatchRollout(RolloutSpec(fixed), layout).initial_state(row)["act"][model.actuator("l_vasti").id] == 0.7
    muscles, joints = model_names()
    with pytest.raises(ConfigError, match="initial_state.activations.l_vastii"):
        campaign_from_dict({"name": "t", "simulation": {"initial_state": {"activations": {"l_vastii": 0.7}}}},
                           muscles=muscles, joints=joints)
