"""Replay to rerun: a synthetic standing recording, logged to .rrd and read back."""

from collections import defaultdict

import mujoco
import numpy as np
import pytest
import rerun as rr

import horse_mjcf
from reflexctl.recording import LIMBS, Recording
from reflexctl.replay import (
    activation_colors,
    capsule_pose,
    frame_indices,
    log_recording,
    muscle_tendon_ids,
    quat_to_mat,
    tendon_path,
)

DT, DURATION, FPS = 0.001, 0.3, 100.0


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return horse_mjcf.load("17D50M")


def standing_recording(model: mujoco.MjModel, seed: int = 0) -> Recording:
    """0.3 s at 1 ms of the 'stand' keyframe, root_x ramping 0 -> 3 cm, random activations."""
    rng = np.random.default_rng(seed)
    n = int(round(DURATION / DT))
    time = np.arange(n) * DT
    qpos = np.tile(model.key_qpos[0], (n, 1))
    qpos[:, 0] += np.linspace(0.0, 0.03, n)
    qvel = np.zeros((n, model.nv))
    qvel[:, 0] = 0.03 / DURATION
    names = [model.actuator(i).name for i in range(model.nu)]
    data = mujoco.MjData(model)
    data.qpos[:] = qpos[0]
    mujoco.mj_forward(model, data)
    com = np.tile(data.subtree_com[0], (n, 1))
    com[:, 0] += qpos[:, 0] - qpos[0, 0]
    grf = np.zeros((n, 4, 3))
    grf[:, :, 2] = 1300.0
    return Recording(
        variant="17D50M",
        muscle_names=names,
        time=time,
        qpos=qpos,
        qvel=qvel,
        excitation=rng.uniform(0.0, 1.0, (n, model.nu)),
        activation=rng.uniform(0.0, 1.0, (n, model.nu)),
        muscle_force=rng.uniform(0.0, 500.0, (n, model.nu)),
        fibre_length=rng.uniform(0.8, 1.2, (n, model.nu)),
        grf=grf,
        hoof_pos=np.zeros((n, 4, 3)),
        com=com,
        metabolic_power=np.full(n, 400.0),
        meta={"seed": seed, "note": "synthetic"},
    )


def read_chunks(path) -> dict[str, list]:
    """Chunks of the first recording store of an .rrd, by entity path (no leading '/')."""
    chunks = defaultdict(list)
    for chunk in rr.chunk.RrdReader(path).stream():
        chunks[chunk.entity_path.lstrip("/")].append(chunk)
    return chunks


def temporal_rows(chunks: list) -> int:
    return sum(c.num_rows for c in chunks if not c.is_static)


@pytest.fixture(scope="module")
def logged(model, tmp_path_factory):
    rec = standing_recording(model)
    path = log_recording(rec, model, rrd_path=tmp_path_factory.mktemp("rrd") / "stand.rrd", fps=FPS)
    return rec, path, read_chunks(path)


# ------------------------------------------------------------------ .rrd contents


def test_file_written_and_returned(logged):
    _, path, _ = logged
    assert path.suffix == ".rrd" and path.stat().st_size > 0


def test_body_transforms_one_row_per_frame(logged, model):
    rec, _, chunks = logged
    n_frames = len(frame_indices(rec.time, FPS))
    assert n_frames == 30  # 0.3 s at 100 fps
    for b in range(1, model.nbody):
        entity = f"world/bodies/{model.body(b).name}"
        assert temporal_rows(chunks[entity]) == n_frames, entity
        assert all("sim_time" in c.timeline_names for c in chunks[entity] if not c.is_static)


def column(chunks: list, name: str) -> np.ndarray:
    """A component column of an entity's temporal chunks, rows in sim_time order."""
    rows = []
    for c in chunks:
        if not c.is_static:
            batch = c.to_record_batch()
            t = batch.column("sim_time").to_numpy()
            rows += [(ti, np.asarray(v.as_py()[0])) for ti, v in zip(t, batch.column(name))]
    return np.array([v for _, v in sorted(rows, key=lambda r: r[0])])


def test_logged_values_match_mujoco_and_recording(logged, model):
    rec, _, chunks = logged
    idx = frame_indices(rec.time, FPS)
    data = mujoco.MjData(model)
    torso = model.body("torso").id
    xpos = []
    for i in idx:
        data.qpos[:] = rec.qpos[i]
        mujoco.mj_forward(model, data)
        xpos.append(data.xpos[torso].copy())
    translation = column(chunks["world/bodies/torso"], "Transform3D:translation")
    np.testing.assert_allclose(translation, xpos, atol=1e-6)  # float32 in the file
    vectors = column(chunks["world/grf/LH"], "Arrows3D:vectors")
    weight = rec.body_mass * np.linalg.norm(model.opt.gravity)
    np.testing.assert_allclose(vectors[:, 2], 1300.0 / weight, rtol=1e-6)  # 1 m per BW
    colors = column(chunks["world/muscles/l_glut_med"], "LineStrips3D:colors").astype(np.uint32)
    red, blue = colors >> 24, (colors >> 8) & 0xFF
    np.testing.assert_array_equal(red, activation_colors(rec.activation[idx, 0])[:, 0])
    np.testing.assert_array_equal(blue, activation_colors(rec.activation[idx, 0])[:, 2])


def test_static_geometry_per_body(logged):
    _, _, chunks = logged
    assert chunks["world/bodies/torso/ellipsoids"][0].is_static
    assert chunks["world/bodies/l_thigh/capsules"][0].is_static
    assert chunks["world/bodies/l_fore_hoof/boxes"][0].is_static
    assert chunks["world/bodies/l_fore_hoof/ellipsoids"][0].is_static  # hoof spheres
    assert "world/bodies/torso/cylinders" not in chunks  # group-4 wrap cylinders skipped


def test_fifty_muscles_logged_per_frame(logged):
    rec, _, chunks = logged
    muscles = {e for e in chunks if e.startswith("world/muscles/")}
    assert len(muscles) == 50
    assert {f"world/muscles/{n}" for n in rec.muscle_names} == muscles
    n_frames = len(frame_indices(rec.time, FPS))
    assert temporal_rows(chunks["world/muscles/l_glut_med"]) == n_frames


def test_grf_com_and_plots(logged):
    rec, _, chunks = logged
    n_frames = len(frame_indices(rec.time, FPS))
    for limb in LIMBS:
        assert temporal_rows(chunks[f"world/grf/{limb}"]) == n_frames
        assert temporal_rows(chunks[f"plots/grf_bw/{limb}"]) == len(rec.time)
    assert all(c.is_static for c in chunks["world/com_path"])
    assert temporal_rows(chunks["world/com"]) == n_frames
    for entity in ("plots/forward_speed", "plots/metabolic_power"):
        assert temporal_rows(chunks[entity]) == len(rec.time)
    for kind in ("excitation", "activation"):
        assert sum(e.startswith(f"plots/{kind}/") for e in chunks) == 50
    timelines = {t for cs in chunks.values() for c in cs for t in c.timeline_names}
    assert timelines == {"sim_time"}


def test_contact_trace_per_limb(model, tmp_path):
    """The whole ground-contact trace, an entity per limb so left and right never share a line: its
    vertical GRF (BW) and its stance as the gait analysis counts it (LH lifts for 100 ms, with a
    2 ms toe tap in the swing that is no stance), and the footfall lines at their own levels."""
    rec = standing_recording(model)
    rec.grf[100:200, 0, 2] = 0.0
    rec.grf[150:152, 0, 2] = 200.0
    chunks = read_chunks(log_recording(rec, model, rrd_path=tmp_path / "contact.rrd", fps=FPS))
    n = len(rec.time)
    for limb in LIMBS:
        for entity in (f"plots/contact/{limb}/grf_bw", f"plots/contact/{limb}/stance", f"plots/footfalls/{limb}"):
            assert temporal_rows(chunks[entity]) == n, entity
    weight = rec.body_mass * np.linalg.norm(model.opt.gravity)
    grf = column(chunks["plots/contact/LH/grf_bw"], "Scalars:scalars").ravel()
    np.testing.assert_allclose(grf, rec.grf[:, 0, 2] / weight, rtol=1e-6)
    expected = np.ones(n)
    expected[100:200] = 0.0  # the tap is debounced away, as in the gait analysis
    np.testing.assert_array_equal(column(chunks["plots/contact/LH/stance"], "Scalars:scalars").ravel(), expected)
    np.testing.assert_array_equal(column(chunks["plots/contact/RH/stance"], "Scalars:scalars").ravel(), np.ones(n))
    for j, limb in enumerate(LIMBS):
        levels = column(chunks[f"plots/footfalls/{limb}"], "Scalars:scalars").ravel()
        top = len(LIMBS) - 1 - j
        assert set(np.round(levels, 6)) == ({top, top + 0.8} if limb == "LH" else {top + 0.8}), limb


def test_two_calls_do_not_mix(model, tmp_path):
    rec = standing_recording(model)
    short = Recording(**{**rec.__dict__, **{k: getattr(rec, k)[:100] for k in (
        "time", "qpos", "qvel", "excitation", "activation", "muscle_force", "fibre_length",
        "grf", "hoof_pos", "com", "metabolic_power")}})
    a = log_recording(short, model, rrd_path=tmp_path / "a.rrd", fps=50.0)
    b = log_recording(short, model, rrd_path=tmp_path / "b.rrd", fps=100.0)
    assert temporal_rows(read_chunks(a)["world/bodies/torso"]) == 5
    assert temporal_rows(read_chunks(b)["world/bodies/torso"]) == 10
    assert len(rr.chunk.RrdReader(b).recordings()) == 1


def test_needs_a_destination(model):
    with pytest.raises(ValueError, match="rrd_path"):
        log_recording(standing_recording(model), model)


def test_rejects_mismatched_qpos(model, tmp_path):
    rec = standing_recording(model)
    rec.qpos = rec.qpos[:, :-1]
    with pytest.raises(ValueError, match="qpos"):
        log_recording(rec, model, rrd_path=tmp_path / "x.rrd")


# ------------------------------------------------------------------ helpers


def test_frame_indices():
    t = np.arange(300) * 0.001
    idx = frame_indices(t, 100.0)
    assert len(idx) == 30 and idx[0] == 0 and np.allclose(np.diff(t[idx]), 0.01)
    assert np.array_equal(frame_indices(t, None), np.arange(300))
    assert np.array_equal(frame_indices(t, 5000.0), np.arange(300))  # above the sample rate
    with pytest.raises(ValueError):
        frame_indices(t, 0.0)


def test_activation_colors_blue_to_red():
    c = activation_colors(np.array([0.0, 1.0, 0.5, 2.0]))
    assert c.dtype == np.uint8 and c.shape == (4, 3)
    assert c[0].tolist() == [0, 0, 255] and c[1].tolist() == [255, 0, 0] and c[3].tolist() == [255, 0, 0]


def test_capsule_pose_matches_mujoco_geom_centres(model):
    """Rerun capsule start + half length along its z, in the world, = MuJoCo's geom_xpos."""
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    capsules = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_CAPSULE)
    assert len(capsules) > 10
    for g in capsules:
        b, half = model.geom_bodyid[g], model.geom_size[g, 1]
        start = capsule_pose(model.geom_pos[g], model.geom_quat[g], half)
        axis = quat_to_mat(model.geom_quat[g])[:, 2]
        centre_body = start + axis * half
        centre_world = data.xpos[b] + data.xmat[b].reshape(3, 3) @ centre_body
        np.testing.assert_allclose(centre_world, data.geom_xpos[g], atol=1e-9)
        np.testing.assert_allclose(data.xmat[b].reshape(3, 3) @ axis,
                                   data.geom_xmat[g].reshape(3, 3)[:, 2], atol=1e-9)


def polyline_length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def test_tendon_paths_follow_mujoco_lengths(model):
    """Polyline length (sites + filled wrap arcs) = MuJoCo's tendon length, in 40 poses
    (the stand keyframe and random joint angles; some wraps go beyond 180 degrees)."""
    rng = np.random.default_rng(0)
    data = mujoco.MjData(model)
    names = [model.actuator(i).name for i in range(model.nu)]
    ids = muscle_tendon_ids(model, names)
    assert ids[0] == model.tendon(names[0]).id
    n_wrapped = 0
    for pose in range(40):
        mujoco.mj_resetDataKeyframe(model, data, 0)
        if pose:
            data.qpos[3:] = rng.uniform(*model.jnt_range[3:].T)
        mujoco.mj_forward(model, data)
        for t in ids:
            path = tendon_path(model, data, t)
            n_wrapped += path.shape[0] > data.ten_wrapnum[t]
            assert path.shape[0] >= 2 and np.all(np.any(path != 0.0, axis=1))
            assert polyline_length(path) == pytest.approx(data.ten_length[t], rel=1e-3), (
                pose, model.tendon(t).name)
    assert n_wrapped > 0


WRAP_XML = """
<mujoco>
  <worldbody>
    <site name="a" pos="-0.3 0 0.05"/>
    <site name="b" pos="0.3 0 0.05"/>
    <site name="side" pos="0 0 -0.5"/>
    <geom name="ball" type="sphere" size="0.1" pos="0 0 0"/>
    <geom name="drum" type="cylinder" size="0.1 0.05" pos="0 0 0" euler="90 0 0"/>
  </worldbody>
  <tendon>
    <spatial name="over_ball"><site site="a"/><geom geom="ball"/><site site="b"/></spatial>
    <spatial name="under_drum">
      <site site="a"/><geom geom="drum" sidesite="side"/><site site="b"/>
    </spatial>
  </tendon>
</mujoco>
"""


@pytest.mark.parametrize("tendon", ["over_ball", "under_drum"])
def test_wrap_arcs_on_a_sphere_and_the_long_way_round_a_cylinder(tendon):
    m = mujoco.MjModel.from_xml_string(WRAP_XML)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    path = tendon_path(m, d, m.tendon(tendon).id)
    assert path.shape[0] > 4  # arc filled in
    assert polyline_length(path) == pytest.approx(d.ten_length[m.tendon(tendon).id], rel=1e-3)
    if tendon == "under_drum":  # the side site pulls it under, past 180 degrees
        assert path[:, 2].min() < -0.09


# ------------------------------------------------------------------ Recording round trip


def test_recording_save_load_round_trip(model, tmp_path):
    rec = standing_recording(model)
    path = rec.save(tmp_path / "stand.npz")
    back = Recording.load(path)
    assert back.variant == rec.variant and back.muscle_names == rec.muscle_names
    assert back.body_mass == rec.body_mass and back.meta == rec.meta
    for name in ("time", "qpos", "qvel", "excitation", "activation", "muscle_force",
                 "fibre_length", "grf", "hoof_pos", "com", "metabolic_power"):
        np.testing.assert_array_equal(getattr(back, name), getattr(rec, name), err_msg=name)
    assert back.dt == pytest.approx(DT)
