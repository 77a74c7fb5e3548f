"""clearance (shaping term, NOT the study's): how high the hooves lift in swing.

Every swing of at least measures.min_swing s that ends in a touchdown scores
min(1, max(0, 1 - rise / measures.clearance_target)), rise being how high the hoof's lowest
contact sphere got above its lift-off height (m); the term is the mean over all such swings
(1 when there are none). A hoof that skims the floor trips when the gait is perturbed.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register
from .swings import rollout_swings


def clearance_term(shortfall: ArrayLike, swings: ArrayLike) -> np.ndarray:
    """Shaping term for hoof clearance in swing, dimensionless in [0, 1]: the mean over all
    graded swings (every limb) of each swing's shortfall (see :class:`StepCounter`), 0 when
    every swing lifted its hoof at least the target height above its lift-off, 1 when none
    lifted it at all or no swing was graded.

    Args:
        shortfall: summed shortfalls per limb, shape (N, L).
        swings: graded swings per limb, shape (N, L).
    """
    total = np.asarray(shortfall, dtype=float).sum(axis=1)
    count = np.asarray(swings, dtype=float).sum(axis=1)
    return np.divide(total, count, out=np.ones(len(total)), where=count > 0)


class ClearanceMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.swings = rollout_swings(info)

    def sample(self, s: Sample) -> None:
        self.swings.update(s)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        counter = self.swings.counter
        return clearance_term(counter.shortfall, counter.swings)


@register
class Clearance(CostTerm):
    __doc__ = __doc__
    name, core = "clearance", False
    rank, default_weight = 14, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return ClearanceMeter(info)
