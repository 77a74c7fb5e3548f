"""Swings and steps of each hoof, counted from its vertical ground reaction force: the
shared meter of the stepping and clearance terms. Shapes: N rows x L limbs (LIMB_ORDER)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

PARTNER = (3, 2, 1, 0)  # each limb's contralateral partner in LIMB_ORDER (LH-RH, LF-RF)


class StepCounter:
    """Counts steps per limb during a rollout, vectorised over N simulations x L limbs.

    A step is a swing (vertical GRF at or below ``threshold`` N) that lasts at least
    ``min_swing`` s and ends in a touchdown with the hoof at least ``min_advance`` m ahead
    (forward x) of where it lifted off. So a hoof held up, shuffled in place, or dragged
    back does not count; a limb that starts in the air starts its swing at the first sample.
    With ``partner`` ((L,) index of each limb's contralateral limb of the same girdle), a
    swing counts only if the partner was in contact at its lift-off: left and right then
    have to alternate (walk, trot, pace, gallop), while hopping both limbs of a girdle
    together (pronk, bound) earns nothing. Only live simulations are updated.

    ``touched_down`` (N, L) marks the limbs that landed at the last update after a swing of at
    least ``min_swing`` s (the footfalls the lag term places).

    When :meth:`update` is given hoof heights, every swing of at least ``min_swing`` s that
    ends in a touchdown (advancing or not) is also graded for clearance, for
    :func:`clearance_term`: its rise is the hoof's highest point in the swing above its height
    at lift-off, m, and its shortfall min(1, max(0, 1 - rise / clearance_target)). ``swings``
    (N, L) counts them, ``shortfall`` (N, L) sums their shortfalls.
    """

    def __init__(self, n: int, limbs: int, threshold: float, min_swing: float = 0.15,
                 min_advance: float = 0.2, partner: ArrayLike | None = None,
                 clearance_target: float = 0.08) -> None:
        if threshold < 0 or min_swing < 0:
            raise ValueError("threshold and min_swing must be >= 0")
        if clearance_target <= 0:
            raise ValueError("clearance_target must be > 0")
        self.clearance_target = float(clearance_target)
        self.lift_z = np.zeros((n, limbs))
        self.peak_z = np.zeros((n, limbs))
        self.swings = np.zeros((n, limbs), dtype=int)
        self.shortfall = np.zeros((n, limbs))
        self.threshold, self.min_swing, self.min_advance = float(threshold), float(min_swing), float(min_advance)
        self.in_swing = np.zeros((n, limbs), dtype=bool)
        self.swing_start = np.zeros((n, limbs))
        self.lift_x = np.zeros((n, limbs))
        self.steps = np.zeros((n, limbs), dtype=int)
        self.partner = None if partner is None else np.asarray(partner, dtype=int)
        if self.partner is not None and self.partner.shape != (limbs,):
            raise ValueError(f"partner must have shape ({limbs},)")
        self.supported = np.ones((n, limbs), dtype=bool)
        self.touched_down = np.zeros((n, limbs), dtype=bool)  # the last update's landings after a full swing

    def update(self, alive: ArrayLike, t: float, grf_z: ArrayLike, hoof_x: ArrayLike,
               hoof_z: ArrayLike | None = None) -> None:
        """One sample at time t (s): alive (N,) bool, grf_z (N, L) N, hoof_x (N, L) m and,
        for the clearance grades, hoof_z (N, L) m."""
        alive = np.asarray(alive, dtype=bool)[:, None]
        contact = np.asarray(grf_z, dtype=float) > self.threshold
        x = np.asarray(hoof_x, dtype=float)
        lift = alive & ~self.in_swing & ~contact
        land = alive & self.in_swing & contact
        long_enough = land & (t - self.swing_start >= self.min_swing)
        self.touched_down = long_enough
        good = long_enough & self.supported & (x - self.lift_x >= self.min_advance)
        self.steps += good
        if hoof_z is not None:
            z = np.asarray(hoof_z, dtype=float)
            rise = np.maximum(self.peak_z, z) - self.lift_z
            self.swings += long_enough
            self.shortfall += np.where(long_enough, np.clip(1.0 - rise / self.clearance_target, 0.0, 1.0), 0.0)
            swinging = alive & self.in_swing & ~land
            self.peak_z = np.where(lift, z, np.where(swinging, np.maximum(self.peak_z, z), self.peak_z))
            self.lift_z = np.where(lift, z, self.lift_z)
        if self.partner is not None:
            self.supported = np.where(lift, contact[:, self.partner], self.supported)
        self.in_swing = (self.in_swing | lift) & ~land
        self.swing_start = np.where(lift, t, self.swing_start)
        self.lift_x = np.where(lift, x, self.lift_x)


class RolloutSwings:
    """The one StepCounter of a rollout, shared by every term that reads swings (stepping counts
    its steps, clearance grades its swings): built on first use from the campaign's measures and
    updated once per sample, however many terms ask."""

    def __init__(self, info) -> None:
        m = info.measures
        self.counter = StepCounter(info.n, 4, info.contact_threshold, m.min_swing, m.min_advance,
                                   partner=PARTNER if m.step_needs_support else None,
                                   clearance_target=m.clearance_target)
        self._last = None

    def update(self, s) -> StepCounter:
        """Take sample ``s`` (a costs.Sample) unless it was already taken; returns the counter."""
        if s is not self._last:
            self._last = s
            self.counter.update(s.alive, s.t, s.grf_z, s.hoof_x, s.hoof_clearance)
        return self.counter


def rollout_swings(info) -> RolloutSwings:
    """The rollout's shared swing counter (kept in ``info.shared``)."""
    if "swings" not in info.shared:
        info.shared["swings"] = RolloutSwings(info)
    return info.shared["swings"]
