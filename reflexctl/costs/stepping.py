"""stepping (shaping term, NOT the study's): credit for steps, for gait initiation.

stepping = 1 - mean over limbs of min(1, steps / (measures.step_rate x duration)), a step being
a swing of at least measures.min_swing s that lands at least measures.min_advance m ahead and
(measures.step_needs_support) starts while the other limb of its girdle is loaded, so that left
and right alternate; hopping both together earns nothing.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register
from .swings import rollout_swings


def stepping_term(steps: ArrayLike, target_steps: float) -> np.ndarray:
    """Shaping term for gait initiation, dimensionless in [0, 1]: 0 when every limb took at
    least ``target_steps`` steps, 1 when none did.

    stepping = 1 - mean over limbs of min(1, steps / target_steps).

    Args:
        steps: steps per limb, shape (N, 4) (see :class:`StepCounter`).
        target_steps: steps per limb that earn full credit, > 0.
    """
    if target_steps <= 0:
        raise ValueError("target_steps must be > 0")
    steps = np.asarray(steps, dtype=float)
    return 1.0 - np.minimum(1.0, steps / target_steps).mean(axis=1)


class SteppingMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.target = info.measures.step_rate * info.duration
        self.swings = rollout_swings(info)

    def sample(self, s: Sample) -> None:
        self.swings.update(s)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return stepping_term(self.swings.counter.steps, self.target)


@register
class Stepping(CostTerm):
    __doc__ = __doc__
    name, core = "stepping", False
    rank, default_weight = 10, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return SteppingMeter(info)
