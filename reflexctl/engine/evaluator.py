"""The Evaluator protocol: what the optimiser needs from any execution backend.

An evaluator rolls out a population of (N, P) parameter rows, each from one of its starts,
and returns costs and measures per row. The local process pool (``engine.local``) is the
default backend; cluster and GPU backends implement the same protocol, so the optimiser never
changes with the backend.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass
class EvaluationResult:
    """Per-row results, each (N,): cost, terms (name -> (N,), the cost terms plus distance,
    mean_speed and time_simulated), fell (bool), time_simulated (s), and recordings (one per
    row) when asked for."""

    cost: np.ndarray
    terms: dict
    fell: np.ndarray
    time_simulated: np.ndarray
    recordings: list | None = None

    def row(self, i: int) -> dict:
        """Row i as plain floats: every term, cost, fell, time_simulated."""
        out = {k: float(v[i]) for k, v in self.terms.items()}
        out.update(cost=float(self.cost[i]), fell=bool(self.fell[i]), time_simulated=float(self.time_simulated[i]))
        return out


class Evaluator(Protocol):
    """Rolls out populations; a context manager that frees its workers on exit."""

    def evaluate(self, params: np.ndarray, record: bool = False, start_ids: np.ndarray | None = None,
                 step_dead: bool | None = None) -> EvaluationResult:
        """(N, P) rows -> per-row results; start_ids (N,) picks each row's start (default 0)."""

    def close(self) -> None:
        """Free workers and memory."""

    def __enter__(self) -> "Evaluator": ...

    def __exit__(self, *exc) -> None: ...
