"""effort (core, the study's option): mean over the duration of sum over muscles of u^p.

p = measures.effort_exponent (2 or 3); unsimulated time after a fall counts 0.
"""

from __future__ import annotations

import numpy as np

from .base import CostTerm, Meter, RolloutInfo, Sample, TimeMeanMeter, register, row_sum


class EffortMeter(TimeMeanMeter):
    def __init__(self, info: RolloutInfo) -> None:
        super().__init__(info)
        self.p = int(info.measures.effort_exponent)
        if self.p not in (2, 3):
            raise ValueError(f"effort_exponent must be 2 or 3, got {self.p}")

    def rate(self, s: Sample) -> np.ndarray:
        return row_sum(np.clip(s.u, 0.0, 1.0) ** self.p)


@register
class Effort(CostTerm):
    __doc__ = __doc__
    name, core = "effort", True
    rank, default_weight = 3, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return EffortMeter(info)
