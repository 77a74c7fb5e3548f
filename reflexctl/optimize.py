"""CMA-ES campaigns: ask / evaluate / tell, run folders, checkpoint and resume.

CMA-ES (pycma) searches a normalised space z = (x - x0) / s0 over the free parameters,
where x0 is the initial mean and s0 each parameter's initial spread (layout defaults, or
an init file's mean/best and std); one unit of z is one spread, and
``optimizer.sigma0`` is the initial global step in those units. Parameter bounds map to
z-space bounds handled by pycma's BoundTransform. Non-free parameters stay at x0.

Stops: max generations, target fitness, flat fitness (population cost spread below
``flat_fitness_tol``), or min progress: the slope of a least-squares line through the
generation-best costs over the last ``progress_window`` generations, relative to the
line's current value, smaller than ``min_progress``.

Fade (optimizer.fade_to): the feedforward scale falls within the run, one fade_step after each
generation whose best cost (its fade_count best costs) is at most fade_below (with fade_needs_gait
also walking from every start, with fade_validate also from fresh starts); the current scale is
in the checkpoint and in history.csv, best.yaml is the best at its own scale (its ``feedforward_scale`` field), written
with ``best_campaign.yaml`` (the campaign at that scale: what ``reflexctl evaluate RUN`` uses),
and ``fade_reached/`` (best.yaml + campaign.yaml) holds the candidate that made the last step,
at the scale it met fade_below.

Resume: ``checkpoint.pkl`` holds the pickled optimiser, numpy's global random state
(pycma samples from it), the history and the best so far; 3 generations + resume + 3
equals 6 in one go, bit for bit.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
import signal
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import cma
import numpy as np
import yaml

import horse_mjcf

from . import results
from .config import Campaign, ConfigError, OptimizerConfig, campaign_from_dict
from .reflex import ReflexLayout, read_parameter_file, read_state_file
from .rollout import EvaluationResult, Evaluator, SimulationSettings


def settings_from_campaign(c: Campaign) -> SimulationSettings:
    """Rollout settings of a campaign; reads (and checks) its state file, if any."""
    v_min, v_max = c.measures.speed_range
    qpos = qvel = act = None
    if c.simulation.initial_state.state_file is not None:
        qpos, qvel, act = read_state_file(c.simulation.initial_state.state_file, horse_mjcf.load(c.model.variant))
        qpos, qvel, act = tuple(qpos), tuple(qvel), None if act is None else tuple(act)
    return SimulationSettings(
        variant=c.model.variant, reciprocal_apparatus=c.model.reciprocal_apparatus,
        muscle_strength=c.model.muscle_strength,
        duration=c.simulation.duration, dt=c.simulation.dt,
        control_dt=c.simulation.control_dt, min_com_height=c.simulation.termination.min_com_height,
        height_reference=c.simulation.termination.height_reference,
        max_pitch=c.simulation.termination.max_pitch, delay_scale=c.controller.delay_scale,
        delay_overrides=dict(c.controller.delay_overrides), v_min=v_min, v_max=v_max,
        weights=dict(c.measures.weights), effort_exponent=c.measures.effort_exponent,
        slow_twitch=c.measures.slow_twitch, basal_rate=c.measures.basal_rate,
        step_rate=c.measures.step_rate, min_swing=c.measures.min_swing, min_advance=c.measures.min_advance,
        step_needs_support=c.measures.step_needs_support, alternation_fraction=c.measures.alternation_fraction,
        periodicity_min_lag=c.measures.periodicity_min_lag, periodicity_max_lag=c.measures.periodicity_max_lag,
        periodicity_start=c.measures.periodicity_start, periodicity_scale=c.measures.periodicity_scale,
        periodicity_mirror=c.measures.periodicity_mirror, antiphase_start=c.measures.antiphase_start,
        antiphase_signal=c.measures.antiphase_signal, antiphase_floor=c.measures.antiphase_floor,
        split_start=c.measures.split_start, split_floor=c.measures.split_floor, split_target=c.measures.split_target,
        clearance_target=c.measures.clearance_target, speed_from=c.measures.speed_from, speed_start=c.measures.speed_start,
        ground_contact=c.simulation.initial_state.ground_contact,
        stance_at_rest=c.simulation.initial_state.stance_at_rest,
        joint_velocities=dict(c.simulation.initial_state.joint_velocities), state_qpos=qpos, state_qvel=qvel, state_act=act,
        assist_height_stiffness=c.simulation.assist.height_stiffness,
        assist_height_damping=c.simulation.assist.height_damping,
        assist_pitch_stiffness=c.simulation.assist.pitch_stiffness,
        assist_pitch_damping=c.simulation.assist.pitch_damping, assist_max_force=c.simulation.assist.max_force,
        assist_max_torque=c.simulation.assist.max_torque)


def layout_from_campaign(c: Campaign, feedforward_scale: float | None = None) -> ReflexLayout:
    """The campaign's controller layout; ``feedforward_scale`` replaces the campaign's (a fade)."""
    model = horse_mjcf.load(c.model.variant)
    init = c.simulation.initial_state
    return ReflexLayout.from_model(model, symmetric=c.controller.symmetric, antagonistic=c.controller.antagonistic,
                                   length_offset=c.controller.length_offset,
                                   optimize_initial_state=c.controller.optimize_initial_state,
                                   forward_speed=init.forward_speed, pitch=init.pitch,
                                   joint_offsets=dict(init.joint_offsets),
                                   optimize_initial_velocities=c.controller.optimize_initial_velocities,
                                   joint_velocities=dict(init.joint_velocities),
                                   gait_state=c.controller.gait_state,
                                   feedforward_harmonics=c.controller.feedforward_harmonics,
                                   feedforward_scale=(c.controller.feedforward_scale if feedforward_scale is None
                                                      else feedforward_scale),
                                   feedforward_fore_scale=c.controller.feedforward_fore_scale,
                                   feedforward_hind_scale=c.controller.feedforward_hind_scale,
                                   feedforward_gain_std=(c.controller.feedforward_gain_std
                                                         if c.controller.feedforward_gain else None),
                                   feedforward_reset=c.controller.feedforward_reset,
                                   feedforward_reset_after=c.controller.feedforward_reset_after,
                                   feedforward_pll=c.controller.feedforward_pll,
                                   feedforward_pll_after=c.controller.feedforward_pll_after)


@dataclass
class StartPoint:
    """Initial mean x0 (P,), spread s0 (P,), free mask (P,) and notes about the init file."""

    x0: np.ndarray
    s0: np.ndarray
    free: np.ndarray
    notes: list


def start_point(c: Campaign, layout: ReflexLayout) -> StartPoint:
    x0, s0, notes = layout.mean(), layout.std(), []
    if c.controller.init_file is not None:
        path = c.controller.init_file
        doc = results.read_yaml(path)
        column = "value"
        if isinstance(doc, dict) and isinstance(doc.get("parameters"), dict):
            first = next(iter(doc["parameters"].values()))
            if isinstance(first, dict):
                column = c.controller.init_use
        values = read_parameter_file(path, column=column)
        stds = ({k: float(v) for k, v in doc["std"].items()} if isinstance(doc, dict) and isinstance(doc.get("std"), dict)
                else {})
        if layout.gait_state:
            # a pure controller continued as a gait-state one starts with swing = stance
            copied = [n for n in layout.names if ".swing." in n and n not in values and n.replace(".swing.", ".") in values]
            for n in copied:
                values[n] = values[n.replace(".swing.", ".")]
                if n.replace(".swing.", ".") in stds:
                    stds[n] = stds[n.replace(".swing.", ".")]
            if copied:
                notes.append(f"{path}: {len(copied)} swing-phase parameters start at their stance values")
        x0, missing, unused = layout.from_dict(values, base=x0)
        if stds:
            s0, _, _ = layout.from_dict(stds, base=s0)
        s0 = s0 * c.controller.init_std_scale
        if c.controller.feedforward_gain:  # its own spread, whatever the file says
            s0[layout.index("ff.gain")] = c.controller.feedforward_gain_std
        if missing:
            notes.append(f"{path}: {len(missing)} parameters not in the file take their defaults: "
                         + ", ".join(missing[:8]) + (" ..." if len(missing) > 8 else ""))
        if unused:
            notes.append(f"{path}: {len(unused)} names not in this layout were ignored: " + ", ".join(unused[:8]))
    return StartPoint(layout.clip(x0), np.maximum(s0, 1e-6), layout.select(c.controller.free), notes)


def _start_spreads(o: OptimizerConfig, layout: ReflexLayout) -> np.ndarray:
    """(P,) the robust_* spread of each parameter in its own units: speed, joint velocities and
    joint angles of the init.* parameters, robust_parameter_sd for every other parameter."""
    sd = np.full(layout.size, float(o.robust_parameter_sd))
    for i, n in enumerate(layout.names):
        if n == "init.forward_speed":
            sd[i] = o.robust_speed_sd
        elif n.startswith("init.") and n.endswith(".vel"):
            sd[i] = o.robust_velocity_sd
        elif n.startswith("init."):
            sd[i] = o.robust_angle_sd
    return sd


def start_perturbations(c: Campaign, layout: ReflexLayout, generation: int | None = None) -> np.ndarray:
    """(K, P) offsets added to each candidate's parameters for its K starts (optimizer.robust_starts):
    row 0 zero (the campaign's own start), the others normal draws on the init.* parameters (speed,
    angle and velocity spreads of the optimizer section) and, with robust_parameter_sd > 0, on every
    other parameter too, from optimizer.robust_seed, or,
    with ``generation`` (optimizer.robust_redraw), from (robust_seed, generation)."""
    o = c.optimizer
    seed = o.robust_seed if generation is None else [o.robust_seed, int(generation)]
    d = np.random.default_rng(seed).standard_normal((o.robust_starts, layout.size)) * _start_spreads(o, layout)
    d[0] = 0.0
    return d


def validation_perturbations(c: Campaign, layout: ReflexLayout, generation: int) -> np.ndarray:
    """(V, P) offsets of optimizer.fade_validate's V fresh starts for ``generation``: every row a
    normal draw with the robust_* spreads (as ``start_perturbations``, parameters included,
    none of them the campaign's own start), from (robust_seed, generation, 3), a stream no
    training start is drawn from."""
    o = c.optimizer
    rng = np.random.default_rng([o.robust_seed, int(generation), 3])
    return rng.standard_normal((o.fade_validate, layout.size)) * _start_spreads(o, layout)


def start_grades(c: Campaign, generation: int | None = None) -> np.ndarray | None:
    """(K,) ground grade of each of the K robust starts (optimizer.robust_grade_sd; rise over run,
    + downhill): 0 for start 0, normal draws for the others, from robust_seed (or, with
    ``generation``, from robust_seed and the generation) on a stream of their own, so the
    starts' other perturbations are the same with and without grades. None when the sd is 0."""
    o = c.optimizer
    if o.robust_grade_sd <= 0:
        return None
    seed = [o.robust_seed, 1] if generation is None else [o.robust_seed, int(generation), 1]
    g = np.random.default_rng(seed).standard_normal(o.robust_starts) * o.robust_grade_sd
    g[0] = 0.0
    return g


def start_frequency_factors(c: Campaign, generation: int | None = None) -> np.ndarray | None:
    """(K,) factor on ff.frequency of each of the K robust starts (optimizer.robust_frequency_sd):
    1 for start 0, 1 + normal draws for the others, from robust_seed (or robust_seed and the
    generation) on a stream of their own, so the other perturbations are unchanged by it. None
    when the sd is 0."""
    o = c.optimizer
    if o.robust_frequency_sd <= 0:
        return None
    seed = [o.robust_seed, 2] if generation is None else [o.robust_seed, int(generation), 2]
    f = 1.0 + np.random.default_rng(seed).standard_normal(o.robust_starts) * o.robust_frequency_sd
    f[0] = 1.0
    return f


def evaluate_robust(ev: Evaluator, layout: ReflexLayout, x: np.ndarray, offsets: np.ndarray,
                    factors: np.ndarray | None = None, grades: np.ndarray | None = None) -> EvaluationResult:
    """Each (N, P) candidate from every start of the (K, P) offsets (bounds clipped); cost, terms
    and time alive are means over the K, fell is true when any start fell. K = 1 with a zero row
    is a plain evaluation. ``factors`` (K, P), if given, multiplies each start's row after the
    offset (a fade margin: the pattern coefficients of start k scaled down); ``grades`` (K,), if
    given, is the ground slope of each start (``start_grades``)."""
    n, k = x.shape[0], offsets.shape[0]
    if k == 1 and not offsets.any() and factors is None and grades is None:
        return ev.evaluate(x)
    rows = x[:, None, :] + offsets[None, :, :]
    if factors is not None:
        rows = rows * factors[None, :, :]
    rows = layout.clip(rows.reshape(n * k, -1))
    r = ev.evaluate(rows, grades=None if grades is None else np.tile(grades, n))
    mean = lambda a: np.asarray(a, dtype=float).reshape(n, k).mean(axis=1)  # noqa: E731
    return EvaluationResult(mean(r.cost), {t: mean(v) for t, v in r.terms.items()},
                            np.asarray(r.fell).reshape(n, k).any(axis=1), mean(r.time_simulated))


def gain_search(evaluate, layout: ReflexLayout, x: np.ndarray, steps: int, floor: float = 0.0,
                gait_tol: float = 0.005) -> tuple[EvaluationResult, np.ndarray, int]:
    """The lowest ff.gain at which each of the (N, P) candidates still walks (optimizer.gain_search_*).

    ``evaluate`` maps (n, P) rows to an EvaluationResult (n,). A row walks when it did not fall
    and its gait term is at most ``gait_tol``. Every row is rolled out at gain 1; those that walk
    there are bisected ``steps`` times on [floor, 1] (floor assumed not to walk). Returns the
    result of each row at its lowest walking gain (at gain 1 for a row that does not walk
    there), the (N, P) rows with that gain set, and the number of rows rolled out."""
    g = layout.index("ff.gain")
    n = x.shape[0]
    rows = x.copy()
    rows[:, g] = 1.0
    res = evaluate(rows)
    out = EvaluationResult(np.array(res.cost, dtype=float), {t: np.array(v, dtype=float) for t, v in res.terms.items()},
                           np.array(res.fell, dtype=bool), np.array(res.time_simulated, dtype=float))
    walks = lambda r: ~np.asarray(r.fell, dtype=bool) & (np.asarray(r.terms["gait"]) <= gait_tol)  # noqa: E731
    ok = walks(res)
    lo, hi = np.full(n, float(floor)), np.ones(n)
    rolled = n
    for _ in range(steps):
        idx = np.flatnonzero(ok)
        if idx.size == 0:
            break
        mid = 0.5 * (lo[idx] + hi[idx])
        trial = rows[idx].copy()
        trial[:, g] = mid
        r = evaluate(trial)
        rolled += idx.size
        w = walks(r)
        hi[idx[w]], lo[idx[~w]] = mid[w], mid[~w]
        for name, v in (("cost", r.cost), ("fell", r.fell), ("time_simulated", r.time_simulated)):
            getattr(out, name)[idx[w]] = np.asarray(v)[w]
        for t, v in r.terms.items():
            out.terms[t][idx[w]] = np.asarray(v)[w]
    rows[:, g] = np.where(ok, hi, 1.0)
    return out, rows, rolled


def _row_of(z: np.ndarray, row: np.ndarray) -> int:
    """Index of the (N, D) z row equal to ``row`` (D,): where pycma's ask() put an injected solution."""
    hit = np.flatnonzero((z == row[None, :]).all(axis=1))
    if not len(hit):
        raise RuntimeError("optimizer.evaluate_mean: the injected CMA-ES mean is not among the asked candidates")
    return int(hit[0])


class _Stop:
    requested = False

    def __call__(self, *_):
        if _Stop.requested:
            raise KeyboardInterrupt
        _Stop.requested = True
        print("\nstopping after this generation (ctrl-C again to abort now)", file=sys.stderr)


def _progress_stop(bests: list, window: int, min_progress: float) -> bool:
    if min_progress <= 0 or len(bests) < window:
        return False
    y = np.array(bests[-window:])
    x = np.arange(window, dtype=float)
    slope, intercept = np.polyfit(x, y, 1)
    trend = abs(intercept + slope * (window - 1))
    return abs(slope) * window / max(trend, 1e-12) < min_progress


class Optimization:
    """One run: campaign + run folder. ``run()`` continues from a checkpoint if present."""

    def __init__(self, campaign: Campaign, run_dir: Path, workers: int | None = None, progress: bool = True):
        self.c, self.dir = campaign, Path(run_dir)
        self.layout = layout_from_campaign(campaign)
        self.start = start_point(campaign, self.layout)
        self.settings = settings_from_campaign(campaign)
        self.workers = workers or campaign.worker_count()
        self.progress = progress
        self.offsets = start_perturbations(campaign, self.layout)  # (K, P), K = optimizer.robust_starts
        self.grades = start_grades(campaign)  # (K,) or None (level ground)
        self.clock_factors = start_frequency_factors(campaign)  # (K,) or None (every start on its own clock)
        # (P,) the pattern coefficients <muscle>.ff.a<k> / .ff.b<k>, which the pattern is linear in
        self.pattern_coefficients = np.array([".ff.a" in n or ".ff.b" in n for n in self.layout.names], dtype=bool)
        self.gain_index = self.layout.index("ff.gain") if "ff.gain" in self.layout.names else None
        o = campaign.optimizer
        popsize = o.population_size(int(self.start.free.sum()))
        if o.fade_to is not None and o.fade_count > popsize:
            raise ConfigError(f"campaign {campaign.name!r}", "optimizer.fade_count",
                              f"must be at most the population ({popsize}, optimizer.population or CMA-ES's "
                              "default): a generation has no more candidates")

    # -------------------------------------------------------------- folder
    def _write_metadata(self) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        results.atomic_write(self.dir / "campaign.yaml", self.c.to_yaml())
        results.write_yaml(self.dir / "run.yaml", {
            "variant": self.c.model.variant,
            "model_sha256": results.model_hash(horse_mjcf.model_path(self.c.model.variant)),
            "seed": self.c.optimizer.seed, "parameters": self.layout.size,
            "free_parameters": int(self.start.free.sum()), "versions": results.package_versions(),
            "notes": self.start.notes})

    def mean_x(self, st: dict) -> np.ndarray:
        """(P,) the CMA-ES mean of checkpoint state st in parameter units: pycma's phenotype of it
        (``result.xfavorite``, brought into the bounds by its boundary transform, as every sampled
        candidate is), the point that optimizer.evaluate_mean rolls out. Before session 21 this was
        the genotype mean clipped to the bounds, which differs where the mean lies beyond a bound
        (5 of rect41's 519 parameters at generation 17)."""
        return self._x(np.asarray(st["es"].result.xfavorite)[None])[0]

    def _x(self, z: np.ndarray) -> np.ndarray:
        x = np.tile(self.start.x0, (len(z), 1))
        x[:, self.start.free] = self.start.x0[self.start.free] + self.start.s0[self.start.free] * np.asarray(z)
        return self.layout.clip(x)

    def _new_state(self) -> dict:
        free = self.start.free
        lo, hi = self.layout.bounds()
        zlo = (lo[free] - self.start.x0[free]) / self.start.s0[free]
        zhi = (hi[free] - self.start.x0[free]) / self.start.s0[free]
        popsize = self.c.optimizer.population_size(int(free.sum()))
        opts = {"seed": self.c.optimizer.seed, "popsize": popsize, "bounds": [list(zlo), list(zhi)],
                "verbose": -9, "maxiter": 10**9, "tolflatfitness": 10**9, "tolfun": 0, "tolfunhist": 0,
                "tolx": 0, "tolstagnation": 10**9, "CMA_diagonal": bool(self.c.optimizer.diagonal)}
        es = cma.CMAEvolutionStrategy(np.zeros(int(free.sum())), self.c.optimizer.sigma0, opts)
        return {"es": es, "rng": np.random.get_state(), "history": [], "best_cost": math.inf, "best_x": None,
                "best_measures": None, "generation": 0, "evaluations": 0, "wall_s": 0.0, "stop": None}

    def _save(self, st: dict) -> dict:
        """Write the checkpoint and history; returns the state read back from the checkpoint bytes,
        which the run continues with: pycma's state is not bit-identical across a pickle round trip
        (its lazily updated eigenbasis, from ~300 parameters), so an uninterrupted run makes the
        same round trip every generation as a resumed one does once."""
        blob = pickle.dumps(st)
        results.atomic_write(self.dir / "checkpoint.pkl", blob)
        results.atomic_write(self.dir / "history.csv", results.history_text(st["history"]))
        return pickle.loads(blob)

    def _load(self) -> dict | None:
        path = self.dir / "checkpoint.pkl"
        if not path.exists():
            return None
        self._check_same_run()
        return pickle.loads(path.read_bytes())

    def _check_same_run(self) -> None:
        """Refuse to resume a checkpoint made by another campaign or another model build."""
        def comparable(text: str, reparse: bool = False) -> dict:
            d = yaml.safe_load(text) or {}
            if reparse:
                # fields added to the schema since the checkpoint was made take their defaults
                try:
                    d = yaml.safe_load(campaign_from_dict(d, base_dir=self.dir).to_yaml())
                except ConfigError:
                    pass  # compared as written, so it differs
            d.get("optimizer", {}).pop("max_generations", None)  # may be raised to continue a run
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

    def _fading(self) -> bool:
        return self.c.optimizer.fade_to is not None

    def _campaign_at(self, scale: float) -> Campaign:
        return self.c.with_value("controller.feedforward_scale", float(scale))

    def _write_best(self, st: dict) -> None:
        extra = {"generation": st["generation"], "cost": float(st["best_cost"]), "measures": st["best_measures"]}
        if self._fading():
            extra["feedforward_scale"] = float(st["best_scale"])
            results.atomic_write(self.dir / "best_campaign.yaml", self._campaign_at(st["best_scale"]).to_yaml())
        self.layout.write_file(self.dir / "best.yaml", st["best_x"], extra={
            **extra, "mean": self.layout.to_dict(self.mean_x(st)),
            "std": self.layout.to_dict(self.std_x(st))})

    def _write_reached(self, st: dict, x: np.ndarray, cost: float, measures: dict, scale: float) -> None:
        """fade_reached/: the candidate (P,) that met fade_below at ``scale``, with its campaign."""
        d = self.dir / "fade_reached"
        d.mkdir(exist_ok=True)
        results.atomic_write(d / "campaign.yaml", self._campaign_at(scale).to_yaml())
        self.layout.write_file(d / "best.yaml", x, extra={
            "generation": st["generation"], "cost": float(cost), "measures": measures,
            "feedforward_scale": float(scale), "std": self.layout.to_dict(self.std_x(st))})

    def _margin_factors(self, scale: float) -> np.ndarray | None:
        """(K, P) row factors of optimizer.fade_margin: 1, except the pattern coefficients
        (<muscle>.ff.a<k> / .ff.b<k>, which the pattern is linear in) of start k, scaled so that
        it runs at max(fade_to, scale - fade_margin x k / (K-1)); None without a margin."""
        o = self.c.optimizer
        if not self._fading() or o.fade_margin <= 0 or scale <= 0:
            return None
        k = len(self.offsets)
        at = np.maximum(o.fade_to, scale - o.fade_margin * np.arange(k) / (k - 1))
        f = np.ones((k, self.layout.size))
        f[:, self.pattern_coefficients] = (at / scale)[:, None]
        return f

    def _start_factors(self, scale: float | None) -> np.ndarray | None:
        """(K, P) row factors of every start: the fade margin's (at ``scale``; None: no margin)
        times the clock factors of optimizer.robust_frequency_sd on ff.frequency; None if neither."""
        f = None if scale is None else self._margin_factors(scale)
        if self.clock_factors is None:
            return f
        if f is None:
            f = np.ones((len(self.offsets), self.layout.size))
        f[:, self.layout.index("ff.frequency")] *= self.clock_factors
        return f

    def _fade_step(self, st: dict, costs: np.ndarray, gait: np.ndarray, x: np.ndarray,
                   ev: Evaluator) -> int | None:
        """Lower st["scale"] one fade_step when optimizer.fade_count of this generation's (N,) costs
        met fade_below (the best alone by default), each with a (N,) gait term of 0 under
        fade_needs_gait and, under fade_validate, from enough of the fresh validation starts
        (rolled out here with ``ev``, the (N, P) candidates ``x``; counted in st["evaluations"] and
        st["wall_s"], the number that passed in st["validated"]); returns the index of the best such
        candidate, or None (no step)."""
        o = self.c.optimizer
        st["validated"] = None
        if not self._fading() or st["scale"] <= o.fade_to:
            return None
        ok = costs <= o.fade_below
        if o.fade_needs_gait:
            ok &= np.asarray(gait) <= 1e-9  # 0 up to rounding
        if o.fade_validate and ok.sum() >= o.fade_count:
            ok = self._validate(st, x, ok, ev)
        if ok.sum() < o.fade_count:
            return None
        st["scale"] = self._next_scale(st)
        st["best_cost"] = math.inf  # the best so far is per scale
        st["progress_from"] = st["generation"]
        return int(np.flatnonzero(ok)[np.argmin(costs[ok])])

    def _next_scale(self, st: dict) -> float:
        """The scale one fade step below st["scale"], not below fade_to."""
        o = self.c.optimizer
        return max(o.fade_to, round(st["scale"] - o.fade_step, 10))

    def _validate(self, st: dict, x: np.ndarray, ok: np.ndarray, ev: Evaluator) -> np.ndarray:
        """(N,) ok restricted to the candidates that also walk (gait term 0) from at least
        fade_validate_min of the generation's fade_validate fresh starts (rolled out for
        fade_validate_duration s when that is set, at the next scale under fade_validate_ahead,
        else with ``ev``)."""
        o = self.c.optimizer
        idx = np.flatnonzero(ok)
        d = validation_perturbations(self.c, self.layout, st["generation"])
        rows = self.layout.clip((x[idx][:, None, :] + d[None, :, :]).reshape(len(idx) * len(d), -1))
        t0 = time.perf_counter()
        longer = o.fade_validate_duration is not None and o.fade_validate_duration != self.settings.duration
        if longer or o.fade_validate_ahead:
            settings = (dataclasses.replace(self.settings, duration=float(o.fade_validate_duration)) if longer
                        else self.settings)
            scale = self._next_scale(st) if o.fade_validate_ahead else st["scale"]
            with Evaluator(settings, layout_from_campaign(self.c, scale), self.workers) as other:
                res = other.evaluate(rows)
        else:
            res = ev.evaluate(rows)
        walks = (np.asarray(res.terms["gait"]) <= 1e-9).reshape(len(idx), len(d))
        st["wall_s"] += time.perf_counter() - t0
        st["evaluations"] += len(rows)
        need = o.fade_validate if o.fade_validate_min is None else o.fade_validate_min
        passed = walks.sum(axis=1) >= need
        st["validated"] = int(passed.sum())
        out = np.zeros_like(ok)
        out[idx[passed]] = True
        return out

    def std_x(self, st: dict) -> np.ndarray:
        """(P,) the search's current spread per parameter of checkpoint state st, in parameter units
        (sigma x sep-CMA scaling x the start spread; fixed parameters keep their start spread)."""
        s = self.start.s0.copy()
        es = st["es"]
        s[self.start.free] = self.start.s0[self.start.free] * es.sigma * np.asarray(es.sigma_vec.scaling) * np.sqrt(es.sm.variances)
        return s

    # -------------------------------------------------------------- loop
    def run(self, max_generations: int | None = None) -> dict:
        st = self._load()
        if st is None:
            self._write_metadata()
            st = self._new_state()
        st.setdefault("scale", self.c.controller.feedforward_scale)
        st.setdefault("best_scale", st["scale"])
        if st["stop"] and max_generations is None:
            return st
        o = self.c.optimizer
        limit = max_generations if max_generations is not None else o.max_generations
        # an explicit limit extends a run that had stopped: max generations is then that limit,
        # and the progress test looks only at generations from here on (kept in the checkpoint)
        if st["stop"]:
            st["progress_from"] = st["generation"]
        st["stop"] = None
        np.random.set_state(st["rng"])
        es = st["es"]
        _Stop.requested = False
        old = signal.signal(signal.SIGINT, _Stop()) if _is_main_thread() else None
        ev = Evaluator(self.settings, layout_from_campaign(self.c, st["scale"]), self.workers)
        try:
            while st["generation"] < limit and not _Stop.requested:
                t0 = time.perf_counter()
                if o.robust_redraw:
                    self.offsets = start_perturbations(self.c, self.layout, st["generation"] + 1)
                    self.grades = start_grades(self.c, st["generation"] + 1)
                    self.clock_factors = start_frequency_factors(self.c, st["generation"] + 1)
                if o.evaluate_mean:  # as given: force=True skips pycma's length repair of a zero step
                    es.inject([np.asarray(es.mean)], force=True)
                    mean_z = np.asarray(es.result.xfavorite)
                z = np.array(es.ask())
                # pycma puts its own injected directions (if any) before the injected mean
                at_mean = _row_of(z, mean_z) if o.evaluate_mean else None
                x = self._x(z)
                if o.gain_search_steps:
                    res, x, rolled = gain_search(
                        lambda rows: evaluate_robust(ev, self.layout, rows, self.offsets, self._start_factors(None),
                                                     self.grades), self.layout, x,
                        o.gain_search_steps, o.gain_search_floor, o.gain_search_gait)
                else:
                    res = evaluate_robust(ev, self.layout, x, self.offsets, self._start_factors(st["scale"]), self.grades)
                    rolled = len(z)
                costs = np.where(np.isfinite(res.cost), res.cost, 1e9)
                es.tell(list(z), list(costs))
                st["generation"] += 1
                st["evaluations"] += rolled * len(self.offsets)
                dt = time.perf_counter() - t0
                st["wall_s"] += dt
                k = int(np.argmin(costs))
                scale = st["scale"]
                if costs[k] < st["best_cost"]:
                    st["best_cost"], st["best_x"], st["best_measures"] = float(costs[k]), x[k].copy(), res.row(k)
                    st["best_scale"] = scale
                    improved = True
                else:
                    improved = False
                b = res.row(k)
                st["history"].append({
                    "generation": st["generation"], "evaluations": st["evaluations"], "best": float(costs[k]),
                    "median": float(np.median(costs)), "sigma": float(es.sigma),
                    **({"mean": float(costs[at_mean])} if o.evaluate_mean else {}),
                    **{f"best_{t}": b[t] for t in results.BEST_MEASURES},
                    "feedforward_scale": scale, **({"best_ff_gain": float(x[k, self.gain_index])}
                                                   if self.gain_index is not None else {}),
                    "wall_s": round(st["wall_s"], 3), "evals_per_s": round(rolled * len(self.offsets) / dt, 3)})
                if improved:
                    self._write_best(st)
                reached = self._fade_step(st, costs, res.terms["gait"], x, ev)
                if st["validated"] is not None:
                    st["history"][-1].update(validated=st["validated"], evaluations=st["evaluations"],
                                             wall_s=round(st["wall_s"], 3))
                stepped = reached is not None
                if stepped:
                    self._write_reached(st, x[reached], float(costs[reached]), res.row(reached), scale)
                st["stop"] = self._stop_reason(st, costs, limit)
                st["rng"] = np.random.get_state()
                st = self._save(st)
                es = st["es"]
                self._show(st, limit, dt)
                if st["stop"]:
                    break
                if stepped:
                    ev.close()
                    ev = Evaluator(self.settings, layout_from_campaign(self.c, st["scale"]), self.workers)
        finally:
            ev.close()
            if old is not None:
                signal.signal(signal.SIGINT, old)
        if self.progress:
            print(file=sys.stderr)
        return st

    def _stop_reason(self, st: dict, costs: np.ndarray, limit: int) -> str | None:
        o = self.c.optimizer
        at_end = not self._fading() or st["scale"] <= o.fade_to
        if o.target_fitness is not None and at_end and st["best_cost"] <= o.target_fitness:
            return "target fitness"
        if np.ptp(costs) <= o.flat_fitness_tol:
            return "flat fitness"
        recent = st["history"][st.get("progress_from", 0):]
        if _progress_stop([h["best"] for h in recent], o.progress_window, o.min_progress):
            return "min progress"
        if st["generation"] >= max(limit, o.max_generations):  # a smaller explicit limit only pauses
            return "max generations"
        return None

    def _show(self, st: dict, limit: int, dt: float) -> None:
        if not self.progress:
            return
        h = st["history"][-1]
        eta = (limit - st["generation"]) * st["wall_s"] / st["generation"]
        fade = f"scale {st['scale']:.4g} " if self._fading() else ""
        best = f"{st['best_cost']:.4g}" if math.isfinite(st["best_cost"]) else "- (new scale)"
        print(f"\r{self.dir.name}: gen {st['generation']}/{limit} {fade}best {best} "
              f"median {h['median']:.4g} sigma {h['sigma']:.3g} {h['evals_per_s']:.1f} eval/s "
              f"ETA {eta / 60:.1f} min   ", end="", file=sys.stderr, flush=True)


def _is_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


class ResumeError(RuntimeError):
    """A run folder's checkpoint does not belong to the campaign or model being run."""


def run_to(opt: "Optimization", generations: int | None = None) -> dict:
    """Run (or resume) one optimisation; an explicit ``generations`` larger than a finished run's
    count continues it to that many (a finished checkpoint otherwise returns at once)."""
    st = opt.run()
    if generations is not None and st["stop"] == "max generations" and st["generation"] < generations:
        st = opt.run(max_generations=generations)
    return st


def run_campaign(campaign: Campaign, *, workers: int | None = None, out: Path | None = None,
                 generations: int | None = None, resume: Path | None = None, progress: bool = True) -> list[Path]:
    """Run every (sweep value x seed) run of a campaign; a sweep continues from the previous best."""
    base = Path(out) if out is not None else campaign.output
    if generations is not None:
        campaign = campaign.with_value("optimizer.max_generations", generations)
    runs = campaign.expand_runs()
    dirs = []
    previous_best: dict[int, Path] = {}
    missed: set[int] = set()  # seeds whose sequence stopped at a stage short of the target
    for name, c in runs:
        run_dir = (Path(resume) if resume is not None and len(runs) == 1 else base / name)
        seed = c.optimizer.seed
        if seed in missed:
            continue
        if campaign.sweep is not None and seed in previous_best:
            c = c.with_value("controller.init_file", str(previous_best[seed]))
            c = c.with_value("controller.init_use", "best")
        opt = Optimization(c, run_dir, workers=workers, progress=progress)
        for note in opt.start.notes:
            print(note, file=sys.stderr)
        st = run_to(opt, generations)
        if (run_dir / "best.yaml").exists():
            previous_best[seed] = run_dir / "best.yaml"
        dirs.append(run_dir)
        if _Stop.requested:
            break
        print(f"{name}: {st['stop'] or 'stopped'} after {st['generation']} generations, best {st['best_cost']:.4g}",
              file=sys.stderr)
        target = c.optimizer.target_fitness
        if campaign.sweep is not None and campaign.sweep.stop_unless_target and not st["best_cost"] <= target:
            missed.add(seed)
            print(f"{name}: best {st['best_cost']:.4g} did not reach optimizer.target_fitness {target:g}; "
                  f"the sweep stops here for seed {seed} (sweep.stop_unless_target; rerun with a larger "
                  f"--generations to continue this stage)", file=sys.stderr)
    return dirs
