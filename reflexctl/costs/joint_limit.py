"""joint_limit (core, the study's): time mean of the joint-limit torque, N m s per s.

Every limb joint has a one-sided restoring torque beyond its range (the model's ``<joint>_limit``
tendon springs); the term is the integral over the time alive of sum_j |tau_j| / duration, so a
gait that leans on its limits pays for it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutInfo, Sample, TimeMeanMeter, register, row_sum


def joint_limit_torque(q: ArrayLike, lower: ArrayLike, upper: ArrayLike, stiffness: float = 500.0) -> np.ndarray:
    """(N, J) one-sided restoring torque, N m, of angles q (N, J) rad beyond [lower, upper] (J,):
    -stiffness (N m/rad) x (q - clip(q, lower, upper))."""
    q = np.asarray(q, dtype=float)
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    if np.any(lower > upper):
        raise ValueError("lower must be <= upper for every joint")
    return -stiffness * (q - np.clip(q, lower, upper))


class LimitMeter(TimeMeanMeter):
    def __init__(self, info: RolloutInfo, threshold: float = 0.0) -> None:
        super().__init__(info)
        self.threshold = threshold  # N m below which limit torque is free

    def rate(self, s: Sample) -> np.ndarray:
        return row_sum(np.maximum(0.0, np.abs(s.limit_torque) - self.threshold))


@register
class JointLimit(CostTerm):
    __doc__ = __doc__
    name, core = "joint_limit", True
    rank, default_weight = 2, 0.01

    def meter(self, info: RolloutInfo) -> Meter:
        return LimitMeter(info)
