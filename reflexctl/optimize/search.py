"""One CMA-ES run: ask / evaluate / tell, its run folder, checkpoint and resume.

CMA-ES (pycma) searches a normalised space z = (x - x0) / s0 over the free parameters (x0 the
initial mean, s0 each parameter's initial spread; ``optimize.starts``); one unit of z is one
spread and ``optimizer.sigma0`` the initial global step in those units. Bounds map to z-space
bounds handled by pycma's BoundTransform; parameters that are not free stay at x0. pycma draws
its samples from the run's own ``numpy.random.Generator`` (seeded by ``optimizer.seed``, kept
in the checkpoint), never from numpy's global state.

Stops: max generations, target fitness, flat fitness (population cost spread below
``flat_fitness_tol``), or min progress: the slope of a least-squares line through the
generation-best costs over the last ``progress_window`` generations, relative to the line's
current value, smaller than ``min_progress``.

Run folder: campaign.yaml (resolved), run.yaml (model hash, versions, seed, backend), history.csv
(a row per generation, with the loop's efficiency: sim_fraction of the workers' time inside rollouts
and the shards' straggle), best.yaml (the best so far with the search's mean and spread) and
checkpoint.pkl. Resume: 3 generations + resume + 3 equals 6 in one go, bit for bit.
"""

from __future__ import annotations

import contextlib
import math
import pickle
import signal
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import cma
import numpy as np
import yaml

import horse_mjcf

from .. import results
from ..controllers import layout_from_campaign
from ..engine import campaign_start, make_evaluator
from ..engine.memory import memory_problem
from .curriculum import curriculum_for
from .starts import evaluate_robust, start_perturbations, start_point
from .tracking import rollout_spec


class ResumeError(RuntimeError):
    """A run folder's checkpoint does not belong to the campaign or model being run."""


class GeneratorNormal:
    """pycma's ``randn`` option on an explicit numpy Generator: randn(*shape) -> normal draws."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


@dataclass
class SearchState:
    """Everything a run needs to go on (pickled as the checkpoint).

    es: the pycma strategy (its ``randn`` draws from rng); history: a dict per generation;
    best_cost / best_x (P,) / best_measures: the best so far; generation, evaluations (rollouts),
    wall_s; stop: the stop reason or None; progress_from: the generation the min-progress test
    starts at; scale / best_scale: the feedforward scale of a fade (None without one).
    """

    es: object
    rng: np.random.Generator
    history: list = field(default_factory=list)
    best_cost: float = math.inf
    best_x: np.ndarray | None = None
    best_measures: dict | None = None
    generation: int = 0
    evaluations: int = 0
    wall_s: float = 0.0
    stop: str | None = None
    progress_from: int = 0
    scale: float | None = None
    best_scale: float | None = None


class _Stop:
    """SIGINT handler: the first ctrl-C stops after this generation, a second one aborts."""

    requested = False

    def __call__(self, *_):
        if _Stop.requested:
            raise KeyboardInterrupt
        _Stop.requested = True
        print("\nstopping after this generation (ctrl-C again to abort) ...", file=sys.stderr)


def stop_requested() -> bool:
    """Whether ctrl-C asked the running search to stop."""
    return _Stop.requested


@contextlib.contextmanager
def ctrl_c_stops_after_generation():
    """In the main thread: from here on the first ctrl-C stops every running search after its
    generation (``stop_requested``) and a second one aborts; elsewhere nothing. Runs in other
    threads (concurrent runs) see the same request."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _Stop.requested = False
    old = signal.signal(signal.SIGINT, _Stop())
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def progress_stalled(bests: list, window: int, min_progress: float) -> bool:
    """Whether the last ``window`` generation-best costs fall by less than ``min_progress`` (relative)."""
    if len(bests) < window:
        return False
    y = np.array(bests[-window:])
    x = np.arange(window, dtype=float)
    slope, intercept = np.polyfit(x, y, 1)
    trend = abs(intercept + slope * (window - 1))
    return abs(slope) * window / max(trend, 1e-12) < min_progress


def _loop_fields(timing, generation_s: float) -> dict:
    """history.csv's loop efficiency of one generation: sim_fraction, the share of the workers' wall
    time (generation_s, s, times the shards) spent inside rollouts, and straggle
    (``ShardTiming.straggle``); none where the backend gives no timing."""
    if timing is None or not timing.busy_s or generation_s <= 0:
        return {}
    return {"sim_fraction": round(sum(timing.busy_s) / (len(timing.busy_s) * generation_s), 4),
            "straggle": round(timing.straggle, 4)}


def _row_of(z: np.ndarray, row: np.ndarray) -> int:
    """Index of ``row`` among the rows of z (the injected mean), by exact match."""
    hits = np.flatnonzero((z == row[None, :]).all(axis=1))
    if len(hits) == 0:
        raise RuntimeError("the injected CMA-ES mean is not among the asked candidates")
    return int(hits[0])


class Optimization:
    """One run: campaign + run folder. ``run()`` continues from a checkpoint if present."""

    def __init__(self, campaign, run_dir: Path, workers: int | None = None, progress: bool = True,
                 backend: str | None = None) -> None:
        self.c, self.dir = campaign, Path(run_dir)
        self.layout = layout_from_campaign(campaign)
        self.start = start_point(campaign, self.layout)
        ex = campaign.execution
        self.backend = backend or ex.backend  # None: the campaign's execution.backend
        if self.backend == "ray":  # the actor count; joins the cluster (RayUnavailable without Ray)
            from ..engine.ray_backend import actor_count  # noqa: PLC0415

            self.workers = actor_count(ex.address, workers or ex.actors)
        else:
            if self.backend == "warp":  # the package, the device and the controller, before any file is written
                from ..engine.warp_backend import check_supported, require_warp  # noqa: PLC0415

                require_warp(ex.device, campaign.name)
                check_supported(campaign, self.layout)
            self.workers = workers or campaign.worker_count()
        self.progress = progress
        self.curriculum = curriculum_for(campaign)
        self.offsets = start_perturbations(campaign, self.layout)  # (K, P), K = optimizer.robust_starts
        # bad starts (a state file, a tracking reference) and a generation that cannot fit in memory
        # stop here, before the run folder is written
        rows = campaign.optimizer.population_size(int(self.start.free.sum())) * len(self.offsets)
        problem = memory_problem(horse_mjcf.load(campaign.model.variant), rows)
        if problem:
            from ..config import ConfigError  # noqa: PLC0415

            raise ConfigError(campaign.context.file or f"campaign {campaign.name!r}", "optimizer.population",
                              f"population x optimizer.robust_starts: {problem}")
        spec = rollout_spec(campaign)
        if spec.starts is None and campaign.simulation.initial_state.state_file is not None:
            campaign_start(campaign, horse_mjcf.load(campaign.model.variant))

    # -------------------------------------------------------------- folder
    def _write_metadata(self) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        results.atomic_write(self.dir / "campaign.yaml", self.c.to_yaml())
        results.write_yaml(self.dir / "run.yaml", {
            "variant": self.c.model.variant,
            "model_sha256": results.model_hash(horse_mjcf.model_path(self.c.model.variant)),
            "seed": self.c.optimizer.seed, "parameters": self.layout.size,
            "free_parameters": int(self.start.free.sum()), "backend": self.backend, "workers": self.workers,
            **({"address": self.c.execution.address} if self.backend == "ray" else {}),
            "versions": results.package_versions(), "notes": self.start.notes})

    def mean_x(self, st: SearchState) -> np.ndarray:
        """(P,) the CMA-ES mean in parameter units: pycma's phenotype of it (``result.xfavorite``,
        brought into the bounds as every sampled candidate is), the point evaluate_mean rolls out."""
        return self._x(np.asarray(st.es.result.xfavorite)[None])[0]

    def std_x(self, st: SearchState) -> np.ndarray:
        """(P,) the search's current spread per parameter, in parameter units (sigma x sep-CMA
        scaling x the start spread; fixed parameters keep their start spread)."""
        s = self.start.s0.copy()
        es, free = st.es, self.start.free
        s[free] = self.start.s0[free] * es.sigma * np.asarray(es.sigma_vec.scaling) * np.sqrt(es.sm.variances)
        return s

    def _x(self, z: np.ndarray) -> np.ndarray:
        x = np.tile(self.start.x0, (len(z), 1))
        x[:, self.start.free] = self.start.x0[self.start.free] + self.start.s0[self.start.free] * np.asarray(z)
        return self.layout.clip(x)

    def _new_state(self) -> SearchState:
        free = self.start.free
        lo, hi = self.layout.bounds()
        zlo = (lo[free] - self.start.x0[free]) / self.start.s0[free]
        zhi = (hi[free] - self.start.x0[free]) / self.start.s0[free]
        popsize = self.c.optimizer.population_size(int(free.sum()))
        rng = np.random.default_rng(self.c.optimizer.seed)
        opts = {"seed": np.nan, "randn": GeneratorNormal(rng), "popsize": popsize, "bounds": [list(zlo), list(zhi)],
                "verbose": -9, "maxiter": 10**9, "tolflatfitness": 10**9, "tolfun": 0, "tolfunhist": 0,
                "tolx": 0, "tolstagnation": 10**9, "CMA_diagonal": bool(self.c.optimizer.diagonal)}
        es = cma.CMAEvolutionStrategy(np.zeros(int(free.sum())), self.c.optimizer.sigma0, opts)
        return SearchState(es=es, rng=rng)

    def _save(self, st: SearchState) -> SearchState:
        """Write the checkpoint and history; returns the state read back from the checkpoint bytes,
        which the run continues with: pycma's state is not bit-identical across a pickle round trip
        (its lazily updated eigenbasis), so an uninterrupted run makes the same round trip every
        generation as a resumed one does once."""
        blob = pickle.dumps(st)
        results.atomic_write(self.dir / "checkpoint.pkl", blob)
        results.atomic_write(self.dir / "history.csv", results.history_text(st.history))
        return pickle.loads(blob)

    def checkpoint_generation(self) -> int | None:
        """The generation of this folder's checkpoint (None without one); checks it is this run's."""
        st = self._load()
        return None if st is None else st.generation

    def _load(self) -> SearchState | None:
        path = self.dir / "checkpoint.pkl"
        if not path.exists():
            return None
        self._check_same_run()
        st = pickle.loads(path.read_bytes())
        if not isinstance(st, SearchState):
            raise ResumeError(f"{path}: not a checkpoint of this version of reflexctl; use another output folder")
        return st

    def _check_same_run(self) -> None:
        """Refuse to resume a checkpoint made by another campaign or another model build."""
        from ..config import ConfigError, campaign_from_dict  # noqa: PLC0415

        def comparable(text: str, reparse: bool = False) -> dict:
            d = yaml.safe_load(text) or {}
            if reparse:
                try:
                    d = yaml.safe_load(campaign_from_dict(d, base_dir=self.dir).to_yaml())
                except ConfigError:
                    pass  # compared as written, so it differs
            d.get("optimizer", {}).pop("max_generations", None)  # may be raised to continue a run
            d.pop("workers", None)  # the worker count changes no result
            d.pop("execution", None)  # nor the backend
            return d

        saved = self.dir / "campaign.yaml"
        if saved.exists() and comparable(saved.read_text(), reparse=True) != comparable(self.c.to_yaml()):
            raise ResumeError(f"{self.dir}: the checkpoint was made with a different campaign "
                              f"(compare {saved}); use another output folder or delete this one")
        meta = self.dir / "run.yaml"
        if meta.exists():
            old = (results.read_yaml(meta) or {}).get("model_sha256")
            now = results.model_hash(horse_mjcf.model_path(self.c.model.variant))
            if old is not None and old != now:
                raise ResumeError(f"{self.dir}: run.yaml: model_sha256: the checkpoint was made with another "
                                  f"build of {self.c.model.variant} ({old[:12]}..., now {now[:12]}...); "
                                  "use another output folder or delete this one")

    def _write_best(self, st: SearchState) -> None:
        extra = {"generation": st.generation, "cost": float(st.best_cost), "measures": st.best_measures,
                 **self.curriculum.best_extra(self.dir, st)}
        self.layout.write_file(self.dir / "best.yaml", st.best_x, extra={
            **extra, "mean": self.layout.to_dict(self.mean_x(st)), "std": self.layout.to_dict(self.std_x(st))})

    def _evaluator(self, st: SearchState):
        c = self.curriculum.campaign(st)
        spec = rollout_spec(c)
        return make_evaluator(spec, layout_from_campaign(c), self.workers, self.backend), spec

    # -------------------------------------------------------------- loop
    def run(self, max_generations: int | None = None) -> SearchState:
        st = self._load()
        if st is None:
            self._write_metadata()
            st = self._new_state()
        self.curriculum.start(st)
        o = self.c.optimizer
        raised = st.stop == "max generations" and st.generation < o.max_generations  # the campaign's limit grew
        if st.stop and max_generations is None and not raised:
            return st
        limit = max_generations if max_generations is not None else o.max_generations
        # an explicit limit extends a run that had stopped: the progress test then looks only at
        # the generations from here on
        if st.stop:
            st.progress_from = st.generation
        st.stop = None
        es = st.es
        ev, spec = self._evaluator(st)
        with contextlib.ExitStack() as stack:
            stack.enter_context(ctrl_c_stops_after_generation())
            stack.callback(lambda: ev.close())
            while st.generation < limit and not _Stop.requested:
                t0 = time.perf_counter()
                if o.robust_redraw:
                    self.offsets = start_perturbations(self.c, self.layout, st.generation + 1)
                if o.evaluate_mean:  # force=True skips pycma's length repair of a zero step
                    es.inject([np.asarray(es.mean)], force=True)
                    mean_z = np.asarray(es.result.xfavorite)
                z = np.array(es.ask())
                at_mean = _row_of(z, mean_z) if o.evaluate_mean else None  # pycma's own injections come first
                x = self._x(z)
                offsets, ids = self.offsets, None
                if spec.starts is not None and len(spec.starts) > 1:  # tracking: one row per reference start
                    ids = np.arange(len(spec.starts))
                    offsets = np.zeros((len(ids), self.layout.size))
                res = evaluate_robust(ev, self.layout, x, offsets, ids)
                costs = np.where(np.isfinite(res.cost), res.cost, 1e9)
                es.tell(list(z), list(costs))
                st.generation += 1
                st.evaluations += len(z) * len(offsets)
                dt = time.perf_counter() - t0
                st.wall_s += dt
                k = int(np.argmin(costs))
                improved = costs[k] < st.best_cost
                if improved:
                    st.best_cost, st.best_x, st.best_measures = float(costs[k]), x[k].copy(), res.row(k)
                    st.best_scale = st.scale
                b = res.row(k)
                st.history.append({
                    "generation": st.generation, "evaluations": st.evaluations, "best": float(costs[k]),
                    "median": float(np.median(costs)), "sigma": float(es.sigma),
                    **({"mean": float(costs[at_mean])} if o.evaluate_mean else {}),
                    **{f"best_{t}": b[t] for t in results.BEST_MEASURES if t in b},
                    **self.curriculum.history_fields(st),
                    "wall_s": round(st.wall_s, 3), "evals_per_s": round(len(z) * len(offsets) / dt, 3),
                    **_loop_fields(res.timing, dt)})
                if improved:
                    self._write_best(st)
                changed = self.curriculum.after_generation(self, st, costs, res, x)
                st.stop = self._stop_reason(st, costs, limit)
                st = self._save(st)
                es = st.es
                self._show(st, limit)
                if st.stop:
                    break
                if changed:
                    ev.close()
                    ev, spec = self._evaluator(st)
        if self.progress:
            print(file=sys.stderr)
        return st

    def _stop_reason(self, st: SearchState, costs: np.ndarray, limit: int) -> str | None:
        o = self.c.optimizer
        if o.target_fitness is not None and self.curriculum.at_end(st) and st.best_cost <= o.target_fitness:
            return "target fitness"
        if np.ptp(costs) <= o.flat_fitness_tol:
            return "flat fitness"
        if progress_stalled([h["best"] for h in st.history[st.progress_from:]], o.progress_window, o.min_progress):
            return "min progress"
        if st.generation >= max(limit, o.max_generations):  # a smaller explicit limit only pauses
            return "max generations"
        return None

    def _show(self, st: SearchState, limit: int) -> None:
        if not self.progress:
            return
        h = st.history[-1]
        eta = (limit - st.generation) * st.wall_s / st.generation
        best = f"{st.best_cost:.4g}" if math.isfinite(st.best_cost) else "- (new stage)"
        print(f"\r{self.dir.name}: gen {st.generation}/{limit} {self.curriculum.label(st)}best {best} "
              f"median {h['median']:.4g} sigma {h['sigma']:.3g} {h['evals_per_s']:.1f} eval/s "
              f"ETA {eta / 60:.1f} min   ", end="", file=sys.stderr, flush=True)
