"""Behaviour of the cost terms and the rollout accumulator, against closed forms."""

import numpy as np
import pytest

from reflexctl.measures import (
    AlternationMeter,
    GirdlePhaseMeter,
    antiphase_term,
    clearance_term,
    StepCounter,
    alternation_term,
    row_sum,
    stepping_term,
    MeasureAccumulator,
    cost_of_transport,
    gait_score,
    joint_limit_torque,
    speed_score,
)


def test_cost_of_transport_known_and_minimum_distance():
    cot = cost_of_transport(np.array([5000.0, 5000.0, 5000.0]), 500.0, np.array([10.0, 0.3, -4.0]))
    np.testing.assert_allclose(cot, [1.0, 10.0, 10.0])


def test_speed_score():
    s = speed_score(np.array([1.5, 1.0, 2.0, 0.5, 0.0, -2.0, 3.0]), 1.0, 2.0)
    # scale = min(1, 2) = 1
    np.testing.assert_allclose(s, [1.0, 1.0, 1.0, 0.5, 0.0, -1.0, 0.0])
    # scale never below 0.1
    assert speed_score(0.1, 0.0, 1.0) == pytest.approx(1.0)
    assert speed_score(-0.05, 0.0, 1.0) == pytest.approx(0.5)


def test_gait_score():
    g = gait_score(
        np.array([10.0, 5.0, 10.0, 0.0]), 10.0, np.array([1.5, 1.5, 0.5, 1.5]), 1.0, 2.0
    )
    # in range / fall at half time / half-way below range / immediate fall
    np.testing.assert_allclose(g, [0.0, 0.5, 0.5, 1.0])


def test_joint_limit_torque_signs():
    q = np.array([[0.5, -1.2, 0.0], [1.2, 0.0, -0.7]])
    tau = joint_limit_torque(q, lower=np.array([-1.0, -1.0, -0.5]), upper=np.array([1.0, 1.0, 0.5]))
    np.testing.assert_allclose(tau, [[0.0, 100.0, 0.0], [-100.0, 0.0, 100.0]])


def _run(acc, steps, power, vx, tau, u, alive_until=None):
    for k in range(steps):
        alive = np.ones(acc.n, bool) if alive_until is None else k < alive_until
        acc.update(alive, power, vx, tau, u)


def test_accumulator_constant_inputs_closed_form():
    n, dt, steps = 2, 0.01, 100  # T = 1 s
    acc = MeasureAccumulator(n, dt, v_min=1.0, v_max=2.0, limit_torque_threshold=10.0)
    power = np.array([300.0, 600.0])
    vx = np.array([1.5, 0.5])
    tau = np.array([[30.0, -5.0], [-20.0, 0.0]])  # excess over 10: 20 and 10
    u = np.array([[0.5, 0.5, 0.0], [1.0, 0.0, 0.0]])
    _run(acc, steps, power, vx, tau, u)
    res = acc.result(np.zeros(n), np.array([1.5, 0.5]), duration=1.0, body_mass=100.0,
                     weights={"mcot": 1.0})
    np.testing.assert_allclose(acc.energy, [300.0, 600.0])
    np.testing.assert_allclose(res["time_simulated"], [1.0, 1.0])
    np.testing.assert_allclose(res["mcot"], [300.0 / (100 * 1.5), 600.0 / 100])
    np.testing.assert_allclose(res["gait"], [0.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(res["joint_limit"], [20.0, 10.0])
    np.testing.assert_allclose(res["effort"], [0.5, 1.0])
    np.testing.assert_allclose(res["distance"], [1.5, 0.5])
    np.testing.assert_allclose(res["mean_speed"], [1.5, 0.5])
    np.testing.assert_allclose(res["cost"], res["mcot"])
    res3 = acc.result(np.zeros(n), np.ones(n), 1.0, 100.0, {}, effort_exponent=3)
    np.testing.assert_allclose(res3["effort"], [0.25, 1.0])
    np.testing.assert_allclose(res3["cost"], 0.0)


def test_accumulator_masking_stops_dead_sims():
    n, dt = 2, 0.1
    acc = MeasureAccumulator(n, dt, v_min=1.0, v_max=2.0)
    power = np.array([100.0, 100.0])
    for k in range(10):  # duration 1 s; sim 1 falls after 5 steps
        alive = np.array([True, k < 5])
        vx = np.array([1.5, 1.5 if k < 5 else np.nan])  # dead state may be NaN
        acc.update(alive, power, vx, np.zeros((n, 1)), np.zeros((n, 2)))
    res = acc.result(np.zeros(n), np.array([1.5, 0.75]), 1.0, 50.0, {"gait": 100.0})
    np.testing.assert_allclose(acc.energy, [100.0, 50.0])
    np.testing.assert_allclose(res["time_simulated"], [1.0, 0.5])
    np.testing.assert_allclose(res["gait"], [0.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(res["mean_speed"], [1.5, 1.5])
    np.testing.assert_allclose(res["mcot"], [100 / (50 * 1.5), 50 / 50])
    np.testing.assert_allclose(res["cost"], [0.0, 50.0], atol=1e-9)
    assert np.all(np.isfinite(acc.speed_score_integral))


def test_weights_combine_and_unknown_key_raises():
    acc = MeasureAccumulator(1, 0.5, v_min=1.0, v_max=2.0)
    _run(acc, 2, np.array([200.0]), np.array([0.5]), np.array([[3.0]]), np.array([[1.0, 1.0]]))
    w = {"mcot": 0.1, "gait": 100.0, "joint_limit": 0.01, "effort": 2.0}
    res = acc.result(np.zeros(1), np.array([2.0]), 1.0, 10.0, w)
    terms = {"mcot": 200 / (10 * 2.0), "gait": 0.5, "joint_limit": 3.0, "effort": 2.0}
    for k, v in terms.items():
        assert res[k][0] == pytest.approx(v)
    assert res["cost"][0] == pytest.approx(sum(w[k] * terms[k] for k in w))
    with pytest.raises(ValueError, match="speed"):
        acc.result(np.zeros(1), np.ones(1), 1.0, 10.0, {"speed": 1.0})
    with pytest.raises(ValueError, match="effort_exponent"):
        acc.result(np.zeros(1), np.ones(1), 1.0, 10.0, {}, effort_exponent=4)


def test_accumulator_bad_shape_raises():
    acc = MeasureAccumulator(3, 0.01, 1.0, 2.0)
    with pytest.raises(ValueError, match="metabolic_power"):
        acc.update(np.ones(3, bool), np.ones(2), np.ones(3), np.zeros((3, 1)), np.zeros((3, 1)))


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


def test_clearance_weight_needs_the_term():
    acc = MeasureAccumulator(1, 0.01, 1.0, 2.0)
    with pytest.raises(ValueError, match="clearance"):
        acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "clearance": 5.0})
    out = acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "clearance": 5.0}, clearance=np.array([0.2]))
    assert out["cost"][0] == pytest.approx(out["gait"][0] + 1.0)


def test_stepping_term():
    steps = np.array([[2, 2, 2, 2], [0, 0, 0, 0], [1, 2, 4, 0]])
    assert stepping_term(steps, 2.0).tolist() == [0.0, 1.0, pytest.approx(1 - (0.5 + 1 + 1 + 0) / 4)]
    with pytest.raises(ValueError):
        stepping_term(steps, 0.0)


def test_stepping_weight_needs_the_term():
    acc = MeasureAccumulator(1, 0.01, 1.0, 2.0)
    with pytest.raises(ValueError, match="stepping"):
        acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "stepping": 5.0})
    out = acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "stepping": 5.0}, stepping=np.array([0.5]))
    assert out["stepping"][0] == 0.5 and out["cost"][0] == pytest.approx(out["gait"][0] + 2.5)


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


def _walk_contacts(times, duty, offsets):
    """(T, 4) vertical GRF (N) of limbs in LIMB_ORDER loaded for `duty` of each 1 s cycle,
    starting at the given phase offsets."""
    return np.stack([np.where(((times - o) % 1.0) < duty, 1000.0, 0.0) for o in offsets], axis=1)


def test_alternation_meter_and_term_tell_walk_from_bound_and_held_limb():
    """Measured on synthetic contact traces (4 s at 5 ms): a walk (duty 0.6, LH 0, LF 0.25,
    RF 0.75, RH 0.5) leaves each limb alone in its girdle 40 % of the time and scores 0; a
    bound (left and right in phase) and a stand with one forelimb held up score 1 in the
    girdles concerned; dead simulations stop accumulating."""
    dt, times = 0.005, np.arange(0.0, 4.0, 0.005)
    traces = {
        "walk": _walk_contacts(times, 0.6, (0.0, 0.25, 0.75, 0.5)),
        "bound": _walk_contacts(times, 0.6, (0.0, 0.5, 0.5, 0.0)),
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


def test_alternation_weight_needs_the_term():
    acc = MeasureAccumulator(1, 0.01, 1.0, 2.0)
    with pytest.raises(ValueError, match="alternation"):
        acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "alternation": 5.0})
    out = acc.result(np.zeros(1), np.ones(1), 1.0, 500.0, {"gait": 1.0, "alternation": 5.0},
                     alternation=np.array([0.2]))
    assert out["alternation"][0] == 0.2 and out["cost"][0] == pytest.approx(out["gait"][0] + 1.0)


def test_row_sum_does_not_depend_on_the_batch():
    """A row's sum is bit-identical whether it is summed alone or among others."""
    rng = np.random.default_rng(3)
    a = rng.normal(size=(7, 50)) * 10.0 ** rng.integers(-3, 4, size=(7, 50))
    together = row_sum(a)
    for i in range(len(a)):
        assert together[i] == row_sum(a[i:i + 1])[0]
    assert np.allclose(together, a.sum(axis=1), rtol=1e-12, atol=1e-9)
    assert row_sum(np.zeros((3, 0))).tolist() == [0.0, 0.0, 0.0]


def test_support_distance_caps_the_speed_credit():
    """With support_distance the gait measure scores the mean speed of min(COM, hoof) travel:
    a trunk that moved 2 m over hooves that moved 0.5 m is scored at 0.5 m of travel."""
    acc = MeasureAccumulator(2, 0.01, 0.9, 1.6)
    for _ in range(400):
        acc.update(np.array([True, True]), np.full(2, 500.0), np.full(2, 0.5), np.zeros((2, 1)), np.zeros((2, 1)))
    args = (np.zeros(2), np.array([2.0, 2.0]), 4.0, 500.0, {"gait": 1.0})
    plain = acc.result(*args)
    capped = acc.result(*args, support_distance=np.array([0.5, 3.0]))
    assert capped["gait"][0] == pytest.approx(gait_score(4.0, 4.0, 0.5 / 4.0, 0.9, 1.6))
    assert capped["gait"][1] == pytest.approx(gait_score(4.0, 4.0, 2.0 / 4.0, 0.9, 1.6))  # COM is the lesser
    assert capped["gait"][0] > capped["gait"][1]
    assert plain["gait"][0] == pytest.approx(1.0 - speed_score(0.5, 0.9, 1.6))  # per-step COM score


def test_speed_start_scores_only_the_speed_after_it():
    """A coast: 1.5 m/s for the first 2 s, then 0.5 m/s for 2 s (band 0.9-1.6). Without
    speed_start the per-step score averages the two halves; with speed_start 2 s only the slow
    half counts, over a 2 s window. The support form measures its distances (and the time alive)
    from speed_start as well; a row that fell before speed_start has no scored time (gait 1).
    The reported mean speed still covers the whole run."""
    def coast(speed_start):
        acc = MeasureAccumulator(2, 0.01, 0.9, 1.6, speed_start=speed_start)
        for k in range(400):
            alive = np.array([True, k < 150])
            acc.update(alive, np.full(2, 500.0), np.full(2, 1.5 if k < 200 else 0.5), np.zeros((2, 1)),
                       np.zeros((2, 1)))
        return acc
    end = np.array([4.0, 2.25])  # COM x at termination, m
    plain = coast(0.0).result(np.zeros(2), end, 4.0, 500.0, {"gait": 1.0})
    late = coast(2.0).result(np.zeros(2), end, 4.0, 500.0, {"gait": 1.0})
    slow, fast = speed_score(0.5, 0.9, 1.6), speed_score(1.5, 0.9, 1.6)
    assert plain["gait"][0] == pytest.approx(1.0 - (fast + slow) / 2)
    assert late["gait"][0] == pytest.approx(1.0 - slow)
    assert late["gait"][1] == pytest.approx(1.0)  # fell at 1.5 s: nothing scored after 2 s
    assert plain["gait"][1] == pytest.approx(1.0 - fast * 1.5 / 4.0)
    np.testing.assert_allclose(late["mean_speed"], plain["mean_speed"])
    support = coast(2.0).result(np.zeros(2), end, 4.0, 500.0, {"gait": 1.0},
                                support_distance=np.array([1.0, 0.0]), com_x_speed_start=np.array([3.0, 2.25]))
    assert support["gait"][0] == pytest.approx(gait_score(2.0, 2.0, 1.0 / 2.0, 0.9, 1.6))
    assert support["gait"][1] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="com_x_speed_start"):
        coast(2.0).result(np.zeros(2), end, 4.0, 500.0, {"gait": 1.0}, support_distance=np.ones(2))
    with pytest.raises(ValueError, match="speed_start"):
        coast(2.0).result(np.zeros(2), end, 2.0, 500.0, {"gait": 1.0})
    with pytest.raises(ValueError, match="speed_start"):
        MeasureAccumulator(2, 0.01, 0.9, 1.6, speed_start=-1.0)


def _hoof_swings(times, phases, amplitude=0.4):
    """(T, 4) hoof fore-aft positions relative to the COM, m: sinusoids at 1 Hz with the given
    phase per limb (fractions of a cycle, LIMB_ORDER), offset fore (+0.7) and hind (-0.7)."""
    offset = np.array([-0.7, 0.7, 0.7, -0.7])
    return offset + amplitude * np.sin(2 * np.pi * (times[:, None] - np.asarray(phases)[None, :]))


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
    walk = _hoof_swings(times, (0.0, 0.25, 0.75, 0.5))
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
    small = _hoof_swings(times, (0.0, 0.25, 0.75, 0.5), amplitude=tiny)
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


