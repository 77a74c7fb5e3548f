"""drag (shaping term, NOT the study's): hooves that skim the floor in swing (toe drag).

For each limb, every measure sample of a swing (vertical GRF at or below the contact threshold)
from ``MIDSWING_AFTER`` s after its lift-off on is a mid-swing sample; it drags when the hoof's
lowest contact sphere is within the gait checks' ``DRAG_CLEARANCE_M`` (5 mm) of the floor, or
when it touches the floor for less than ``MIN_STANCE`` s (a scuff, not a touchdown). The
term is the mean over the limbs of each limb's dragging share of its mid-swing samples (a limb
with none counts 0). The check ``swing_drag`` (``gait.checks``) reads the middle 80 % of each
steady swing of a replay; the term, counted online, also takes a swing's last samples before
touchdown, where the hoof comes down (about one or two 5 ms samples of a 0.4 s swing).
"""

from __future__ import annotations

import numpy as np

from ..gait.checks import DRAG_CLEARANCE_M
from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register

MIDSWING_AFTER = 0.04  # s after lift-off: the hoof is still leaving the floor before this
MIN_STANCE = 0.03  # s: a shorter contact in swing is a scuff, not a touchdown (the gait analysis' debounce)


class DragMeter(Meter):
    """Counts, per row and limb (N, 4), mid-swing samples and those with the hoof within
    ``clearance`` m of the floor. A contact during a swing ends it only once it has lasted
    ``min_stance`` s; a shorter one is a scuff, and its samples count as dragging mid-swing
    samples. Only live rows are updated."""

    def __init__(self, n: int, threshold: float, sample_dt: float, clearance: float = DRAG_CLEARANCE_M,
                 after: float = MIDSWING_AFTER, min_stance: float = MIN_STANCE) -> None:
        self.threshold, self.clearance, self.after = float(threshold), float(clearance), float(after)
        self.min_samples = max(1, int(np.ceil(min_stance / sample_dt - 1e-9)))
        self.in_swing = np.zeros((n, 4), dtype=bool)
        self.lift_t = np.zeros((n, 4))  # s, the current swing's lift-off
        self.run = np.zeros((n, 4), dtype=int)  # samples of the contact now under way in a swing
        self.pending = np.zeros((n, 4))  # mid-swing samples of that contact (all dragging)
        self.midswing = np.zeros((n, 4))
        self.dragging = np.zeros((n, 4))

    def update(self, alive, t: float, grf_z, clearance) -> None:
        """One sample at time t (s): alive (N,), grf_z (N, 4) N, clearance (N, 4) m."""
        alive = np.asarray(alive, dtype=bool)[:, None]
        contact = np.asarray(grf_z, dtype=float) > self.threshold
        low = np.asarray(clearance, dtype=float) < self.clearance
        lift = alive & ~self.in_swing & ~contact
        self.lift_t = np.where(lift, t, self.lift_t)
        swinging = alive & (self.in_swing | lift)
        mid = swinging & (t - self.lift_t >= self.after)
        touching = swinging & contact
        self.run = np.where(touching, self.run + 1, np.where(swinging, 0, self.run))
        self.pending += touching & mid
        scuffed = swinging & ~contact & (self.pending > 0)  # the contact ended before it became a stance
        self.midswing += np.where(scuffed, self.pending, 0.0)
        self.dragging += np.where(scuffed, self.pending, 0.0)
        self.pending = np.where(scuffed, 0.0, self.pending)
        free = swinging & ~contact & mid
        self.midswing += free
        self.dragging += free & low
        landed = touching & (self.run >= self.min_samples)
        self.pending = np.where(landed, 0.0, self.pending)
        self.run = np.where(landed, 0, self.run)
        self.in_swing = (self.in_swing | lift) & ~landed

    def term(self) -> np.ndarray:
        """(N,) the mean over limbs of the dragging share of mid-swing samples."""
        share = np.divide(self.dragging, self.midswing, out=np.zeros_like(self.dragging), where=self.midswing > 0)
        return share.mean(axis=1)


class _Meter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.meter = DragMeter(info.n, info.contact_threshold, info.sample_dt)

    def sample(self, s: Sample) -> None:
        self.meter.update(s.alive, s.t, s.grf_z, s.hoof_clearance)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.meter.term()


@register
class Drag(CostTerm):
    __doc__ = __doc__
    name, core = "drag", False
    rank, default_weight = 14, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return _Meter(info)
