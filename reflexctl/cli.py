"""The ``reflexctl`` command: optimize, evaluate, replay, report, static, robustness, save-state,
own-start, publish, filmstrip, bench.

Every subcommand that replays a result takes a TARGET: a run folder (its best.yaml, scored under
its best_campaign.yaml or campaign.yaml) or a parameter file (scored under --campaign, or the
default campaign). Bad input (a flag out of range, a missing file, a campaign or parameter file
that does not validate) is reported on stderr, naming the file or flag and the reason, with exit
status 2 and nothing written.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any, Callable

from . import results
from .runfolder import InputError, evaluate_file, load_campaign_file, load_target, params_of

EXIT_INPUT = 2
EXIT_ENVIRONMENT = 1  # the machine lacks something (OpenGL for filmstrip); the input is fine
EXIT_INTERRUPTED = 130  # ctrl-C (128 + SIGINT)



class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line ("reflexctl CMD: error: ..."), exit 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(EXIT_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _check(a: argparse.Namespace, checks: dict[str, tuple[bool, str]]) -> None:
    """Exit 2 with one line at the first failed check; checks maps a flag ("--draws") to
    (whether its value is acceptable, what it must be)."""
    for flag, (ok, must) in checks.items():
        if not ok:
            a.parser.error(f"{flag}: must be {must}, got {getattr(a, flag.lstrip('-').replace('-', '_'))}")


def _replay_args(p: argparse.ArgumentParser, duration: bool = True) -> None:
    """The arguments of every replaying subcommand: TARGET, --campaign and (optionally) --duration."""
    p.add_argument("target", metavar="TARGET", help="run folder (best.yaml + campaign.yaml) or parameter file")
    p.add_argument("--campaign", help="campaign file (default: the run folder's, else the default campaign)")
    p.add_argument("--ignore-unknown-parameters", action="store_true",
                   help="score a parameter file even if it names parameters this layout does not have")
    if duration:
        p.add_argument("--duration", type=float, help="simulated seconds (default: the campaign's)")


def _duration_ok(a: argparse.Namespace) -> tuple[bool, str]:
    return a.duration is None or a.duration > 0, "> 0 s"


def _next_steps(dirs: list[Path]) -> None:
    """Print how to look at what a run made (stderr, so that stdout stays the folder list)."""
    done = [d for d in dirs if (d / "best.yaml").exists()]
    if done:
        d = done[-1]
        print(f"next: reflexctl report {d}    (figures and report.md)\n"
              f"      reflexctl replay {d} --spawn    (watch it in rerun)\n"
              f"      reflexctl evaluate {d}    (its measures)", file=sys.stderr)


def cmd_optimize(a: argparse.Namespace) -> int:
    from .optimize import is_pipeline, load_pipeline, run_campaign, run_pipeline, stop_requested

    _check(a, {"--workers": (a.workers is None or 1 <= a.workers <= 1024, "an integer in [1, 1024]"),
               "--generations": (a.generations is None or a.generations >= 1, "an integer >= 1")})
    if a.resume is not None:
        ckpt = Path(a.resume) / "checkpoint.pkl"
        if not ckpt.is_file():
            raise InputError(f"--resume {a.resume}: no checkpoint.pkl there (a typo? start a new run without --resume)")
    if a.address is not None and a.backend == "local":
        a.parser.error("--address: names a Ray cluster; it needs --backend ray (or none)")

    def execution(c):  # --backend and --address override the campaign's execution section
        if a.backend is not None or a.address is not None:
            c = c.with_value("execution.backend", a.backend or "ray")
        return c if a.address is None else c.with_value("execution.address", a.address)

    if is_pipeline(a.campaign):
        if a.resume or a.seed is not None or a.generations is not None:
            a.parser.error("--resume, --seed and --generations are for a campaign; rerun a pipeline to continue it")
        name, stages = load_pipeline(a.campaign, load_campaign_file)
        _check(a, {"--from-stage": (1 <= a.from_stage <= len(stages), f"a stage number in [1, {len(stages)}]")})
        if (a.from_stage > 1) != (a.init is not None):
            a.parser.error("--from-stage K > 1 and --init PARAMS go together (stage K starts from PARAMS)")
        if a.init is not None and not Path(a.init).is_file():
            raise InputError(f"--init {a.init}: no such parameter file")
        stages = [st.map(execution) if isinstance(st, list) else execution(st) for st in stages]
        first = stages[0][0] if isinstance(stages[0], list) else stages[0]
        out = Path(a.out) if a.out else first.output
        dirs = run_pipeline(name, stages, out=out, workers=a.workers, progress=not a.quiet,
                            first_stage=a.from_stage, init=Path(a.init).resolve() if a.init else None)
    else:
        if a.from_stage != 1 or a.init is not None:
            a.parser.error("--from-stage and --init are for a pipeline file (a mapping with stages)")
        c = execution(load_campaign_file(a.campaign))
        seed = a.seed
        if seed is None and a.resume:  # a resumed run keeps its own seed (it may have come from --seed)
            meta = Path(a.resume) / "run.yaml"
            if meta.is_file():
                seed = (results.read_yaml(meta) or {}).get("seed")
        if seed is not None:  # one run with this seed instead of the campaign's seed(s)
            c = c.with_value("seeds", None).with_value("optimizer.seed", int(seed))
        dirs = run_campaign(c, workers=a.workers, out=Path(a.out) if a.out else None, generations=a.generations,
                            resume=Path(a.resume) if a.resume else None, progress=not a.quiet)
    for d in dirs:
        print(d)
    if stop_requested():
        again = f"reflexctl optimize {a.campaign}" + (f" --out {a.out}" if a.out else "")
        print(f"interrupted: the checkpoint is saved; continue with: {again}", file=sys.stderr)
        return EXIT_INTERRUPTED
    if a.report and dirs and (dirs[-1] / "best.yaml").exists():
        print(f"report: {write_run_report(dirs[-1])}", file=sys.stderr)
    _next_steps(dirs)
    return 0


def cmd_evaluate(a: argparse.Namespace) -> int:
    params, campaign = params_of(a.params)
    metrics, _, _ = evaluate_file(str(params), a.campaign or campaign, a.duration,
                                  unknown_ok=a.ignore_unknown_parameters)
    if a.json:
        print(json.dumps(metrics, allow_nan=False, default=lambda v: None))
    else:
        for k, v in metrics.items():
            if k != "checks":
                print(f"{k:20s} {v}")
        for name, ch in metrics.get("checks", {}).items():
            if name == "walk":
                print(f"{'true walk':20s} {'yes' if ch else 'no'} (needs strides, both lags, duty_min, hind_grf_dip, "
                      "swing_drag and hard_stop to pass)")
            else:
                value = "n/a" if ch["value"] is None else f"{ch['value']:.3g}"
                print(f"check {name:14s} {value:>8s}  {'pass' if ch['pass'] else 'FAIL'}  ({ch['target']})")
    return 0


def cmd_replay(a: argparse.Namespace) -> int:
    from .replay import log_recording

    params, campaign = params_of(a.target)
    _, rec, _ = evaluate_file(str(params), a.campaign or campaign, a.duration,
                              unknown_ok=a.ignore_unknown_parameters)
    rrd = a.rrd or (str(Path(a.target) / "replay.rrd") if Path(a.target).is_dir()
                    else str(Path(params).with_suffix(".rrd")))
    out = log_recording(rec, rrd_path=None if a.spawn and not a.rrd else rrd, spawn=a.spawn)
    print(out or "viewer spawned")
    return 0


def write_run_report(run_dir: str | os.PathLike[str], duration: float | None = None) -> Path:
    """Score a run folder and write its metrics.json and report/ (report.md and figures);
    returns the report.md path."""
    from .report import write_report

    run = Path(run_dir)
    params, campaign = params_of(run)
    metrics, rec, report = evaluate_file(str(params), campaign, duration)
    (run / "metrics.json").write_text(json.dumps(metrics, indent=1, default=lambda v: None), encoding="utf-8")
    hist = run / "history.csv"
    return write_report(run, rec, report, metrics, history_path=hist if hist.exists() else None)


def cmd_report(a: argparse.Namespace) -> int:
    _check(a, {"--duration": _duration_ok(a)})
    if not Path(a.run_dir).is_dir():
        raise InputError(f"{a.run_dir}: not a run folder")
    print(write_run_report(a.run_dir, a.duration))
    return 0


def cmd_static(a: argparse.Namespace) -> int:
    import horse_mjcf

    from .controllers import ReflexLayout
    from .results import write_yaml
    from .static import standing_activations

    model = horse_mjcf.load(a.variant)
    act, residual = standing_activations(model)
    layout = ReflexLayout.from_model(model, symmetric=True)
    values = {n: 0.0 for n in layout.names if not n.startswith("init.")}
    for i in range(model.nu):
        name = model.actuator(i).name
        if name.startswith("l_"):
            values[f"{name[2:]}.C0"] = round(float(act[i]), 6)
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_yaml(out, {"parameters": values, "source": f"static optimisation of 'stand' ({a.variant})",
                     "max_residual_torque_Nm": round(float(abs(residual).max()), 6)})
    print(out)
    return 0


def cmd_robustness(a: argparse.Namespace) -> int:
    from .robustness import perturbed_replays, summary_lines

    _check(a, {"--draws": (a.draws >= 0, ">= 0"), "--eps": (a.eps >= 0, ">= 0"), "--starts": (a.starts >= 1, ">= 1"),
               "--spread-scale": (a.spread_scale >= 0, ">= 0"),
               "--feedforward-scale": (a.feedforward_scale is None or a.feedforward_scale >= 0, ">= 0"),
               "--duration": _duration_ok(a),
               "--workers": (a.workers is None or a.workers >= 1, ">= 1")})
    params, c = load_target(a.target, a.campaign, a.duration)
    if a.table:
        return _robustness_table(a, params, c)
    if a.starts > 1 and not c.controller.optimize_initial_state and c.optimizer.robust_parameter_sd == 0:
        a.parser.error("--starts: the campaign perturbs nothing at its starts (controller.optimize_initial_state "
                       "is false and optimizer.robust_parameter_sd is 0); use --starts 1")
    if a.feedforward_scale is not None and c.controller.feedforward_harmonics == 0:
        a.parser.error("--feedforward-scale: the controller has no feedforward pattern to scale "
                       "(controller.feedforward_harmonics is 0)")
    out = perturbed_replays(c, params, draws=a.draws, eps=a.eps, starts=a.starts, seed=a.seed,
                            spread_scale=a.spread_scale, feedforward_scale=a.feedforward_scale, workers=a.workers)
    T = c.simulation.duration
    if a.json:
        print(json.dumps({"parameter_file": str(params), "duration": T, **{k: r.to_dict() for k, r in out.items()}}))
        return 0
    at = f"; pattern at scale {a.feedforward_scale:g}" if a.feedforward_scale is not None else ""
    print(f"{params}: {T:g} s; parameters moved by N(0, {a.eps:g}); starts perturbed as optimizer.robust_* x "
          f"{a.spread_scale:g}{at}")
    print("\n".join(summary_lines(out, T)))
    return 0


def _robustness_table(a: argparse.Namespace, params: Path, c) -> int:
    from .robustness_table import default_scenarios, markdown_table, robustness_table

    _check(a, {"--seeds": (a.seeds >= 0, ">= 0"), "--long": (a.long >= 0, ">= 0 s")})
    if a.write and not Path(a.target).is_dir():
        a.parser.error(f"--write: {a.target} is not a run folder (robustness.md and .json go into one)")
    rows = robustness_table(c, params, default_scenarios(c, seeds=a.seeds, long_duration=a.long),
                            workers=a.workers, unknown_ok=a.ignore_unknown_parameters)
    table = markdown_table(rows)
    doc = {"parameter_file": str(params), "duration": c.simulation.duration, "dt": c.simulation.dt,
           "mujoco": results.package_versions().get("mujoco"), "scenarios": [r.to_dict() for r in rows]}
    if a.write:
        run = Path(a.target)
        head = (f"# Robustness of {run.name}\n\nReplays of best.yaml under its campaign "
                f"({c.simulation.duration:g} s, dt {c.simulation.dt * 1e3:g} ms, MuJoCo {doc['mujoco']}) with one "
                "change each (reflexctl robustness --table). Measures are means over the rollouts that lived.\n\n")
        results.atomic_write(run / "robustness.json", json.dumps(doc, indent=1, default=lambda v: None) + "\n")
        results.atomic_write(run / "robustness.md", head + table + "\n")
    if a.json:
        print(json.dumps(doc, default=lambda v: None))
    else:
        print(f"{params}: {c.simulation.duration:g} s")
        print(table)
    return 0


def cmd_save_state(a: argparse.Namespace) -> int:
    from .states import pattern_periods, save_state

    _check(a, {"--time": (a.time > 0, "> 0 s")})
    out = Path(a.out)
    if out.is_dir() or not out.parent.is_dir():
        a.parser.error(f"--out: {out}: " + ("is a folder" if out.is_dir() else f"no folder {out.parent}"))
    params, own = params_of(a.target)
    camp = a.campaign or own
    state = save_state(params, load_campaign_file(camp), a.time, out, campaign_path=camp)
    print(f"wrote {out} (t = {state['time']:.3f} s)")
    periods = pattern_periods(params, state["time"])
    if periods is not None:
        print(f"  pattern clock at {periods:.4f} periods: a rollout from this state restarts it at 0 "
              f"({abs(periods - round(periods)):.4f} of a period out of phase)")
    return 0


def cmd_own_start(a: argparse.Namespace) -> int:
    from .own_start import NoStateFile, own_start

    out = Path(a.out)
    if out.exists() and not (out.is_dir() and not any(out.iterdir())):
        a.parser.error(f"--out: {out}: exists and is not an empty folder")
    params, c = load_target(a.target, a.campaign)
    try:
        own_start(params, c, out)
    except NoStateFile as e:
        raise InputError(f"{a.target}: {e}") from None
    print(f"wrote {out / 'campaign.yaml'} and {out / 'best.yaml'}\n"
          f"next: reflexctl evaluate {out}    (replays it from its own start)\n"
          f"      reflexctl optimize {out / 'campaign.yaml'}    (optimises it there, from these parameters)")
    return 0


def cmd_publish(a: argparse.Namespace) -> int:
    import shutil

    from .publish import check_publishable, publish_run

    _check(a, {"--duration": _duration_ok(a)})
    _, _, dst = check_publishable(a.run_dir, a.name, a.into, a.reached, a.force)
    created = not dst.exists()
    dst = publish_run(a.run_dir, a.name, a.into, reached=a.reached, force=a.force)
    if not a.no_report:
        try:
            write_run_report(dst, a.duration)
        except BaseException:
            if created:  # a failed publication leaves nothing behind
                shutil.rmtree(dst, ignore_errors=True)
            raise
    print(f"wrote {dst}")
    return 0


def cmd_filmstrip(a: argparse.Namespace) -> int:
    from .filmstrip import NoRenderer, filmstrip, frame_times
    from .engine import build_model

    _check(a, {"--every": (a.every > 0, "> 0 s"), "--duration": _duration_ok(a),
               "--columns": (a.columns >= 1, ">= 1")})
    out = Path(a.out)
    if out.suffix.lower() != ".png" or not out.parent.is_dir():
        a.parser.error(f"--out: {out}: " + ("expected a .png file" if out.suffix.lower() != ".png"
                                            else f"no folder {out.parent}"))
    params, c = load_target(a.target, a.campaign, a.duration)
    _, rec, _ = evaluate_file(str(params), c)
    try:
        sheet = filmstrip(rec, build_model(c), every=a.every, columns=a.columns)
    except NoRenderer as err:
        print(f"{a.parser.prog}: {err}", file=sys.stderr)
        return EXIT_ENVIRONMENT
    import matplotlib.image

    matplotlib.image.imsave(out, sheet)
    times = frame_times(rec, a.every)
    print(f"wrote {out}: {len(times)} frames at {[round(float(t), 2) for t in times]} s")
    return 0


def cmd_compare(a: argparse.Namespace) -> int:
    from .report.sweep import format_sweep, sweep_rows, write_sweep

    _check(a, {"--duration": _duration_ok(a)})
    for t in a.targets:
        if not Path(t).exists():
            a.parser.error(f"TARGET: {t} does not exist (a run folder or parameter file)")
    rows = sweep_rows(a.targets, a.duration)
    if a.out:
        for path in write_sweep(rows, a.out):
            print(f"wrote {path}", file=sys.stderr)
    print(json.dumps(rows) if a.json else format_sweep(rows))
    return 0


def cmd_energy(a: argparse.Namespace) -> int:
    from .energy_audit import energy_audit, format_audit

    _check(a, {"--duration": _duration_ok(a), "--top": (a.top >= 1, ">= 1")})
    params, c = load_target(a.target, a.campaign, a.duration)
    audit = energy_audit(c, str(params), unknown_ok=a.ignore_unknown_parameters)
    print(json.dumps(audit) if a.json else format_audit(audit, a.top))
    return 0


def cmd_profile(a: argparse.Namespace) -> int:
    from .profiling import format_profile, profile

    workers = _int_list(a, "--workers", a.workers)
    _check(a, {"--duration": (0 < a.duration <= 600, "in (0, 600] s"),
               "--population": (1 <= a.population <= 4096, "in 1..4096")})
    if a.target is not None and not Path(a.target).exists():
        a.parser.error(f"TARGET: {a.target} does not exist (a run folder or parameter file)")
    if a.wraps:
        from .profiling import format_wraps, wraps_view

        w = wraps_view(a.target, a.duration)
        print(json.dumps(w, default=float) if a.json else format_wraps(w))
        return 0
    p = profile(a.target, a.duration, a.population, workers)
    print(json.dumps(p, default=float) if a.json else format_profile(p))
    return 0


def _int_list(a: argparse.Namespace, flag: str, text: str) -> list[int]:
    try:
        values = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        values = []
    if not values or min(values) < 1:
        a.parser.error(f"{flag}: must be comma-separated counts >= 1, got {text!r}")
    return values


def cmd_bench(rest: list[str]) -> int:
    from . import bench

    return bench.main(rest)


COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "optimize": cmd_optimize, "evaluate": cmd_evaluate, "replay": cmd_replay, "report": cmd_report,
    "static": cmd_static, "robustness": cmd_robustness, "save-state": cmd_save_state, "own-start": cmd_own_start,
    "publish": cmd_publish,
    "filmstrip": cmd_filmstrip, "profile": cmd_profile, "energy": cmd_energy,
    "compare": cmd_compare}


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="reflexctl", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)

    def command(name: str, **kw: Any) -> argparse.ArgumentParser:
        s = sub.add_parser(name, **kw)
        s.set_defaults(parser=s)
        return s

    o = command("optimize", help="run a campaign or a pipeline of campaigns (CMA-ES)",
                description="Run a campaign (every seed x sweep value) or a pipeline file (its stages in order, "
                            "each from the previous stage's best). Rerunning the same command continues it.")
    o.add_argument("campaign", help="campaign or pipeline YAML")
    o.add_argument("--backend", choices=("local", "ray", "warp"),
                   help="execution backend (overrides the campaign's execution.backend, default local: worker "
                        "processes on this machine; ray: actors of a Ray cluster, see docs/cluster.md; warp: one MuJoCo "
                        "Warp batch per generation on execution.device, see docs/gpu.md)")
    o.add_argument("--address", help="with --backend ray: the cluster, 'auto' or host:port (overrides "
                                     "execution.address; default: a private Ray instance on this machine)")
    o.add_argument("--report", action="store_true", help="when done, score the (last) run and write its report")
    o.add_argument("--from-stage", type=int, default=1, metavar="K",
                   help="pipeline: start at stage K (1-based), from --init (e.g. a committed best of stage K-1)")
    o.add_argument("--init", metavar="PARAMS", help="pipeline: the parameter file stage --from-stage starts from")
    o.add_argument("--resume", metavar="RUN_DIR", help="continue a single run from its checkpoint")
    o.add_argument("--workers", type=int, help="worker processes, or with --backend ray actors (overrides the "
                                                "campaign's workers or execution.actors)")
    o.add_argument("--out", help="output directory (overrides the campaign's)")
    o.add_argument("--generations", type=int, help="max generations (overrides the campaign's)")
    o.add_argument("--seed", type=int, help="run once with this CMA-ES seed (overrides optimizer.seed and seeds)")
    o.add_argument("--quiet", action="store_true", help="no progress line")
    e = command("evaluate", help="measures of one parameter file")
    e.add_argument("params", help="parameter file, or a run folder (its best.yaml and campaign.yaml)")
    e.add_argument("--campaign")
    e.add_argument("--duration", type=float)
    e.add_argument("--json", action="store_true")
    e.add_argument("--workers", type=int)
    e.add_argument("--ignore-unknown-parameters", action="store_true",
                   help="score a parameter file even if it names parameters this layout does not have")
    r = command("replay", help="re-simulate and log to rerun")
    r.add_argument("target", help="RUN_DIR or parameter file")
    r.add_argument("--rrd")
    r.add_argument("--spawn", action="store_true")
    r.add_argument("--campaign")
    r.add_argument("--duration", type=float)
    r.add_argument("--ignore-unknown-parameters", action="store_true",
                   help="replay a parameter file even if it names parameters this layout does not have")
    rp = command("report", help="figures, report.md and metrics.json of a run folder")
    rp.add_argument("run_dir")
    rp.add_argument("--duration", type=float)
    st = command("static", help="static-optimisation standing activations -> parameter file")
    st.add_argument("--variant", default="17D50M")
    st.add_argument("--out", default="stand_static.yaml")
    rb = command("robustness", help="replay a result from perturbed parameters and starts: lived or fell",
                 description="Replay TARGET as it is, then --draws times with every parameter moved by N(0, --eps) "
                             "in its own units (clipped to its bounds, drawn from --seed), and from the --starts - 1 "
                             "perturbed starts of the campaign's optimizer.robust_* settings (spreads times "
                             "--spread-scale, drawn from optimizer.robust_seed). Prints each rollout's time alive, "
                             "speed, cost and whether it lived the whole duration, then how many did.")
    _replay_args(rb)
    rb.add_argument("--draws", type=int, default=6, help="parameter draws (default 6)")
    rb.add_argument("--eps", type=float, default=1e-3, help="sd of each parameter's draw (default 1e-3)")
    rb.add_argument("--starts", type=int, default=4, help="starts K: the campaign's own + K - 1 perturbed (default 4)")
    rb.add_argument("--spread-scale", type=float, default=1.0, help="factor on the robust_* spreads (default 1)")
    rb.add_argument("--seed", type=int, default=0, help="seed of the parameter draws (default 0)")
    rb.add_argument("--feedforward-scale", type=float, default=None,
                    help="replay a hybrid controller (feedforward pattern, not the study's) at this pattern scale")
    rb.add_argument("--workers", type=int, default=1, help="rollout processes (default 1)")
    rb.add_argument("--json", action="store_true", help="one JSON object instead of the table")
    rb.add_argument("--table", action="store_true",
                    help="the published-gait checks instead: start speed x0.95/x1.05, pitch +-0.02 rad, 1 %% motor "
                         "noise on --seeds seeds, dt 0.5 and 2 ms, --long s; one row per check")
    rb.add_argument("--seeds", type=int, default=10, help="with --table: motor-noise seeds (default 10)")
    rb.add_argument("--long", type=float, default=60.0, help="with --table: the long replay, s (default 60; 0: none)")
    rb.add_argument("--write", action="store_true",
                    help="with --table: also write robustness.md and robustness.json into the run folder TARGET")
    ss = command("save-state", help="write a replay's state at time T as a state file",
                 description="Replay TARGET for T s and write qpos, qvel (joint name -> value, root_x 0) and act "
                             "(muscle name -> activation) at the last control step at or before T, for "
                             "simulation.initial_state.state_file. A rollout that falls before T writes nothing.")
    _replay_args(ss, duration=False)
    ss.add_argument("--time", type=float, required=True, help="T, s")
    ss.add_argument("--out", required=True, help="state file to write (YAML)")
    os_ = command("own-start", help="fold a result's recorded start (state file) into its own init.* parameters",
                  description="Write OUT/campaign.yaml and OUT/best.yaml: TARGET started from the 'stand' keyframe, "
                              "its state file's posture and velocities plus its init.* offsets "
                              "held in its own init.* parameters (with the trunk's init.height, init.vertical_speed and "
                              "init.pitch_rate) and its muscle activations (init.<muscle>.act): the same start and the "
                              "same replay, with nothing read from another controller's recording (see "
                              "reflexctl.own_start).")
    _replay_args(os_, duration=False)
    os_.add_argument("--out", required=True, help="folder to write (new, or empty)")
    pb = command("publish", help="copy a run's result files into a results folder, with metrics and report",
                 description="Copy RUN_DIR's best.yaml, history.csv, run.yaml and campaign (paths made relative) "
                             "into INTO/NAME, then score it there (metrics.json, report/).")
    pb.add_argument("run_dir", metavar="RUN_DIR")
    pb.add_argument("name", metavar="NAME")
    pb.add_argument("--into", default=os.path.join("experiments", "results"),
                    help="results folder (default experiments/results)")
    pb.add_argument("--reached", action="store_true",
                    help="publish a fading run's fade_reached/ candidate rather than its best.yaml")
    pb.add_argument("--force", action="store_true", help="replace an existing INTO/NAME's files")
    pb.add_argument("--no-report", action="store_true", help="do not score it (no metrics.json, report/)")
    pb.add_argument("--duration", type=float, help="simulated seconds of the report (default: the campaign's)")
    fs = command("filmstrip", help="side-view frames of a replay as one PNG (needs headless OpenGL)")
    _replay_args(fs)
    fs.add_argument("--out", required=True, help="PNG to write")
    fs.add_argument("--every", type=float, default=0.25, help="s between frames (default 0.25)")
    fs.add_argument("--columns", type=int, default=4, help="frames a row (default 4)")
    cp = command("compare", help="several results side by side against speed and horse data (a speed sweep)",
                 description="Replay each TARGET (run folder, or parameter file with the default campaign) and "
                             "tabulate gait class, stride length and frequency against the warmblood's, duty factors, "
                             "fore-hind lag, MCOT and Froude number, sorted by speed; --out also writes sweep.md, "
                             "sweep.json and sweep.png (stride, duty factor and MCOT against speed, with the "
                             "warmblood line, the walk-run Froude band and the horse's cost of transport).")
    cp.add_argument("targets", metavar="TARGET", nargs="+", help="run folders or parameter files")
    cp.add_argument("--duration", type=float, help="simulated s of each replay (default: each campaign's)")
    cp.add_argument("--out", help="folder for sweep.md, sweep.json and sweep.png")
    cp.add_argument("--json", action="store_true", help="one JSON list instead of the table")
    en = command("energy", help="where a gait's energy goes: metabolic terms, muscle and limit-spring work, "
                                "co-contraction per joint",
                 description="Replay TARGET and split its metabolic cost of transport into basal, activation, "
                             "maintenance and shortening heat and fibre work; muscle work per muscle and limb; "
                             "limit-spring work, time beyond the range and at the rigid stop, and co-contraction "
                             "per joint, all in J/(kg m) (see reflexctl.energy_audit).")
    _replay_args(en)
    en.add_argument("--top", type=int, default=12, help="muscles listed, costliest first (default 12)")
    en.add_argument("--json", action="store_true", help="one JSON object instead of the tables")
    pr = command("profile", help="where a rollout's wall time goes: MuJoCo stages, controller, measures, fixed costs",
                 description="Profile one workload: MuJoCo's stage timers and the position functions one by one, "
                             "the closed loop against bare physics and the split of its Python part, per-process "
                             "fixed costs, and sim-s/s per core at each worker count (see reflexctl.profiling).")
    pr.add_argument("target", metavar="TARGET", nargs="?",
                    help="run folder or parameter file to profile (default: the bench's default population)")
    pr.add_argument("--duration", type=float, default=2.0, help="simulated s per rollout (default 2)")
    pr.add_argument("--population", type=int, default=8, help="rows in the batch (default 8)")
    pr.add_argument("--workers", default="1,2", help="worker counts of the throughput view (default 1,2)")
    pr.add_argument("--wraps", action="store_true",
                    help="instead: per tendon and wrapping cylinder, how often the path wraps on it over TARGET's "
                         "replay (--duration s) and over random configurations within the joint ranges")
    pr.add_argument("--json", action="store_true", help="one JSON object instead of the tables")
    sub.add_parser("bench", help="throughput benchmark (see reflexctl bench --help)", add_help=False)
    return p


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["bench"]:
        return cmd_bench(argv[1:])
    if argv[:1] == ["filmstrip"] and "mujoco" not in sys.modules:
        os.environ.setdefault("MUJOCO_GL", "egl")  # mujoco picks its GL backend when imported

    from .config import ConfigError, format_errors
    from .optimize import ResumeError
    from .controllers import ParameterFileError
    from .engine.ray_backend import RayUnavailable

    a = parser().parse_args(argv)
    try:
        return COMMANDS[a.cmd](a)
    except KeyboardInterrupt:  # a second ctrl-C: abort at once, no traceback
        print("aborted; the last checkpoint is intact (rerun the same command to continue)", file=sys.stderr)
        return EXIT_INTERRUPTED
    except ConfigError as err:
        print(format_errors(err), file=sys.stderr)
        return EXIT_INPUT
    except (InputError, ParameterFileError, FileNotFoundError, ResumeError, RayUnavailable) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:  # output piped into head & co.
        sys.stdout = open(os.devnull, "w")
        return 0
    except OSError as err:  # disk full, permission, read-only folder: the input was fine
        where = f"{err.filename}: " if getattr(err, "filename", None) else ""
        print(f"error: {where}{err.strerror or err}", file=sys.stderr)
        return EXIT_ENVIRONMENT


if __name__ == "__main__":
    sys.exit(main())
