"""Cost terms: a registry, one file per term.

The study's terms (``core``): gait (speed), mcot, joint_limit, effort. Shaping terms, NOT the
study's: stepping, alternation, antiphase, clearance, feedforward, tracking. ``TERMS`` maps each
name (a ``measures.weights`` key) to its term; ``build_meters`` makes the meters of one rollout
and ``combine`` weighs the finished terms into the cost.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from . import alternation, antiphase, clearance, effort, feedforward, gait, joint_limit, mcot, stepping, tracking  # noqa: F401  (registers)
from .base import TERMS, CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register, row_sum

__all__ = ["CORE_TERMS", "SHAPING_TERMS", "TERMS", "CostTerm", "Meter", "RolloutEnd", "RolloutInfo", "Sample",
           "build_meters", "combine", "register", "row_sum"]

CORE_TERMS = ("gait", "mcot", "joint_limit", "effort")
SHAPING_TERMS = tuple(sorted(n for n, t in TERMS.items() if not t.core))
assert set(CORE_TERMS) == {n for n, t in TERMS.items() if t.core}


def build_meters(info: RolloutInfo) -> dict[str, Meter]:
    """name -> meter of every registered term this rollout can measure."""
    names = CORE_TERMS + SHAPING_TERMS
    return {name: TERMS[name].meter(info) for name in names if TERMS[name].available(info)}


def combine(terms: Mapping[str, np.ndarray], weights: Mapping[str, float], n: int) -> np.ndarray:
    """(N,) sum of weights[k] x terms[k] in the weights' order (a fixed order: bit-reproducible).

    A non-zero weight on a term that was not measured is an error."""
    cost = np.zeros(n)
    for name, w in weights.items():
        if name in terms:
            cost = cost + float(w) * terms[name]
        elif float(w) != 0.0:
            raise ValueError(f"the {name} weight needs the {name} term, which this rollout does not measure")
    return cost
