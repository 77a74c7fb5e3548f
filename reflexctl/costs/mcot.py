"""mcot (core, the study's): metabolic cost of transport, J/(kg m).

MCOT = metabolic energy (Bhargava et al. 2004 muscle model plus basal rate, ``energetics``)
over the time alive / (body mass x max(1 m, forward COM distance)); the 1 m floor keeps
standing still or walking backwards from dividing by ~0.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register


def cost_of_transport(energy_j: ArrayLike, body_mass: ArrayLike, distance_m: ArrayLike,
                      min_distance: float = 1.0) -> np.ndarray:
    """(N,) energy (J) / (body mass (kg) x max(min_distance, distance (m)))."""
    energy = np.asarray(energy_j, dtype=float)
    distance = np.maximum(min_distance, np.asarray(distance_m, dtype=float))
    return energy / (np.asarray(body_mass, dtype=float) * distance)


class EnergyMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.body_mass = info.body_mass
        self.energy = np.zeros(info.n)  # J

    def sample(self, s: Sample) -> None:
        self.energy += np.where(s.alive, s.power * s.dt, 0.0)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return cost_of_transport(self.energy, self.body_mass, end.distance)


@register
class Mcot(CostTerm):
    __doc__ = __doc__
    name, core = "mcot", True
    rank, default_weight = 1, 0.1

    def meter(self, info: RolloutInfo) -> Meter:
        return EnergyMeter(info)
