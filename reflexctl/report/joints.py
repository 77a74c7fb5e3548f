"""Joint angles over the stride, in a named convention: flexion positive.

Angles are in degrees from the model's 'stand' pose (qpos 0 of each limb hinge), signed so that
flexion is positive, as in the horse kinematics literature; the sign of flexion of each hinge is
``directions['flex']`` in horse_mjcf's joints.yaml. The scapula (sct) does not flex: its angle is
signed retraction positive (its distal end moving backward). Horse names: carpus (wrist), stifle
(knee), hock (ankle), fetlock (mcp / mtp).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..gait import N_PROFILE, GaitReport
from ..recording import Recording
from .contacts import report_strides
from .figures import band, legend_outside, message, new_figure

#: model joint (without its side prefix) -> (horse name, the motion its positive angle is)
JOINT_NAMES = {"sct": ("scapula", "retraction"), "shoulder": ("shoulder", "flexion"),
               "elbow": ("elbow", "flexion"), "wrist": ("carpus", "flexion"), "mcp": ("fore fetlock", "flexion"),
               "hip": ("hip", "flexion"), "knee": ("stifle", "flexion"), "ankle": ("hock", "flexion"),
               "mtp": ("hind fetlock", "flexion")}
_MOTION_KEY = {"flexion": "flex", "retraction": "retract"}


def _body_descends(model: Any, body: int, ancestor: int) -> bool:
    """Whether body is ancestor or lies below it in the kinematic tree."""
    while body > 0:
        if body == ancestor:
            return True
        body = int(model.body_parentid[body])
    return False


def left_limb_joints(model: Any) -> dict[str, list[tuple[str, int]]]:
    """Left-limb hinge joints of a horse model split into fore and hind limbs.

    A joint belongs to the hind limb when its body is at or below the body of ``l_hip``; all
    other ``l_`` hinges are fore-limb joints. Model order is kept (proximal to distal).

    Args:
        model: a compiled mujoco.MjModel of a horse_mjcf variant.

    Returns:
        {"fore": [(name, qpos column), ...], "hind": [...]}.
    """
    import mujoco

    hip_body = int(model.jnt_bodyid[model.joint("l_hip").id])
    out: dict[str, list[tuple[str, int]]] = {"fore": [], "hind": []}
    for j in range(model.njnt):
        name = model.joint(j).name
        if not name.startswith("l_") or model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
            continue
        side = "hind" if _body_descends(model, int(model.jnt_bodyid[j]), hip_body) else "fore"
        out[side].append((name, int(model.jnt_qposadr[j])))
    return out


def flexion_sign(joint: str) -> tuple[int, str, str]:
    """(sign, horse name, positive motion) of a model hinge ('l_elbow' or 'elbow'): the angle in
    the report's convention is sign x qpos. Raises KeyError for a joint the tables do not name."""
    from horse_mjcf.tables import load_tables

    base = joint.split("_", 1)[1] if joint[:2] in ("l_", "r_") else joint
    name, motion = JOINT_NAMES[base]
    return int(load_tables().joints[base].directions[_MOTION_KEY[motion]]), name, motion


def steady_lh_bounds(report: GaitReport) -> np.ndarray:
    """LH touchdown times inside the steady window, s, shape (k + 1,) for k strides."""
    t0, t1 = report.steady_window
    lh = np.asarray(report.touchdowns["LH"], dtype=float)
    return lh[(lh >= t0 - 1e-9) & (lh <= t1 + 1e-9)]


def stride_normalised(time: np.ndarray, signal: np.ndarray, bounds: np.ndarray, n_points: int = N_PROFILE
                      ) -> np.ndarray:
    """Signal over each stride [bounds[i], bounds[i+1]] resampled to n_points.

    Args:
        time: sample times, s, shape (T,).
        signal: one signal, any unit, shape (T,).
        bounds: stride boundaries (touchdowns), s, shape (k + 1,); strides not fully inside
            [time[0], time[-1]] are dropped.
        n_points: samples per stride, 0..100 % gait cycle.

    Returns:
        Resampled strides, shape (k', n_points), linear interpolation.
    """
    b = np.asarray(bounds, dtype=float)
    a, e = b[:-1], b[1:]
    keep = (a >= time[0]) & (e <= time[-1])
    a, e = a[keep], e[keep]
    s = np.linspace(0.0, 1.0, n_points)
    grid = a[:, None] + s[None, :] * (e - a)[:, None]
    return np.interp(grid, time, signal).reshape(-1, n_points)


def stride_cycles(time: np.ndarray, signal: np.ndarray, strides: np.ndarray, n_points: int = N_PROFILE
                  ) -> np.ndarray:
    """Signal over each stride (touchdown to next touchdown; strides (k, 3) s as from
    contacts.report_strides) resampled to n_points, shape (k', n_points); strides not inside the
    recording are dropped."""
    s = np.asarray(strides, float).reshape(-1, 3)
    keep = (s[:, 0] >= time[0]) & (s[:, 2] <= time[-1])
    s = s[keep]
    grid = s[:, :1] + np.linspace(0.0, 1.0, n_points)[None, :] * (s[:, 2:3] - s[:, :1])
    return np.interp(grid, time, signal).reshape(-1, n_points)


def joint_angle_cycles(recording: Recording, report: GaitReport) -> dict[str, dict[str, np.ndarray]]:
    """Left-limb joint angles over each steady stride of their own limb (fore joints over the LF
    strides, hind joints over the LH strides), degrees, flexion positive (flexion_sign).

    Returns:
        {"fore": {model joint name: (k, N_PROFILE)}, "hind": {...}}, 0..100 % of the stride from
        the limb's touchdown.
    """
    import horse_mjcf

    model = horse_mjcf.load(recording.variant)
    qpos = np.asarray(recording.qpos, float)
    if qpos.ndim != 2 or qpos.shape[1] != model.nq:
        raise ValueError(f"qpos shape {qpos.shape} does not match nq={model.nq}")
    time = np.asarray(recording.time, float)
    strides = report_strides(report)
    out: dict[str, dict[str, np.ndarray]] = {}
    for side, limb in (("fore", "LF"), ("hind", "LH")):
        out[side] = {name: np.degrees(flexion_sign(name)[0] * stride_cycles(time, qpos[:, col], strides[limb]))
                     for name, col in left_limb_joints(model)[side]}
    return out


def plot_joint_angles(recording: Recording, report: GaitReport) -> Figure:
    """Left fore and hind joint angles (deg from stand, flexion positive) over % of each limb's own
    stride (LF touchdown to touchdown for the fore limb, LH for the hind), mean +/- 1 SD over the
    steady strides; the mean lift-off (the limb's duty factor) is a dashed line.

    Args:
        recording: the rollout; qpos (T, nq) in rad for hinges, time (T,) s.
        report: its gait analysis (its steady strides).
    """
    cycles = joint_angle_cycles(recording, report)
    x = np.linspace(0.0, 100.0, N_PROFILE)
    fig = new_figure(8.0, 6.5)
    axes = fig.subplots(2, 1)
    for ax, (side, limb) in zip(axes, (("fore", "LF"), ("hind", "LH"))):
        n = 0
        for k, (name, c) in enumerate(cycles[side].items()):
            n = c.shape[0]
            if n:
                _, horse, motion = flexion_sign(name)
                label = horse if motion == "flexion" else f"{horse} ({motion} +)"
                band(ax, x, c.mean(axis=0), c.std(axis=0), f"C{k}", label)
        duty = report.duty_factor.get(limb)
        if n and duty is not None and np.isfinite(duty):
            ax.axvline(100.0 * duty, color="0.3", ls="--", lw=1.0, label=f"lift-off ({100 * duty:.0f} %)")
        if n:
            legend_outside(ax)
        else:
            message(ax, f"no steady {limb} strides in the recording")
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set_ylabel(f"left {side} limb\nflexion + (deg from stand)")
        ax.set_xlabel(f"% of {limb} stride (from {limb} touchdown)")
        ax.set_title(f"left {side} limb, mean ± 1 SD over {n} {limb} strides", fontsize="small")
        ax.set_xlim(0.0, 100.0)
        ax.grid(True, alpha=0.3)
    fig.suptitle("Joint angles (flexion positive)", fontsize="medium")
    return fig
