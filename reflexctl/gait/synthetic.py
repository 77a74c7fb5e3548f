"""Synthetic gaits with known footfalls, stance profiles and speeds: the fixtures that check the
gait analysis (``gait.analysis``) against textbook patterns (Hildebrand) and that draw example
footfall diagrams. Shapes as in ``gait.analysis`` (T samples, limbs in LIMBS order).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .analysis import G, LIMBS

# Hoof position relative to the COM at mid-stance in synthetic_gait, m (horse-like).
_HOOF_OFFSET = {"LH": -0.55, "LF": 0.65, "RF": 0.65, "RH": -0.55}

# Footfall offsets (cycles) for synthetic_gait; the asymmetric gaits lead left.
PATTERNS: dict[str, dict[str, float]] = {
    "walk": {"LH": 0.0, "LF": 0.25, "RH": 0.5, "RF": 0.75},
    "tölt/amble": {"LH": 0.0, "LF": 0.25, "RH": 0.5, "RF": 0.75},
    "trot": {"LH": 0.0, "RF": 0.0, "RH": 0.5, "LF": 0.5},
    "pace": {"LH": 0.0, "LF": 0.0, "RH": 0.5, "RF": 0.5},
    "canter": {"RH": 0.0, "LH": 0.3, "RF": 0.3, "LF": 0.5},
    "transverse gallop": {"RH": 0.0, "LH": 0.12, "RF": 0.4, "LF": 0.52},
    "rotary gallop": {"RH": 0.0, "LH": 0.12, "LF": 0.4, "RF": 0.52},
    "half bound": {"LH": 0.0, "RH": 0.0, "LF": 0.4, "RF": 0.55},
    "bound": {"LH": 0.0, "RH": 0.0, "LF": 0.5, "RF": 0.5},
}



def synthetic_from_stances(
    stances: Mapping[str, Sequence[tuple[float, float]]],
    speed: float,
    duration: float,
    dt: float = 0.001,
    body_weight: float = 545.0 * G,
    peak_bw: float = 0.6,
    fore_aft_bw: float = 0.1,
) -> dict[str, Any]:
    """Synthetic rollout signals from explicit stance intervals.

    Vertical GRF is a half sine of peak peak_bw body weights over each stance; fore-aft
    GRF is -fore_aft_bw * sin(2 pi s) (braking, then propulsion). The COM moves at a
    constant speed. Each hoof is planted where the COM is at mid-stance plus a fixed
    limb offset, stays still during stance and moves forward on a cosine ramp in swing.

    Args:
        stances: limb -> (touchdown, lift-off) times, s, ascending, non-overlapping.
        speed: forward speed, m/s.
        duration: record length, s.
        dt: sample interval, s.
        body_weight: body weight, N.
        peak_bw: vertical GRF peak, body weights.
        fore_aft_bw: fore-aft GRF amplitude, body weights.

    Returns:
        Dict with time (T,), grf (T, 4, 2), hoof_x (T, 4), com_x (T,), body_weight,
        ready for ``analyze(**signals)``.
    """
    time = np.arange(0.0, duration, dt)
    grf = np.zeros((time.size, 4, 2))
    hoof_x = np.zeros((time.size, 4))
    for j, limb in enumerate(LIMBS):
        iv = np.asarray(stances.get(limb, []), dtype=float).reshape(-1, 2)
        if iv.shape[0] == 0:
            hoof_x[:, j] = speed * time + _HOOF_OFFSET[limb]
            continue
        on, off = iv[:, 0], iv[:, 1]
        plant = speed * 0.5 * (on + off) + _HOOF_OFFSET[limb]
        i = np.clip(np.searchsorted(on, time, side="right") - 1, 0, on.size - 1)
        s = (time - on[i]) / (off[i] - on[i])
        in_stance = (s >= 0.0) & (s <= 1.0)
        fz = peak_bw * body_weight * np.sin(np.pi * s)
        fx = -fore_aft_bw * body_weight * np.sin(2 * np.pi * s)
        grf[:, j, 1] = np.where(in_stance, fz, 0.0)
        grf[:, j, 0] = np.where(in_stance, fx, 0.0)
        hoof_x[:, j] = _swing_ramp(time, on, off, plant, i)
    return {
        "time": time,
        "grf": grf,
        "hoof_x": hoof_x,
        "com_x": speed * time,
        "body_weight": body_weight,
    }


def _swing_ramp(
    time: np.ndarray, on: np.ndarray, off: np.ndarray, plant: np.ndarray, i: np.ndarray
) -> np.ndarray:
    """Hoof x: at plant[i] from on[i] to off[i], cosine ramp to plant[i+1] in swing.

    i is the index of the last stance started at or before each time (clipped to 0).
    Before the first and after the last stance the hoof stays at that stance's spot.
    """
    x = plant[i].copy()
    nxt = np.minimum(i + 1, on.size - 1)
    swing = (time > off[i]) & (nxt > i)
    u = (time[swing] - off[i][swing]) / (on[nxt][swing] - off[i][swing])
    x[swing] += (plant[nxt][swing] - plant[i][swing]) * 0.5 * (1.0 - np.cos(np.pi * u))
    return x


def synthetic_gait(
    pattern: str | Mapping[str, float],
    duty: float,
    stride_time: float,
    speed: float,
    duration: float,
    dt: float = 0.001,
    body_weight: float = 545.0 * G,
    peak_bw: float | None = None,
    fore_aft_bw: float = 0.1,
) -> dict[str, Any]:
    """Synthetic rollout of a perfectly periodic gait with known footfalls.

    Limb L touches down at (k + offset_L) * stride_time for integer k and stays in
    stance for duty * stride_time, so stride length = speed * stride_time.

    Args:
        pattern: a key of PATTERNS, or a dict limb -> touchdown offset (cycles).
        duty: duty factor, same for all limbs, in (0, 1).
        stride_time: stride period, s.
        speed: forward speed, m/s.
        duration: record length, s.
        dt: sample interval, s.
        body_weight: body weight, N.
        peak_bw: vertical GRF peak, body weights; default pi / (8 duty), which makes
            the four limbs carry one body weight on average.
        fore_aft_bw: fore-aft GRF amplitude, body weights.

    Returns:
        Signals as from synthetic_from_stances.
    """
    offsets = PATTERNS[pattern] if isinstance(pattern, str) else pattern
    if peak_bw is None:
        peak_bw = math.pi / (8.0 * duty)
    ks = np.arange(-2, math.ceil(duration / stride_time) + 2)
    stances = {}
    for limb in LIMBS:
        on = (ks + offsets[limb]) * stride_time
        stances[limb] = list(zip(on, on + duty * stride_time))
    return synthetic_from_stances(
        stances, speed, duration, dt, body_weight, peak_bw, fore_aft_bw
    )
