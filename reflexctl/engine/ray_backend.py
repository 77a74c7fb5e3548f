"""The Ray backend: rollouts on persistent actors of a Ray cluster (the optional ``cluster`` extra).

Each actor is one process with one CPU. It builds the compiled model and batch engine (a
``BatchRollout``) once per rollout spec, on the first task that needs it, and keeps it: tasks
carry only parameter rows, start indices and a reference to the spec. A generation's (N, P)
rows are dealt as in the local pool (``engine.local.deal``: one shard of several candidates per
actor) and the shards' results put back in row order (``engine.local.merge``). Every row's
arithmetic is independent of the rows beside it, so the results are bit-identical to the local
backend's for any actor count.

The actors form one pool per driver process (``actor_pool``) that every ``RayEvaluator`` of
that size shares: the concurrent runs of a campaign (``optimize.runner``), a curriculum's
successive stages and the runs of a sweep all use the same actors. A dispatcher thread hands
each task to an idle actor (so a task's time is that of its own rollouts) and collects the
results.

Faults, per task: an actor that dies (killed, out of memory, node lost) is replaced by a new
one and its task is run again; a task still running after ``execution.task_timeout_s`` has its
actor killed and replaced, and is run again; a rollout that raises is run again on another
actor. Each says so on stderr. After ``execution.retries`` failed reruns the task's rows score
as fallen: cost NaN (which the optimiser counts as 1e9), every term NaN, ``fell`` true, no time
simulated; the run goes on. A rerun gives the same numbers, so a generation whose actor died
has the results it would have had.

Ray is imported only when this backend is used; without it, ``RayUnavailable`` says how to
install it.
"""

from __future__ import annotations

import atexit
import collections
import hashlib
import logging
import os
import pickle
import sys
import threading
import time
from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np

from .evaluator import EvaluationResult
from .local import deal, merge
from .rollout import BatchRollout, RolloutSpec

RAY_MISSING = "the ray backend needs Ray, an optional extra: pip install -e '.[cluster]'"
SPECS_PER_ACTOR = 4  # rollout specs an actor keeps built (least recently used dropped first)
ACTOR_START_S = 300.0  # s an actor pool may take to start (its nodes may be starting too)
_POLL_S = 0.02  # s: the dispatcher's longest wait before it looks at timeouts and new tasks


class RayUnavailable(RuntimeError):
    """The ray backend was asked for but Ray is not installed."""


def require_ray():
    """The ``ray`` module; RayUnavailable (with the install command) when it is missing."""
    try:
        import ray  # noqa: PLC0415
    except ImportError:
        raise RayUnavailable(RAY_MISSING) from None
    return ray


def _say(text: str) -> None:
    print(f"\nray backend: {text}", file=sys.stderr, flush=True)


# ------------------------------------------------------------------------------- actors
class RolloutActor:
    """One actor process: builds a BatchRollout per rollout spec once and runs shards on it."""

    def __init__(self) -> None:
        self.rollouts: collections.OrderedDict = collections.OrderedDict()

    def ready(self) -> int:
        """The actor's process id, once it has started."""
        return os.getpid()

    def run(self, key: str, box: list, params: np.ndarray, record: bool, start_ids: np.ndarray,
            step_dead: bool | None) -> dict:
        """``BatchRollout.run`` of one shard, plus busy_s (s spent in it, the build excluded).

        key: the spec's digest; box: [ObjectRef of (spec, layout)], read only on a cache miss."""
        rollout = self.rollouts.get(key)
        if rollout is None:
            import ray  # noqa: PLC0415

            spec, layout = ray.get(box[0])
            rollout = self.rollouts[key] = BatchRollout(spec, layout)
            while len(self.rollouts) > SPECS_PER_ACTOR:
                self.rollouts.popitem(last=False)
        self.rollouts.move_to_end(key)
        t0 = time.perf_counter()
        out = rollout.run(params, record, start_ids=start_ids, step_dead=step_dead)
        out["busy_s"] = time.perf_counter() - t0
        return out


_REMOTE = None


def _remote_class():
    global _REMOTE
    if _REMOTE is None:
        ray = require_ray()
        # reruns are this module's: Ray itself neither restarts an actor nor retries its tasks
        _REMOTE = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(RolloutActor)
    return _REMOTE


# ------------------------------------------------------------------------------- connection
_LOCK = threading.RLock()
_POOLS: dict[int, "ActorPool"] = {}
_STARTED_HERE = False


def connect(address: str | None = None, actors: int | None = None) -> None:
    """Join the Ray cluster at ``address`` ('auto', host:port, ray://host:port), or with None start
    a private one on this machine with max(actors, CPU count) CPUs; nothing if already joined."""
    global _STARTED_HERE
    ray = require_ray()
    with _LOCK:
        if ray.is_initialized():
            return
        quiet = {"logging_level": logging.WARNING, "configure_logging": True}
        if address is None:
            ray.init(num_cpus=max(actors or 0, os.cpu_count() or 1), include_dashboard=False, **quiet)
            _STARTED_HERE = True
        else:
            ray.init(address=address, **quiet)
        atexit.register(shutdown)


def cluster_cpus() -> int:
    """CPUs of the joined cluster (at least 1)."""
    return max(1, int(require_ray().cluster_resources().get("CPU", 1)))


def actor_count(address: str | None = None, actors: int | None = None) -> int:
    """The actor count a pool would have: ``actors``, else one per CPU of the cluster (joined here)."""
    connect(address, actors)
    return int(actors) if actors else cluster_cpus()


def actor_pool(address: str | None = None, actors: int | None = None) -> "ActorPool":
    """This process's pool of ``actors`` actors (None: one per cluster CPU), created on first use.

    Pools of another size that no evaluator uses are closed first, so that their CPUs are free."""
    n = actor_count(address, actors)
    with _LOCK:
        pool = _POOLS.get(n)
        if pool is None:
            for other in [p for p in _POOLS.values() if p.users == 0]:
                other.close()
            pool = _POOLS[n] = ActorPool(n)
        pool.users += 1
        return pool


def shutdown() -> None:
    """Close every pool, and stop Ray if this process started it."""
    global _STARTED_HERE
    with _LOCK:
        for pool in list(_POOLS.values()):
            pool.close()
        if _STARTED_HERE:
            ray = require_ray()
            if ray.is_initialized():
                ray.shutdown()
            _STARTED_HERE = False


# ------------------------------------------------------------------------------- the pool
@dataclass
class _Task:
    """One shard: what the actor gets, and its fault policy."""

    key: str
    box: list
    params: np.ndarray
    record: bool
    start_ids: np.ndarray
    step_dead: bool | None
    timeout: float | None
    retries: int
    future: Future = field(default_factory=Future)
    attempts: int = 0  # failed runs so far
    last_slot: int = -1


class ActorPool:
    """``size`` persistent actors and the dispatcher thread that runs tasks on them.

    ``submit`` queues a shard and returns a Future of its result dict; the dispatcher gives
    each queued task to an idle actor (one task per actor at a time) and handles the faults
    described in the module docstring. Thread-safe: several evaluators may submit at once.
    Counters: ``tasks`` run, ``busy_s`` (s the actors spent in rollouts) and ``replaced``
    (actors that died or timed out)."""

    def __init__(self, size: int) -> None:
        ray = require_ray()
        import ray.exceptions  # noqa: F401, PLC0415  (used as ray.exceptions)

        self.size, self.users = int(size), 0
        cls = _remote_class()
        self.actors = [cls.remote() for _ in range(self.size)]
        try:
            ray.get([a.ready.remote() for a in self.actors], timeout=ACTOR_START_S)
        except ray.exceptions.GetTimeoutError:
            for a in self.actors:
                ray.kill(a, no_restart=True)
            raise RuntimeError(f"ray backend: {self.size} actors (one CPU each) did not start within "
                               f"{ACTOR_START_S:g} s; the cluster has {cluster_cpus()} CPUs (ray status): ask for "
                               f"fewer (execution.actors, --workers) or add nodes") from None
        self._cond = threading.Condition()
        self._pending: collections.deque[_Task] = collections.deque()
        self._running: dict = {}  # ObjectRef -> (slot, task, deadline)
        self._idle = list(range(self.size))
        self._closed = False
        self.tasks, self.busy_s, self.replaced = 0, 0.0, 0
        self._thread = threading.Thread(target=self._loop, name="ray-dispatcher", daemon=True)
        self._thread.start()

    def submit(self, task: _Task) -> Future:
        with self._cond:
            if self._closed:
                raise RuntimeError("the Ray actor pool is closed")
            self._pending.append(task)
            self._dispatch()
        return task.future

    def busy_slots(self) -> list[int]:
        """Slots (indices into ``actors``) running a task now."""
        with self._cond:
            return sorted(slot for slot, _, _ in self._running.values())

    # ------------------------------------------------------------------ dispatcher
    def _dispatch(self) -> None:
        """Start queued tasks on idle actors (the caller holds the lock); a rerun avoids the
        actor it failed on when another is idle."""
        while self._pending and self._idle:
            task = self._pending.popleft()
            others = [s for s in self._idle if s != task.last_slot]
            slot = (others or self._idle)[0]
            self._idle.remove(slot)
            task.last_slot = slot
            ref = self.actors[slot].run.remote(task.key, task.box, task.params, task.record, task.start_ids,
                                               task.step_dead)
            deadline = time.monotonic() + task.timeout if task.timeout else float("inf")
            self._running[ref] = (slot, task, deadline)

    def _loop(self) -> None:
        ray = require_ray()
        import ray.exceptions  # noqa: F401, PLC0415  (used as ray.exceptions)
        while True:
            with self._cond:
                if self._closed:
                    return
                refs = list(self._running)
            if not refs:
                with self._cond:
                    self._cond.wait(_POLL_S)
                continue
            ready, _ = ray.wait(refs, num_returns=1, timeout=_POLL_S)
            with self._cond:
                if self._closed:
                    return
                for ref in ready:
                    self._finish(ray, ref)
                now = time.monotonic()
                for ref, (slot, task, deadline) in list(self._running.items()):
                    if now > deadline:
                        del self._running[ref]
                        self._replace(ray, slot)
                        self._failed(task, f"a task of {len(task.params)} rows timed out after {task.timeout:g} s "
                                           f"(execution.task_timeout_s); its actor was replaced")
                self._dispatch()

    def _finish(self, ray, ref) -> None:
        slot, task, _ = self._running.pop(ref)
        try:
            out = ray.get(ref)
        except ray.exceptions.RayTaskError as err:  # the rollout raised; the actor lives
            self._idle.append(slot)
            cause = str(err).strip().splitlines()[-1] if str(err).strip() else type(err).__name__
            self._failed(task, f"a rollout of {len(task.params)} rows raised ({cause})")
        except ray.exceptions.RayError as err:  # the actor died, or its node
            self._replace(ray, slot)
            self._failed(task, f"actor {slot} was lost ({type(err).__name__}) with a task of {len(task.params)} "
                               f"rows; a new actor took its place")
        else:
            self._idle.append(slot)
            self.tasks += 1
            self.busy_s += float(out.get("busy_s", 0.0))
            task.future.set_result(out)

    def _replace(self, ray, slot: int) -> None:
        try:
            ray.kill(self.actors[slot], no_restart=True)
        except Exception:  # noqa: BLE001  (already gone)
            pass
        self.actors[slot] = _remote_class().remote()
        self.replaced += 1
        self._idle.append(slot)

    def _failed(self, task: _Task, why: str) -> None:
        task.attempts += 1
        if task.attempts <= task.retries:
            _say(f"{why}; running it again on another actor (rerun {task.attempts} of {task.retries})")
            self._pending.appendleft(task)
        elif task.record:
            _say(f"{why}; no reruns left")
            task.future.set_exception(RuntimeError(f"ray backend: {why}, after {task.retries} reruns"))
        else:
            _say(f"{why}; no reruns left (execution.retries = {task.retries}): its {len(task.params)} rows "
                 f"score as fallen (cost 1e9)")
            task.future.set_result({"penalised": True, "n": len(task.params)})

    def close(self) -> None:
        """Kill the actors and stop the dispatcher; queued tasks fail."""
        ray = require_ray()
        with self._cond:
            if self._closed:
                return
            self._closed = True
            for task in list(self._pending) + [t for _, t, _ in self._running.values()]:
                if not task.future.done():
                    task.future.set_exception(RuntimeError("the Ray actor pool was closed"))
            self._pending.clear()
            self._running.clear()
            self._cond.notify_all()
        for a in self.actors:
            try:
                ray.kill(a, no_restart=True)
            except Exception:  # noqa: BLE001
                pass
        with _LOCK:
            if _POOLS.get(self.size) is self:
                del _POOLS[self.size]


def _penalty(n: int, names) -> dict:
    """The result dict of n rows that failed: fallen, cost and every term NaN, nothing simulated."""
    nan = np.full(n, np.nan)
    return {"cost": nan.copy(), "terms": {k: nan.copy() for k in names}, "fell": np.ones(n, dtype=bool),
            "time_simulated": np.zeros(n)}


def _term_names(spec: RolloutSpec) -> list[str]:
    """The terms a rollout of this spec reports (for rows of which no rollout came back)."""
    from ..costs import CORE_TERMS, SHAPING_TERMS  # noqa: PLC0415

    names = [t for t in CORE_TERMS + SHAPING_TERMS if t != "tracking" or spec.reference is not None]
    return names + ["distance", "mean_speed", "time_simulated"]


# ------------------------------------------------------------------------------- evaluator
class RayEvaluator:
    """Evaluates (N, P) parameter arrays on the actors of a Ray cluster (``Evaluator`` protocol).

    spec: a RolloutSpec or a Campaign; layout: the controller layout (default: the campaign's);
    actors: the actor count (default ``execution.actors``, else one per cluster CPU); execution:
    the campaign's ``execution`` section (address, task_timeout_s, retries; default the spec's
    campaign's). Results are bit-identical to ``LocalEvaluator``'s.
    """

    backend = "ray"

    def __init__(self, spec, layout=None, actors: int | None = None, execution=None) -> None:
        require_ray()
        from ..controllers import layout_from_campaign  # noqa: PLC0415
        from .model import build_model  # noqa: PLC0415

        spec = spec if isinstance(spec, RolloutSpec) else RolloutSpec(spec)
        c = spec.campaign
        model = build_model(c)
        self.spec = spec.with_starts(model)  # state files are read here, not on the cluster's nodes
        self.layout = layout if layout is not None else layout_from_campaign(c, model)
        ex = execution if execution is not None else c.execution
        self.address, self.timeout, self.retries = ex.address, ex.task_timeout_s, ex.retries
        self._wanted = actors or ex.actors
        self._pool: ActorPool | None = None
        self._box: list | None = None
        self._key = hashlib.sha256(pickle.dumps((self.spec, self.layout))).hexdigest()

    @property
    def pool(self) -> ActorPool:
        """The shared actor pool (joined, and the spec put in the object store, on first use)."""
        if self._pool is None:
            self._pool = actor_pool(self.address, self._wanted)
            self._box = [require_ray().put((self.spec, self.layout))]
        return self._pool

    @property
    def workers(self) -> int:
        """The actor count."""
        return self.pool.size

    def evaluate(self, params: np.ndarray, record: bool = False, start_ids: np.ndarray | None = None,
                 step_dead: bool | None = None) -> EvaluationResult:
        """(N, P) parameter rows -> per-row results (``Evaluator.evaluate``)."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        if params.shape[1] != self.layout.size:
            raise ValueError(f"expected (N, {self.layout.size}) parameters, got {params.shape}")
        n = params.shape[0]
        ids = np.zeros(n, dtype=int) if start_ids is None else np.asarray(start_ids, dtype=int).reshape(-1)
        if ids.shape != (n,):
            raise ValueError(f"start_ids: expected ({n},) indices, got shape {ids.shape}")
        pool = self.pool
        t0 = time.perf_counter()
        idx = deal(n, min(pool.size, n))
        futures = [pool.submit(_Task(self._key, self._box, params[c], record, ids[c], step_dead, self.timeout,
                                     self.retries)) for c in idx]
        parts = [f.result() for f in futures]
        good = [p for p in parts if not p.get("penalised")]
        names = list(good[0]["terms"]) if good else _term_names(self.spec)
        parts = [_penalty(p["n"], names) if p.get("penalised") else p for p in parts]
        return merge(parts, idx, record, time.perf_counter() - t0)

    def close(self) -> None:
        """Release the shared pool (its actors stay up for the next evaluator; ``shutdown``
        stops them)."""
        if self._pool is not None:
            with _LOCK:
                self._pool.users -= 1
            self._pool, self._box = None, None

    def __enter__(self) -> "RayEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
