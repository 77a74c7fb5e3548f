"""Replay a :class:`~reflexctl.recording.Recording` in the rerun viewer (rerun-sdk 0.41).

Kinematics are re-computed from ``recording.qpos`` (one ``mujoco.mj_forward`` per logged
frame); everything else is read from the recording. Data go to a fresh
``rr.RecordingStream`` (never the global one), sent column by column with
``send_columns``, so two calls in one process never mix.

Conventions
-----------
- World frame of the model: x forward, z up, metres (``world`` is logged as
  ``RIGHT_HAND_Z_UP``).
- Timeline ``sim_time``: a duration in seconds, equal to ``recording.time``.
- 3D frames are subsampled to ``fps``: the first sample at or after each multiple of
  ``1 / fps`` from ``time[0]``. Plots use every sample unless ``plot_fps`` is given.
- Quaternions are sent to rerun as xyzw (MuJoCo stores wxyz).
- One body weight (BW) = ``recording.body_mass * |gravity|`` N.

Entity paths
------------
- ``world/bodies/<body>``: ``Transform3D`` per frame (body pose in the world frame).
- ``world/bodies/<body>/{capsules,ellipsoids,boxes,cylinders}``: static visual geometry
  in the body frame (geom groups ``GEOM_GROUPS``; planes and invisible geoms skipped).
- ``world/muscles/<muscle>``: ``LineStrips3D`` per frame, the tendon path (m), coloured by
  activation (blue = 0 to red = 1).
- ``world/grf/<limb>``: ``Arrows3D`` per frame from the hoof body origin, the force of the
  floor on the hoof, ``grf_scale`` m per BW. Limbs LH, LF, RF, RH.
- ``world/com_path``: static ``LineStrips3D`` of the whole COM path (m);
  ``world/com``: ``Points3D`` per frame, the current COM.
- ``plots/forward_speed``: COM x velocity, m/s (finite differences of ``recording.com``).
- ``plots/grf_bw/<limb>``: vertical GRF, BW (the four limbs in one view).
- ``plots/contact/<limb>/grf_bw`` and ``plots/contact/<limb>/stance``: the whole ground-contact
  trace of one limb, one view per limb (zoom in on the timeline): its vertical GRF (BW) and its
  stance as the gait analysis counts it (1 = stance, 0 = swing; ``reflexctl.gait.stance_mask``,
  ``CONTACT_THRESHOLD_BW``).
- ``plots/footfalls/<limb>``: a footfall diagram over the whole rollout, one line per limb at
  its own level (LH 3, LF 2, RF 1, RH 0) that steps up by ``FOOTFALL_HEIGHT`` during stance.
- ``plots/excitation/<muscle>``, ``plots/activation/<muscle>``: in [0, 1].
- ``plots/metabolic_power``: whole-body metabolic power, W.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from .gait import stance_mask
from .recording import LIMBS, Recording

TIMELINE = "sim_time"
GEOM_GROUPS = (0, 1, 2)  # 1 = bones, 2 = hoof spheres; 3-5 are contact/wrap helpers
LIMB_COLORS = {"LH": (31, 119, 180), "LF": (255, 127, 14), "RF": (44, 160, 44), "RH": (214, 39, 40)}
COM_COLOR = (255, 215, 0)
MUSCLE_RADIUS = 0.006  # m, line-strip radius of a tendon path
ARROW_RADIUS = 0.01  # m
CONTACT_THRESHOLD_BW = 0.02  # vertical GRF above which a hoof is in contact, BW (the gait analysis')
FOOTFALL_HEIGHT = 0.8  # step of a limb's footfall line during stance
STANCE_COLOR = (90, 90, 90)
VIEWER_TIMEOUT_S = 30.0  # s, longest wait for a spawned viewer to take the data
_CAPSULE, _SPHERE, _CYLINDER = (int(t) for t in (
    mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_SPHERE, mujoco.mjtGeom.mjGEOM_CYLINDER))
_GEOM_KINDS = {  # mjtGeom -> entity suffix of the drawn archetype
    _CAPSULE: "capsules",
    _SPHERE: "ellipsoids",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoids",
    int(mujoco.mjtGeom.mjGEOM_BOX): "boxes",
    _CYLINDER: "cylinders",
}


@dataclass(frozen=True)
class Kinematics:
    """Forward kinematics at the logged frames (F frames, B bodies, M muscles).

    Attributes:
        xpos: body positions, m, shape (F, B, 3).
        xquat: body orientations, wxyz, shape (F, B, 4).
        tendon_paths: ``tendon_paths[k][f]`` = path of muscle k at frame f, m, shape (P, 3).
        hoof_pos: hoof body positions, m, shape (F, 4, 3), LIMBS order.
    """

    xpos: np.ndarray
    xquat: np.ndarray
    tendon_paths: list[list[np.ndarray]]
    hoof_pos: np.ndarray


# ------------------------------------------------------------------ small helpers


def frame_indices(time: np.ndarray, fps: float | None) -> np.ndarray:
    """Indices of the samples logged at ``fps`` frames per second.

    Args:
        time: sample times, s, shape (T,), increasing.
        fps: frames per second; None = every sample.

    Returns:
        Increasing unique indices into ``time``, shape (F,).
    """
    n = len(time)
    if fps is None or n == 0:
        return np.arange(n)
    if fps <= 0:
        raise ValueError(f"fps must be > 0, got {fps}")
    n_frames = int(np.floor((time[-1] - time[0]) * fps + 1e-9)) + 1
    targets = time[0] + np.arange(n_frames) / fps
    idx = np.searchsorted(time, targets - 1e-9)  # tolerance for float time stamps
    return np.unique(np.clip(idx, 0, n - 1))


def activation_colors(activation: np.ndarray) -> np.ndarray:
    """RGB colours blue (a = 0) to red (a = 1); activation shape (...,) -> (..., 3) uint8."""
    a = np.clip(np.asarray(activation, dtype=float), 0.0, 1.0)[..., None]
    blue, red = np.array([0.0, 0.0, 255.0]), np.array([255.0, 0.0, 0.0])
    return np.round((1.0 - a) * blue + a * red).astype(np.uint8)


def wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    """Reorder quaternions, shape (..., 4): MuJoCo wxyz -> rerun xyzw."""
    return np.asarray(q)[..., [1, 2, 3, 0]]


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of a unit quaternion q (wxyz, shape (4,))."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(q, dtype=float))
    return mat.reshape(3, 3)


def capsule_pose(pos: np.ndarray, quat: np.ndarray, half_length: float) -> np.ndarray:
    """Start of a rerun capsule (which runs from its translation along local +z).

    Args:
        pos: MuJoCo capsule centre in the parent frame, m, shape (3,).
        quat: its orientation, wxyz, shape (4,) (the capsule axis is its local z).
        half_length: half the length of the cylindrical part, m.

    Returns:
        Translation of the capsule's first end-cap centre, m, shape (3,).
    """
    return np.asarray(pos, dtype=float) - quat_to_mat(quat)[:, 2] * half_length


def tendon_path(model: mujoco.MjModel, data: mujoco.MjData, tendon_id: int) -> np.ndarray:
    """World path of a spatial tendon after ``mj_forward``, m, shape (P, 3).

    The sites and wrap tangent points of ``data.wrap_xpos``, with the arc around each
    engaged wrap geom filled in (``data.wrap_obj`` marks the two tangent points on geom g
    with g; sites are -1, pulleys -2). Points exactly at the origin are dropped as unused
    wrap slots; MuJoCo 4.0.1 already leaves disengaged wraps out of ``ten_wrapnum``.
    """
    adr, num = data.ten_wrapadr[tendon_id], data.ten_wrapnum[tendon_id]
    pts = data.wrap_xpos.reshape(-1, 3)[adr : adr + num]
    obj = data.wrap_obj.reshape(-1)[adr : adr + num]
    used = np.any(pts != 0.0, axis=1)
    out: list[np.ndarray] = []
    for i in np.flatnonzero(used):
        out.append(pts[i])
        tangent_pair = 0 < i < num - 1 and used[i + 1] and obj[i] >= 0 and obj[i + 1] == obj[i]
        if tangent_pair:  # pts[i - 1] is the site before the wrap
            out.extend(wrap_arc(model, data, int(obj[i]), pts[i - 1], pts[i], pts[i + 1]))
    return np.array(out).reshape(-1, 3)


def wrap_arc(model: mujoco.MjModel, data: mujoco.MjData, geom: int, before: np.ndarray,
             p0: np.ndarray, p1: np.ndarray, max_step: float = np.pi / 36) -> np.ndarray:
    """Interior points of the tendon arc from tangent point p0 to p1 on a wrap geom.

    The tendon arrives at p0 from ``before`` (all world, m, shape (3,)), which tells which
    way round it goes: MuJoCo may wrap the long way (beyond 180 degrees) when a side site
    asks for it. Cylinder: helix about the geom's z axis, z linear in angle; sphere: great
    circle. Steps of at most ``max_step`` rad.

    Returns:
        Points strictly between p0 and p1, m, shape (K, 3); K = 0 for other geom types.
    """
    centre, rot = data.geom_xpos[geom], data.geom_xmat[geom].reshape(3, 3)
    a, b, v = rot.T @ (p0 - centre), rot.T @ (p1 - centre), rot.T @ (p0 - before)  # geom frame
    gtype = int(model.geom_type[geom])
    if gtype == _CYLINDER:
        local = _cylinder_arc(a, b, v, max_step)
    elif gtype == _SPHERE:
        local = _sphere_arc(a, b, v, max_step)
    else:
        return np.empty((0, 3))
    return centre + local @ rot.T


def _cylinder_arc(a: np.ndarray, b: np.ndarray, v: np.ndarray, max_step: float) -> np.ndarray:
    """Helix points between a and b (geom frame, m) turning the way the arrival v turns."""
    t0, t1 = np.arctan2(a[1], a[0]), np.arctan2(b[1], b[0])
    sweep = (t1 - t0 + np.pi) % (2 * np.pi) - np.pi  # shorter way, (-pi, pi]
    turn = np.sign(a[0] * v[1] - a[1] * v[0])  # +1: counter-clockwise about z
    if abs(sweep) < 1e-9:  # coincident tangent points (inside wrap): no arc
        return np.empty((0, 3))
    if turn * sweep < 0:
        sweep += turn * 2 * np.pi
    s = _arc_fractions(abs(sweep), max_step)
    r = 0.5 * (np.hypot(a[0], a[1]) + np.hypot(b[0], b[1]))
    ang = t0 + s * sweep
    return np.column_stack([r * np.cos(ang), r * np.sin(ang), a[2] + s * (b[2] - a[2])])


def _sphere_arc(a: np.ndarray, b: np.ndarray, v: np.ndarray, max_step: float) -> np.ndarray:
    """Great-circle points between a and b (geom frame, m), leaving a along v."""
    r = 0.5 * (np.linalg.norm(a) + np.linalg.norm(b))
    u = a / np.linalg.norm(a)
    w = b - (b @ u) * u  # towards b along the shorter arc
    if np.linalg.norm(w) < 1e-12:
        return np.empty((0, 3))
    w /= np.linalg.norm(w)
    theta = float(np.arccos(np.clip(u @ b / np.linalg.norm(b), -1.0, 1.0)))
    if v @ w < 0:  # leaves a away from b: the longer way round
        w, theta = -w, 2 * np.pi - theta
    phi = _arc_fractions(theta, max_step) * theta
    return r * (np.outer(np.cos(phi), u) + np.outer(np.sin(phi), w))


def _arc_fractions(angle: float, max_step: float) -> np.ndarray:
    """Fractions in (0, 1) of the interior points of an arc of ``angle`` rad, shape (K,)."""
    n = int(np.ceil(angle / max_step))
    return np.arange(1, n) / n if n > 1 else np.empty(0)


def muscle_tendon_ids(model: mujoco.MjModel, names: list[str]) -> list[int]:
    """Tendon id of each muscle: its actuator's tendon, else the tendon of the same name."""
    ids = []
    for name in names:
        try:
            act = model.actuator(name)
        except KeyError:
            ids.append(model.tendon(name).id)
            continue
        if int(model.actuator_trntype[act.id]) != int(mujoco.mjtTrn.mjTRN_TENDON):
            raise ValueError(f"actuator {name!r} does not act on a tendon")
        ids.append(int(model.actuator_trnid[act.id, 0]))
    return ids


def hoof_body_ids(model: mujoco.MjModel) -> list[int]:
    """Body id of each limb's hoof (LIMBS order): the body of the geoms named ``<limb>_*``."""
    ids = []
    for limb in LIMBS:
        bodies = {
            int(model.geom_bodyid[g])
            for g in range(model.ngeom)
            if model.geom(g).name.startswith(f"{limb}_")
        }
        if len(bodies) != 1:
            raise ValueError(f"expected the geoms {limb}_* on one hoof body, found {len(bodies)}")
        ids.append(bodies.pop())
    return ids


def body_weight(recording: Recording, model: mujoco.MjModel) -> float:
    """One body weight, N."""
    return float(recording.body_mass * np.linalg.norm(model.opt.gravity))


# ------------------------------------------------------------------ kinematics


def compute_kinematics(
    model: mujoco.MjModel, qpos: np.ndarray, tendon_ids: list[int], hoofs: list[int]
) -> Kinematics:
    """Run ``mj_forward`` on each row of ``qpos`` (shape (F, nq)) and collect poses/paths."""
    data = mujoco.MjData(model)
    n = len(qpos)
    xpos = np.empty((n, model.nbody, 3))
    xquat = np.empty((n, model.nbody, 4))
    paths: list[list[np.ndarray]] = [[] for _ in tendon_ids]
    for f, q in enumerate(qpos):
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        xpos[f], xquat[f] = data.xpos, data.xquat
        for k, t in enumerate(tendon_ids):
            paths[k].append(tendon_path(model, data, t))
    return Kinematics(xpos, xquat, paths, xpos[:, hoofs])


# ------------------------------------------------------------------ static geometry


def _geom_archetypes(model: mujoco.MjModel, body: int, groups: tuple[int, ...]) -> dict:
    """Visual geoms of a body as ``{entity suffix: rerun archetype}`` in the body frame."""
    parts: dict[str, dict[str, list]] = {}
    for g in np.flatnonzero(model.geom_bodyid == body):
        kind = _geom_kind(model, g, groups)
        if kind is None:
            continue
        size, pos, quat = model.geom_size[g], model.geom_pos[g], model.geom_quat[g]
        p = parts.setdefault(kind, {"a": [], "b": [], "pos": [], "quat": [], "rgba": []})
        gtype = int(model.geom_type[g])
        if gtype == _CAPSULE:
            p["a"].append(2.0 * size[1])  # length
            p["b"].append(size[0])  # radius
            pos = capsule_pose(pos, quat, size[1])
        elif gtype == _CYLINDER:
            p["a"].append(2.0 * size[1])
            p["b"].append(size[0])
        elif gtype == _SPHERE:
            p["a"].append(np.full(3, size[0]))  # half sizes
        else:
            p["a"].append(size.copy())  # half sizes (ellipsoid, box)
        p["pos"].append(pos)
        p["quat"].append(wxyz_to_xyzw(quat))
        p["rgba"].append(np.round(model.geom_rgba[g] * 255).astype(np.uint8))
    return {kind: _archetype(kind, p) for kind, p in parts.items()}


def _geom_kind(model: mujoco.MjModel, g: int, groups: tuple[int, ...]) -> str | None:
    """Entity suffix of a drawable visual geom, or None to skip it."""
    if model.geom_group[g] not in groups or model.geom_rgba[g, 3] == 0.0:
        return None
    return _GEOM_KINDS.get(int(model.geom_type[g]))  # planes, meshes, hfields: not drawn


def _archetype(kind: str, p: dict[str, list]):
    """Build the rerun archetype of one geometry kind from its collected instances."""
    common = dict(quaternions=p["quat"], colors=p["rgba"], fill_mode=rr.components.FillMode.Solid)
    if kind == "capsules":
        return rr.Capsules3D(lengths=p["a"], radii=p["b"], translations=p["pos"], **common)
    if kind == "cylinders":
        return rr.Cylinders3D(lengths=p["a"], radii=p["b"], centers=p["pos"], **common)
    if kind == "ellipsoids":
        return rr.Ellipsoids3D(half_sizes=p["a"], centers=p["pos"], **common)
    return rr.Boxes3D(half_sizes=p["a"], centers=p["pos"], **common)


def log_geometry(rec: rr.RecordingStream, model: mujoco.MjModel, groups=GEOM_GROUPS) -> None:
    """Log every body's visual geometry once, static, under ``world/bodies/<body>/``."""
    for b in range(1, model.nbody):
        for kind, arch in _geom_archetypes(model, b, tuple(groups)).items():
            rec.log(f"world/bodies/{model.body(b).name}/{kind}", arch, static=True)


# ------------------------------------------------------------------ time-varying data


def _time(times: np.ndarray) -> list[rr.TimeColumn]:
    """The ``sim_time`` index of one ``send_columns`` call (times in s, shape (F,))."""
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(times, dtype=float))]


def log_bodies(rec: rr.RecordingStream, model: mujoco.MjModel, times: np.ndarray,
               kin: Kinematics) -> None:
    """One ``Transform3D`` column per body (world pose at each frame)."""
    for b in range(1, model.nbody):
        cols = rr.Transform3D.columns(
            translation=kin.xpos[:, b], quaternion=wxyz_to_xyzw(kin.xquat[:, b])
        )
        rec.send_columns(f"world/bodies/{model.body(b).name}", indexes=_time(times), columns=cols)


def log_muscles(rec: rr.RecordingStream, names: list[str], times: np.ndarray,
                kin: Kinematics, activation: np.ndarray) -> None:
    """Tendon paths per frame, coloured by activation (shape (F, M), in [0, 1])."""
    colors = activation_colors(activation)
    for k, name in enumerate(names):
        cols = rr.LineStrips3D.columns(
            strips=kin.tendon_paths[k], colors=colors[:, k], radii=np.full(len(times), MUSCLE_RADIUS)
        )
        rec.send_columns(f"world/muscles/{name}", indexes=_time(times), columns=cols)


def log_grf_arrows(rec: rr.RecordingStream, times: np.ndarray, origins: np.ndarray,
                   grf: np.ndarray, weight: float, scale: float) -> None:
    """GRF arrows per limb: origins (F, 4, 3) m, grf (F, 4, 3) N, ``scale`` m per BW."""
    vectors = grf * (scale / weight)
    for j, limb in enumerate(LIMBS):
        rec.log(f"world/grf/{limb}", rr.Arrows3D.from_fields(colors=LIMB_COLORS[limb],
                                                             radii=ARROW_RADIUS), static=True)
        cols = rr.Arrows3D.columns(origins=origins[:, j], vectors=vectors[:, j])
        rec.send_columns(f"world/grf/{limb}", indexes=_time(times), columns=cols)


def log_com(rec: rr.RecordingStream, times: np.ndarray, com: np.ndarray) -> None:
    """Static whole COM path and the current COM point per frame (com (F, 3), m)."""
    rec.log("world/com_path", rr.LineStrips3D([com], colors=COM_COLOR, radii=0.004), static=True)
    rec.log("world/com", rr.Points3D.from_fields(colors=COM_COLOR, radii=0.03), static=True)
    rec.send_columns("world/com", indexes=_time(times), columns=rr.Points3D.columns(positions=com))


def forward_speed(time: np.ndarray, com: np.ndarray) -> np.ndarray:
    """COM x velocity, m/s, shape (T,), by finite differences (zeros for T < 2)."""
    if len(time) < 2:
        return np.zeros(len(time))
    return np.gradient(com[:, 0], time)


def _scalars(rec: rr.RecordingStream, path: str, times: np.ndarray, values: np.ndarray,
             name: str, color=None) -> None:
    """One plotted series: static style, then the values (shape (F,)) as one column."""
    rec.log(path, rr.SeriesLines(names=name, colors=color), static=True)
    rec.send_columns(path, indexes=_time(times), columns=rr.Scalars.columns(scalars=values))


def log_plots(rec: rr.RecordingStream, recording: Recording, idx: np.ndarray,
              weight: float) -> None:
    """Time series under ``plots/`` at the samples ``idx`` (shape (S,))."""
    t = recording.time[idx]
    speed = forward_speed(recording.time, recording.com)[idx]
    _scalars(rec, "plots/forward_speed", t, speed, "forward speed (m/s)")
    for j, limb in enumerate(LIMBS):
        grf_bw = recording.grf[idx, j, 2] / weight
        _scalars(rec, f"plots/grf_bw/{limb}", t, grf_bw, limb, LIMB_COLORS[limb])
    for k, name in enumerate(recording.muscle_names):
        _scalars(rec, f"plots/excitation/{name}", t, recording.excitation[idx, k], name)
        _scalars(rec, f"plots/activation/{name}", t, recording.activation[idx, k], name)
    _scalars(rec, "plots/metabolic_power", t, recording.metabolic_power[idx], "metabolic power (W)")
    log_contact(rec, recording, idx, weight)


def stance(recording: Recording, weight: float) -> np.ndarray:
    """Stance of each hoof as the gait analysis counts it, bool, shape (T, 4): vertical GRF above
    CONTACT_THRESHOLD_BW body weights (weight, N), debounced (``reflexctl.gait.stance_mask``)."""
    t = np.asarray(recording.time, dtype=float)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    return stance_mask(recording.grf[:, :, 2], weight, dt, CONTACT_THRESHOLD_BW)


def log_contact(rec: rr.RecordingStream, recording: Recording, idx: np.ndarray, weight: float) -> None:
    """The whole ground-contact trace at the samples ``idx`` (shape (S,)): per limb its vertical
    GRF (BW) and stance (0/1) under ``plots/contact/<limb>/``, and the footfall lines under
    ``plots/footfalls/<limb>``."""
    t = recording.time[idx]
    on = stance(recording, weight)[idx].astype(float)
    for j, limb in enumerate(LIMBS):
        base = f"plots/contact/{limb}"
        _scalars(rec, f"{base}/grf_bw", t, recording.grf[idx, j, 2] / weight, f"{limb} vertical GRF (BW)",
                 LIMB_COLORS[limb])
        _scalars(rec, f"{base}/stance", t, on[:, j], f"{limb} stance (1) / swing (0)", STANCE_COLOR)
        level = len(LIMBS) - 1 - j
        _scalars(rec, f"plots/footfalls/{limb}", t, level + FOOTFALL_HEIGHT * on[:, j], limb, LIMB_COLORS[limb])


# ------------------------------------------------------------------ stream and entry point


def blueprint() -> rrb.Blueprint:
    """Default layout: the 3D horse beside speed, ground-contact (all limbs, footfalls, one view
    per limb), muscle and power plots."""
    per_limb = [rrb.TimeSeriesView(origin=f"plots/contact/{limb}", name=f"{limb} contact") for limb in LIMBS]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="world", name="horse"),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="plots/forward_speed", name="forward speed (m/s)"),
                rrb.Tabs(
                    rrb.TimeSeriesView(origin="plots/grf_bw", name="vertical GRF (BW)"),
                    rrb.TimeSeriesView(origin="plots/footfalls", name="footfalls (LH top; up = stance)"),
                    rrb.Vertical(*per_limb, name="contact per limb"),
                ),
                rrb.Tabs(
                    rrb.TimeSeriesView(origin="plots/activation", name="activation"),
                    rrb.TimeSeriesView(origin="plots/excitation", name="excitation"),
                ),
                rrb.TimeSeriesView(origin="plots/metabolic_power", name="metabolic power (W)"),
            ),
            column_shares=[2, 1],
        )
    )


def open_stream(app_id: str, rrd_path: Path | None, spawn: bool) -> rr.RecordingStream:
    """A fresh (non-global) recording stream writing to ``rrd_path`` and/or a spawned viewer."""
    rec = rr.RecordingStream(app_id)
    bp = blueprint()
    if spawn and rrd_path is not None:
        rec.spawn(connect=False)
        rec.set_sinks(rr.GrpcSink(), rr.FileSink(str(rrd_path)), default_blueprint=bp)
    elif spawn:
        rec.spawn(default_blueprint=bp)
    else:
        rec.save(rrd_path, default_blueprint=bp)
    return rec


def close_stream(rec: rr.RecordingStream, spawn: bool) -> None:
    """Flush and disconnect (which closes a file sink, writing its footer).

    Raises RuntimeError if a spawned viewer took no data within ``VIEWER_TIMEOUT_S``
    (without a timeout the flush waits forever); a file sink is still closed.
    """
    try:
        rec.flush(timeout_sec=VIEWER_TIMEOUT_S if spawn else 1e38)
    finally:
        rec.disconnect()


def _check_shapes(recording: Recording, model: mujoco.MjModel) -> None:
    """Raise ValueError when the recording does not fit the model."""
    n, m = len(recording.time), len(recording.muscle_names)
    expected = {
        "qpos": (n, model.nq), "excitation": (n, m), "activation": (n, m), "grf": (n, 4, 3),
        "com": (n, 3), "metabolic_power": (n,),
    }
    for name, shape in expected.items():
        got = np.shape(getattr(recording, name))
        if got != shape:
            raise ValueError(f"recording.{name} has shape {got}, expected {shape}")


def log_recording(
    recording: Recording,
    model: mujoco.MjModel | None = None,
    *,
    rrd_path: str | Path | None = None,
    spawn: bool = False,
    app_id: str = "reflexctl",
    fps: float = 100.0,
    plot_fps: float | None = None,
    grf_scale: float = 1.0,
) -> Path | None:
    """Log a recording to rerun (see the module docstring for the entity layout).

    Args:
        recording: the rollout; its arrays share T samples.
        model: the horse model; default ``horse_mjcf.load(recording.variant)``.
        rrd_path: .rrd file to write (parent folders are created).
        spawn: open a rerun viewer and stream to it (also writes ``rrd_path`` if given).
        app_id: rerun application id.
        fps: 3D frames per second of ``sim_time`` (bodies, muscles, GRF arrows, COM).
        plot_fps: samples per second of the plots; None = every recorded sample.
        grf_scale: GRF arrow length, m per body weight.

    Returns:
        The .rrd path written, or None when only a viewer was spawned.
    """
    if rrd_path is None and not spawn:
        raise ValueError("give rrd_path, spawn=True, or both")
    if model is None:
        import horse_mjcf

        model = horse_mjcf.load(recording.variant)
    _check_shapes(recording, model)
    path = None if rrd_path is None else Path(rrd_path)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)

    idx = frame_indices(recording.time, fps)
    times = recording.time[idx]
    kin = compute_kinematics(model, recording.qpos[idx], muscle_tendon_ids(model, recording.muscle_names),
                             hoof_body_ids(model))
    weight = body_weight(recording, model)

    rec = open_stream(app_id, path, spawn)
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    log_geometry(rec, model)
    log_bodies(rec, model, times, kin)
    log_muscles(rec, recording.muscle_names, times, kin, recording.activation[idx])
    log_grf_arrows(rec, times, kin.hoof_pos, recording.grf[idx], weight, grf_scale)
    log_com(rec, times, recording.com[idx])
    log_plots(rec, recording, frame_indices(recording.time, plot_fps), weight)
    close_stream(rec, spawn)
    return path
