"""The default backend: rollouts sharded over local worker processes.

Each worker process holds one ``BatchRollout`` (compiled model, controller, meters' set-up)
for the whole run and receives only parameter rows and start indices. Rows are dealt out in a
fixed shuffled order (a shard's time is that of its rows still alive; a candidate's robust
starts sit side by side and live or fall together), and results are put back in row order, so
the results are bit-identical for any worker count.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import time

import mujoco
import numpy as np

from .evaluator import EvaluationResult, ShardTiming
from .rollout import BatchRollout, RolloutSpec

_ROLLOUT: BatchRollout | None = None


def _init_worker(spec: RolloutSpec, layout) -> None:
    global _ROLLOUT
    # ctrl-C in a terminal signals the whole process group: the parent alone decides (stop after
    # this generation, or abort on a second ctrl-C and terminate the pool)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _ROLLOUT = BatchRollout(spec, layout)


def _run_shard(args) -> dict:
    params, record, start_ids, step_dead = args
    t0 = time.perf_counter()
    out = _ROLLOUT.run(params, record, start_ids=start_ids, step_dead=step_dead)
    out["busy_s"] = time.perf_counter() - t0
    return out


def merge(parts: list[dict], idx: list[np.ndarray], record: bool, wall_s: float | None = None) -> EvaluationResult:
    """One EvaluationResult in row order from shard results ``parts`` of rows ``idx``; with wall_s
    (s) and each part's ``busy_s``, its timing."""
    order = np.argsort(np.concatenate(idx))
    cat = lambda arrays: np.concatenate(arrays)[order]  # noqa: E731
    terms = {k: cat([p["terms"][k] for p in parts]) for k in parts[0]["terms"]}
    recs = [r for p in parts for r in p.get("recordings", [])] if record else None
    recs = [recs[i] for i in order] if recs else recs
    timing = None
    if wall_s is not None and all("busy_s" in p for p in parts):
        timing = ShardTiming(float(wall_s), tuple(float(p["busy_s"]) for p in parts))
    return EvaluationResult(cat([p["cost"] for p in parts]), terms, cat([p["fell"] for p in parts]),
                            cat([p["time_simulated"] for p in parts]), recs, timing)


def deal(n_rows: int, shards: int) -> list[np.ndarray]:
    """Row indices of each of ``shards`` shards: a fixed shuffled deal of n_rows."""
    dealt = np.random.default_rng(n_rows).permutation(n_rows)
    return [dealt[k::shards] for k in range(shards)]


class LocalEvaluator:
    """Evaluates (N, P) parameter arrays with ``workers`` processes (1 = in this process).

    spec: a RolloutSpec or a Campaign (its own start); layout: the controller layout
    (default: the campaign's).
    """

    backend = "local"

    def __init__(self, spec, layout=None, workers: int | None = None) -> None:
        self.spec = spec if isinstance(spec, RolloutSpec) else RolloutSpec(spec)
        self.workers = max(1, workers or os.cpu_count() or 1)
        self._pool = None
        self._local: BatchRollout | None = None
        self._layout = layout

    @property
    def rollout(self) -> BatchRollout:
        """The in-process BatchRollout (built on first use)."""
        if self._local is None:
            self._local = BatchRollout(self.spec, self._layout)
            self.spec = self._local.spec  # with its default start filled in
        return self._local

    @property
    def layout(self):
        return self.rollout.layout

    @property
    def model(self) -> mujoco.MjModel:
        return self.rollout.model

    def evaluate(self, params: np.ndarray, record: bool = False, start_ids: np.ndarray | None = None,
                 step_dead: bool | None = None) -> EvaluationResult:
        """(N, P) parameter rows -> per-row results (``Evaluator.evaluate``); step_dead as in
        ``BatchRollout.run``."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        size = self.rollout.layout.size
        if params.shape[1] != size:
            raise ValueError(f"expected (N, {size}) parameters, got {params.shape}")
        n = params.shape[0]
        ids = np.zeros(n, dtype=int) if start_ids is None else np.asarray(start_ids, dtype=int).reshape(-1)
        if ids.shape != (n,):
            raise ValueError(f"start_ids: expected ({n},) indices, got shape {ids.shape}")
        t0 = time.perf_counter()
        if self.workers == 1 or n == 1:
            out = self.rollout.run(params, record, start_ids=ids, step_dead=step_dead)
            busy = time.perf_counter() - t0
            return EvaluationResult(out["cost"], out["terms"], out["fell"], out["time_simulated"],
                                    out.get("recordings"), ShardTiming(busy, (busy,)))
        if self._pool is None:
            ctx = mp.get_context("fork")
            self._pool = ctx.Pool(self.workers, initializer=_init_worker, initargs=(self.spec, self.rollout.layout))
        idx = deal(n, min(self.workers, n))
        parts = self._pool.map(_run_shard, [(params[c], record, ids[c], step_dead) for c in idx])
        return merge(parts, idx, record, time.perf_counter() - t0)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
            self._pool = None

    def __enter__(self) -> "LocalEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
