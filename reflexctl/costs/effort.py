"""effort (core, the study's option): mean over the duration of sum over muscles of u^p.

p = measures.effort_exponent (2 or 3); unsimulated time after a fall counts 0.
"""

from __future__ import annotations

import numpy as np

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register, row_sum


class EffortMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.p = int(info.measures.effort_exponent)
        if self.p not in (2, 3):
            raise ValueError(f"effort_exponent must be 2 or 3, got {self.p}")
        self.integral = np.zeros(info.n)  # s

    def sample(self, s: Sample) -> None:
        u = np.clip(s.u, 0.0, 1.0)
        self.integral += np.where(s.alive, row_sum(u**self.p) * s.dt, 0.0)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.integral / end.duration


@register
class Effort(CostTerm):
    __doc__ = __doc__
    name, core = "effort", True
    rank, default_weight = 3, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return EffortMeter(info)
