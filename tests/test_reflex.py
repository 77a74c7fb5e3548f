"""Behaviour of the reflex controller (``reflexctl.controllers``): parameter layout, excitation
law, the batched controller interface, parameter files, and MuJoCo's native delayed sensors
that feed it.

Shapes: N = simulations, P = parameters, M = muscles (50 on 17D50M).
"""

import itertools

import mujoco
import mujoco.batch
import numpy as np
import pytest

from conftest import make_campaign
from horse_mjcf.info import moment_arms, stand_data
from reflexctl.controllers import (ControlInput, GaitStateController, ParameterFileError, ReflexController, ReflexGains,
                                   ReflexLayout, SensorMap, SparseGains, build_controller, excitation, is_pure,
                                   symmetric_parameter_name)
from reflexctl.engine import BatchRollout, build_model

DT = 0.001  # s
CAMPAIGN = make_campaign(simulation={"dt": DT})


@pytest.fixture(scope="module")
def model():
    return build_model(CAMPAIGN)


@pytest.fixture(scope="module")
def layout(model):
    return ReflexLayout.from_model(model)


@pytest.fixture(scope="module")
def layout_full(model):
    return ReflexLayout.from_model(model, symmetric=False)


def _names(model):
    return [model.actuator(i).name for i in range(model.nu)]


def _opposite_on_shared_joint(model, min_arm=1e-3):
    """(M, M) bool: same side and opposite moment-arm signs on a limb joint both cross, at 'stand'."""
    arms = moment_arms(model, stand_data(model))  # (M, nv), m or m/rad
    dofs = [model.jnt_dofadr[j] for j in range(model.njnt) if not model.joint(j).name.startswith("root_")]
    a = arms[:, dofs]
    crosses = np.abs(a) > min_arm
    opposite = ((a[:, None, :] * a[None, :, :]) < 0) & crosses[:, None, :] & crosses[None, :, :]
    names = _names(model)
    side = np.array([n[:2] for n in names])
    return opposite.any(-1) & (side[:, None] == side[None, :]) & ~np.eye(model.nu, dtype=bool)


# ------------------------------------------------------------------------------ layout
def test_every_muscle_has_c0_kl_kf(model, layout, layout_full):
    for name in _names(model):
        assert name[:2] in ("l_", "r_")
        for kind in ("C0", "KL", "KF"):
            assert f"{name[2:]}.{kind}" in layout.names
            assert f"{name}.{kind}" in layout_full.names


def test_gain_sign_bounds(layout):
    for p in layout.params:
        if p.name.startswith("init."):
            continue
        pathway, kind = p.name.rsplit(".", 1)
        if kind == "KL" and "-" not in pathway:
            assert p.lower >= 0.0, p  # monosynaptic length feedback is excitatory
        if kind == "KL" and "-" in pathway:
            assert p.upper <= 0.0, p  # antagonistic length feedback is inhibitory
        assert p.lower <= p.mean <= p.upper, p


def test_antagonistic_pairs_are_same_side_opposite_moment_arms(model, layout):
    names = _names(model)
    expected = _opposite_on_shared_joint(model)
    got = np.zeros_like(expected)
    for t, s in layout.pathways:
        assert names[t][:2] == names[s][:2], (names[t], names[s])
        got[t, s] = True
    np.testing.assert_array_equal(got, expected)  # every such pair, and only those
    idx = {n: i for i, n in enumerate(names)}
    assert (idx["l_glut_med"], idx["l_iliopsoas"]) in layout.pathways
    assert (idx["l_glut_med"], idx["l_vasti"]) not in layout.pathways
    assert not any(names[t][:2] != names[s][:2] for t, s in layout.pathways)
    assert "glut_med-iliopsoas.KL" in layout.names and "glut_med-iliopsoas.KF" in layout.names
    assert "glut_med-vasti.KL" not in layout.names


def test_symmetric_shares_names_and_rows(model, layout):
    names = _names(model)
    assert not any(n.startswith(("l_", "r_")) for n in layout.names)
    rng = np.random.default_rng(3)
    lo, hi = layout.bounds()
    g = layout.gains(rng.uniform(lo, hi, (2, layout.size)))
    left = [i for i, n in enumerate(names) if n.startswith("l_")]
    right = [names.index("r_" + names[i][2:]) for i in left]
    np.testing.assert_array_equal(g.c0[:, left], g.c0[:, right])
    for mat in (g.kl, g.kf):
        np.testing.assert_array_equal(mat[:, left][:, :, left], mat[:, right][:, :, right])
        assert np.all(mat[:, left][:, :, right] == 0)  # no cross-side pathways


def test_asymmetric_doubles_muscle_parameters(layout, layout_full):
    def muscle_params(lay):
        return [n for n in lay.names if not n.startswith("init.")]

    assert len(muscle_params(layout_full)) == 2 * len(muscle_params(layout))
    assert [n for n in layout_full.names if n.startswith("init.")] == [n for n in layout.names if n.startswith("init.")]
    assert len(layout_full.pathways) == len(layout.pathways)


@pytest.mark.parametrize("symmetric", [True, False])
@pytest.mark.parametrize("param,kind,target,source", [
    ("glut_med.C0", "c0", "glut_med", None),
    ("vasti.KL", "kl", "vasti", "vasti"),
    ("gastroc.KF", "kf", "gastroc", "gastroc"),
    ("glut_med-iliopsoas.KL", "kl", "glut_med", "iliopsoas"),
    ("glut_med-iliopsoas.KF", "kf", "glut_med", "iliopsoas"),
])
def test_gains_maps_one_parameter_to_its_entry(model, symmetric, param, kind, target, source):
    lay = ReflexLayout.from_model(model, symmetric=symmetric)
    names = _names(model)
    x = np.zeros(lay.size)
    x[lay.index(param if symmetric else "l_" + param.replace("-", "-l_"))] = 0.37
    g = lay.gains(x)
    expect = np.zeros(g.c0.shape if kind == "c0" else g.kl.shape)
    for side in ("l_", "r_") if symmetric else ("l_",):
        t = names.index(side + target)
        if kind == "c0":
            expect[0, t] = 0.37
        else:
            expect[0, t, names.index(side + source)] = 0.37
    for k in ("c0", "kl", "kf"):
        np.testing.assert_array_equal(getattr(g, k), expect if k == kind else np.zeros_like(getattr(g, k)))
    assert g.l0ref is None


# ------------------------------------------------------------------------------ excitation
def _gains(c0, kf, kl, l0ref=None, rectified=False):
    return ReflexGains(np.array(c0, float), np.array(kf, float), np.array(kl, float),
                       None if l0ref is None else np.array(l0ref, float), rectified)


def test_excitation_hand_computed():
    # M = 2, N = 1: u_i = C0_i + sum_j KF_ij F_j + sum_j KL_ij L_j, then clip
    g = _gains([[0.1, 0.2]], [[[0.5, 0.0], [0.1, -0.2]]], [[[0.3, -0.1], [0.0, 0.4]]])
    F, L = np.array([[0.4, 0.5]]), np.array([[1.0, 0.5]])
    u0 = 0.1 + 0.5 * 0.4 + 0.0 * 0.5 + 0.3 * 1.0 - 0.1 * 0.5  # 0.55
    u1 = 0.2 + 0.1 * 0.4 - 0.2 * 0.5 + 0.0 * 1.0 + 0.4 * 0.5  # 0.34
    np.testing.assert_allclose(excitation(g, F, L), [[u0, u1]], rtol=0, atol=1e-15)


def test_excitation_clips_to_unit_interval():
    g = _gains([[0.5, 0.5, 1.5]], np.zeros((1, 3, 3)), np.diag([2.0, -2.0, 0.0])[None])
    u = excitation(g, np.zeros((1, 3)), np.array([[1.0, 1.0, 1.0]]))
    np.testing.assert_array_equal(u, [[1.0, 0.0, 1.0]])  # 2.5 -> 1, -1.5 -> 0, 1.5 -> 1


def test_excitation_length_offset_free_and_rectified():
    kl = np.array([[[2.0, 0.0], [-1.0, 0.5]]])
    l0 = np.array([[[1.1, 1.0], [0.8, 0.9]]])
    L = np.array([[1.0, 1.2]])
    c0 = [[0.3, 0.4]]
    zero = np.zeros((1, 2, 2))
    free = excitation(_gains(c0, zero, kl, l0), np.zeros((1, 2)), L)
    # u0 = 0.3 + 2 (1.0 - 1.1) = 0.1; u1 = 0.4 - (1.0 - 0.8) + 0.5 (1.2 - 0.9) = 0.35
    np.testing.assert_allclose(free, [[0.1, 0.35]], atol=1e-15)
    rect = excitation(_gains(c0, zero, kl, l0, rectified=True), np.zeros((1, 2)), L)
    # u0 = 0.3 + 2 max(0, -0.1) = 0.3; u1 as above (both offsets positive)
    np.testing.assert_allclose(rect, [[0.3, 0.35]], atol=1e-15)


@pytest.mark.parametrize("offset", ["free", "rectified"])
def test_layout_length_offset_parameters(model, offset):
    lay = ReflexLayout.from_model(model, length_offset=offset)
    assert "vasti.L0" in lay.names and "glut_med-iliopsoas.L0" in lay.names
    names = _names(model)
    x = lay.mean()
    x[lay.index("vasti.L0")] = 1.2
    g = lay.gains(x)
    assert g.rectified == (offset == "rectified")
    i = names.index("l_vasti")
    assert g.l0ref[0, i, i] == 1.2 and g.l0ref[0, names.index("r_vasti"), names.index("r_vasti")] == 1.2
    lo, hi = lay.bounds()
    # C0 is the excitation at L = L0ref: below 0 it makes a reflex silent until its source is stretched
    assert (lo[lay.index("vasti.C0")], hi[lay.index("vasti.C0")]) == (-2.0, 2.0)
    assert (lo[lay.index("glut_med-iliopsoas.L0")], hi[lay.index("glut_med-iliopsoas.L0")]) == (0.0, 2.0)
    plain = ReflexLayout.from_model(model)
    assert plain.bounds()[0][plain.index("vasti.C0")] == 0.0 and plain.bounds()[1][plain.index("vasti.C0")] == 1.0
    with pytest.raises(ValueError, match="length_offset"):
        ReflexLayout.from_model(model, length_offset="bogus")


@pytest.mark.parametrize("offset", ["none", "rectified"])
def test_excitation_rows_independent_bit_for_bit(model, offset):
    lay = ReflexLayout.from_model(model, length_offset=offset)
    rng = np.random.default_rng(7)
    n, M = 9, model.nu
    lo, hi = lay.bounds()
    g = lay.gains(rng.uniform(lo, hi, (n, lay.size)))
    F, L = rng.uniform(0, 1.5, (n, M)), rng.uniform(0.5, 1.5, (n, M))
    u = excitation(g, F, L)
    for i in range(n):
        sl = slice(i, i + 1)
        gi = ReflexGains(g.c0[sl], g.kf[sl], g.kl[sl], None if g.l0ref is None else g.l0ref[sl], g.rectified)
        assert np.array_equal(excitation(gi, F[sl], L[sl]), u[sl])
    order = rng.permutation(n)
    gp = ReflexGains(g.c0[order], g.kf[order], g.kl[order], None if g.l0ref is None else g.l0ref[order], g.rectified)
    assert np.array_equal(excitation(gp, F[order], L[order]), u[order])


def test_excitation_bias_is_added_before_the_clip():
    g = _gains([[0.2, 0.9]], np.zeros((1, 2, 2)), np.zeros((1, 2, 2)))
    F = L = np.zeros((1, 2))
    np.testing.assert_allclose(excitation(g, F, L, np.array([[0.3, 0.3]])), [[0.5, 1.0]], atol=1e-15)
    np.testing.assert_allclose(excitation(g, F, L, np.array([[-0.5, -0.1]])), [[0.0, 0.8]], atol=1e-15)


# ------------------------------------------------------------------------------ batched controller
def _signals(model, n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(0, 1.5, (n, model.nu)), rng.uniform(0.5, 1.5, (n, model.nu))


@pytest.mark.parametrize("offset", ["none", "rectified"])
def test_reflex_controller_steps_the_law_rows_independent(model, offset):
    """ReflexController.step is the law of the layout's gains (its sparse pathway sum equals the
    dense form up to rounding), each row bit for bit what it gives alone or in another order;
    initial_excitation of one row is that row's law."""
    lay = ReflexLayout.from_model(model, length_offset=offset)
    rng = np.random.default_rng(5)
    lo, hi = lay.bounds()
    x = rng.uniform(lo, hi, (6, lay.size))
    F, L = _signals(model, 6, 1)
    ctl = build_controller(lay)
    assert isinstance(ctl, ReflexController) and ctl.drives == () and is_pure(lay)
    ctl.reset(x)
    u = ctl.step(ControlInput(0.0, F, L, np.ones((6, 4), dtype=bool)))
    assert u.shape == (6, model.nu) and np.all((u >= 0) & (u <= 1))
    np.testing.assert_allclose(u, excitation(lay.gains(x), F, L), rtol=0, atol=1e-12)
    assert ctl.outputs() == {}
    for i in range(6):
        ctl.reset(x[i: i + 1])
        assert np.array_equal(ctl.step(ControlInput(0.3, F[i: i + 1], L[i: i + 1], np.ones((1, 4), bool))), u[i: i + 1])
    order = rng.permutation(6)
    ctl.reset(x[order])
    assert np.array_equal(ctl.step(ControlInput(0.0, F[order], L[order], np.ones((6, 4), bool))), u[order])
    np.testing.assert_allclose(ctl.initial_excitation(x[2], F[2:3], L[2:3]), u[2:3], rtol=0, atol=1e-12)


def test_sparse_gains_sum_only_the_layouts_pathways(model, layout):
    """SparseGains over the layout's pathway mask equal the dense law; a mask without a
    muscle's own pathway is refused."""
    rng = np.random.default_rng(2)
    lo, hi = layout.bounds()
    g = layout.gains(rng.uniform(lo, hi, (3, layout.size)))
    F, L = _signals(model, 3, 4)
    mask = layout.pathway_mask()
    assert mask.trace() == model.nu and mask.sum() == model.nu + len(layout.pathways)
    sparse = SparseGains.from_dense(g, mask)
    assert len(sparse.source) == mask.sum()
    np.testing.assert_allclose(excitation(sparse, F, L), excitation(g, F, L), rtol=0, atol=1e-12)
    bad = mask.copy()
    bad[3] = False
    with pytest.raises(ValueError, match="pathway"):
        SparseGains.from_dense(g, bad)


def test_build_controller_composes_what_the_layout_asks_for(model):
    """A gait-state layout gets a GaitStateController; a feedforward pattern becomes a drive whose
    value the controller reports (for the feedforward cost term) and adds before the clip; at
    feedforward_scale 0 there is no drive and the controller is the study's (is_pure)."""
    assert isinstance(build_controller(ReflexLayout.from_model(model, gait_state=True)), GaitStateController)
    assert not is_pure(ReflexLayout.from_model(model, gait_state=True))
    off = ReflexLayout.from_model(model, feedforward_harmonics=1, feedforward_scale=0.0)
    assert is_pure(off) and build_controller(off).drives == ()
    ff = ReflexLayout.from_model(model, feedforward_harmonics=1)
    assert not is_pure(ff)
    ctl = build_controller(ff)
    assert [d.name for d in ctl.drives] == ["feedforward"]
    x = ff.mean()
    x[ff.index("vasti.ff.a1")] = 0.2
    x[ff.index("ff.frequency")] = 1.0
    F, L = _signals(model, 1, 6)
    ctl.reset(x[None])
    u = ctl.step(ControlInput(0.1, F, L, np.ones((1, 4), bool)))
    bias = ctl.outputs()["feedforward"]
    assert bias.shape == (1, model.nu)
    i = [ff.muscle_names.index(m) for m in ("l_vasti", "r_vasti")]
    np.testing.assert_allclose(bias[0, i], [0.2 * np.cos(0.2 * np.pi), -0.2 * np.cos(0.2 * np.pi)], atol=1e-12)
    assert np.count_nonzero(bias) == 2  # right runs half a period behind
    np.testing.assert_allclose(u, excitation(ff.gains(x), F, L, bias), rtol=0, atol=1e-12)


def test_gait_state_controller_switches_per_limb(model):
    """Each muscle takes the swing law while its limb is unloaded, the stance law otherwise."""
    lay = ReflexLayout.from_model(model, gait_state=True)
    lo, hi = lay.bounds()
    x = np.random.default_rng(8).uniform(lo, hi, (2, lay.size))
    F, L = _signals(model, 2, 9)
    stance = np.array([[True, False, True, False], [False, True, False, True]])
    ctl = build_controller(lay)
    ctl.reset(x)
    u = ctl.step(ControlInput(0.0, F, L, stance))
    limb = np.array(lay.muscle_limb)
    want = np.where(stance[:, limb], excitation(lay.gains(x), F, L), excitation(lay.gains(x, "swing"), F, L))
    np.testing.assert_allclose(u, want, rtol=0, atol=1e-12)
    assert not np.allclose(excitation(lay.gains(x), F, L), excitation(lay.gains(x, "swing"), F, L))


def test_sensor_map_normalises_force_and_fibre_length(model):
    """F = -force / F0 and L = (length - lengthrange start) / L0 + range0, read at each muscle's
    delayed sensor addresses."""
    sm = SensorMap.from_model(model)
    rng = np.random.default_rng(1)
    data = np.zeros((2, model.nsensordata))
    frc, length = rng.uniform(-5000, 0, (2, model.nu)), rng.uniform(0.1, 0.5, (2, model.nu))
    data[:, sm.frc_adr], data[:, sm.len_adr] = frc, length
    F, L = sm.signals(data)
    np.testing.assert_allclose(F, -frc / sm.f0, rtol=1e-12)
    np.testing.assert_allclose(L, (length - sm.lr0) / sm.l0 + sm.range0, rtol=1e-12)
    np.testing.assert_allclose(sm.fibre_length(length), L, rtol=1e-12)


# ------------------------------------------------------------------------------ parameter files
def test_parameter_file_round_trip(layout, tmp_path):
    rng = np.random.default_rng(1)
    lo, hi = layout.bounds()
    x = rng.uniform(lo, hi)
    path = layout.write_file(tmp_path / "p.yaml", x, extra={"note": "test"})
    vec, missing, unused = layout.read_file(path)
    np.testing.assert_array_equal(vec, x)
    assert missing == [] and unused == []


def test_smaller_layout_file_fills_defaults(model, layout, tmp_path):
    small = ReflexLayout.from_model(model, antagonistic=False)
    x = small.mean() + 0.01
    path = small.write_file(tmp_path / "small.yaml", x)
    vec, missing, unused = layout.read_file(path)
    assert unused == []
    assert set(missing) == set(layout.names) - set(small.names)
    assert missing and all("-" in n for n in missing)  # exactly the antagonistic pathways
    for name in layout.names:
        want = x[small.index(name)] if name in small.names else layout.mean()[layout.index(name)]
        assert vec[layout.index(name)] == want, name


def test_unknown_names_reported_unused(layout, tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("parameters:\n  glut_med.C0: 0.25\n  nonexistent.KL: 1.0\n", encoding="utf-8")
    vec, missing, unused = layout.read_file(path)
    assert unused == ["nonexistent.KL"]
    assert vec[layout.index("glut_med.C0")] == 0.25
    assert "glut_med.C0" not in missing and len(missing) == layout.size - 1


@pytest.mark.parametrize("text,field", [
    ("parameters:\n  glut_med.C0: abc\n", "parameters.glut_med.C0"),
    ("parameters:\n  glut_med.C0: .nan\n", "parameters.glut_med.C0"),
    ("parameters:\n  glut_med.C0: {mean: 0.1}\n", "parameters.glut_med.C0"),
    ("", "parameters"),
    ("parameters: {}\n", "parameters"),
    ("parameters: [1, 2\n", "<yaml>"),
])
def test_malformed_files_raise_naming_file_and_field(layout, tmp_path, text, field):
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ParameterFileError) as info:
        layout.read_file(path)
    assert info.value.file == str(path) and info.value.field == field
    assert str(path) in str(info.value) and field in str(info.value)


def test_missing_file_raises(layout, tmp_path):
    path = tmp_path / "absent.yaml"
    with pytest.raises(ParameterFileError) as info:
        layout.read_file(path)
    assert info.value.file == str(path) and info.value.field == "<file>"


# ------------------------------------------------------------------------------ delays
def _sensor_ids(model, kind):
    return np.array([model.sensor(f"{n}_{kind}_delayed").id for n in _names(model)])


def _prefilled_data(model, layout):
    """MjData at t = 0 loaded with BatchRollout.initial_state (history prefilled), forwarded."""
    st = BatchRollout(CAMPAIGN, layout).initial_state(layout.mean())
    d = mujoco.MjData(model)
    for k, v in st.items():
        getattr(d, k)[:] = v
    d.time = 0.0
    mujoco.mj_forward(model, d)
    return d, st


def test_prefilled_delayed_sensors_read_initial_value(model, layout):
    d, _ = _prefilled_data(model, layout)
    for kind, value in (("len", d.actuator_length), ("frc", d.actuator_force)):
        ids = _sensor_ids(model, kind)
        assert np.all(model.sensor_delay[ids] > 0)
        np.testing.assert_allclose(d.sensordata[model.sensor_adr[ids]], value, rtol=1e-12, atol=1e-12)
    assert np.all(d.actuator_length > 0)


def test_prefill_survives_batch_state_rows(model, layout):
    """What BatchRollout.run does: the prefilled history travels in the batch's state rows."""
    _, st = _prefilled_data(model, layout)
    batch = mujoco.batch.Batch(model, 2, nthread=1)
    f = {k: batch.bind(k) for k in ("qpos", "qvel", "act", "history", "time", "sensordata", "actuator_length")}
    for k, v in st.items():
        f[k][:] = v
    f["time"][:] = 0.0
    batch.forward()
    ids = _sensor_ids(model, "len")
    np.testing.assert_allclose(f["sensordata"][:, model.sensor_adr[ids]], f["actuator_length"], rtol=1e-12)


def test_without_prefill_delayed_sensors_read_zero(model):
    d = stand_data(model)  # mj_resetDataKeyframe + mj_forward: history not prefilled
    ids = _sensor_ids(model, "len")
    assert np.all(d.sensordata[model.sensor_adr[ids]] == 0.0)
    assert np.all(d.actuator_length > 0)


def test_delayed_sensor_equals_undelayed_value_delay_plus_one_step_earlier(model, layout):
    """After mj_step returns at t, a delayed sensor reads the quantity at t - dt - delay."""
    d, _ = _prefilled_data(model, layout)
    steps = 120  # 0.12 s > largest delay (42.5 ms) + dt
    d.ctrl[:] = 1.0  # full excitation: every muscle shortens and its force rises
    ids = {k: _sensor_ids(model, k) for k in ("len", "frc")}
    # undelayed quantity at state time tau = k dt (computed in the forward pass of the step from k dt)
    tau = [0.0]
    undelayed = {"len": [d.actuator_length.copy()], "frc": [d.actuator_force.copy()]}
    delayed = {"len": [], "frc": []}
    times = []
    for _ in range(steps):
        mujoco.mj_step(model, d)
        times.append(d.time)
        tau.append(d.time)
        undelayed["len"].append(d.actuator_length.copy())  # describes t - dt
        undelayed["frc"].append(d.actuator_force.copy())
        for k in delayed:
            delayed[k].append(d.sensordata[model.sensor_adr[ids[k]]].copy())
    tau = np.array(tau[:-1])  # the sample after the last step describes times[-1] - dt
    times = np.array(times)
    moved = False
    for k in ("len", "frc"):
        q = np.array(undelayed[k][1:])  # q[j] = quantity at tau[j]
        got = np.array(delayed[k])  # (steps, M)
        delay = model.sensor_delay[ids[k]]  # (M,) s
        for i in range(model.nu):
            want = np.interp(times - DT - delay[i], tau, q[:, i], left=q[0, i])
            scale = np.abs(np.diff(q[:, i])).max() + 1e-12  # one step's change: interpolation tolerance
            np.testing.assert_allclose(got[:, i], want, rtol=0, atol=1e-6 * scale + 1e-12, err_msg=f"{k} {i}")
            # and really delayed: at the end it differs from the current value by more than the tolerance
            late = np.abs(got[-1, i] - q[-1, i])
            moved |= late > 10 * scale
    assert moved


def test_delay_is_model_sensor_delay(model):
    """delay_scale and overrides reach sensor_delay, and the history covers them."""
    names = _names(model)
    m2 = build_model(make_campaign(simulation={"dt": DT},
                                   controller={"delay_scale": 2.0, "delay_overrides": {names[0]: 0.01}}))
    for kind in ("len", "frc"):
        ids = _sensor_ids(model, kind)
        np.testing.assert_allclose(m2.sensor_delay[ids[1:]], 2.0 * model.sensor_delay[ids[1:]])
        assert m2.sensor_delay[ids[0]] == pytest.approx(0.02)
        assert np.all(m2.sensor_history[ids, 0] * DT >= m2.sensor_delay[ids])


def test_select_with_exclusions():
    import horse_mjcf

    layout = ReflexLayout.from_model(horse_mjcf.load("17D50M"))
    mask = layout.select(["*", "!*-*"])
    names = np.array(layout.names)
    assert not any("-" in n for n in names[mask])
    assert all(("-" in n) for n in names[~mask])
    assert layout.select(["init.*"]).sum() == len([n for n in names if n.startswith("init.")])


def test_symmetric_parameter_name_drops_sides_of_every_muscle():
    assert symmetric_parameter_name("l_glut_med.KL") == "glut_med.KL"
    assert symmetric_parameter_name("r_iliopsoas-r_glut_med.KF") == "iliopsoas-glut_med.KF"
    assert symmetric_parameter_name("l_vasti.swing.C0") == "vasti.swing.C0"
    assert symmetric_parameter_name("init.l_hip.vel") == "init.l_hip.vel"
