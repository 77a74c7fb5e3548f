"""Running campaigns: single runs, sweeps and seeds, and pipelines of stages.

``run_campaign`` runs every (seed x sweep value) run of a campaign, each sweep stage from the
previous stage's best: one after the other, or on the ray backend each seed's runs at the same
time as the other seeds', sharing the actors (a pool of optimisations: while one run is between
generations, or waits for its slowest shard, the others keep the actors busy).
``run_pipeline`` runs a pipeline file's stages (each a campaign file) in order, each from the
previous stage's best: a staged curriculum such as tracking a teacher over growing windows and
then walking alone. Running the same command again continues
where it stopped: finished runs return at once, an interrupted one resumes from its checkpoint.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path

import yaml

from .search import Optimization, SearchState, ctrl_c_stops_after_generation, stop_requested


def run_to(opt: Optimization, generations: int | None = None) -> SearchState:
    """Run (or resume) one optimisation; an explicit ``generations`` larger than a finished run's
    count continues it to that many (a finished checkpoint otherwise returns at once)."""
    st = opt.run()
    if generations is not None and st.stop == "max generations" and st.generation < generations:
        st = opt.run(max_generations=generations)
    return st


def _announce(opt: Optimization, name: str) -> None:
    done = opt.checkpoint_generation()
    if done is not None:
        print(f"{name}: resuming from generation {done} ({opt.dir})", file=sys.stderr)
    for note in opt.start.notes:
        print(note, file=sys.stderr)


def run_campaign(campaign, *, workers: int | None = None, out: Path | None = None, generations: int | None = None,
                 resume: Path | None = None, progress: bool = True, backend: str | None = None,
                 concurrent: bool | None = None) -> list[Path]:
    """Run every (sweep value x seed) run of a campaign; a sweep continues from the previous best.
    Returns the run folders, in the campaign's run order.

    backend: None for the campaign's ``execution.backend``. concurrent: run each seed's sequence
    of runs (its sweep) in a thread of its own, all sharing the backend's workers, so that the
    seeds' generations interleave; None: when the backend is ray and there are several seeds.
    Each run gives the same run folder as on its own."""
    # absolute, because a sweep stage's init_file is its previous best and a relative campaign path
    # is read relative to the campaign file, not the working directory
    base = (Path(out) if out is not None else campaign.output).resolve()
    if generations is not None:
        campaign = campaign.with_value("optimizer.max_generations", generations)
    runs = campaign.expand_runs()
    chains: dict[int, list] = {}  # seed -> its runs in order (seeds are expand_runs' outer loop)
    for name, c in runs:
        chains.setdefault(c.optimizer.seed, []).append((name, c))
    backend = backend or campaign.execution.backend
    if concurrent is None:
        concurrent = backend == "ray" and len(chains) > 1
    if concurrent and backend != "ray":
        raise ValueError("concurrent runs share the actors of the ray backend; with the local backend each run "
                         "has the worker processes to itself (use backend ray, or concurrent=False)")
    one = resume is not None and len(runs) == 1

    def chain(seq: list) -> list[Path]:
        return _run_chain(campaign, seq, base, Path(resume) if one else None, workers, generations, progress,
                          backend)

    if not concurrent or len(chains) == 1:
        dirs = []
        for seq in chains.values():
            dirs += chain(seq)
            if stop_requested():
                break
        return dirs
    found: dict[int, list[Path]] = {}
    errors: list[BaseException] = []

    def work(seed: int, seq: list) -> None:
        try:
            found[seed] = chain(seq)
        except BaseException as err:  # noqa: BLE001  (re-raised in the calling thread)
            errors.append(err)

    with ctrl_c_stops_after_generation():
        threads = [threading.Thread(target=work, args=item, name=f"runs-seed-{item[0]}", daemon=True)
                   for item in chains.items()]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    if errors:
        raise errors[0]
    return [d for seed in chains for d in found.get(seed, [])]


def _run_chain(campaign, seq: list, base: Path, resume: Path | None, workers: int | None, generations: int | None,
               progress: bool, backend: str) -> list[Path]:
    """One seed's runs in order, each sweep stage from the previous stage's best; the run folders."""
    dirs: list[Path] = []
    previous_best: Path | None = None
    for name, c in seq:
        run_dir = resume if resume is not None else base / name
        seed = c.optimizer.seed
        if campaign.sweep is not None and previous_best is not None:
            c = c.with_value("controller.init_file", str(previous_best))
            c = c.with_value("controller.init_use", "best")
        opt = Optimization(c, run_dir, workers=workers, progress=progress, backend=backend)
        _announce(opt, name)
        st = run_to(opt, generations)
        if (run_dir / "best.yaml").exists():
            previous_best = run_dir / "best.yaml"
        dirs.append(run_dir)
        if stop_requested():
            break
        print(f"{name}: {st.stop or 'stopped'} after {st.generation} generations, best {st.best_cost:.4g}",
              file=sys.stderr)
        target = c.optimizer.target_fitness
        if campaign.sweep is not None and campaign.sweep.stop_unless_target and not st.best_cost <= target:
            print(f"{name}: best {st.best_cost:.4g} did not reach optimizer.target_fitness {target:g}; "
                  f"the sweep stops here for seed {seed} (sweep.stop_unless_target; rerun with a larger "
                  f"--generations to continue this stage)", file=sys.stderr)
            break
    return dirs


def is_pipeline(path: str | Path) -> bool:
    """Whether a YAML file is a pipeline (a mapping with ``stages``) rather than a campaign."""
    try:
        doc = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return False
    return isinstance(doc, dict) and "stages" in doc


def load_pipeline(path: str | Path, load) -> tuple[str, list]:
    """(name, stages) of a pipeline file: ``name`` and ``stages``, a list of ``{campaign: FILE}``
    (relative to the pipeline file), each loaded as a Campaign, or ``{campaign: FILE, seeds: [S, ...],
    trial: G}`` (trial optional, default TRIAL_GENERATIONS), loaded as a SeededStage: the campaign
    under each seed (see run_pipeline). ``load`` loads one campaign file (raising ConfigError); a
    bad pipeline raises ConfigError naming the file and field."""
    from ..config import ConfigError  # noqa: PLC0415

    path = Path(path)
    doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    problems = []
    name = doc.get("name")
    if not isinstance(name, str) or not name:
        problems.append(("name", "required: a run-folder name"))
    stages = doc.get("stages")
    if not isinstance(stages, list) or not stages:
        problems.append(("stages", "required: a non-empty list of {campaign: FILE}"))
        stages = []
    unknown = sorted(set(doc) - {"name", "stages", "output"})
    for k in unknown:
        problems.append((k, "unknown key (known: name, stages, output)"))
    campaigns = []
    for i, st in enumerate(stages):
        if (not isinstance(st, dict) or "campaign" not in st or not set(st) <= {"campaign", "seeds", "trial"}
                or not isinstance(st["campaign"], str)):
            problems.append((f"stages[{i}]", "must be a mapping {campaign: FILE} or {campaign: FILE, seeds: [S, ...], "
                                             "trial: G}"))
            continue
        seeds = st.get("seeds")
        trial = st.get("trial", TRIAL_GENERATIONS)
        if "trial" in st and (seeds is None or type(trial) is not int or trial < 1):
            problems.append((f"stages[{i}].trial", f"generations of the next stage that choose among this stage's "
                                                   f"seeds: an integer >= 1 beside seeds, got {trial!r}"))
            continue
        if seeds is not None and (not isinstance(seeds, list) or len(seeds) < 2 or len(set(map(repr, seeds))) != len(seeds)
                                  or not all(type(v) is int and v >= 0 for v in seeds)):
            problems.append((f"stages[{i}].seeds", f"must be a list of two or more distinct integers >= 0, got {seeds!r}"))
            continue
        file = (path.parent / st["campaign"]).resolve()
        if not file.is_file():
            problems.append((f"stages[{i}].campaign", f"no such file: {file}"))
            continue
        try:
            c = load(file)
        except ConfigError as err:
            problems.extend((f"stages[{i}].campaign ({err.file}) {key}", why) for key, why in err.errors)
            continue
        if seeds is not None and i > 0 and isinstance(stages[i - 1], dict) and stages[i - 1].get("seeds") is not None:
            problems.append((f"stages[{i}].seeds", "a stage with seeds cannot follow one: its seeds are chosen by "
                                                   "trials of this stage"))
            continue
        campaigns.append(c if seeds is None else SeededStage([c.with_value("optimizer.seed", s) for s in seeds], trial))
    if problems:
        raise ConfigError(str(path), problems[0][0], problems[0][1], *problems[1:])
    return name, campaigns


TRIAL_GENERATIONS = 20  # default generations of the next stage that choose among a stage's seeds


class SeededStage(list):
    """A pipeline stage run under several seeds: its campaigns (one per seed), and ``trial``, the
    generations of the next stage tried from each seed's best to choose among them."""

    def __init__(self, campaigns, trial: int = TRIAL_GENERATIONS):
        super().__init__(campaigns)
        self.trial = trial

    def map(self, fn) -> "SeededStage":
        """The same stage with ``fn`` applied to each campaign."""
        return SeededStage([fn(c) for c in self], self.trial)


def _with_init(c, init: Path | None):
    if init is None:
        return c
    return c.with_value("controller.init_file", str(init)).with_value("controller.init_use", "best")


def run_pipeline(name: str, campaigns: list, *, out: Path, workers: int | None = None, progress: bool = True,
                 backend: str | None = None, first_stage: int = 1, init: Path | None = None) -> list[Path]:
    """Run the stages in order under out/name/, each from the previous stage's best; returns the
    stage folders run so far. ``first_stage`` K > 1 starts at stage K (1-based) from ``init``, a
    parameter file such as a committed best of stage K - 1: a pipeline longer than one sitting is
    carried across machines or sessions by its stage bests, which are small text files.

    A stage given as a list of campaigns (a pipeline stage with ``seeds``) runs once per campaign
    into ``0N_<name>/seed-<S>/``. Then the next stage is tried from each seed's best for the
    stage's ``trial`` generations (TRIAL_GENERATIONS for a plain list) in ``0M_<next>/from-seed-<S>/``,
    and the pipeline goes on from the seed whose trial reached the lowest cost: that trial runs on as the next stage. The
    trials' bests and the choice are in ``0N_<name>/selection.yaml``; the chosen seed's best.yaml and
    campaign.yaml are copied to ``0N_<name>/``. A stage's best can score well on its own window
    and still sit in a basin that the next, longer window does not leave, and its score under that
    window at the start does not tell: a few generations of the next stage do. A several-seed last
    stage goes on from its lowest own best."""
    from .. import results  # noqa: PLC0415

    if not 1 <= first_stage <= len(campaigns):
        raise ValueError(f"first_stage must be in [1, {len(campaigns)}], got {first_stage}")
    if (first_stage > 1) != (init is not None):
        raise ValueError("a pipeline started after its first stage needs the parameter file to start from, and only then")
    out = Path(out).resolve()  # each stage's init_file is a path under out, read relative to its campaign file
    dirs, previous = [], None if init is None else Path(init).resolve()
    chosen_trial: tuple[Path, Path] | None = None  # (the next stage's folder, its start) picked by trials
    for i, stage in enumerate(campaigns):
        if i + 1 < first_stage:
            continue
        runs = stage if isinstance(stage, list) else [stage]
        stage_dir = Path(out) / name / f"{i + 1:02d}_{runs[0].name}"
        done = []
        for c in runs:
            start = previous
            run_dir = stage_dir / f"seed-{c.optimizer.seed}" if len(runs) > 1 else stage_dir
            if chosen_trial is not None:  # this stage goes on from the winning trial
                run_dir, start = chosen_trial
            c = _with_init(c, start)
            many = f", seed {c.optimizer.seed}" if len(runs) > 1 else ""
            label = f"{name} stage {i + 1}/{len(campaigns)} ({c.name}{many})"
            opt = Optimization(c, run_dir, workers=workers, progress=progress, backend=backend)
            _announce(opt, label)
            st = run_to(opt)
            if stop_requested():
                return dirs + [run_dir]
            print(f"{label}: {st.stop or 'stopped'} after {st.generation} generations, best {st.best_cost:.4g}",
                  file=sys.stderr)
            done.append(run_dir)
        chosen_trial = None
        if len(runs) > 1:
            trial_generations = getattr(stage, "trial", TRIAL_GENERATIONS)
            nxt = campaigns[i + 1] if i + 1 < len(campaigns) else None
            if nxt is None:
                costs = {r.name: float(results.read_yaml(r / "best.yaml")["cost"]) for r in done}
                chosen, how = min(done, key=lambda r: costs[r.name]), "own best"
            else:
                costs = {}
                for r in done:
                    tdir = Path(out) / name / f"{i + 2:02d}_{nxt.name}" / f"from-{r.name}"
                    opt = Optimization(_with_init(nxt, r / "best.yaml"), tdir, workers=workers, progress=progress,
                                       backend=backend)
                    _announce(opt, f"{name} stage {i + 2} trial from {r.name}")
                    ran = opt.checkpoint_generation()
                    if ran is None or ran < trial_generations:
                        opt.run(max_generations=trial_generations)
                        if stop_requested():
                            return dirs + [tdir]
                    costs[r.name] = float(results.read_yaml(tdir / "best.yaml")["cost"])
                chosen = min(done, key=lambda r: costs[r.name])
                how = f"{nxt.name} after {trial_generations} generations"
                chosen_trial = (Path(out) / name / f"{i + 2:02d}_{nxt.name}" / f"from-{chosen.name}",
                                chosen / "best.yaml")
            for f in ("best.yaml", "campaign.yaml"):  # the stage folder then evaluates as its chosen run
                results.atomic_write(stage_dir / f, (chosen / f).read_bytes())
            results.write_yaml(stage_dir / "selection.yaml", {"scored_by": how, "best_cost": costs,
                                                              "chosen": chosen.name})
            print(f"{name} stage {i + 1}: going on from {chosen.name} "
                  f"({', '.join(f'{k} {v:.4g}' for k, v in costs.items())}; {how})", file=sys.stderr)
        folder = stage_dir if len(runs) > 1 else done[0]  # done[0]: the winning trial's folder after a seeds stage
        dirs.append(folder)
        previous = folder / "best.yaml"
    return dirs
