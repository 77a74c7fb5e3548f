"""antiphase (shaping term, NOT the study's): left and right hooves swing in antiphase.

Over [measures.antiphase_start, duration] s, per girdle the correlation r of the left and right
hooves' fore-aft velocities (measures.antiphase_signal "velocity") or positions ("position")
relative to the COM (the product of their stds floored at measures.antiphase_floor^2), scored
(1 + r) / 2 and averaged over girdles, the window after a fall scoring 1: 0 in exact antiphase
(walk, trot, pace, tölt), 1 in phase (bound, pronk), 0.5 for hooves that do not move.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register

GIRDLES = ((0, 3), (1, 2))  # (left, right) limb indices in LIMB_ORDER (LH, LF, RF, RH): hind, fore
ANTIPHASE_SIGNALS = ("velocity", "position")


class FiniteDifference:
    """Velocity of a sampled signal by backward differences: ``update(t, x)`` returns
    (x - x_prev) / (t - t_prev), or None for the first sample and for a sample not later than the
    previous one. Shapes as given (here (N, 4) hoof positions, m -> m/s)."""

    def __init__(self) -> None:
        self._last: tuple[float, np.ndarray] | None = None  # (t, x) of the previous sample

    def update(self, t: float, x: ArrayLike) -> np.ndarray | None:
        x = np.asarray(x, dtype=float)
        last, self._last = self._last, (float(t), x.copy())
        if last is None or t <= last[0]:
            return None
        return (x - last[1]) / (t - last[0])


class GirdlePhaseMeter:
    """Accumulates, per simulation, the moments of each hoof's fore-aft signal relative to the
    body's centre of mass over a window starting at ``start`` s, for :func:`antiphase_term`.

    ``signal`` "velocity" (default) uses the hoof's fore-aft velocity relative to the COM
    (finite difference between samples, m/s): only the stride-scale motion counts. "position"
    uses the relative position itself, m; its correlation also follows slow drifts of where
    the hooves stand under the body (one hind hoof wandering back for seconds while the other
    moves forward scores as antiphase without a single alternating stride), which an optimiser
    exploits. Only live simulations are updated; every sample has the same weight
    (equal spacing)."""

    def __init__(self, n: int, start: float, signal: str = "velocity") -> None:
        if start < 0:
            raise ValueError("start must be >= 0")
        if signal not in ANTIPHASE_SIGNALS:
            raise ValueError(f"signal must be one of {ANTIPHASE_SIGNALS}, got {signal!r}")
        self.start, self.signal = float(start), signal
        self.count = np.zeros(n)
        self.sum = np.zeros((n, 4))
        self.sum_sq = np.zeros((n, 4))
        self.sum_cross = np.zeros((n, len(GIRDLES)))
        self._velocity = FiniteDifference()

    def update(self, alive: ArrayLike, t: float, rel_x: ArrayLike) -> None:
        """One sample at time t (s): alive (N,) bool, rel_x (N, 4) hoof x minus COM x, m."""
        rel_x = np.asarray(rel_x, dtype=float)
        if self.signal == "velocity":
            value = self._velocity.update(t, rel_x)
            if value is None:
                return
        else:
            value = rel_x
        if t < self.start:
            return
        w = np.asarray(alive, dtype=bool)
        x = np.where(w[:, None], value, 0.0)  # a dead row's NaN never enters
        self.count += w
        self.sum += x
        self.sum_sq += x * x
        self.sum_cross += np.stack([x[:, a] * x[:, b] for a, b in GIRDLES], axis=1)


def antiphase_term(meter: GirdlePhaseMeter, time_alive: ArrayLike, duration: float,
                   amplitude_floor: float) -> np.ndarray:
    """Shaping term for left-right antiphase, dimensionless in [0, 1], per simulation (N,):
    0 when in both girdles the left and right hooves swing fore and aft in exact antiphase
    (walk, trot, pace, tölt), 1 when in phase (bound, pronk), 0.5 when they do not move.

    Per girdle, r = cov(x_L, x_R) / max(std x_L std x_R, amplitude_floor^2) over the window
    (x a hoof's velocity, or position, relative to the COM: the meter's signal), scored
    (1 + r) / 2; the term is the girdle mean, and the part of the window after a fall scores 1:
    antiphase = f x mean_g (1 + r_g) / 2 + (1 - f), f = window time alive / window length.
    Unlike :func:`alternation_term` it is smooth in the phase lag, so it grades how far a
    bound is from a walk rather than only rewarding single support once reached.

    Args:
        meter: the accumulated window moments.
        time_alive: simulated time before a fall (duration when none), s, (N,).
        duration: intended simulation duration, s (> meter.start).
        amplitude_floor: std of the signal (m/s for velocity, m for position; > 0) below which
            the swing counts as small: tiny antiphase jitter earns little.
    """
    if duration <= meter.start or amplitude_floor <= 0:
        raise ValueError("duration must be > the window start and amplitude_floor > 0")
    k = np.maximum(meter.count, 1.0)
    mean = meter.sum / k[:, None]
    var = np.maximum(meter.sum_sq / k[:, None] - mean**2, 0.0)
    phase = []
    for g, (a, b) in enumerate(GIRDLES):
        cov = meter.sum_cross[:, g] / k - mean[:, a] * mean[:, b]
        r = np.clip(cov / np.maximum(np.sqrt(var[:, a] * var[:, b]), amplitude_floor**2), -1.0, 1.0)
        phase.append((1.0 + r) / 2.0)
    f = np.clip((np.asarray(time_alive, dtype=float) - meter.start) / (duration - meter.start), 0.0, 1.0)
    f = np.where(meter.count >= 2, f, 0.0)  # fewer than two samples: no phase to measure
    return f * np.stack(phase, axis=1).mean(axis=1) + (1.0 - f)


class AntiphaseMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        m = info.measures
        self.floor, self.start = m.antiphase_floor, m.antiphase_start
        self.phase = GirdlePhaseMeter(info.n, m.antiphase_start, m.antiphase_signal)

    def sample(self, s: Sample) -> None:
        self.phase.update(s.alive, s.t, s.hoof_rel_x)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        if self.start >= end.duration:  # too short to show a phase (the campaign check refuses a weight on it)
            return np.ones(len(end.time_simulated))
        return antiphase_term(self.phase, end.time_simulated, end.duration, self.floor)


@register
class Antiphase(CostTerm):
    __doc__ = __doc__
    name, core = "antiphase", False
    rank, default_weight = 12, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return AntiphaseMeter(info)
