"""gait (core, the study's): SCONE's gait measure, how well the horse kept the target speed.

gait = 1 - (integral of the per-sample speed score) / duration, in [0, 2]: 0 when the COM's
forward speed stayed inside [target_speed - speed_tolerance, target_speed + speed_tolerance]
the whole time, 1 for a fall at once (the unsimulated time scores 0), 2 at worst.
measures.speed_from "support" scores the mean speed min(COM distance, mean hoof distance) /
time alive instead (closed form, ``gait_score``), so that leaning or gliding the trunk over
planted hooves earns no speed credit. With measures.speed_start > 0 only the run from that
time on is scored, normalised by duration - speed_start.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register


def speed_score(v: ArrayLike, v_min: float, v_max: float) -> np.ndarray:
    """SCONE speed score of a forward speed (m/s, any shape), dimensionless in [-1, 1].

    score = clamp(1 - violation / max(min(|v_min|, |v_max|), 0.1), -1, 1), where violation
    is how far v lies outside [v_min, v_max] (0 inside).
    """
    if v_min > v_max:
        raise ValueError(f"v_min ({v_min}) must be <= v_max ({v_max})")
    v = np.asarray(v, dtype=float)
    violation = np.maximum(v_min - v, 0.0) + np.maximum(v - v_max, 0.0)
    scale = max(min(abs(v_min), abs(v_max)), 0.1)
    return np.clip(1.0 - violation / scale, -1.0, 1.0)


def gait_score(time_reached: ArrayLike, duration: float, mean_speed: ArrayLike, v_min: float,
               v_max: float) -> np.ndarray:
    """(N,) closed-form gait measure of a mean speed over [0, time_reached] (s): 1 - score x
    time_reached / duration; the unsimulated time after a fall scores 0."""
    if duration <= 0:
        raise ValueError("duration must be > 0")
    t = np.clip(np.asarray(time_reached, dtype=float), 0.0, duration)
    return 1.0 - speed_score(mean_speed, v_min, v_max) * t / duration


class GaitMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        m = info.measures
        self.v_min, self.v_max = m.speed_range
        self.speed_start, self.support = float(m.speed_start), m.speed_from == "support"
        self.elapsed = 0.0
        self.integral = np.zeros(info.n)  # s

    def sample(self, s: Sample) -> None:
        # the sample covers (elapsed, elapsed + dt]; it is scored when it starts at speed_start or later
        scored = self.elapsed >= self.speed_start - 1e-9 * s.dt
        self.elapsed += s.dt
        rate = speed_score(s.com_vx, self.v_min, self.v_max) * float(scored)
        self.integral += np.where(s.alive, rate * s.dt, 0.0)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        if not 0 <= self.speed_start < end.duration:
            raise ValueError(f"speed_start ({self.speed_start:g} s) must be < duration ({end.duration:g} s)")
        window = end.duration - self.speed_start
        if not self.support:
            return 1.0 - self.integral / window
        com = end.distance if self.speed_start <= 0 else end.com_x_end - end.com_x_window
        hooves = (end.hoof_x_end - end.hoof_x_window).mean(axis=1)
        travelled = np.minimum(com, hooves)
        t_window = np.maximum(end.time_alive - self.speed_start, 0.0)
        speed = np.divide(travelled, t_window, out=np.zeros(len(travelled)), where=t_window > 0)
        return gait_score(t_window, window, speed, self.v_min, self.v_max)


@register
class Gait(CostTerm):
    __doc__ = __doc__
    name, core = "gait", True
    rank, default_weight = 0, 100.0

    def meter(self, info: RolloutInfo) -> Meter:
        return GaitMeter(info)
