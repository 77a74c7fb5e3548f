"""Physics facts about the generated horse (horse_mjcf)."""

import math

import mujoco
import numpy as np
import pytest

import horse_mjcf
from horse_mjcf import build
from horse_mjcf.info import moment_arms, stand_data
from horse_mjcf.muscle_params import model_l0_f0, peak_force
from horse_mjcf.tables import load_tables


@pytest.fixture(scope="module", params=horse_mjcf.VARIANTS)
def model(request):
    return horse_mjcf.load(request.param)


def test_regeneration_is_byte_identical():
    for variant in horse_mjcf.VARIANTS:
        assert build.model_xml(variant) == horse_mjcf.model_path(variant).read_text(encoding="utf-8"), variant


def test_unknown_variant_lists_the_variants():
    with pytest.raises(ValueError, match="17D50M, 19D50M"):
        horse_mjcf.load("18D")


def test_mass_heights_dof(model):
    assert abs(model.body_subtreemass[0] - 545.0) < 0.005 * 545.0
    d = stand_data(model)
    assert abs(d.site("withers").xpos[2] - 1.61) < 0.03
    assert abs(d.body("l_thigh").xpos[2] - 1.11) < 0.03
    expected = 19 if model.nq == 19 else 17
    assert model.nq == model.nv == expected
    assert model.nu == 50
    names = {model.joint(i).name for i in range(model.njnt)}
    assert {"root_x", "root_z", "root_pitch"} <= names
    for side in "lr":
        for j in ("hip", "knee", "ankle", "sct", "shoulder", "elbow", "wrist"):
            assert f"{side}_{j}" in names
        assert (f"{side}_mtp" in names) == (expected == 19)


def test_all_hooves_touch_and_nothing_penetrates(model):
    d = stand_data(model)
    spheres = [i for i in range(model.ngeom) if model.geom(i).name[:2] in horse_mjcf.LIMB_ORDER]
    assert len(spheres) == 20
    bottoms = np.array([d.geom_xpos[i][2] - model.geom_size[i][0] for i in spheres])
    assert bottoms.min() > -0.005 and bottoms.max() < 0.005
    touching = {model.geom(d.contact.geom2[k] if model.geom(d.contact.geom1[k]).name == "floor"
                           else d.contact.geom1[k]).name[:2] for k in range(d.ncon)}
    assert touching == set(horse_mjcf.LIMB_ORDER)


def test_only_hooves_and_trunk_collide_with_floor_only(model):
    floor = model.geom("floor").id
    for i in range(model.ngeom):
        for k in range(model.ngeom):
            if i == k:
                continue
            can = (model.geom_contype[i] & model.geom_conaffinity[k]) or (model.geom_contype[k] & model.geom_conaffinity[i])
            if can:
                assert floor in (i, k), (model.geom(i).name, model.geom(k).name)


def _mirror_name(name):
    return ("r_" + name[2:]) if name.startswith("l_") else name


def test_left_right_mirror_symmetry(model):
    for i in range(model.nu):
        name = model.actuator(i).name
        if not name.startswith("l_"):
            continue
        k = model.actuator(_mirror_name(name)).id
        np.testing.assert_array_equal(model.actuator_gainprm[i], model.actuator_gainprm[k])
        np.testing.assert_array_equal(model.actuator_lengthrange[i], model.actuator_lengthrange[k])
        np.testing.assert_array_equal(model.actuator_dynprm[i], model.actuator_dynprm[k])
    for b in range(model.nbody):
        name = model.body(b).name
        if name.startswith("l_"):
            k = model.body(_mirror_name(name)).id
            assert model.body_mass[b] == model.body_mass[k]
            np.testing.assert_allclose(model.body_pos[b] * [1, -1, 1], model.body_pos[k], atol=1e-12)
    for j in range(model.njnt):
        name = model.joint(j).name
        if name.startswith("l_"):
            np.testing.assert_array_equal(model.jnt_range[j], model.jnt_range[model.joint(_mirror_name(name)).id])


def test_muscle_parameters_follow_the_study(model):
    t = load_tables()
    l0, f0 = model_l0_f0(model)
    for i in range(model.nu):
        mus = t.muscles[model.actuator(i).name[2:]]
        assert tuple(model.actuator_gainprm[i, 0:2]) == mus.tuning_range
        assert math.isclose(f0[i], float(peak_force(mus.mass.value, l0[i])), rel_tol=1e-5)  # XML keeps 6 digits
        assert math.isclose(model.actuator_gainprm[i, 6], 6.6)
        np.testing.assert_allclose(model.actuator_dynprm[i, 0:2], [0.0194, 0.0775])


def test_moment_arm_signs_match_declared_actions(model):
    t = load_tables()
    d = stand_data(model)
    arms = moment_arms(model, d)
    checked = 0
    for i in range(model.nu):
        name = model.actuator(i).name
        for j, (action, _) in t.muscles[name[2:]].crosses.items():
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{name[0]}_{j}")
            if jid < 0:
                continue
            sign = t.joints[j].directions[action]
            assert sign * arms[i, model.jnt_dofadr[jid]] > 0.005, (name, j, action)
            checked += 1
    assert checked >= 70


def test_fibre_length_within_range_over_tuning_ranges():
    model = horse_mjcf.load("19D50M")
    t = load_tables()
    d = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    l0, _ = model_l0_f0(model)
    for i in range(0, model.nu, 2):
        name = model.actuator(i).name
        mus = t.muscles[name[2:]]
        if mus.l0_from_fascicle:
            continue  # L0 not fitted to the ranges: see the next test
        lo = np.array([t.joints[j].tuning_rad[0] for j in mus.crosses])
        hi = np.array([t.joints[j].tuning_rad[1] for j in mus.crosses])
        adr = [model.jnt_qposadr[model.joint(f"{name[0]}_{j}").id] for j in mus.crosses]
        samples = np.vstack([rng.uniform(lo, hi, size=(60, len(lo))), lo, hi])
        for q in samples:
            d.qpos[:] = 0
            d.qpos[adr] = q
            mujoco.mj_fwdPosition(model, d)
            norm = model.actuator_gainprm[i, 0] + (d.actuator_length[i] - model.actuator_lengthrange[i, 0]) / l0[i]
            r0, r1 = mus.tuning_range
            assert r0 - 1e-9 <= norm <= r1 + 1e-9, (name, q, norm)


def test_fascicle_tuned_gastrocnemius():
    """gastroc: L0 = anatomical fascicle, optimal length at stand, F0 = m sigma / (rho L0);
    it keeps producing force when stifle and hock flex together (reciprocal apparatus) but
    goes slack when the stifle flexes alone."""
    model = horse_mjcf.load("17D50M")
    mus = load_tables().muscles["gastroc"]
    assert mus.l0_from_fascicle
    i = model.actuator("l_gastroc").id
    l0, f0 = model_l0_f0(model)
    assert math.isclose(l0[i], mus.fascicle.value, rel_tol=1e-3)
    assert math.isclose(f0[i], float(peak_force(mus.mass.value, mus.fascicle.value)), rel_tol=1e-3)
    d = mujoco.MjData(model)

    def norm_length(knee_deg, ankle_deg):
        d.qpos[:] = 0
        d.qpos[model.joint("l_knee").qposadr] = np.deg2rad(knee_deg)
        d.qpos[model.joint("l_ankle").qposadr] = np.deg2rad(ankle_deg)
        mujoco.mj_fwdPosition(model, d)
        return 0.5 + (d.actuator_length[i] - model.actuator_lengthrange[i, 0]) / l0[i]

    assert math.isclose(norm_length(0, 0), 1.0, abs_tol=1e-3)
    assert 0.5 < norm_length(30, -45) < 1.5  # flexed together
    assert norm_length(30, 0) < 0.5  # stifle flexed alone: slack


def test_joint_limit_stiffness_is_500():
    """Only the left knee free (all else welded), muscles off: push it past its range."""
    t = load_tables()
    spec = horse_mjcf.spec("17D50M")
    for j in list(spec.joints):
        if j.name != "l_knee":
            spec.delete(j)
    for ten in list(spec.tendons):
        if ten.name.endswith("_limit") and ten.name != "l_knee_limit":
            spec.delete(ten)
    spec.delete(spec.keys[0])
    m = spec.compile()
    m.opt.gravity[:] = 0
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_ACTUATION
    m.dof_damping[0] = 50.0  # settles faster; damping does not move the static equilibrium
    hi = t.joints["knee"].range_rad[1]
    d = mujoco.MjData(m)
    angles = []
    for torque in (25.0, 50.0):  # stays inside the 10 deg before the rigid bone stop
        mujoco.mj_resetData(m, d)
        d.qpos[0] = hi
        d.qfrc_applied[0] = torque
        for _ in range(5000):
            mujoco.mj_step(m, d)
        assert abs(d.qvel[0]) < 1e-3
        angles.append(d.qpos[0])
    stiffness = (50.0 - 25.0) / (angles[1] - angles[0])
    assert 0.7 * 500 <= stiffness <= 1.3 * 500, stiffness
    assert angles[0] - hi == pytest.approx(25.0 / 500, rel=0.05)


def test_passive_sag_is_stable():
    model = horse_mjcf.load("17D50M")
    d = stand_data(model)
    spheres = [i for i in range(model.ngeom) if model.geom(i).name[:2] in horse_mjcf.LIMB_ORDER]
    deepest = 0.0
    for _ in range(2000):
        mujoco.mj_step(model, d)
        bottoms = d.geom_xpos[spheres, 2] - model.geom_size[spheres, 0]
        deepest = min(deepest, bottoms.min())
        assert np.all(np.isfinite(d.qpos)) and np.abs(d.qvel).max() < 50.0
    assert deepest > -0.02
    assert not any(w.number for w in d.warning)
    assert d.subtree_com[0][2] < 1.0  # it really sags: no muscle holds it up


def test_fascicle_tuned_biceps_is_a_shoulder_stay():
    """biceps: L0 = anatomical fascicle (31 mm), optimal at stand, F0 = m sigma / (rho L0) >
    the supraspinatus's F0 (watson2007); stretched past L0 when the shoulder flexes with the
    elbow straight (the stay pulls), slack when the elbow flexes with the shoulder extended."""
    model = horse_mjcf.load("17D50M")
    t = load_tables()
    mus = t.muscles["biceps"]
    assert mus.l0_from_fascicle
    i = model.actuator("l_biceps").id
    l0, f0 = model_l0_f0(model)
    assert math.isclose(l0[i], mus.fascicle.value, rel_tol=1e-3)
    assert math.isclose(f0[i], float(peak_force(mus.mass.value, mus.fascicle.value)), rel_tol=1e-3)
    assert f0[i] > f0[model.actuator("l_supraspin").id]
    d = mujoco.MjData(model)
    shoulder, elbow = t.joints["shoulder"].directions, t.joints["elbow"].directions

    def norm_length(shoulder_flex_deg, elbow_flex_deg):
        d.qpos[:] = 0
        d.qpos[model.joint("l_shoulder").qposadr] = np.deg2rad(shoulder_flex_deg * shoulder["flex"])
        d.qpos[model.joint("l_elbow").qposadr] = np.deg2rad(elbow_flex_deg * elbow["flex"])
        mujoco.mj_fwdPosition(model, d)
        return 0.5 + (d.actuator_length[i] - model.actuator_lengthrange[i, 0]) / l0[i]

    assert math.isclose(norm_length(0, 0), 1.0, abs_tol=1e-3)
    assert norm_length(10, 0) > 1.1  # shoulder flexed, elbow straight: stretched
    assert norm_length(-10, 30) < 0.5  # shoulder extended, elbow flexed: slack


def test_coupled_support_capacity_is_bounded_by_each_joint():
    """One activation pattern for all joints cannot carry more than any joint alone allows;
    its activations are in [0, 1] and balance the needed moments at every joint."""
    from horse_mjcf.info import limb_support_setup, coupled_support_capacity, support_capacity

    m = horse_mjcf.load("17D50M")
    for limb, free in (("LH", ()), ("LF", ("l_wrist",))):
        bw, active = coupled_support_capacity(m, limb, free)
        single = support_capacity(m, limb)
        assert 0 < bw <= min(v[2] for k, v in single.items() if k not in free) + 1e-9
        assert all(0 < a <= 1 + 1e-9 for a in active.values())
        arms, fmax, joints, need = limb_support_setup(m, limb)
        a = np.zeros(m.nu)
        for name, val in active.items():
            a[m.actuator(name).id] = val
        for name, dof in joints:
            if name not in free:
                dropped = 0.01 * np.abs(arms[:, dof] * fmax).sum()  # activations <= 0.01 are not listed
                assert abs(arms[:, dof] @ (a * fmax) - need[dof] * bw) <= dropped, name


def test_forelimb_biarticular_pair_can_extend_shoulder_and_elbow_together():
    """Lombard pairing: the biceps (shoulder extensor, elbow flexor) and the triceps long head
    (shoulder flexor, elbow extensor) can only extend both joints together if the biceps's
    shoulder/elbow moment-arm ratio exceeds the long head's. Without it one forelimb held at
    most 0.49 BW; with it, and the infraspinatus in the supraspinatus group, the coupled capacity covers a walk's peak forelimb load (~0.6 BW) with a
    reserve (0.92 BW)."""
    from horse_mjcf.info import coupled_support_capacity

    m = horse_mjcf.load("17D50M")
    arms = moment_arms(m, stand_data(m))
    dof = {j: m.jnt_dofadr[m.joint(f"l_{j}").id] for j in ("shoulder", "elbow")}
    ratio = {mu: abs(arms[m.actuator(f"l_{mu}").id, dof["shoulder"]] / arms[m.actuator(f"l_{mu}").id, dof["elbow"]])
             for mu in ("biceps", "triceps_long")}
    assert ratio["biceps"] > ratio["triceps_long"], ratio
    bw, active = coupled_support_capacity(m, "LF", ("l_wrist",))
    assert bw >= 0.85 and "l_biceps" in active and "l_triceps_long" in active


def test_support_capacity_lever_arms_and_values():
    """Torque per body weight at each limb joint = horizontal distance from the joint axis to
    the sole point x body weight (a vertical force in the sagittal plane); capacities are
    positive."""
    import numpy as np

    from horse_mjcf import load
    from horse_mjcf.info import HOOF_BODY, stand_data, support_capacity

    m = load("17D50M")
    d = stand_data(m)
    weight = m.body_subtreemass[0] * 9.81
    for limb in ("LH", "LF"):
        cap = support_capacity(m, limb)
        body = m.body(HOOF_BODY[limb]).id
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body and m.geom_type[g] == 2]
        sole_x = d.geom_xpos[geoms, 0].mean()
        for joint, (need, capacity, bw) in cap.items():
            axis_x = d.xanchor[m.joint(joint).id, 0]
            assert abs(abs(need) - abs(sole_x - axis_x) * weight) < 1e-6 * weight, joint
            assert capacity > 0 and bw > 0


def test_reciprocal_apparatus_links_stifle_and_hock():
    """With the option, flexing the stifle beyond the slack pulls the hock into flexion (and the
    stifle back), with the tabled stiffness; at 'stand' the link is slack; off, nothing links them."""
    jp = load_tables().joint_params
    k, slack = jp["reciprocal_stiffness"].value, math.radians(jp["reciprocal_slack"].value)
    for linked in (False, True):
        spec = horse_mjcf.spec("17D50M")
        if linked:
            horse_mjcf.add_reciprocal_apparatus(spec)
        m = spec.compile()
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, m.key("stand").id)
        mujoco.mj_forward(m, d)
        knee, ankle = m.joint("r_knee"), m.joint("r_ankle")
        assert d.qfrc_passive[ankle.dofadr[0]] == pytest.approx(0.0, abs=1e-9)  # slack at stand
        d.qpos[knee.qposadr[0]] += 0.3  # stifle flexion is positive, hock flexion negative
        mujoco.mj_forward(m, d)
        expected = k * (0.3 - slack) if linked else 0.0
        assert -d.qfrc_passive[ankle.dofadr[0]] == pytest.approx(expected, rel=1e-6, abs=1e-9)
        assert -d.qfrc_passive[knee.dofadr[0]] == pytest.approx(expected, rel=1e-6, abs=1e-9)


def test_muscle_strength_scales_force_and_support_capacity():
    """horse_mjcf.scale_muscle_strength multiplies every muscle's F0, active and passive, leaves
    everything else alone, and scales the coupled single-limb support capacity by the same
    factor (the LP is linear in F0); a factor <= 0 is refused."""
    from horse_mjcf.info import coupled_support_capacity

    base = horse_mjcf.load("17D50M")
    spec = horse_mjcf.spec("17D50M")
    horse_mjcf.scale_muscle_strength(spec, 1.5)
    strong = spec.compile()
    np.testing.assert_allclose(strong.actuator_gainprm[:, 2], 1.5 * base.actuator_gainprm[:, 2])
    np.testing.assert_allclose(strong.actuator_biasprm[:, 2], 1.5 * base.actuator_biasprm[:, 2])
    np.testing.assert_array_equal(strong.actuator_lengthrange, base.actuator_lengthrange)
    np.testing.assert_array_equal(np.delete(strong.actuator_gainprm, 2, axis=1), np.delete(base.actuator_gainprm, 2, axis=1))
    np.testing.assert_array_equal(model_l0_f0(strong)[0], model_l0_f0(base)[0])
    assert strong.body_subtreemass[0] == base.body_subtreemass[0]
    for limb, free in (("LH", ()), ("LF", ("l_wrist",))):
        assert coupled_support_capacity(strong, limb, free)[0] == pytest.approx(
            1.5 * coupled_support_capacity(base, limb, free)[0], rel=1e-6)
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="muscle strength"):
            horse_mjcf.scale_muscle_strength(horse_mjcf.spec("17D50M"), bad)
