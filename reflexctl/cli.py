"""The ``reflexctl`` command: optimize, evaluate, bench, replay, report."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from . import results
from .measures import WEIGHT_KEYS

if TYPE_CHECKING:
    from .config import Campaign

EXIT_INPUT = 2


def model_names() -> tuple[list[str], list[str]]:
    """Muscle and limb-joint names a campaign is checked against (the 19D50M superset: the same
    muscles as 17D50M, plus the MTP joints)."""
    import horse_mjcf

    m = horse_mjcf.load("19D50M")
    muscles = [m.actuator(i).name for i in range(m.nu)]
    joints = [m.joint(j).name for j in range(m.njnt) if not m.joint(j).name.startswith("root_")]
    return muscles, joints


def _campaign(path: str | None):
    from .config import campaign_from_dict, load_campaign

    muscles, joints = model_names()
    if path is None:
        return campaign_from_dict({"name": "evaluate"}, muscles=muscles, joints=joints)
    return load_campaign(path, muscles=muscles, joints=joints)


def cmd_optimize(a) -> int:
    from .optimize import run_campaign

    c = _campaign(a.campaign)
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
    return 0


def campaign_for_output(path: str, keep_state: bool = True) -> tuple["Campaign", Path | None]:
    """(campaign of path validated without its controller.init_file and, unless keep_state, its
    simulation.initial_state.state_file; the state file it names, resolved against its folder as the
    loader does, whether or not it exists yet, or None): for a tool that writes those files, which
    the campaign may already name before they exist."""
    import yaml

    from .config import campaign_from_dict, resolve_path

    with open(path, encoding="utf-8") as fh:
        raw = yaml.safe_load(fh)
    if not isinstance(raw, dict):
        return _campaign(path), None  # let the loader name the problem
    ctrl = raw.get("controller") if isinstance(raw.get("controller"), dict) else {}
    init = (raw.get("simulation") or {}).get("initial_state") if isinstance(raw.get("simulation"), dict) else None
    named = init.get("state_file") if isinstance(init, dict) else None
    if named is not None and not isinstance(named, (str, os.PathLike)):
        return _campaign(path), None  # let the loader name the problem
    base = Path(path).resolve().parent
    state = resolve_path(base, named) if named is not None else None
    raw = {**raw, "controller": {k: v for k, v in ctrl.items() if k != "init_file"}}
    if isinstance(init, dict) and not keep_state:
        raw["simulation"] = {**raw["simulation"], "initial_state": {k: v for k, v in init.items() if k != "state_file"}}
    muscles, joints = model_names()
    return (campaign_from_dict(raw, file=str(path), base_dir=base, muscles=muscles, joints=joints), state)


def evaluate_file(params_path: str, campaign_path: str | Campaign | None, duration: float | None,
                  workers: int | None = 1, record: bool = True):
    """Evaluate one parameter file under a campaign (its path, an already loaded Campaign, or None
    for the default one); returns (metrics dict, Recording or None, gait report or None)."""
    import numpy as np

    from . import gait
    from .config import Campaign
    from .optimize import layout_from_campaign, settings_from_campaign
    from .reflex import read_parameter_file
    from .rollout import Evaluator

    c = campaign_path if isinstance(campaign_path, Campaign) else _campaign(campaign_path)
    if duration is not None:
        c = c.with_value("simulation.duration", duration)
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    doc = results.read_yaml(params_path)
    found_at = doc.get("feedforward_scale") if isinstance(doc, dict) and isinstance(doc.get("parameters"), dict) else None
    if isinstance(found_at, (int, float)) and abs(found_at - c.controller.feedforward_scale) > 1e-12:
        print(f"note: {params_path} was found at feedforward_scale {found_at:g}; evaluating at "
              f"{c.controller.feedforward_scale:g}", file=sys.stderr)
    x, missing, unused = layout.from_dict(values)
    settings = settings_from_campaign(c)
    with Evaluator(settings, layout, workers=1) as ev:
        res = ev.evaluate(x[None], record=record)
    row = res.row(0)
    metrics = {"fell": row["fell"], "time_simulated": row["time_simulated"], "target_speed": c.measures.target_speed,
               "mean_speed": row["mean_speed"], "mcot": row["mcot"], "cost": row["cost"],
               "terms": {k: row[k] for k in (*WEIGHT_KEYS, "distance")},
               "missing_parameters": len(missing), "unused_parameters": len(unused)}
    report = None
    rec = res.recordings[0] if record and res.recordings else None
    if rec is not None and len(rec.time) > 2:
        report = gait.analyze(rec.time, rec.grf[:, :, [0, 2]], rec.hoof_pos[:, :, 0], rec.com[:, 0],
                              body_weight=rec.body_mass * 9.81)
        g = report.to_dict()
        metrics.update(gait=g["gait"], strides=g["strides"], duty_factor=g["duty_factor"],
                       stride_length=g["stride_length"], stride_frequency=g["stride_frequency"], froude=g["froude"])
    _ = np
    return metrics, rec, report


def cmd_evaluate(a) -> int:
    params, campaign = _params_of(a.params)
    metrics, _, _ = evaluate_file(str(params), a.campaign or campaign, a.duration)
    if a.json:
        print(json.dumps(metrics, allow_nan=False, default=lambda v: None))
    else:
        for k, v in metrics.items():
            print(f"{k:20s} {v}")
    return 0


def replay_target_parser(description: str) -> argparse.ArgumentParser:
    """An argument parser with the arguments every replaying tool takes: TARGET (a run folder or
    a parameter file), --campaign (defaults to the run folder's campaign.yaml) and --duration (s)."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("target", help="run folder (best.yaml + campaign.yaml) or parameter file")
    p.add_argument("--campaign")
    p.add_argument("--duration", type=float)
    return p


def ranges_ok(a: argparse.Namespace, checks: dict[str, bool]) -> bool:
    """False (after printing "--name: out of range (value)" to stderr) at the first failed check;
    checks maps an option ("--draws") to whether its value is acceptable. --duration is always
    checked (None or > 0)."""
    for name, ok in {**checks, "--duration": a.duration is None or a.duration > 0}.items():
        if not ok:
            print(f"{name}: out of range ({getattr(a, name[2:].replace('-', '_'))})", file=sys.stderr)
            return False
    return True


def replay_target(a: argparse.Namespace) -> tuple[Path, Campaign]:
    """(parameter file, campaign) of a replay_target_parser's arguments: the run folder's (or
    --campaign's) campaign, the default one when there is neither, with --duration applied."""
    params, camp = _params_of(a.target)
    c = _campaign(a.campaign or camp)
    if a.duration is not None:
        c = c.with_value("simulation.duration", a.duration)
    return params, c


def replayed(a: argparse.Namespace, compute):
    """(parameter file, campaign, compute(campaign, parameter file as str)) for a replaying tool,
    or None after printing the reason to stderr when the target, campaign or parameters are bad
    (ConfigError, ParameterFileError, FileNotFoundError) or compute refuses them (ValueError,
    prefixed with the campaign or target); the tool then exits 2."""
    from .config import ConfigError
    from .reflex import ParameterFileError

    try:
        params, c = replay_target(a)
        return params, c, compute(c, str(params))
    except (ConfigError, ParameterFileError, FileNotFoundError) as err:
        print(err, file=sys.stderr)
    except ValueError as err:
        print(f"{a.campaign or a.target}: {err}", file=sys.stderr)
    return None


def _params_of(target: str) -> tuple[Path, str | None]:
    p = Path(target)
    if p.is_dir():
        if not (p / "best.yaml").exists():
            raise FileNotFoundError(f"{p}: no best.yaml in this run folder")
        for name in ("best_campaign.yaml", "campaign.yaml"):  # a fading run scored best.yaml under the first
            if (p / name).exists():
                return p / "best.yaml", str(p / name)
        return p / "best.yaml", None
    return p, None


def cmd_replay(a) -> int:
    from .replay import log_recording

    params, campaign = _params_of(a.target)
    _, rec, _ = evaluate_file(str(params), a.campaign or campaign, a.duration)
    rrd = a.rrd or (str(Path(a.target) / "replay.rrd") if Path(a.target).is_dir() else str(Path(params).with_suffix(".rrd")))
    out = log_recording(rec, rrd_path=None if a.spawn and not a.rrd else rrd, spawn=a.spawn)
    print(out or "viewer spawned")
    return 0


def cmd_report(a) -> int:
    from .report import write_report

    run = Path(a.run_dir)
    params, campaign = _params_of(a.run_dir)
    metrics, rec, report = evaluate_file(str(params), campaign, a.duration)
    (run / "metrics.json").write_text(json.dumps(metrics, indent=1, default=lambda v: None), encoding="utf-8")
    hist = run / "history.csv"
    print(write_report(run, rec, report, metrics, history_path=hist if hist.exists() else None))
    return 0


def cmd_static(a) -> int:
    import horse_mjcf

    from .reflex import ReflexLayout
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


def cmd_bench(a, rest) -> int:
    from . import bench

    return bench.main(rest)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="reflexctl", description=__doc__)
    sub = p.add_subparsers(dest="cmd", required=True)
    o = sub.add_parser("optimize", help="run a campaign (CMA-ES)")
    o.add_argument("campaign")
    o.add_argument("--resume", metavar="RUN_DIR", help="continue a single run from its checkpoint")
    o.add_argument("--workers", type=int)
    o.add_argument("--out", help="output directory (overrides the campaign's)")
    o.add_argument("--generations", type=int, help="max generations (overrides the campaign's)")
    o.add_argument("--seed", type=int, help="run once with this CMA-ES seed (overrides optimizer.seed and seeds)")
    o.add_argument("--quiet", action="store_true", help="no progress line")
    e = sub.add_parser("evaluate", help="measures of one parameter file")
    e.add_argument("params", help="parameter file, or a run folder (its best.yaml and campaign.yaml)")
    e.add_argument("--campaign")
    e.add_argument("--duration", type=float)
    e.add_argument("--json", action="store_true")
    e.add_argument("--workers", type=int)
    r = sub.add_parser("replay", help="re-simulate and log to rerun")
    r.add_argument("target", help="RUN_DIR or parameter file")
    r.add_argument("--rrd")
    r.add_argument("--spawn", action="store_true")
    r.add_argument("--campaign")
    r.add_argument("--duration", type=float)
    rp = sub.add_parser("report", help="figures and report.md of a run folder")
    rp.add_argument("run_dir")
    rp.add_argument("--duration", type=float)
    st = sub.add_parser("static", help="static-optimisation standing activations -> parameter file")
    st.add_argument("--variant", default="17D50M")
    st.add_argument("--out", default="stand_static.yaml")
    sub.add_parser("bench", help="throughput benchmark (see reflexctl bench --help)", add_help=False)
    return p


def main(argv: list[str] | None = None) -> int:
    from .config import ConfigError, format_errors
    from .optimize import ResumeError
    from .reflex import ParameterFileError

    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["bench"]:
        return cmd_bench(None, argv[1:])
    a = parser().parse_args(argv)
    try:
        return {"optimize": cmd_optimize, "evaluate": cmd_evaluate, "replay": cmd_replay,
                "report": cmd_report, "static": cmd_static}[a.cmd](a)
    except ConfigError as err:
        print(format_errors(err), file=sys.stderr)
        return EXIT_INPUT
    except (ParameterFileError, FileNotFoundError, ResumeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:  # output piped into head & co.
        sys.stdout = open(os.devnull, "w")
        return 0


if __name__ == "__main__":
    sys.exit(main())
