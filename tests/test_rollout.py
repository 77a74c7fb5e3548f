"""Behaviour of the batched closed-loop engine (``reflexctl.engine``): determinism, termination,
recording, cost bookkeeping, starts, and the open-loop replay the benchmark relies on.

Short rollouts (0.3-0.5 s simulated) keep the file fast; the default controllers of the
layout fall within about 0.3 s, which exercises termination too.
"""

import os

import mujoco
import numpy as np
import pytest

import horse_mjcf
from conftest import make_campaign
from reflexctl.bench import default_population, replay
from reflexctl.config import ConfigError, load_campaign
from reflexctl.controllers import ReflexLayout, layout_from_campaign, muscle_limbs, read_parameter_file
from reflexctl.costs.gait import gait_score, speed_score
from reflexctl.engine import (BatchRollout, LocalEvaluator, RolloutSpec, ShardTiming, StartState, build_model,
                              hoof_spheres, muscle_passive_force)

CAMPAIGN = make_campaign(simulation={"duration": 0.5})
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _sim(**simulation):
    """A campaign with these simulation keys (the rest default); initial_state and termination
    are sections of their own."""
    return make_campaign(simulation=simulation)


@pytest.fixture(scope="module")
def layout():
    return ReflexLayout.from_model(build_model(CAMPAIGN))


@pytest.fixture(scope="module")
def params(layout):
    return default_population(layout, 4, seed=11)  # (4, P)


@pytest.fixture(scope="module")
def local(layout):
    with LocalEvaluator(CAMPAIGN, layout, workers=1) as ev:
        yield ev


def _assert_same(a, b, rows_a=slice(None), rows_b=slice(None)):
    """Bit-identical cost, terms, fell and time_simulated (rows selected from each)."""
    assert np.array_equal(a.cost[rows_a], b.cost[rows_b])
    assert np.array_equal(a.fell[rows_a], b.fell[rows_b])
    assert np.array_equal(a.time_simulated[rows_a], b.time_simulated[rows_b])
    assert a.terms.keys() == b.terms.keys()
    for k in a.terms:
        assert np.array_equal(a.terms[k][rows_a], b.terms[k][rows_b]), k


def _zero_controller(layout):
    """All excitations 0: C0 = 0 and every gain 0 (initial state at 'stand')."""
    return np.zeros((1, layout.size))


# ------------------------------------------------------------------------------ determinism
def test_same_results_any_worker_count_batch_and_order(layout, params, local):
    ref = local.evaluate(params)
    assert np.all(np.isfinite(ref.cost))
    with LocalEvaluator(CAMPAIGN, layout, workers=2) as ev2:
        _assert_same(ref, ev2.evaluate(params))
        recs2 = ev2.evaluate(params, record=True).recordings  # rows dealt out in turn, put back in order
    recs1 = local.evaluate(params, record=True).recordings
    assert len(recs1) == len(recs2) == len(params)
    for a, b in zip(recs1, recs2):
        assert np.array_equal(a.com, b.com) and np.array_equal(a.time, b.time)
    assert not np.array_equal(recs1[0].com, recs1[1].com)
    for i in range(len(params)):
        _assert_same(ref, local.evaluate(params[i: i + 1]), [i], [0])
    _assert_same(ref, local.evaluate(params[::-1]), slice(None), slice(None, None, -1))
    _assert_same(ref, local.evaluate(params))  # repeat: no state left over between calls


def test_shard_timing_straggle():
    assert ShardTiming(1.0, (0.5, 0.5)).straggle == 0.0
    assert ShardTiming(1.0, (1.0, 0.5)).straggle == pytest.approx(0.25)  # the short shard idle half the time
    assert ShardTiming(1.0, (0.8,)).straggle == 0.0 and ShardTiming(0.0, (0.0, 0.0)).straggle == 0.0


def test_evaluations_say_how_long_each_shard_was_busy(layout, params, local):
    """One shard in process, one per worker in a pool; each shard's busy time lies within the
    evaluation's wall time."""
    one = local.evaluate(params).timing
    assert len(one.busy_s) == 1 and 0 < one.busy_s[0] <= one.wall_s
    with LocalEvaluator(CAMPAIGN, layout, workers=2) as ev2:
        two = ev2.evaluate(params).timing
    assert len(two.busy_s) == 2 and all(0 < b <= two.wall_s for b in two.busy_s)
    assert 0.0 <= two.straggle < 1.0


def test_evaluator_refuses_wrong_shapes(layout, params, local):
    with pytest.raises(ValueError, match="parameters"):
        local.evaluate(params[:, :-1])
    with pytest.raises(ValueError, match="start_ids"):
        local.evaluate(params, start_ids=np.zeros(3, dtype=int))
    with pytest.raises(ValueError, match="start_ids"):
        local.evaluate(params, start_ids=np.ones(4, dtype=int))  # the campaign has one start


# ------------------------------------------------------------------------------ termination
def test_zero_excitation_falls_early(layout):
    c = _sim(duration=1.0)
    with LocalEvaluator(c, layout, workers=1) as ev:
        res = ev.evaluate(_zero_controller(layout))
    assert res.fell[0]
    assert 0.0 < res.time_simulated[0] < c.simulation.duration
    assert res.terms["time_simulated"][0] <= res.time_simulated[0]
    assert np.isfinite(res.cost[0])


@pytest.mark.parametrize("case", ["speed", "gains"])
def test_nan_row_does_not_spoil_the_batch(layout, params, local, case):
    bad = params[1].copy()
    if case == "speed":
        bad[layout.index("init.forward_speed")] = 1e6  # m/s: unstable at the first step
    else:
        bad[layout.select(["*.KL", "*.KF"])] *= 1e6
    batch = np.vstack([params[0], bad, params[2]])
    res = local.evaluate(batch)
    if case == "speed":  # the blow-up is caught at the first measure sample
        assert res.fell[1] and res.time_simulated[1] == pytest.approx(CAMPAIGN.simulation.control_dt)
    # (huge gains make every excitation bang-bang 0 or 1; whether that row falls within 0.5 s
    # depends on the model, so only its neighbours are checked)
    alone = local.evaluate(params[[0, 2]])
    _assert_same(alone, res, slice(None), [0, 2])
    res_bad = local.evaluate(bad[None])  # alone too: no crash even if it dies at its first step
    assert res_bad.fell[0] == res.fell[1] and res_bad.time_simulated[0] == res.time_simulated[1]
    assert np.isfinite(res_bad.terms["distance"][0])


# ------------------------------------------------------------------------------ recording
def test_recording_shapes_grf_and_com(layout):
    c = _sim(duration=0.3, control_dt=0.001)
    s = c.simulation
    x = np.zeros((1, layout.size))
    x[0, layout.select(["*.C0"])] = 0.5  # co-contraction: stands a little longer
    with LocalEvaluator(c, layout, workers=1) as ev:
        res = ev.evaluate(x, record=True)
        model = ev.model
    (rec,) = res.recordings
    T = int(round(res.time_simulated[0] / (s.dt * s.control_steps)))
    M = model.nu
    assert len(rec.time) == T
    assert rec.qpos.shape == (T, model.nq) and rec.qvel.shape == (T, model.nv)
    for a in (rec.excitation, rec.activation, rec.muscle_force, rec.fibre_length):
        assert a.shape == (T, M)
    assert rec.grf.shape == (T, 4, 3) and rec.hoof_pos.shape == (T, 4, 3)
    assert rec.com.shape == (T, 3) and rec.metabolic_power.shape == (T,)
    np.testing.assert_allclose(rec.time, s.control_dt * np.arange(1, T + 1), rtol=0, atol=1e-9)
    assert rec.meta["dt"] == s.dt and rec.meta["control_dt"] == pytest.approx(s.control_dt)
    assert np.all((rec.excitation >= 0) & (rec.excitation <= 1))
    np.testing.assert_allclose(rec.excitation[:, 0], 0.5)
    # the floor pushes up (GRF in N, world frame) with a good part of the body weight while the
    # co-contracting horse sinks at the start (about 0.5 body weights, accelerating down)
    weight = rec.body_mass * 9.81
    early = rec.grf[:5, :, 2].sum(1).mean()
    assert 0.3 * weight < early < 1.2 * weight
    assert np.all(rec.grf[:5, :, 2] >= 0)
    assert abs(rec.body_mass - model.body_subtreemass[0]) < 1e-9
    # COM starts at the standing height and drops when it falls
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, model.key("stand").id)
    mujoco.mj_forward(model, d)
    assert abs(rec.com[0, 2] - d.subtree_com[0, 2]) < 0.01
    assert rec.com[-1, 2] < rec.com[0, 2]


# ------------------------------------------------------------------------------ measures
def test_cost_is_weighted_sum_of_terms(layout, params, local):
    res = local.evaluate(params)
    weights = CAMPAIGN.measures.weights
    assert all(k in res.terms for k, w in weights.items() if w)
    total = sum(w * res.terms[k] for k, w in weights.items() if k in res.terms)
    np.testing.assert_allclose(res.cost, total, rtol=1e-12, atol=0)
    row = res.row(0)
    assert row["cost"] == res.cost[0] and row["fell"] == bool(res.fell[0])
    assert row["time_simulated"] == res.time_simulated[0] and row["gait"] == res.terms["gait"][0]


# ------------------------------------------------------------------------------ replay (bench)
def test_open_loop_replay_reproduces_closed_loop(layout, params):
    w = BatchRollout(_sim(duration=0.3), layout)
    out = w.run(params[:2], record=True, stop_when_all_dead=False, return_ctrl=True)
    assert out["ctrl"].shape == (2, w.n_control, w.model.nu)
    assert out["state0"].shape == (2, mujoco.mj_stateSize(w.model, mujoco.mjtState.mjSTATE_INTEGRATION))
    assert all(len(r.time) == w.n_control for r in out["recordings"])  # full duration despite falls
    qpos = replay(w.model, out["state0"], out["ctrl"], w.control_steps, chunk=37)
    closed = np.stack([r.qpos[-1] for r in out["recordings"]])
    assert np.array_equal(qpos, closed)
    # stopping early keeps the results up to termination: same measures
    early = w.run(params[:2])
    for k in early["terms"]:
        assert np.array_equal(early["terms"][k], out["terms"][k]), k


def test_passive_force_matches_mujoco():
    from horse_mjcf.muscle_params import model_l0_f0

    m = horse_mjcf.load("17D50M")
    l0, f0 = model_l0_f0(m)
    for i in (0, 7, 24):
        lr, r0 = m.actuator_lengthrange[i], m.actuator_gainprm[i, 0]
        for ln in (0.6, 1.0, 1.1, 1.3, 1.45, 1.7):
            length = lr[0] + (ln - r0) * l0[i]
            ref = -mujoco.mju_muscleBias(length, lr, m.actuator_acc0[i], m.actuator_biasprm[i, :9])
            assert muscle_passive_force(np.array(ln), f0[i]) == pytest.approx(ref, rel=1e-9, abs=1e-9)


# ------------------------------------------------------------------------------ initial state
def _start(ground_contact=False, **initial_state):
    return make_campaign(simulation={"duration": 0.5,
                                     "initial_state": {"ground_contact": ground_contact, **initial_state}})


def test_ground_contact_sets_the_lowest_hoof_on_the_floor():
    """With offsets that lift every hoof, ground_contact puts the lowest sphere at z = 0;
    without it the keyframe height is kept and the horse starts in the air."""
    m = build_model(CAMPAIGN)
    offsets = {"l_hip": -0.3, "r_hip": -0.3, "l_sct": -0.3, "r_sct": -0.3, "r_elbow": -0.5, "r_wrist": 0.8}
    lay = ReflexLayout.from_model(m, joint_offsets=offsets)
    spheres = hoof_spheres(m)
    assert len(spheres) == 20
    gaps = {}
    for on in (False, True):
        w = BatchRollout(_start(ground_contact=on), lay)
        st = w.initial_state(lay.mean())
        d = mujoco.MjData(w.model)
        d.qpos[:] = st["qpos"]
        mujoco.mj_kinematics(w.model, d)
        bottom = d.geom_xpos[spheres, 2] - w.model.geom_size[spheres, 0]
        gaps[on] = bottom.min()
    assert abs(gaps[True]) < 1e-9
    assert gaps[False] > 1e-3


def test_hoof_floor_clearance_is_each_hoofs_lowest_sphere_above_the_floor():
    """At 'stand' set on the floor the lowest hoof reads 0 and every hoof stands within 1 cm;
    raising the trunk 5 cm raises every hoof's reading 5 cm; one hoof's spheres are its own."""
    w = BatchRollout(_start(ground_contact=True), ReflexLayout.from_model(build_model(CAMPAIGN)))
    m = w.model
    d = mujoco.MjData(m)
    d.qpos[:] = w.initial_state(w.layout.mean())["qpos"]
    mujoco.mj_kinematics(m, d)
    on_floor = w.hoof_floor_clearance(d.geom_xpos[None])[0]
    assert on_floor.shape == (4,) and abs(on_floor.min()) < 1e-9 and on_floor.max() < 0.01
    d.qpos[m.jnt_qposadr[m.joint("root_z").id]] += 0.05
    mujoco.mj_kinematics(m, d)
    assert w.hoof_floor_clearance(d.geom_xpos[None])[0] == pytest.approx(on_floor + 0.05, abs=1e-9)
    assert all(set(g) <= set(hoof_spheres(m)) and len(g) == 5 for g in w.hoof_sphere_grid)
    assert [m.geom_bodyid[g[0]] for g in w.hoof_sphere_grid] == list(w.hoof_body)


def _started(rollout, vec):
    st = rollout.initial_state(vec)
    d = mujoco.MjData(rollout.model)
    d.qpos[:], d.qvel[:] = st["qpos"], st["qvel"]
    mujoco.mj_forward(rollout.model, d)
    return st, d


def _hoof_velocity(rollout, d, limb):
    """(vx, vz, wy) of the hoof's lowest contact point, world frame."""
    m = rollout.model
    g = rollout.starts.hoof_geoms_of[limb]
    low = g[np.argmin(d.geom_xpos[g, 2])]
    point = d.geom_xpos[low] - np.array([0.0, 0.0, m.geom_size[low, 0]])
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    mujoco.mj_jac(m, d, jacp, jacr, point, rollout.hoof_body[limb])
    return np.array([jacp[0] @ d.qvel, jacp[2] @ d.qvel, jacr[1] @ d.qvel])


@pytest.mark.parametrize("variant", ["17D50M", "19D50M"])
def test_stance_at_rest_starts_planted_hooves_at_rest(variant):
    """With a push of 1.4 m/s, planted hooves (here the right pair, the left pair lifted) get
    joint velocities that keep their contact point still and the hoof unrotated; the lifted
    hooves move with the trunk; without the option every hoof slides at 1.4 m/s."""
    offsets = {"l_hip": -0.3, "l_knee": 0.2, "l_elbow": -0.5, "l_wrist": 0.8}
    m = build_model(make_campaign(model={"variant": variant}))
    lay = ReflexLayout.from_model(m, joint_offsets=offsets, forward_speed=1.4)
    for on in (False, True):
        c = make_campaign(model={"variant": variant}, simulation={
            "duration": 0.5, "initial_state": {"ground_contact": True, "stance_at_rest": on}})
        w = BatchRollout(c, lay)
        st, d = _started(w, lay.mean())
        planted = w.starts.planted_limbs(d)
        assert planted.tolist() == [False, False, True, True]  # LH LF RF RH
        assert st["qvel"][m.jnt_dofadr[m.joint("root_x").id]] == pytest.approx(1.4)
        for limb in range(4):
            v = _hoof_velocity(w, d, limb)
            if on and planted[limb]:
                assert np.abs(v).max() < 1e-9, (limb, v)
            else:
                assert v[0] == pytest.approx(1.4, abs=1e-9)
                assert np.abs(v[1:]).max() < 1e-9


def test_initial_joint_velocities_are_parameters():
    """init.<joint>.vel (rad/s) is added to that joint's initial velocity; others stay 0."""
    m = build_model(CAMPAIGN)
    lay = ReflexLayout.from_model(m, optimize_initial_velocities=True, joint_velocities={"l_hip": -1.0})
    assert "init.l_hip.vel" in lay.names and "init.r_ankle.vel" in lay.names
    assert lay.mean()[lay.index("init.l_hip.vel")] == -1.0
    vec = lay.mean()
    vec[lay.index("init.r_shoulder.vel")] = 2.5
    qvel = BatchRollout(CAMPAIGN, lay).initial_state(vec)["qvel"]
    expect = np.zeros(m.nv)
    expect[m.jnt_dofadr[m.joint("l_hip").id]] = -1.0
    expect[m.jnt_dofadr[m.joint("r_shoulder").id]] = 2.5
    assert np.array_equal(qvel, expect)
    # without the parameters, the campaign's fixed initial_state.joint_velocities apply instead
    plain = ReflexLayout.from_model(m)
    assert not any(n.endswith(".vel") for n in plain.names)
    qvel = BatchRollout(_start(joint_velocities={"r_knee": 0.7}), plain).initial_state(plain.mean())["qvel"]
    assert qvel[m.jnt_dofadr[m.joint("r_knee").id]] == 0.7 and np.count_nonzero(qvel) == 1
    with pytest.raises(ValueError, match="needs optimize_initial_state"):
        ReflexLayout.from_model(m, optimize_initial_state=False, optimize_initial_velocities=True)


def test_fixed_initial_state_applies_without_optimize_initial_state():
    """With optimize_initial_state off, the campaign's forward speed, pitch and joint offsets
    still set the start (held fixed, no init.* parameters), not 'stand' at rest; the campaign's
    layout (controllers.layout_from_campaign) does the same."""
    m = build_model(CAMPAIGN)
    fixed = ReflexLayout.from_model(m, optimize_initial_state=False, forward_speed=0.8, pitch=0.05,
                                    joint_offsets={"l_elbow": -0.3})
    assert not any(n.startswith("init.") for n in fixed.names)
    optimised = ReflexLayout.from_model(m, forward_speed=0.8, pitch=0.05, joint_offsets={"l_elbow": -0.3})
    a = BatchRollout(CAMPAIGN, fixed).initial_state(fixed.mean())
    b = BatchRollout(CAMPAIGN, optimised).initial_state(optimised.mean())
    assert np.array_equal(a["qpos"], b["qpos"]) and np.array_equal(a["qvel"], b["qvel"])
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("stand").id)
    elbow = m.jnt_qposadr[m.joint("l_elbow").id]
    assert a["qpos"][elbow] == pytest.approx(d.qpos[elbow] - 0.3)
    assert a["qvel"][m.jnt_dofadr[m.joint("root_x").id]] == pytest.approx(0.8)
    c = make_campaign(controller={"optimize_initial_state": False}, simulation={
        "duration": 0.5, "initial_state": {"forward_speed": 0.8, "pitch": 0.05, "joint_offsets": {"l_elbow": -0.3}}})
    lay = layout_from_campaign(c)
    assert lay.names == fixed.names
    own = BatchRollout(c).initial_state(lay.mean())
    assert np.array_equal(own["qpos"], a["qpos"]) and np.array_equal(own["qvel"], a["qvel"])


def test_height_reference_stand_measures_falls_from_the_stand_not_a_crouched_start():
    """A start crouched ~4 % below the stand is alive with the default (its own start as the
    reference) and terminated at once with height_reference 'stand' and a 97 % threshold."""
    m = build_model(CAMPAIGN)
    layout = ReflexLayout.from_model(m, joint_offsets={"l_knee": 0.3, "r_knee": 0.3, "l_ankle": -0.4,
                                                       "r_ankle": -0.4, "l_elbow": -0.3, "r_elbow": -0.3})

    def campaign(**termination):
        return make_campaign(simulation={"duration": 0.05, "initial_state": {"ground_contact": True},
                                         "termination": {"min_com_height": 0.97, **termination}})

    own = BatchRollout(campaign(), layout)
    stand = BatchRollout(campaign(height_reference="stand"), layout)
    st = own.initial_state(layout.mean())
    d = mujoco.MjData(m)
    d.qpos[:] = st["qpos"]
    mujoco.mj_forward(m, d)
    assert d.subtree_com[0, 2] < 0.97 * stand.stand_com_z  # the start is below the stand threshold
    assert stand.stand_com_z == pytest.approx(1.1235, abs=0.01)
    assert own.run(layout.mean()[None])["time_simulated"][0] > 0.02
    assert stand.run(layout.mean()[None])["time_simulated"][0] <= 0.005 + 1e-9


def test_start_ids_pick_each_rows_start():
    """A RolloutSpec with several starts: a row run from start k gives bit for bit what the same
    row gives in a rollout whose only start is k, whatever the other rows start from."""
    lay = ReflexLayout.from_model(build_model(CAMPAIGN))
    c = _sim(duration=0.2)
    base = BatchRollout(c, lay)
    st = base.initial_state(lay.mean(), with_controller=False)
    m = base.model
    push = np.zeros(m.nv)
    push[m.jnt_dofadr[m.joint("root_x").id]] = 0.5  # m/s
    starts = (StartState(), StartState(st["qpos"], st["qvel"] + push))
    both = BatchRollout(RolloutSpec(c, starts), lay)
    x = np.tile(lay.mean(), (3, 1))
    out = both.run(x, start_ids=np.array([1, 0, 1]))
    assert out["cost"][0] == out["cost"][2] != out["cost"][1]
    for k in (0, 1):
        alone = BatchRollout(RolloutSpec(c, (starts[k],)), lay).run(x[:1])
        for row in np.flatnonzero(np.array([1, 0, 1]) == k):
            assert alone["cost"][0] == out["cost"][row] and alone["time_simulated"][0] == out["time_simulated"][row]
            for t in alone["terms"]:
                assert alone["terms"][t][0] == out["terms"][t][row], t
    with pytest.raises(ValueError, match="start_ids"):
        both.run(x, start_ids=np.array([0, 1, 2]))


def test_reciprocal_apparatus_is_read_from_the_campaign():
    def tendons(c):
        m = build_model(c)
        return {m.tendon(i).name for i in range(m.ntendon)}

    assert {"l_reciprocal", "r_reciprocal"} <= tendons(make_campaign(model={"reciprocal_apparatus": True}))
    assert "l_reciprocal" not in tendons(CAMPAIGN)


def test_muscle_strength_is_read_from_the_campaign_and_checked():
    """model.muscle_strength reaches the rollout's model (F0 x factor; 1 leaves the study's model
    as it is) and a value <= 0 stops the campaign with the field named."""
    base = build_model(CAMPAIGN).actuator_gainprm[:, 2]
    np.testing.assert_allclose(build_model(make_campaign(model={"muscle_strength": 2.0})).actuator_gainprm[:, 2],
                               2.0 * base)
    np.testing.assert_array_equal(build_model(make_campaign()).actuator_gainprm[:, 2], base)
    with pytest.raises(ConfigError) as info:
        make_campaign(model={"muscle_strength": 0})
    assert "model.muscle_strength" in dict(info.value.errors)


# ------------------------------------------------------------------------------ gait-state option
def test_muscle_limbs():
    LIMB_ORDER = horse_mjcf.LIMB_ORDER
    m = build_model(CAMPAIGN)
    limbs = muscle_limbs(m)
    names = [m.actuator(i).name for i in range(m.nu)]
    for name, limb in zip(names, limbs):
        assert LIMB_ORDER[limb][0] == name[0].upper()
    hind = {n[2:] for n, k in zip(names, limbs) if LIMB_ORDER[k] == "LH"}
    assert {"glut_med", "vasti", "gastroc", "ddf_h"} <= hind and len(hind) == 11
    assert {"triceps_long", "serr_thor", "carpal_flex"} <= {n[2:] for n, k in zip(names, limbs) if LIMB_ORDER[k] == "RF"}


def test_gait_state_with_equal_phases_is_the_pure_controller():
    """Swing parameters equal to the stance ones give bit-identical rollouts to the pure
    layout; the pure layout has no .swing. parameters."""
    m = build_model(CAMPAIGN)
    pure = ReflexLayout.from_model(m, forward_speed=1.0)
    gs = ReflexLayout.from_model(m, forward_speed=1.0, gait_state=True)
    assert not any(".swing." in n for n in pure.names)
    assert len(gs.names) == len(pure.names) + 3 * 25
    x = np.random.default_rng(3).normal(pure.mean(), pure.std())
    x = pure.clip(x)
    values = pure.to_dict(x)
    y = gs.from_dict(values)[0]
    for n in gs.names:
        if ".swing." in n:
            y[gs.index(n)] = values[n.replace(".swing.", ".")]
    c = make_campaign(simulation={"duration": 0.4, "initial_state": {"ground_contact": True}})
    a = BatchRollout(c, pure).run(x[None], return_ctrl=True)
    b = BatchRollout(c, gs).run(y[None], return_ctrl=True)
    assert np.array_equal(a["ctrl"], b["ctrl"]) and np.array_equal(a["cost"], b["cost"])


def test_gait_state_uses_swing_gains_for_limbs_in_the_air():
    """A muscle whose stance C0 is 0 and swing C0 is 1 (every KL, KF 0) is fully excited
    exactly at the control steps where its limb's vertical GRF (read after the previous
    step) is at or below 2 % body weight; left limbs start lifted, so both phases occur."""
    m = build_model(CAMPAIGN)
    offsets = {"l_hip": -0.3, "l_knee": 0.2, "l_elbow": -0.5, "l_wrist": 0.8}
    lay = ReflexLayout.from_model(m, joint_offsets=offsets, gait_state=True)
    x = lay.mean()
    for n in lay.names:
        if n.endswith(".KL") or n.endswith(".KF"):
            x[lay.index(n)] = 0.0
    for muscle in ("iliopsoas", "biceps"):
        x[lay.index(f"{muscle}.C0")] = 0.0
        x[lay.index(f"{muscle}.swing.C0")] = 1.0
    c = make_campaign(simulation={"duration": 0.3, "initial_state": {"ground_contact": True}})
    out = BatchRollout(c, lay).run(x[None], record=True)
    rec = out["recordings"][0]
    names = [m.actuator(i).name for i in range(m.nu)]
    threshold = 0.02 * rec.body_mass * 9.81
    seen = set()
    for muscle, limbs in (("iliopsoas", {"l": 0, "r": 3}), ("biceps", {"l": 1, "r": 2})):
        for side, limb in limbs.items():
            u = rec.excitation[1:, names.index(f"{side}_{muscle}")]
            swing = rec.grf[:-1, limb, 2] <= threshold
            assert np.array_equal(u, np.where(swing, 1.0, 0.0)), (muscle, side)
            seen.update(swing.tolist())
    assert seen == {True, False}


def test_speed_start_scores_only_the_run_after_it():
    """A limp horse pushed at 1.4 m/s (band 1.2-1.6 m/s) pitches forward and speeds up. With
    speed_start 0.3 s the gait term is what the recording gives for the run after 0.3 s alone:
    in the COM form 1 - (sum of per-step speed scores x dt after 0.3 s) / 0.3 s, in the support
    form the gait score of min(COM, mean hoof) travel from the sample at 0.3 s to the end, over
    0.3 s. speed_start 0 is the default bit for bit; one at or past the duration is refused."""
    lay = ReflexLayout.from_model(build_model(CAMPAIGN), forward_speed=1.4)
    push = np.zeros((1, lay.size))
    push[0, lay.index("init.forward_speed")] = 1.4

    def campaign(**measures):
        return make_campaign(
            simulation={"duration": 0.6, "initial_state": {"ground_contact": True},
                        "termination": {"min_com_height": 0.01}},
            measures={"target_speed": 1.4, "speed_tolerance": 0.2, "weights": {"gait": 1.0}, **measures})

    gait = {}
    for source in ("com", "support"):
        for t in (0.0, 0.3):
            out = BatchRollout(campaign(speed_from=source, speed_start=t), lay).run(push, record=True)
            gait[source, t], rec = out["terms"]["gait"][0], out["recordings"][0]
        default = BatchRollout(campaign(speed_from=source), lay).run(push)
        assert default["terms"]["gait"][0] == gait[source, 0.0]
        assert abs(gait[source, 0.3] - gait[source, 0.0]) > 0.01
        dt = rec.time[1] - rec.time[0]
        k = int(np.argmin(np.abs(rec.time - 0.3)))
        assert rec.time[k] == pytest.approx(0.3)
        if source == "com":
            scored = rec.time > 0.3 + dt / 2
            expected = 1.0 - speed_score(rec.qvel[scored, 0], 1.2, 1.6).sum() * dt / 0.3
        else:
            travel = min(rec.com[-1, 0] - rec.com[k, 0], (rec.hoof_pos[-1, :, 0] - rec.hoof_pos[k, :, 0]).mean())
            expected = gait_score(0.3, 0.3, travel / 0.3, 1.2, 1.6)
        assert gait[source, 0.3] == pytest.approx(expected, rel=1e-9), source
    with pytest.raises((ConfigError, ValueError), match="speed_start"):
        BatchRollout(campaign(speed_start=0.6), lay).run(push)


def test_fallen_rows_are_not_stepped_and_nothing_measured_changes():
    """Rows that fell are left out of the physics while others live (the default, step_dead None)
    with every cost, term, fall and time alive bit for bit what stepping them on gives: here a
    committed 20 s walk (the hybrid teacher, pattern at 0.42) for 3 s with its shaping terms on, beside
    copies of it moved far enough to fall at different times."""
    walk = os.path.join(ROOT, "experiments", "results", "walk_stand20_cfade17_s042")
    c = load_campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 3.0)
    lay = layout_from_campaign(c)
    x, missing, _ = lay.from_dict(read_parameter_file(os.path.join(walk, "best.yaml")))
    assert not missing
    rng = np.random.default_rng(4)
    spread = np.array([0.2, 0.5, 1.0, 2.0])[:, None] * lay.std()  # x the layout's default spreads
    rows = lay.clip(np.vstack([x, x + spread * rng.standard_normal((4, lay.size))]))
    w = BatchRollout(c, lay)
    skipped, stepped = w.run(rows), w.run(rows, step_dead=True)
    t = skipped["time_simulated"]
    assert t[0] == 3.0 and len(set(t[1:])) == 4 and (t[1:] < 3.0).all()  # four falls at four times
    for key in ("cost", "fell", "time_simulated"):
        assert np.array_equal(skipped[key], stepped[key]), key
    assert skipped["terms"].keys() == stepped["terms"].keys()
    for k in skipped["terms"]:
        assert np.array_equal(skipped["terms"][k], stepped["terms"][k]), k
    # the same through the evaluator with recordings: step_dead=False keeps each row's recording up
    # to its fall bit for bit and freezes it from then on
    with LocalEvaluator(c, lay, workers=1) as ev:
        frozen, full = ev.evaluate(rows, record=True, step_dead=False), ev.evaluate(rows, record=True)
    assert np.array_equal(frozen.cost, full.cost) and np.array_equal(frozen.time_simulated, full.time_simulated)
    for i, (a, b) in enumerate(zip(frozen.recordings, full.recordings)):
        up = a.time <= t[i] + 1e-9
        assert np.array_equal(a.qpos[up], b.qpos[up]) and np.array_equal(a.hoof_pos[up], b.hoof_pos[up]), i
        if t[i] < 3.0:  # after the fall: frozen in one, stepped on with no excitation in the other
            assert np.all(a.qpos[~up] == a.qpos[~up][0]) and not np.array_equal(a.qpos[~up], b.qpos[~up]), i
