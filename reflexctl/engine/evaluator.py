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


@dataclass(frozen=True)
class ShardTiming:
    """Where one evaluation's wall time went: wall_s, s from dispatch to the merged result; busy_s
    (W,) s each of the W shards spent inside its rollout. A backend that cannot tell gives none."""

    wall_s: float
    busy_s: tuple[float, ...]

    @property
    def straggle(self) -> float:
        """1 - mean / max of the shards' busy times: the share of the slowest shard's time the
        others, on average, sat idle waiting for it (0 for one shard or a perfect balance)."""
        longest = max(self.busy_s, default=0.0)
        return 0.0 if longest <= 0 else 1.0 - sum(self.busy_s) / (len(self.busy_s) * longest)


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
    timing: ShardTiming | None = None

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
