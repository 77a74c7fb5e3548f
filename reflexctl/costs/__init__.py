"""Cost terms: a registry, one file per term.

The study's terms (``core``): gait (speed), mcot, joint_limit, effort. Shaping terms, NOT the
study's: stepping, alternation, antiphase, clearance, drag, grf_dip, hard_stop, lag,
feedforward, tracking. ``TERMS`` maps each name (a ``measures.weights`` key) to its term;
``build_meters`` makes the meters of one rollout and ``combine`` weighs the finished terms into the
cost.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

import importlib
import pkgutil

from .base import TERMS, CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register, row_sum

for _module in pkgutil.iter_modules(__path__):  # every term file registers itself
    if _module.name not in ("base", "swings"):
        importlib.import_module(f"{__name__}.{_module.name}")

__all__ = ["CORE_TERMS", "DEFAULT_WEIGHTS", "SHAPING_TERMS", "TERMS", "CostTerm", "Meter", "RolloutEnd", "RolloutInfo", "Sample",
           "build_meters", "combine", "register", "row_sum"]

_ORDER = sorted(TERMS, key=lambda n: (TERMS[n].rank, n))
CORE_TERMS = tuple(n for n in _ORDER if TERMS[n].core)
SHAPING_TERMS = tuple(n for n in _ORDER if not TERMS[n].core)
DEFAULT_WEIGHTS = {n: TERMS[n].default_weight for n in _ORDER}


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
