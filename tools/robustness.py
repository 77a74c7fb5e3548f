"""Does a controller walk because it is stable, or because its one start was lucky?

    python tools/robustness.py RUN_DIR|PARAMS [--campaign C] [--duration T] [--draws N]
                               [--eps E] [--starts K] [--spread-scale F] [--seed S]
                               [--feedforward-scale X] [--grade G]

Replays the parameter file (a run folder's best.yaml and campaign.yaml by default) as it is, then
N times with every parameter moved by N(0, E) in its own units (clipped to its bounds), and from
the K - 1 perturbed starts of the campaign's optimizer.robust_* settings (K from --starts, default
4; the spreads and seed are the campaign's, the spreads times F, default 1). Prints each rollout's
time alive, speed and cost, and the share that lived the whole duration. Session 9: every best of
sessions 6-8 fell in most draws at E = 1e-3, and even at 1e-8; a gait worth publishing should not.
--feedforward-scale replays a hybrid controller (one with a feedforward pattern, NOT the study's)
with its pattern at scale X instead of the campaign's: session 16's fade candidates walk at their
own scale and fall 0.001 below it. --grade G puts every rollout on a slope of grade G (rise over
run, + downhill), added to the starts' own grades (optimizer.robust_grade_sd, times F): session
17's fade candidates fall within 3-10 s at G = +-0.002.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import ranges_ok, replay_target, replay_target_parser  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign, start_grades, start_perturbations  # noqa: E402
from reflexctl.reflex import ParameterFileError, read_parameter_file  # noqa: E402
from reflexctl.rollout import Evaluator  # noqa: E402


def robustness_rows(campaign, params_path: str, draws: int, eps: float, starts: int, seed: int,
                    spread_scale: float = 1.0, feedforward_scale: float | None = None, grade: float = 0.0) -> dict:
    """{'nominal': (1,), 'parameters': (draws,), 'starts': (starts - 1,)} dicts of arrays
    time_simulated (s), mean_speed (m/s), cost, fell (bool) for the three kinds of rollout; the
    starts' spreads are the campaign's optimizer.robust_*_sd times spread_scale; feedforward_scale
    (not None) replaces controller.feedforward_scale (ConfigError without a pattern); every rollout
    is on a slope of ``grade`` plus, for the starts, their optimizer.robust_grade_sd draws x
    spread_scale."""
    if draws < 0 or eps < 0 or starts < 1 or spread_scale < 0:
        raise ValueError("draws, eps and spread_scale must be >= 0 and starts >= 1")
    if starts < 2:  # one start: switch off what only perturbed starts have (the campaign check needs >= 2)
        for key, off in (("robust_redraw", False), ("robust_grade_sd", 0.0), ("robust_parameter_sd", 0.0),
                         ("robust_frequency_sd", 0.0), ("fade_margin", 0.0)):
            if getattr(campaign.optimizer, key) != off:
                campaign = campaign.with_value(f"optimizer.{key}", off)
    c = campaign.with_value("optimizer.robust_starts", int(starts))
    if feedforward_scale is not None:
        if c.controller.feedforward_harmonics == 0:
            raise ConfigError(c.context.file, "controller.feedforward_harmonics",
                              "is 0: there is no feedforward pattern for --feedforward-scale to scale")
        c = c.with_value("controller.feedforward_scale", float(feedforward_scale))
    for key in ("robust_speed_sd", "robust_angle_sd", "robust_velocity_sd", "robust_grade_sd",
                "robust_parameter_sd"):
        c = c.with_value(f"optimizer.{key}", getattr(c.optimizer, key) * spread_scale)
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x, _, _ = layout.from_dict(values)
    rng = np.random.default_rng(seed)
    noisy = layout.clip(x[None] + eps * rng.standard_normal((draws, layout.size))) if draws else np.zeros((0, x.size))
    started = layout.clip(x[None] + start_perturbations(c, layout)[1:])
    rows = np.vstack([x[None], noisy, started])
    drawn = start_grades(c)
    grades = np.full(len(rows), float(grade))
    if drawn is not None:
        grades[1 + draws:] += drawn[1:]
    with Evaluator(settings_from_campaign(c), layout, workers=1) as ev:
        r = ev.evaluate(rows, grades=grades)
    cols = {"time_simulated": r.time_simulated, "mean_speed": r.terms["mean_speed"], "cost": r.cost,
            "fell": np.asarray(r.fell, dtype=bool)}
    cut = {"nominal": slice(0, 1), "parameters": slice(1, 1 + draws), "starts": slice(1 + draws, len(rows))}
    return {k: {name: np.asarray(v)[s] for name, v in cols.items()} for k, s in cut.items()}


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--draws", type=int, default=6)
    p.add_argument("--eps", type=float, default=1e-3)
    p.add_argument("--starts", type=int, default=4)
    p.add_argument("--spread-scale", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--feedforward-scale", type=float, default=None)
    p.add_argument("--grade", type=float, default=0.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--draws": a.draws >= 0, "--eps": a.eps >= 0, "--starts": a.starts >= 1,
                         "--spread-scale": a.spread_scale >= 0,
                         "--feedforward-scale": a.feedforward_scale is None or a.feedforward_scale >= 0,
                         "--grade": abs(a.grade) <= 0.2}):
        return 2
    try:
        params, c = replay_target(a)
        if a.starts > 1 and not c.controller.optimize_initial_state:
            print(f"--starts: the campaign has no init.* parameters to perturb "
                  f"(controller.optimize_initial_state is false); use --starts 1", file=sys.stderr)
            return 2
        out = robustness_rows(c, str(params), a.draws, a.eps, a.starts, a.seed, a.spread_scale,
                              a.feedforward_scale, a.grade)
    except (ConfigError, ParameterFileError, FileNotFoundError) as err:
        print(err, file=sys.stderr)
        return 2
    T = c.simulation.duration
    at = f"; pattern at scale {a.feedforward_scale:g}" if a.feedforward_scale is not None else ""
    at += f"; grade {a.grade:+g}" if a.grade else ""
    print(f"{params}: {T:g} s; parameters moved by N(0, {a.eps:g}); starts perturbed as optimizer.robust_* x "
          f"{a.spread_scale:g}{at}")
    total = alive_total = 0
    for kind, r in out.items():
        for t, v, cost in zip(r["time_simulated"], r["mean_speed"], r["cost"]):
            print(f"  {kind:10s} alive {t:6.2f} s  {v:5.2f} m/s  cost {cost:9.2f}")
        total += len(r["fell"])
        alive_total += int((~r["fell"]).sum())
    perturbed = np.concatenate([out["parameters"]["fell"], out["starts"]["fell"]])
    print(f"lived the whole {T:g} s: {alive_total} of {total} "
          f"({int((~perturbed).sum())} of {len(perturbed)} perturbed)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
