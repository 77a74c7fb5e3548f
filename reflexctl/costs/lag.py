"""lag (shaping term, NOT the study's): the footfall sequence of a walk.

Each forelimb touchdown is placed in the stride of the hind limb on its side: its phase is the time
since that hind limb's last touchdown over the hind limb's last stride period (cycles, mod 1). A
horse's lateral-sequence walk has this Hildebrand lag near 0.25; lateral couplets (pace) put it
near 0, diagonal couplets (trot) near 0.5. Each fore touchdown scores
min(1, max(0, d - measures.lag_tolerance) / (0.5 - measures.lag_tolerance)), d being the circular
distance of its phase from measures.lag_target; the term is the mean over all scored touchdowns of
both sides (1 when there are none). A touchdown counts only after a swing of at least
measures.min_swing s, so contact chatter in stance is not a footfall.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register
from .swings import StepCounter, rollout_swings

SIDES = ((0, 1), (3, 2))  # (hind, fore) in LIMB_ORDER (LH, LF, RF, RH): left, right


def lag_score(phase: ArrayLike, target: float, tolerance: float) -> np.ndarray:
    """Score of fore touchdowns at ``phase`` (cycles) in their hind limb's stride, in [0, 1]: 0 within
    ``tolerance`` of ``target`` (circularly), rising linearly to 1 at the opposite phase.

    Args:
        phase: touchdown phases, cycles, any shape.
        target: the aimed lag, cycles in [0, 1).
        tolerance: half width of the zero-score band, cycles in [0, 0.5).
    """
    if not 0.0 <= tolerance < 0.5:
        raise ValueError("tolerance must be in [0, 0.5)")
    d = np.abs((np.asarray(phase, dtype=float) - target + 0.5) % 1.0 - 0.5)
    return np.clip((d - tolerance) / (0.5 - tolerance), 0.0, 1.0)


class FootfallLagMeter:
    """Scores every fore touchdown of a rollout against the walk's lag; shapes (N, 4) per limb in
    LIMB_ORDER. Footfalls come from a ``StepCounter`` (a swing of at least min_swing s that lands):
    the rollout's shared one (``place`` after it has taken the sample) or, through ``update``, the
    meter's own."""

    def __init__(self, n: int, threshold: float, min_swing: float, target: float, tolerance: float) -> None:
        lag_score(0.0, target, tolerance)  # validates tolerance
        self.target, self.tolerance = float(target), float(tolerance)
        self.counter = StepCounter(n, 4, threshold, min_swing)
        self.touchdown = np.full((n, 4), np.nan)  # s, the last one
        self.before = np.full((n, 4), np.nan)  # s, the one before it
        self.total = np.zeros(n)
        self.count = np.zeros(n, dtype=int)

    def update(self, alive: ArrayLike, t: float, grf_z: ArrayLike) -> None:
        """One sample at time t (s): alive (N,) bool, grf_z (N, 4) N, read by the meter's own counter."""
        self.counter.update(alive, t, grf_z, np.zeros_like(np.asarray(grf_z, dtype=float)))
        self.place(t, self.counter.touched_down)

    def place(self, t: float, footfall: np.ndarray) -> None:
        """Place the footfalls (N, 4) bool that happened at time t (s)."""
        if not footfall.any():  # most samples: nothing to place
            return
        self.before = np.where(footfall, self.touchdown, self.before)
        self.touchdown = np.where(footfall, t, self.touchdown)
        for hind, fore in SIDES:
            period = self.touchdown[:, hind] - self.before[:, hind]
            scored = footfall[:, fore] & np.isfinite(period) & (period > 0)
            with np.errstate(invalid="ignore", divide="ignore"):
                phase = (t - self.touchdown[:, hind]) / period
            self.total += np.where(scored, lag_score(np.where(scored, phase, 0.0), self.target, self.tolerance), 0.0)
            self.count += scored

    def term(self) -> np.ndarray:
        """(N,) mean score of the scored fore touchdowns, 1 where there were none."""
        return np.divide(self.total, self.count, out=np.ones(len(self.total)), where=self.count > 0)


class _LagMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        m = info.measures
        self.swings = rollout_swings(info)
        self.meter = FootfallLagMeter(info.n, info.contact_threshold, m.min_swing, m.lag_target, m.lag_tolerance)

    def sample(self, s: Sample) -> None:
        self.meter.place(s.t, self.swings.update(s).touched_down)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.meter.term()


@register
class FootfallLag(CostTerm):
    __doc__ = __doc__
    name, core = "lag", False
    rank, default_weight = 14, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return _LagMeter(info)
