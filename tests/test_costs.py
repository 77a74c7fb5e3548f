"""Behaviour of the cost terms (``reflexctl.costs``) against closed forms: each term's functions,
each term's meter on a small synthetic sequence of samples, the registry and ``combine``.

Limbs in LIMB_ORDER (LH, LF, RF, RH); girdles LH-RH and LF-RF.
"""

from types import SimpleNamespace

import numpy as np
import pytest

from conftest import make_campaign
from reflexctl.config import DEFAULT_WEIGHTS
from reflexctl.costs import (CORE_TERMS, SHAPING_TERMS, TERMS, RolloutEnd, RolloutInfo, Sample, build_meters, combine,
                             row_sum)
from reflexctl.costs.alternation import AlternationMeter, alternation_term
from reflexctl.costs.antiphase import FiniteDifference, GirdlePhaseMeter, antiphase_term
from reflexctl.costs.clearance import clearance_term
from reflexctl.costs.effort import EffortMeter
from reflexctl.costs.gait import gait_score, speed_score
from reflexctl.costs.joint_limit import LimitMeter, joint_limit_torque
from reflexctl.costs.drag import DragMeter
from reflexctl.costs.grf_dip import HindProfileMeter, profile_dip
from reflexctl.costs.hard_stop import HardStopMeter, limited_hinges
from reflexctl.costs.lag import FootfallLagMeter, lag_score
from reflexctl.costs.mcot import cost_of_transport
from reflexctl.costs.stepping import stepping_term
from reflexctl.costs.swings import StepCounter
from reflexctl.costs.tracking import Channels, TrackingReference, sample_scores

CONTACT = 100.0  # N: contact threshold of the synthetic rollouts


# ------------------------------------------------------------------------------ synthetic rollouts
def _info(n, duration, sample_dt=0.01, body_mass=100.0, reference=None, start_ids=None, measures=None, **keys):
    """RolloutInfo of n rows with the campaign's measures section (keys given as in a campaign's
    ``measures``); control steps of 5 ms (5 physics steps of 1 ms)."""
    m = measures if measures is not None else make_campaign(measures=keys).measures
    return RolloutInfo(n, duration, sample_dt, 0.005, body_mass, body_mass * 9.81, CONTACT, m, reference,
                       start_ids, 0.001, 5)


def _sample(t, dt, alive, **fields):
    """A Sample of len(alive) rows: every field not given is zeros (2 muscles, 1 limited joint)."""
    alive = np.asarray(alive, dtype=bool)
    n = len(alive)
    base = dict(qpos=np.zeros((n, 3)), qvel=np.zeros((n, 3)), com=np.zeros((n, 3)), u=np.zeros((n, 2)),
                power=np.zeros(n), com_vx=np.zeros(n), limit_torque=np.zeros((n, 1)), grf_z=np.zeros((n, 4)),
                hoof_x=np.zeros((n, 4)), hoof_rel_x=np.zeros((n, 4)), hoof_clearance=np.zeros((n, 4)),
                hoof_pos=np.zeros((n, 4, 3)))
    base.update({k: np.asarray(v, dtype=float) for k, v in fields.items()})
    return Sample(t=float(t), dt=float(dt), alive=alive, **base)


def _end(duration, time_alive, com_x_end=None, com_x_window=None, hoof_x_window=None, hoof_x_end=None):
    """RolloutEnd with COM x starting at 0; time_simulated = time_alive."""
    t = np.asarray(time_alive, dtype=float)
    n = len(t)
    zero4 = np.zeros((n, 4))
    return RolloutEnd(duration, t, t.copy(), np.zeros(n),
                      np.zeros(n) if com_x_end is None else np.asarray(com_x_end, dtype=float),
                      np.zeros(n) if com_x_window is None else np.asarray(com_x_window, dtype=float),
                      zero4 if hoof_x_window is None else np.asarray(hoof_x_window, dtype=float),
                      zero4 if hoof_x_end is None else np.asarray(hoof_x_end, dtype=float))


def _meter(name, info):
    return TERMS[name].meter(info)


# ------------------------------------------------------------------------------ registry and combine
def test_registry_holds_the_study_terms_and_the_shaping_terms():
    """The study's terms are core; every other term is a shaping term; every campaign weight
    names a registered term; tracking is measured only with a reference, hard_stop with a model."""
    assert set(CORE_TERMS) == {"gait", "mcot", "joint_limit", "effort"}
    assert {n for n, t in TERMS.items() if t.core} == set(CORE_TERMS)
    assert set(TERMS) == set(CORE_TERMS) | set(SHAPING_TERMS)
    assert set(DEFAULT_WEIGHTS) <= set(TERMS)
    assert all(TERMS[n].name == n and TERMS[n].__doc__ for n in TERMS)
    info = _info(2, 1.0)
    assert set(build_meters(info)) == set(TERMS) - {"tracking", "hard_stop"}  # hard_stop reads the model's ranges
    ref = TrackingReference(np.zeros((1, 3, 1)), Channels(np.array([0]), 0, 0, 0.0, np.array([1.0])))
    assert "tracking" in build_meters(_info(2, 1.0, reference=ref, start_ids=np.zeros(2, dtype=int)))


def test_combine_weighs_terms_and_refuses_a_weight_on_an_unmeasured_term():
    terms = {"mcot": np.array([2.0, 4.0]), "gait": np.array([0.5, 1.0]), "joint_limit": np.array([3.0, 0.0])}
    w = {"mcot": 0.1, "gait": 100.0, "joint_limit": 0.01, "clearance": 0.0}
    np.testing.assert_allclose(combine(terms, w, 2), [0.2 + 50.0 + 0.03, 0.4 + 100.0])
    assert combine(terms, {}, 2).tolist() == [0.0, 0.0]
    for name in ("clearance", "stepping", "speed"):
        with pytest.raises(ValueError, match=name):
            combine(terms, {"gait": 1.0, name: 5.0}, 2)


def test_row_sum_does_not_depend_on_the_batch():
    """A row's sum is bit-identical whether it is summed alone or among others."""
    rng = np.random.default_rng(3)
    a = rng.normal(size=(7, 50)) * 10.0 ** rng.integers(-3, 4, size=(7, 50))
    together = row_sum(a)
    for i in range(len(a)):
        assert together[i] == row_sum(a[i:i + 1])[0]
    assert np.allclose(together, a.sum(axis=1), rtol=1e-12, atol=1e-9)
    assert row_sum(np.zeros((3, 0))).tolist() == [0.0, 0.0, 0.0]


# ------------------------------------------------------------------------------ mcot
def test_cost_of_transport_known_and_minimum_distance():
    cot = cost_of_transport(np.array([5000.0, 5000.0, 5000.0]), 500.0, np.array([10.0, 0.3, -4.0]))
    np.testing.assert_allclose(cot, [1.0, 10.0, 10.0])


def test_mcot_meter_is_energy_over_mass_and_distance():
    """Constant metabolic power for 1 s (one row dead after 0.5 s, its power then NaN):
    energy / (body mass x max(1 m, COM distance))."""
    meter = _meter("mcot", _info(3, 1.0, body_mass=100.0))
    for k in range(100):
        alive = np.array([True, True, k < 50])
        meter.sample(_sample((k + 1) * 0.01, 0.01, alive, power=[300.0, 600.0, 100.0 if k < 50 else np.nan]))
    term = meter.finish(_end(1.0, [1.0, 1.0, 0.5], com_x_end=[1.5, 0.3, -2.0]))
    np.testing.assert_allclose(term, [300.0 / (100 * 1.5), 600.0 / 100, 50.0 / 100])


# ------------------------------------------------------------------------------ gait
def test_speed_score():
    s = speed_score(np.array([1.5, 1.0, 2.0, 0.5, 0.0, -2.0, 3.0]), 1.0, 2.0)
    # scale = min(1, 2) = 1
    np.testing.assert_allclose(s, [1.0, 1.0, 1.0, 0.5, 0.0, -1.0, 0.0])
    # scale never below 0.1
    assert speed_score(0.1, 0.0, 1.0) == pytest.approx(1.0)
    assert speed_score(-0.05, 0.0, 1.0) == pytest.approx(0.5)
    with pytest.raises(ValueError):
        speed_score(1.0, 2.0, 1.0)


def test_gait_score():
    g = gait_score(
        np.array([10.0, 5.0, 10.0, 0.0]), 10.0, np.array([1.5, 1.5, 0.5, 1.5]), 1.0, 2.0
    )
    # in range / fall at half time / half-way below range / immediate fall
    np.testing.assert_allclose(g, [0.0, 0.5, 0.5, 1.0])


def test_gait_meter_integrates_the_speed_score_over_the_time_alive():
    """Band 1-2 m/s over 1 s: in the band scores 0, half-way below it 0.5; a row that falls at
    0.5 s (its speed NaN after) scores 0.5: the unsimulated time earns nothing."""
    meter = _meter("gait", _info(3, 1.0, target_speed=1.5, speed_tolerance=0.5))
    for k in range(100):
        alive = np.array([True, True, k < 50])
        meter.sample(_sample((k + 1) * 0.01, 0.01, alive, com_vx=[1.5, 0.5, 1.5 if k < 50 else np.nan]))
    np.testing.assert_allclose(meter.finish(_end(1.0, [1.0, 1.0, 0.5])), [0.0, 0.5, 0.5], atol=1e-12)


def _coast(speed_start, speed_from="com"):
    """A coast: 1.5 m/s for the first 2 s, then 0.5 m/s for 2 s (band 0.9-1.6); row 1 falls at 1.5 s."""
    meter = _meter("gait", _info(2, 4.0, target_speed=1.25, speed_tolerance=0.35, speed_start=speed_start,
                                 speed_from=speed_from))
    for k in range(400):
        alive = np.array([True, k < 150])
        meter.sample(_sample((k + 1) * 0.01, 0.01, alive, com_vx=np.full(2, 1.5 if k < 200 else 0.5)))
    return meter


def test_speed_start_scores_only_the_speed_after_it():
    """Without speed_start the per-sample score averages the two halves of the coast; with
    speed_start 2 s only the slow half counts, over a 2 s window. The support form measures its
    distances (and the time alive) from speed_start as well; a row that fell before speed_start
    has no scored time (gait 1). A speed_start at the duration is refused."""
    end = _end(4.0, [4.0, 1.5], com_x_end=[4.0, 2.25])
    slow, fast = speed_score(0.5, 0.9, 1.6), speed_score(1.5, 0.9, 1.6)
    plain, late = _coast(0.0).finish(end), _coast(2.0).finish(end)
    assert plain[0] == pytest.approx(1.0 - (fast + slow) / 2)
    assert late[0] == pytest.approx(1.0 - slow)
    assert late[1] == pytest.approx(1.0)  # fell at 1.5 s: nothing scored after 2 s
    assert plain[1] == pytest.approx(1.0 - fast * 1.5 / 4.0)
    windowed = _end(4.0, [4.0, 1.5], com_x_end=[4.0, 2.25], com_x_window=[3.0, 2.25],
                    hoof_x_window=np.zeros((2, 4)), hoof_x_end=np.array([[1.0] * 4, [0.0] * 4]))
    support = _coast(2.0, "support").finish(windowed)
    assert support[0] == pytest.approx(gait_score(2.0, 2.0, 1.0 / 2.0, 0.9, 1.6))
    assert support[1] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="speed_start"):
        _coast(2.0).finish(_end(2.0, [2.0, 1.5]))


def test_support_distance_caps_the_speed_credit():
    """speed_from support scores the mean speed of min(COM, mean hoof) travel: a trunk that moved
    2 m over hooves that moved 0.5 m in 4 s is scored at 0.5 m of travel; where the hooves went
    further the COM's 2 m count. The COM form scores the per-sample COM speed instead."""
    rows = 2
    for source in ("com", "support"):
        meter = _meter("gait", _info(rows, 4.0, target_speed=1.25, speed_tolerance=0.35, speed_from=source))
        for k in range(400):
            meter.sample(_sample((k + 1) * 0.01, 0.01, np.ones(rows, bool), com_vx=np.full(rows, 0.5)))
        gait = meter.finish(_end(4.0, [4.0, 4.0], com_x_end=[2.0, 2.0],
                                 hoof_x_end=np.array([[0.5] * 4, [3.0] * 4])))
        if source == "com":
            np.testing.assert_allclose(gait, 1.0 - speed_score(0.5, 0.9, 1.6))
        else:
            assert gait[0] == pytest.approx(gait_score(4.0, 4.0, 0.5 / 4.0, 0.9, 1.6))
            assert gait[1] == pytest.approx(gait_score(4.0, 4.0, 2.0 / 4.0, 0.9, 1.6))  # COM is the lesser
            assert gait[0] > gait[1]


# ------------------------------------------------------------------------------ joint_limit
def test_joint_limit_torque_signs():
    q = np.array([[0.5, -1.2, 0.0], [1.2, 0.0, -0.7]])
    tau = joint_limit_torque(q, lower=np.array([-1.0, -1.0, -0.5]), upper=np.array([1.0, 1.0, 0.5]))
    np.testing.assert_allclose(tau, [[0.0, 100.0, 0.0], [-100.0, 0.0, 100.0]])
    with pytest.raises(ValueError):
        joint_limit_torque(q, lower=np.array([1.0, 0.0, 0.0]), upper=np.array([0.0, 1.0, 1.0]))


def test_joint_limit_meter_is_the_time_mean_of_the_limit_torque():
    """sum_j |tau_j| integrated over the time alive / duration (N m); a threshold frees the first
    N m of every joint; a dead row stops accumulating."""
    tau = np.array([[30.0, -5.0], [-20.0, 0.0], [10.0, 10.0]])
    info = _info(3, 1.0)
    meter, freed = _meter("joint_limit", info), LimitMeter(info, threshold=10.0)
    for k in range(100):
        s = _sample((k + 1) * 0.01, 0.01, np.array([True, True, k < 25]), limit_torque=tau)
        meter.sample(s)
        freed.sample(s)
    end = _end(1.0, [1.0, 1.0, 0.25])
    np.testing.assert_allclose(meter.finish(end), [35.0, 20.0, 5.0])
    np.testing.assert_allclose(freed.finish(end), [20.0, 10.0, 0.0])


# ------------------------------------------------------------------------------ effort
@pytest.mark.parametrize("p, expect", [(2, [0.5, 1.0, 0.5]), (3, [0.25, 1.0, 0.5])])
def test_effort_meter_is_the_mean_sum_of_powered_excitations(p, expect):
    """mean over the duration of sum_i u_i^p; excitations above 1 count as 1; the time after a
    fall counts 0 (row 2 falls at half time)."""
    u = np.array([[0.5, 0.5], [1.0, 0.0], [1.5, 0.0]])
    meter = _meter("effort", _info(3, 1.0, effort_exponent=p))
    for k in range(100):
        meter.sample(_sample((k + 1) * 0.01, 0.01, np.array([True, True, k < 50]), u=u))
    np.testing.assert_allclose(meter.finish(_end(1.0, [1.0, 1.0, 0.5])), expect)
    with pytest.raises(ValueError, match="effort_exponent"):
        EffortMeter(_info(1, 1.0, measures=SimpleNamespace(effort_exponent=4)))


# ------------------------------------------------------------------------------ stepping (and the step counter)
def _trace(counter, alive, times, fz, x):
    for t, f, xx in zip(times, fz, x):
        counter.update(alive, t, f, xx)


def test_step_counter_counts_real_steps_only():
    """Four limbs, 5 ms samples over 1 s: (0) one 0.3 s swing landing 0.4 m ahead -> 1 step;
    (1) the same swing but only 0.1 s long -> 0; (2) a 0.3 s swing landing in place -> 0;
    (3) lifted at 0.2 s and never put down -> 0. A dead simulation counts nothing."""
    times = np.arange(0.005, 1.0001, 0.005)
    T = len(times)
    fz = np.full((T, 4), 1000.0)
    x = np.zeros((T, 4))
    swing = (times >= 0.3) & (times < 0.6)
    fz[swing, 0] = 0.0
    x[times >= 0.6, 0] = 0.4
    short = (times >= 0.3) & (times < 0.4)
    fz[short, 1] = 0.0
    x[times >= 0.4, 1] = 0.4
    fz[swing, 2] = 0.0
    fz[times >= 0.2, 3] = 0.0
    c = StepCounter(2, 4, threshold=100.0, min_swing=0.15, min_advance=0.2)
    for t, f, xx in zip(times, fz, x):
        c.update(np.array([True, False]), t, np.stack([f, f]), np.stack([xx, xx]))
    assert c.steps.tolist() == [[1, 0, 0, 0], [0, 0, 0, 0]]
    # two full swings in a row on limb 0
    c = StepCounter(1, 1, threshold=100.0)
    fz2 = np.where((times % 0.5) < 0.2, 0.0, 1000.0)
    x2 = np.floor(times / 0.5) * 0.6 + np.where((times % 0.5) < 0.2, 0.0, 0.6)
    _trace(c, np.array([True]), times, fz2[:, None, None], x2[:, None, None])
    assert c.steps.tolist() == [[2]]


def test_step_counter_with_partners_needs_alternation():
    """Two limbs of a girdle: swinging together (pronk) counts nothing with partners, two
    steps each without; alternating (each lifts while the other stands) counts every step."""
    times = np.arange(0.005, 2.0001, 0.005)
    phase = times % 1.0
    together = np.where(phase < 0.3, 0.0, 1000.0)
    x_step = np.floor(times / 1.0) * 0.5 + np.where(phase < 0.3, 0.0, 0.5)
    fz = np.stack([together, together], axis=1)[:, None, :]
    x = np.stack([x_step, x_step], axis=1)[:, None, :]
    free, paired = StepCounter(1, 2, 100.0), StepCounter(1, 2, 100.0, partner=[1, 0])
    _trace(free, np.array([True]), times, fz, x)
    _trace(paired, np.array([True]), times, fz, x)
    assert free.steps.tolist() == [[2, 2]] and paired.steps.tolist() == [[0, 0]]
    a = np.where(phase < 0.3, 0.0, 1000.0)
    b = np.where((phase >= 0.5) & (phase < 0.8), 0.0, 1000.0)
    xa = np.floor(times / 1.0) * 0.5 + np.where(phase < 0.3, 0.0, 0.5)
    xb = np.floor(times / 1.0) * 0.5 + np.where(phase < 0.8, 0.0, 0.5)
    alt = StepCounter(1, 2, 100.0, partner=[1, 0])
    _trace(alt, np.array([True]), times, np.stack([a, b], axis=1)[:, None, :], np.stack([xa, xb], axis=1)[:, None, :])
    assert alt.steps.tolist() == [[2, 2]]
    with pytest.raises(ValueError, match="partner"):
        StepCounter(1, 2, 100.0, partner=[1, 0, 2])


def test_stepping_term():
    steps = np.array([[2, 2, 2, 2], [0, 0, 0, 0], [1, 2, 4, 0]])
    assert stepping_term(steps, 2.0).tolist() == [0.0, 1.0, pytest.approx(1 - (0.5 + 1 + 1 + 0) / 4)]
    with pytest.raises(ValueError):
        stepping_term(steps, 0.0)


def _walk_contacts(times, duty, offsets):
    """(T, 4) vertical GRF (N) of limbs in LIMB_ORDER loaded for `duty` of each 1 s cycle,
    starting at the given phase offsets."""
    return np.stack([np.where(((times - o) % 1.0) < duty, 1000.0, 0.0) for o in offsets], axis=1)


WALK = (0.0, 0.25, 0.75, 0.5)  # LH, LF, RF, RH phase offsets of a lateral-sequence walk
BOUND = (0.0, 0.5, 0.5, 0.0)  # left and right of each girdle in phase


@pytest.mark.parametrize("needs_support", [True, False])
def test_stepping_meter_credits_alternating_steps(needs_support):
    """Synthetic 3 s at 5 ms (duty 0.6, hooves advancing 1 m/s, so every 0.4 s swing lands 0.4 m
    ahead), step_rate 0.5/s: a walk takes 2-3 steps per limb, more than the 1.5 for full credit,
    and scores 0; a stand scores 1; a bound scores 1 when a step needs the other limb of its
    girdle loaded at lift-off (step_needs_support), 0 otherwise; a row dead from the start 1."""
    times = np.arange(0.005, 3.0001, 0.005)
    traces = [_walk_contacts(times, 0.6, WALK), np.full((len(times), 4), 1000.0),
              _walk_contacts(times, 0.6, BOUND), _walk_contacts(times, 0.6, WALK)]
    meter = _meter("stepping", _info(4, 3.0, sample_dt=0.005, step_rate=0.5, step_needs_support=needs_support))
    for i, t in enumerate(times):
        meter.sample(_sample(t, 0.005, [True, True, True, False], grf_z=np.stack([tr[i] for tr in traces]),
                             hoof_x=np.full((4, 4), t)))
    term = meter.finish(_end(3.0, [3.0, 3.0, 3.0, 0.0]))
    assert term.tolist() == [0.0, 1.0, 1.0 if needs_support else 0.0, 1.0]


# ------------------------------------------------------------------------------ clearance
def test_step_counter_grades_swing_clearance_from_the_lift_off_height():
    """One live and one dead simulation, three limbs, 5 ms samples: (0) two 0.3 s swings rising
    4 cm then 2 cm above a 1 cm lift-off height, landing where they lifted (clearance is graded
    whether or not the swing advances) -> shortfalls 0.5 and 0.75 of an 8 cm target; (1) a
    0.1 s swing rising 20 cm -> too short to be graded; (2) a 0.3 s swing rising 10 cm -> 0.
    The dead simulation grades nothing; without heights nothing is graded."""
    times = np.arange(0.005, 2.0001, 0.005)
    fz = np.full((len(times), 3), 1000.0)
    z = np.full((len(times), 3), 0.01)
    for a, rise in ((0.2, 0.04), (1.2, 0.02)):
        s = (times >= a) & (times < a + 0.3)
        fz[s, 0] = 0.0
        z[s, 0] = 0.01 + rise * np.sin(np.pi * (times[s] - a) / 0.3)
    s = (times >= 0.5) & (times < 0.6)
    fz[s, 1], z[s, 1] = 0.0, 0.21
    s = (times >= 0.7) & (times < 1.0)
    fz[s, 2], z[s, 2] = 0.0, 0.01 + 0.1 * np.sin(np.pi * (times[s] - 0.7) / 0.3)
    c = StepCounter(2, 3, threshold=100.0, min_swing=0.15, clearance_target=0.08)
    plain = StepCounter(1, 3, threshold=100.0)
    x = np.zeros(3)
    for t, f, h in zip(times, fz, z):
        c.update(np.array([True, False]), t, np.stack([f, f]), np.stack([x, x]), np.stack([h, h]))
        plain.update(np.array([True]), t, f[None], x[None])
    assert c.swings.tolist() == [[2, 0, 1], [0, 0, 0]]
    assert c.shortfall[0] == pytest.approx([0.5 + 0.75, 0.0, 0.0], abs=0.01)
    assert c.shortfall[1].tolist() == [0.0, 0.0, 0.0]
    assert plain.swings.sum() == 0
    assert clearance_term(c.shortfall, c.swings) == pytest.approx([1.25 / 3, 1.0], abs=0.01)
    with pytest.raises(ValueError, match="clearance_target"):
        StepCounter(1, 1, 100.0, clearance_target=0.0)


def test_clearance_meter_grades_every_swing_against_the_target():
    """Each limb in turn takes one 0.3 s swing (2.5 s at 5 ms), its hoof rising 4 cm above the
    floor, target 8 cm: each swing falls half short and the term is 0.5; swings rising 10 cm
    score 0; a stand has no swing and scores 1."""
    times = np.arange(0.005, 2.5001, 0.005)
    grf, bump = np.full((len(times), 4), 1000.0), np.zeros((len(times), 4))
    for limb in range(4):
        a = 0.2 + 0.5 * limb
        s = (times >= a - 1e-9) & (times < a + 0.3 - 1e-9)
        grf[s, limb] = 0.0
        bump[s, limb] = np.sin(np.pi * (times[s] - a) / 0.3)
    grfs = [grf, grf, np.full_like(grf, 1000.0)]
    heights = [0.04 * bump, 0.10 * bump, np.zeros_like(bump)]
    meter = _meter("clearance", _info(3, 2.5, sample_dt=0.005, clearance_target=0.08))
    for i, t in enumerate(times):
        meter.sample(_sample(t, 0.005, np.ones(3, bool), grf_z=np.stack([g[i] for g in grfs]),
                             hoof_clearance=np.stack([h[i] for h in heights])))
    term = meter.finish(_end(2.5, [2.5, 2.5, 2.5]))
    assert term[0] == pytest.approx(0.5, abs=1e-3)
    assert term[1] == 0.0 and term[2] == 1.0


# ------------------------------------------------------------------------------ alternation
def test_alternation_meter_and_term_tell_walk_from_bound_and_held_limb():
    """Measured on synthetic contact traces (4 s at 5 ms): a walk (duty 0.6, LH 0, LF 0.25,
    RF 0.75, RH 0.5) leaves each limb alone in its girdle 40 % of the time and scores 0; a
    bound (left and right in phase) and a stand with one forelimb held up score 1 in the
    girdles concerned; dead simulations stop accumulating."""
    dt, times = 0.005, np.arange(0.0, 4.0, 0.005)
    traces = {
        "walk": _walk_contacts(times, 0.6, WALK),
        "bound": _walk_contacts(times, 0.6, BOUND),
        "held": np.stack([np.full_like(times, 1000.0), np.zeros_like(times), np.full_like(times, 1000.0),
                          np.full_like(times, 1000.0)], axis=1),
    }
    meter = AlternationMeter(4, threshold=100.0)
    for i, t in enumerate(times):
        grf = np.stack([traces["walk"][i], traces["bound"][i], traces["held"][i], traces["walk"][i]])
        meter.update(np.array([True, True, True, t < 2.0]), dt, grf)
    assert meter.alone[0] == pytest.approx(np.full(4, 0.4 * 4.0), abs=2 * dt)
    assert meter.alone[1].tolist() == [0.0, 0.0, 0.0, 0.0]
    assert meter.alone[2].tolist() == [0.0, 0.0, pytest.approx(4.0), 0.0]  # RF alone, always the same one
    assert meter.alone[3] == pytest.approx(np.full(4, 0.4 * 2.0), abs=2 * dt)  # dead after 2 s
    term = alternation_term(meter.alone, 4.0, 0.3)
    assert term[0] == 0.0 and term[1] == 1.0 and term[2] == 1.0
    assert term[3] == pytest.approx(1.0 - 0.8 / 1.2, abs=0.01)
    with pytest.raises(ValueError):
        alternation_term(meter.alone, 4.0, 0.0)
    with pytest.raises(ValueError):
        AlternationMeter(1, threshold=-1.0)


def test_alternation_term_meter_reads_contacts_at_the_rollouts_threshold():
    """The registered term over Samples: a walk scores 0, a bound 1 (alternation_fraction 0.3);
    loads at or below the rollout's contact threshold are no contact."""
    times = np.arange(0.005, 4.0001, 0.005)
    walk = _walk_contacts(times, 0.6, WALK)
    light = np.where(walk > 0, CONTACT, 0.0)  # the walk's loads, at the threshold: never in contact
    traces = [walk, _walk_contacts(times, 0.6, BOUND), light + np.array([0.0, 0.0, 0.0, 1000.0])]
    meter = _meter("alternation", _info(3, 4.0, sample_dt=0.005, alternation_fraction=0.3))
    for i, t in enumerate(times):
        meter.sample(_sample(t, 0.005, np.ones(3, bool), grf_z=np.stack([tr[i] for tr in traces])))
    term = meter.finish(_end(4.0, [4.0, 4.0, 4.0]))
    assert term.tolist() == [0.0, 1.0, 1.0]


# ------------------------------------------------------------------------------ antiphase
def _hoof_swings(times, phases, amplitude=0.4):
    """(T, 4) hoof fore-aft positions relative to the COM, m: sinusoids at 1 Hz with the given
    phase per limb (fractions of a cycle, LIMB_ORDER), offset fore (+0.7) and hind (-0.7)."""
    offset = np.array([-0.7, 0.7, 0.7, -0.7])
    return offset + amplitude * np.sin(2 * np.pi * (times[:, None] - np.asarray(phases)[None, :]))


def test_finite_difference():
    fd = FiniteDifference()
    assert fd.update(0.0, np.array([1.0])) is None
    np.testing.assert_allclose(fd.update(0.5, np.array([2.0])), [2.0])
    assert fd.update(0.5, np.array([3.0])) is None  # not later than the previous sample


@pytest.mark.parametrize(("signal", "tiny"), [("velocity", 0.004), ("position", 0.014)])
def test_antiphase_term_grades_walk_bound_stand_and_falls(signal, tiny):
    """Synthetic hoof traces (6 s at 5 ms, window from 1 s): a walk (LH 0, LF 0.25, RF 0.75,
    RH 0.5) has each girdle in exact antiphase and scores 0; a bound (left = right) scores 1;
    hooves that do not move score 0.5; a phase lag of 1/8 cycle gives the closed form
    (1 + cos(2 pi lag)) / 2 in between; a walk that falls halfway through the window scores
    0.5 x 0 + 0.5 x 1; samples well before the window and a dead row's NaN never enter; a
    swing below the floor (std 5 cm, or 5 cm/s) earns little. Same for both signals."""
    dt, duration, start = 0.005, 6.0, 1.0
    times = np.arange(dt, duration + dt / 2, dt)
    walk = _hoof_swings(times, WALK)
    traces = [walk, _hoof_swings(times, (0.0, 0.25, 0.25, 0.0)), np.tile(walk[0], (len(times), 1)),
              _hoof_swings(times, (0.0, 0.25, 0.375, 0.125)), walk]
    meter = GirdlePhaseMeter(len(traces), start, signal)
    died = 3.5
    for i, t in enumerate(times):
        x = np.stack([tr[i] for tr in traces])
        if t < start - 0.5:
            x[0] = 5.0  # garbage well before the window
        alive = np.array([True, True, True, True, t < died])
        if not alive[4]:
            x[4] = np.nan
        meter.update(alive, t, x)
    time_alive = np.array([duration] * 4 + [died])
    term = antiphase_term(meter, time_alive, duration, amplitude_floor=0.05)
    assert term[0] == pytest.approx(0.0, abs=1e-3)
    assert term[1] == pytest.approx(1.0, abs=1e-3)
    assert term[2] == pytest.approx(0.5)
    assert term[3] == pytest.approx((1 + np.cos(2 * np.pi * 0.125)) / 2, abs=1e-3)
    assert term[4] == pytest.approx(0.5 * 0.0 + 0.5 * 1.0, abs=2e-3)
    jitter = GirdlePhaseMeter(1, start, signal)
    small = _hoof_swings(times, WALK, amplitude=tiny)
    for i, t in enumerate(times):
        jitter.update(np.array([True]), t, small[i:i + 1])
    assert 0.4 < antiphase_term(jitter, np.array([duration]), duration, 0.05)[0] < 0.5
    with pytest.raises(ValueError):
        antiphase_term(meter, time_alive, start, 0.05)


def test_antiphase_velocity_signal_ignores_slow_drift_that_the_position_signal_rewards():
    """Hooves striding in phase (a bound) while the left ones drift back and the right ones
    forward by 0.5 m over the run: the position signal mistakes the drift for antiphase
    (below 0.5), the velocity signal still sees the bound (above 0.9). Bad signals are refused."""
    dt, duration = 0.005, 10.0
    times = np.arange(dt, duration + dt / 2, dt)
    bound = _hoof_swings(times, (0.0, 0.25, 0.25, 0.0), amplitude=0.1)
    drift = 0.5 * (times / duration)[:, None] * np.array([-1.0, -1.0, 1.0, 1.0])
    scores = {}
    for signal in ("position", "velocity"):
        meter = GirdlePhaseMeter(1, 1.0, signal)
        for i, t in enumerate(times):
            meter.update(np.array([True]), t, (bound + drift)[i:i + 1])
        scores[signal] = antiphase_term(meter, np.array([duration]), duration, 0.05)[0]
    assert scores["position"] < 0.5 < 0.9 < scores["velocity"]
    with pytest.raises(ValueError, match="signal"):
        GirdlePhaseMeter(1, 1.0, "acceleration")


def test_antiphase_term_meter_reads_the_hooves_relative_to_the_com():
    """The registered term over Samples (window from antiphase_start 1 s of 4 s): a walk scores
    about 0, a bound about 1; a rollout too short to reach the window scores 1 for every row."""
    times = np.arange(0.005, 4.0001, 0.005)
    traces = [_hoof_swings(times, WALK), _hoof_swings(times, BOUND)]
    meter = _meter("antiphase", _info(2, 4.0, sample_dt=0.005, antiphase_start=1.0))
    for i, t in enumerate(times):
        meter.sample(_sample(t, 0.005, np.ones(2, bool), hoof_rel_x=np.stack([tr[i] for tr in traces])))
    term = meter.finish(_end(4.0, [4.0, 4.0]))
    assert term[0] == pytest.approx(0.0, abs=1e-3) and term[1] == pytest.approx(1.0, abs=1e-3)
    short = _meter("antiphase", _info(2, 0.5, sample_dt=0.005, antiphase_start=1.0))
    assert short.finish(_end(0.5, [0.5, 0.2])).tolist() == [1.0, 1.0]


# ------------------------------------------------------------------------------ feedforward
def test_feedforward_meter_is_the_mean_pattern_size_over_the_time_alive():
    """Once per control step (5 ms) the controller's "feedforward" output (N, M): the term is the
    mean over the time alive of |pattern| averaged over muscles; a row that falls halfway keeps
    its mean; a controller without the pattern scores 0."""
    info = _info(3, 1.0)
    meter, pure = _meter("feedforward", info), _meter("feedforward", info)
    bias = np.array([[0.2, -0.2, 0.0, 0.0], [0.4, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])
    for k in range(200):
        alive = np.array([True, k < 100, True])
        meter.control(alive, 0.005, {"feedforward": bias})
        pure.control(alive, 0.005, {})
    end = RolloutEnd(1.0, np.array([1.0, 0.5, 1.0]), np.array([1.0, 0.5, 1.0]), np.zeros(3), np.zeros(3),
                     np.zeros(3), np.zeros((3, 4)), np.zeros((3, 4)))
    np.testing.assert_allclose(meter.finish(end), [0.1, 0.1, 0.0], rtol=1e-12)
    assert pure.finish(end).tolist() == [0.0, 0.0, 0.0]


# ------------------------------------------------------------------------------ tracking
def _tracking(values, alive_cap=1.0, speed_band=0.5):
    """Reference over channels qpos[1] (0.03 m), qpos[2] (0.05 rad) and the forward speed qvel[0]
    (0.2 m/s), values (K, S, 3)."""
    channels = Channels(np.array([1, 2]), 0, 0, 0.0, np.array([0.03, 0.05, 0.2]))
    return TrackingReference(np.asarray(values, dtype=float), channels, alive_cap, speed_band)


def _state(values):
    """qpos (N, 3), qvel (N, 3) whose tracked channels are values (N, 3)."""
    v = np.asarray(values, dtype=float)
    n = len(v)
    qpos, qvel = np.zeros((n, 3)), np.zeros((n, 3))
    qpos[:, 1], qpos[:, 2], qvel[:, 0] = v[:, 0], v[:, 1], v[:, 2]
    return qpos, qvel


def test_tracking_meter_scores_the_mean_scaled_error_against_each_rows_start():
    """Two starts, four samples each. A row that copies its start's reference scores 0; one off by
    one scale on one of the three channels scores 1/3; one that falls after two samples scores
    the mean of 0, 0, 1, 1; samples the rollout never reached score 1."""
    rng = np.random.default_rng(0)
    ref = _tracking(rng.normal(size=(2, 4, 3)))
    ids = np.array([0, 1, 1])
    info = _info(3, 0.02, sample_dt=0.005, reference=ref, start_ids=ids)
    meter, cut = _meter("tracking", info), _meter("tracking", info)
    for j in range(4):
        values = ref.values[ids, j].copy()
        values[1, 0] += 0.03
        qpos, qvel = _state(values)
        s = _sample((j + 1) * 0.005, 0.005, np.array([True, True, j < 2]), qpos=qpos, qvel=qvel)
        meter.sample(s)
        if j < 3:
            cut.sample(s)
    np.testing.assert_allclose(meter.finish(_end(0.02, [0.02] * 3)), [0.0, 1 / 3, 0.5], atol=1e-12)
    np.testing.assert_allclose(cut.finish(_end(0.02, [0.02] * 3)), [0.25, 0.5, 0.5], atol=1e-12)


def test_tracking_sample_scores_cap_and_speed_band():
    """A sample scores min(alive_cap, mean squared scaled error); with alive_cap < 1 a live
    sample more than speed_band m/s off the reference's speed scores 1; a dead or non-finite one
    scores 1."""
    scale = np.array([0.1, 0.2])
    ref = np.zeros((4, 2))
    values = np.array([[0.1, 0.0], [1.0, 0.0], [0.0, 0.5], [np.nan, 0.0]])
    alive = np.array([True, True, True, True])
    np.testing.assert_allclose(sample_scores(values, ref, scale, alive), [0.5, 1.0, 1.0, 1.0])
    capped = sample_scores(values, ref, scale, alive, alive_cap=0.3, speed_band=0.4)
    np.testing.assert_allclose(capped, [0.3, 0.3, 1.0, 1.0])  # row 2: 0.5 m/s off the reference speed
    assert sample_scores(values[:1], ref[:1], scale, np.array([False])).tolist() == [1.0]


# ------------------------------------------------------------------------------ lag
def test_lag_score_is_zero_in_the_band_and_one_opposite_circularly():
    s = lag_score([0.25, 0.30, 0.20, 0.0, 0.75, 0.5, 0.95], 0.25, 0.05)
    assert s == pytest.approx([0.0, 0.0, 0.0, 0.2 / 0.45, 1.0, 0.2 / 0.45, 0.25 / 0.45])
    with pytest.raises(ValueError, match="tolerance"):
        lag_score(0.1, 0.25, 0.5)


@pytest.mark.parametrize("offsets, expect", [(WALK, 0.0), ((0.0, 0.0, 0.5, 0.5), 0.2 / 0.45),
                                             ((0.0, 0.5, 0.0, 0.5), 0.2 / 0.45), ((0.0, 0.1, 0.6, 0.5), 0.1 / 0.45)])
def test_lag_meter_places_each_fore_touchdown_in_its_hind_stride(offsets, expect):
    """Synthetic 4 s at 5 ms with 1 s strides (duty 0.6): a lateral-sequence walk (lag 0.25) scores 0,
    a pace (lag 0) and a trot (lag 0.5) 0.2/0.45 at the default 0.25 +- 0.05, a lag of 0.1 on each side
    0.1/0.45; a stand has no footfalls and scores 1, as does a row dead from the start."""
    times = np.arange(0.005, 4.0001, 0.005)
    traces = [_walk_contacts(times, 0.6, offsets), np.full((len(times), 4), 1000.0), _walk_contacts(times, 0.6, offsets)]
    meter = _meter("lag", _info(3, 4.0, sample_dt=0.005))
    for i, t in enumerate(times):
        meter.sample(_sample(t, 0.005, [True, True, False], grf_z=np.stack([tr[i] for tr in traces])))
    term = meter.finish(_end(4.0, [4.0, 4.0, 0.0]))
    assert term == pytest.approx([expect, 1.0, 1.0], abs=0.012)  # touchdowns fall on 5 ms samples


def test_lag_meter_ignores_chatter_shorter_than_min_swing():
    """A walk whose hooves each lose contact for 20 ms in mid-stance scores as the clean walk does."""
    times = np.arange(0.005, 4.0001, 0.005)
    grf = _walk_contacts(times, 0.6, WALK)
    chatter = ((times[:, None] - np.asarray(WALK)) % 1.0 > 0.3) & ((times[:, None] - np.asarray(WALK)) % 1.0 < 0.32)
    grf = np.where(chatter, 0.0, grf)
    meter = FootfallLagMeter(1, CONTACT, 0.15, 0.25, 0.05)
    for i, t in enumerate(times):
        meter.update([True], t, grf[i][None])
    assert meter.term() == pytest.approx([0.0]) and meter.count[0] >= 4


# ------------------------------------------------------------------------------ drag and hard_stop
def test_drag_meter_counts_skimming_and_scuffs_in_mid_swing_only():
    """1 s strides at 5 ms samples, stance the first 0.6 s: row 0 lifts its hooves 5 cm in swing
    (no drag), row 1 skims at 2 mm (all mid-swing samples drag), row 2 lifts 5 cm but scuffs the
    floor for 10 ms in every swing (those samples drag, the swing goes on), row 3 touches down for
    50 ms in mid-swing (a stance: the samples after it, 0.04 s into the new swing, count again)."""
    times = np.arange(0.005, 4.0001, 0.005)
    phase = times % 1.0
    stance = phase < 0.6
    grf = np.where(stance, 1000.0, 0.0)
    z = np.where(stance, 0.0, 0.05)
    rows_grf = [grf, grf, np.where((phase >= 0.8) & (phase < 0.81), 1000.0, grf),
                np.where((phase >= 0.75) & (phase < 0.8), 1000.0, grf)]
    rows_z = [z, np.where(stance, 0.0, 0.002), np.where((phase >= 0.8) & (phase < 0.81), 0.0, z),
              np.where((phase >= 0.75) & (phase < 0.8), 0.0, z)]
    meter = DragMeter(4, CONTACT, 0.005)
    for i, t in enumerate(times):
        meter.update(np.ones(4, dtype=bool), t, np.stack([np.full(4, g[i]) for g in rows_grf]),
                     np.stack([np.full(4, h[i]) for h in rows_z]))
    share = meter.dragging[:, 0] / meter.midswing[:, 0]
    assert share[0] == 0.0 and share[1] == 1.0
    assert share[2] == pytest.approx(2 / 72, abs=0.01)  # 2 scuff samples of (0.4 - 0.04) s / 5 ms
    assert meter.dragging[3, 0] == 0.0 and meter.midswing[3, 0] < meter.midswing[0, 0]
    assert meter.term()[1] == 1.0


def test_hard_stop_meter_is_the_time_share_at_any_rigid_stop():
    meter = HardStopMeter(2, np.array([0, 1]), np.array([-0.5, -1.0]), np.array([0.5, 1.0]))
    for k in range(10):
        q = np.array([[0.499 if k < 5 else 0.0, 0.0], [0.0, 0.2]])  # row 0 at joint 0's stop half the time
        meter.sample(_sample(k * 0.1, 0.1, [True, True], qpos=q))
    assert meter.finish(_end(1.0, [1.0, 1.0])) == pytest.approx([0.5, 0.0])


def test_hard_stop_reads_the_limb_hinges_of_the_model():
    from reflexctl.engine import build_model

    model = build_model(make_campaign())
    adr, lo, hi = limited_hinges(model)
    names = {model.joint(j).name for j in range(model.njnt) if model.jnt_qposadr[j] in set(adr)}
    assert "l_wrist" in names and not any(n.startswith("root_") for n in names) and np.all(lo < hi)


# ------------------------------------------------------------------------------ grf_dip
def _hind_stances(profile, times, duty=0.6):
    """(T, 4) vertical GRF (N) whose hinds carry `profile(s)` body weights over each stance (s the
    fraction of stance, 1 s strides), the fores nothing; body weight 1000 N."""
    s = (times % 1.0) / duty
    fz = np.where(s < 1.0, 1000.0 * profile(np.clip(s, 0, 1)), 0.0)
    return np.stack([fz, np.zeros_like(fz), np.zeros_like(fz), fz], axis=1)


def test_grf_dip_term_scores_a_hump_and_passes_an_m():
    """Hind stances of 0.6 s at 5 ms: an M (two bumps, 0.2 BW dip) scores 0, a single half-sine of
    0.5 BW scores (0.03 - dip) / 0.2 with its (negative) dip, and a row that never stands 1."""
    times = np.arange(0.005, 6.0001, 0.005)
    m_shape = lambda s: 0.3 - 0.2 * np.cos(4 * np.pi * s)  # noqa: E731  (peaks at 25 and 75 %)
    hump = lambda s: 0.5 * np.sin(np.pi * s)  # noqa: E731
    rows = [_hind_stances(m_shape, times), _hind_stances(hump, times), np.zeros((len(times), 4))]
    meter = HindProfileMeter(3, 10.0, 1000.0, 0.005)
    for i in range(len(times)):
        meter.update(np.ones(3, dtype=bool), np.stack([r[i] for r in rows]))
    assert meter.count[0].tolist() == [6, 6] and meter.count[2].tolist() == [0, 0]
    dip = profile_dip(meter.profiles()[1])
    assert np.all(dip < -0.02) and profile_dip(meter.profiles()[0]).min() > 0.1
    assert meter.term() == pytest.approx([0.0, (0.03 - dip.mean()) / 0.2, 1.0], abs=1e-9)


def test_grf_dip_meter_leaves_out_chatter_and_standing():
    """Contacts shorter than 0.1 s and a stance longer than 3 s are not gait stances."""
    times = np.arange(0.005, 8.0001, 0.005)
    chatter = np.where((times % 0.5) < 0.05, 1000.0, 0.0)  # 50 ms touches
    standing = np.where(times < 4.0, 1000.0, 0.0)  # one 4 s stance
    meter = HindProfileMeter(2, 10.0, 1000.0, 0.005)
    for i in range(len(times)):
        meter.update(np.ones(2, dtype=bool), np.array([[chatter[i], 0, 0, chatter[i]], [standing[i], 0, 0, standing[i]]]))
    assert meter.count.tolist() == [[0, 0], [0, 0]] and meter.term().tolist() == [1.0, 1.0]
