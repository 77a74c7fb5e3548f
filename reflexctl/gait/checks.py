"""Is it a horse's gait? Named checks of one rollout against what a horse does.

``gait_checks`` scores a gait report (``gait.analyze``), the hooves' floor clearance and the
time at the rigid joint stops against the criteria of a horse-like walk and tölt. Each check is
``{"value", "target", "pass"}``; ``value`` is None (and ``pass`` False) where the rollout gives no
steady strides to measure. The checks:

- ``strides``: fewest steady strides of any limb, at least ``MIN_STEADY_STRIDES`` (12).
- ``lag_left`` / ``lag_right``: Hildebrand's ipsilateral lag on each side, the fore touchdown's
  phase in its hind limb's stride (cycles); a lateral-sequence walk lies in ``WALK_LAG`` (0.15-0.35;
  a horse's walk is about 0.25, lateral couplets (pace) near 0, diagonal (trot) near 0.5).
- ``duty_min``: the smallest duty factor over the limbs, above 0.5 for a walk (some limb always
  in stance on each side).
- ``hind_grf_dip``: the depth (body weights) of the deepest valley between two peaks of each hind
  limb's mean vertical GRF over stance (the smaller of the two hinds); "M-shaped" when at least
  ``M_DIP_BW``. A walking horse's hind GRF has two peaks with a dip between them.
- ``swing_drag``: the largest fraction, over the limbs, of mid-swing samples (the middle 80 % of
  each steady swing) in which the lowest hoof sphere is within ``DRAG_CLEARANCE_M`` of the floor
  (toe drag); at most ``MAX_DRAG_FRACTION``.
- ``hard_stop``: the largest fraction of the time, over the limb joints, spent at the rigid joint
  stop (within 0.5 degree of MuJoCo's hard range, 10 degrees past the limit springs' range); at
  most ``MAX_HARD_STOP``.
- ``stride_length``: the mean stride (m) against ``MIN_STRIDE_RATIO`` of a warmblood's at the
  same speed (``horse_reference.reference_stride_length``: the line through 1.84 m at 1.53 m/s and
  2.52 m at 3.25 m/s).

``walk`` passes when strides, both lags, duty_min, hind_grf_dip, swing_drag and hard_stop pass:
the criteria of a true walk, whatever the classifier's name for the gait.
"""

from __future__ import annotations

import math
from typing import Any

import mujoco
import numpy as np

from .analysis import LIMBS, GaitReport
from .horse_reference import reference_stride_length

__all__ = ["DRAG_CLEARANCE_M", "HARD_STOP_TOL", "at_hard_stop", "MAX_DRAG_FRACTION", "MAX_HARD_STOP", "MIN_STEADY_STRIDES",
           "MIN_STRIDE_RATIO", "M_DIP_BW", "WALK_LAG", "WALK_CHECKS", "gait_checks", "grf_dip", "hard_stop_fractions",
           "hoof_clearance", "ipsilateral_lags", "swing_drag_fractions"]

MIN_STEADY_STRIDES = 12
WALK_LAG = (0.15, 0.35)  # cycles
M_DIP_BW = 0.03  # body weights
DRAG_CLEARANCE_M = 0.005  # m above the floor: skimming it is scuffing
MAX_DRAG_FRACTION = 0.05
HARD_STOP_TOL = math.radians(0.5)  # rad
MAX_HARD_STOP = 0.01
MIN_STRIDE_RATIO = 0.9  # of the warmblood's stride at the same speed
WALK_CHECKS = ("strides", "lag_left", "lag_right", "duty_min", "hind_grf_dip", "swing_drag", "hard_stop")


def ipsilateral_lags(report: GaitReport) -> tuple[float, float]:
    """(left, right) fore-after-hind touchdown lags, cycles in [0, 1): the LF touchdown in the LH
    stride and the RF touchdown in the RH stride (NaN without steady strides)."""
    ph = report.phases
    left = ph["LF"]
    right = (ph["RF"] - ph["RH"]) % 1.0 if np.isfinite(ph["RF"]) and np.isfinite(ph["RH"]) else math.nan
    return float(left), float(right)


def grf_dip(profile: np.ndarray) -> float:
    """Depth of the deepest valley between two local maxima of a (n,) stance profile: the max over
    pairs of maxima i < j of min(p[i], p[j]) - min(p[i..j]); 0 for a single-peaked profile, NaN for
    a NaN profile."""
    p = np.asarray(profile, dtype=float)
    if p.size < 3 or not np.isfinite(p).all():
        return math.nan
    peaks = [i for i in range(1, p.size - 1) if p[i] > p[i - 1] and p[i] >= p[i + 1]]
    best = 0.0
    for a, i in enumerate(peaks):
        for j in peaks[a + 1:]:
            best = max(best, min(p[i], p[j]) - float(p[i: j + 1].min()))
    return best


def hoof_clearance(model: mujoco.MjModel, qpos: np.ndarray) -> np.ndarray:
    """(T, 4) m: the lowest hoof-sphere point of each limb above the floor (z = 0), LIMBS order,
    at each (T, nq) posture (forward kinematics)."""
    from ..engine import hoof_spheres  # noqa: PLC0415
    import horse_mjcf  # noqa: PLC0415

    spheres = hoof_spheres(model)
    limb_of = {model.body(horse_mjcf.HOOF_BODY[limb]).id: k for k, limb in enumerate(LIMBS)}
    owner = np.array([limb_of[model.geom_bodyid[g]] for g in spheres])
    d = mujoco.MjData(model)
    low = np.empty((len(qpos), len(spheres)))
    for t, q in enumerate(qpos):
        d.qpos[:] = q
        mujoco.mj_kinematics(model, d)
        low[t] = d.geom_xpos[spheres, 2]
    low -= model.geom_size[spheres, 0]
    return np.stack([low[:, owner == k].min(axis=1) for k in range(4)], axis=1)


def swing_drag_fractions(time: np.ndarray, clearance: np.ndarray, report: GaitReport) -> dict[str, float]:
    """Per limb, the fraction of mid-swing samples (middle 80 % of each swing that starts in the
    steady window) with the hoof within DRAG_CLEARANCE_M of the floor; NaN without such swings."""
    out = {}
    lo, hi = report.steady_window
    for k, limb in enumerate(LIMBS):
        offs, ons = np.asarray(report.liftoffs[limb]), np.asarray(report.touchdowns[limb])
        low = total = 0
        for off in offs[(offs >= lo) & (offs < hi)]:
            later = ons[ons > off]
            if not later.size:
                continue
            a, b = off + 0.1 * (later[0] - off), later[0] - 0.1 * (later[0] - off)
            sel = (time >= a) & (time <= b)
            total += int(sel.sum())
            low += int((clearance[sel, k] < DRAG_CLEARANCE_M).sum())
        out[limb] = low / total if total else math.nan
    return out


def at_hard_stop(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Whether each joint angle q (rad) lies within HARD_STOP_TOL of its rigid range [lo, hi]
    (MuJoCo's jnt_range); any broadcastable shapes."""
    return (q <= lo + HARD_STOP_TOL) | (q >= hi - HARD_STOP_TOL)


def hard_stop_fractions(model: mujoco.MjModel, qpos: np.ndarray) -> dict[str, float]:
    """Per limited hinge joint: the fraction of the (T, nq) samples within HARD_STOP_TOL of
    either end of its hard range (model.jnt_range)."""
    out = {}
    for j in range(model.njnt):
        if model.jnt_limited[j] and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
            q = qpos[:, model.jnt_qposadr[j]]
            lo, hi = model.jnt_range[j]
            out[model.joint(j).name] = float(at_hard_stop(q, lo, hi).mean())
    return out


def _check(value: float | None, target: str, ok) -> dict[str, Any]:
    good = value is not None and np.isfinite(value) and bool(ok(value))
    return {"value": None if value is None or not np.isfinite(value) else float(value), "target": target, "pass": good}


def gait_checks(report: GaitReport, drag: dict[str, float], hard_stop: dict[str, float]) -> dict[str, Any]:
    """The named checks (module doc) of one rollout's gait report, per-limb swing drag
    fractions and per-joint hard-stop fractions; plus ``walk``: whether every WALK_CHECKS passes."""
    left, right = ipsilateral_lags(report)
    lo_lag, hi_lag = WALK_LAG
    steady = min(report.strides.values())
    duties = [report.duty_factor[limb] for limb in LIMBS]
    dips = [grf_dip(report.grf_z_mean[LIMBS.index(limb)]) for limb in ("LH", "RH")]
    dip = min(dips) if all(np.isfinite(dips)) else math.nan
    drag_max = max(drag.values()) if drag and all(np.isfinite(list(drag.values()))) else math.nan
    stop_max = max(hard_stop.values()) if hard_stop else 0.0
    ref = reference_stride_length(report.mean_speed)[0]
    checks = {
        "strides": _check(float(steady), f">= {MIN_STEADY_STRIDES} per limb", lambda v: v >= MIN_STEADY_STRIDES),
        "lag_left": _check(left, f"{lo_lag}-{hi_lag} cycles", lambda v: lo_lag <= v <= hi_lag),
        "lag_right": _check(right, f"{lo_lag}-{hi_lag} cycles", lambda v: lo_lag <= v <= hi_lag),
        "duty_min": _check(min(duties) if all(np.isfinite(duties)) else math.nan, "> 0.5", lambda v: v > 0.5),
        "hind_grf_dip": _check(dip, f">= {M_DIP_BW} BW (M-shaped)", lambda v: v >= M_DIP_BW),
        "swing_drag": _check(drag_max, f"<= {MAX_DRAG_FRACTION} of mid-swing", lambda v: v <= MAX_DRAG_FRACTION),
        "hard_stop": _check(stop_max, f"<= {MAX_HARD_STOP} of the time", lambda v: v <= MAX_HARD_STOP),
        "stride_length": _check(report.stride_length, f">= {MIN_STRIDE_RATIO} x warmblood ({ref:.2f} m)"
                                if np.isfinite(ref) else "warmblood line",
                                lambda v: np.isfinite(ref) and v >= MIN_STRIDE_RATIO * ref),
    }
    checks["hard_stop"]["joint"] = max(hard_stop, key=hard_stop.get) if hard_stop else None
    checks["walk"] = all(checks[k]["pass"] for k in WALK_CHECKS)
    return checks
