"""feedforward (shaping term, NOT the study's): the price of the feedforward pattern add-on.

The mean over the time alive of |feedforward excitation| averaged over muscles (excitation
units), 0 without the add-on. A weight on it rewards a hybrid controller for leaning less on
its pattern, a step towards the pure (study's) controller.
"""

from __future__ import annotations

import numpy as np

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, register


class PatternMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.integral = np.zeros(info.n)  # s x excitation
        self.dt, self.steps = info.dt, info.control_steps

    def control(self, alive: np.ndarray, dt: float, outputs: dict[str, np.ndarray]) -> None:
        bias = outputs.get("feedforward")
        if bias is not None:
            self.integral += np.where(alive, np.abs(bias).mean(axis=1), 0.0) * self.dt * self.steps

    def finish(self, end: RolloutEnd) -> np.ndarray:
        t = end.time_simulated
        return np.divide(self.integral, t, out=np.zeros(len(t)), where=t > 0)


@register
class Feedforward(CostTerm):
    __doc__ = __doc__
    name, core = "feedforward", False
    rank, default_weight = 13, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return PatternMeter(info)
