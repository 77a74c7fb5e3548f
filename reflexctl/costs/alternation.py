"""alternation (shaping term, NOT the study's): left and right take turns to carry each girdle.

alternation = 1 - mean over girdles of min(1, min(time LH alone, time RH alone) /
(measures.alternation_fraction x duration)) (fore likewise), "alone" meaning the only loaded limb
of its girdle; in phase (bound, pronk) or one limb held up throughout scores 1, a walk or trot 0.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register


def alternation_term(alone: ArrayLike, duration: float, single_fraction: float) -> np.ndarray:
    """Shaping term for left-right alternation, dimensionless in [0, 1]: 0 when in each girdle
    both limbs carried it alone for at least ``single_fraction`` x ``duration``, 1 when no
    girdle ever had one limb alone on the ground or always the same one.

    alternation = 1 - mean over girdles of min(1, min(alone_L, alone_R) / (single_fraction x duration)).

    A walk (duty factor ~0.6) leaves each limb alone in its girdle ~40 % of the time, a trot or
    pace similar; a bound or pronk (left and right in phase) and a limb held up for the whole
    run score 1.

    Args:
        alone: time each limb was the only loaded limb of its girdle, s, shape (N, 4) in
            LIMB_ORDER (LH, LF, RF, RH; girdles LH-RH and LF-RF).
        duration: intended simulation duration, s (> 0).
        single_fraction: fraction of duration per limb for full credit, in (0, 1].
    """
    if duration <= 0 or not 0 < single_fraction <= 1:
        raise ValueError("duration must be > 0 and single_fraction in (0, 1]")
    a = np.asarray(alone, dtype=float)
    per_girdle = np.stack([np.minimum(a[:, 0], a[:, 3]), np.minimum(a[:, 1], a[:, 2])], axis=1)
    return 1.0 - np.minimum(1.0, per_girdle / (single_fraction * duration)).mean(axis=1)


class AlternationMeter:
    """Accumulates, per simulation and limb, the time that limb alone carried its girdle
    (its vertical GRF above ``threshold`` N, its contralateral partner's not); shape (N, 4),
    limbs in LIMB_ORDER. Only live simulations are updated."""

    PARTNER = (3, 2, 1, 0)  # LH-RH, LF-RF

    def __init__(self, n: int, threshold: float) -> None:
        if threshold < 0:
            raise ValueError("threshold must be >= 0")
        self.threshold = float(threshold)
        self.alone = np.zeros((n, 4))

    def update(self, alive: ArrayLike, dt: float, grf_z: ArrayLike) -> None:
        """One sample covering dt s: alive (N,) bool, grf_z (N, 4) N."""
        contact = np.asarray(grf_z, dtype=float) > self.threshold
        only = contact & ~contact[:, self.PARTNER] & np.asarray(alive, dtype=bool)[:, None]
        self.alone += np.where(only, float(dt), 0.0)


class _AloneMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.fraction = info.measures.alternation_fraction
        self.alone = AlternationMeter(info.n, info.contact_threshold)

    def sample(self, s: Sample) -> None:
        self.alone.update(s.alive, s.dt, s.grf_z)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return alternation_term(self.alone.alone, end.duration, self.fraction)


@register
class Alternation(CostTerm):
    __doc__ = __doc__
    name, core = "alternation", False
    rank, default_weight = 11, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return _AloneMeter(info)
