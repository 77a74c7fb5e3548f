"""Which muscles' feedforward pattern does a hybrid walk need?

    python tools/pattern_knockout.py RUN_DIR|PARAMS [--campaign C] [--duration T] [--fraction F]

Replays a hybrid controller (feedforward pattern, NOT the study's) once as it is and once per
muscle group (a symmetric layout's shared name, else each muscle) with that group's pattern
coefficients times F (default 0: the group's pattern removed, every other group's kept), and
prints each group's pattern amplitude (largest |pattern| over a stride, excitation units) and
how long the walk lives without it, shortest first. Groups whose pattern can go without a fall
can be faded first; those whose loss fells the horse within a stride carry the walk. Session 18,
on rfade31's 0.29 walk: without triceps_long, supraspin, ecr, serr_thor or lat_dorsi it falls
within 0.9 s; without rect_fem, lde, brachioceph, pect_asc or triceps_short it walks the 20 s.
The mean speed shows which groups' pattern brakes the walk and which drives it: session 24, rect46's
0.175 walk from its state at 5.4 s (--fraction 0.9, 4 s): triceps_long x 0.9 speeds it to 0.94 m/s
and it falls at 1.6 s (ecr: 0.85 m/s, falls at 3.0 s), glut_med x 0.9 slows it (0.57 m/s at 2-3 s).
Exit 2 with the reason on bad input.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import read_parameter_file  # noqa: E402
from reflexctl.rollout import Evaluator  # noqa: E402


def knockout_rows(campaign, params_path: str, fraction: float = 0.0) -> tuple[dict, list[dict]]:
    """({'time_simulated', 'fell', 'mean_speed'} of the walk as it is, one dict per muscle group:
    'group', 'amplitude' (largest |pattern| over a stride, at the campaign's scale), 'time_simulated'
    (s), 'fell', 'cost', 'mean_speed' (m/s, over the time alive)), the groups sorted by time alive."""
    if campaign.controller.feedforward_harmonics == 0:
        raise ConfigError(campaign.context.file, "controller.feedforward_harmonics",
                          "is 0: there is no feedforward pattern to knock out")
    if not 0.0 <= fraction < 1.0:
        raise ValueError(f"the fraction must be in [0, 1), got {fraction}")
    layout = layout_from_campaign(campaign)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x = layout.from_dict(values)[0]
    groups = list(dict.fromkeys(layout._pname(m) for m in layout.muscle_names))
    rows = [x]
    for g in groups:
        r = x.copy()
        for k, name in enumerate(layout.names):
            if name.startswith(f"{g}.ff."):
                r[k] *= fraction
        rows.append(r)
    with Evaluator(settings_from_campaign(campaign), layout, workers=1) as ev:
        res = ev.evaluate(np.array(rows))
    pattern = layout.feedforward(x[None])
    amp = np.zeros(len(layout.muscle_names))
    if pattern is not None:
        ts = np.linspace(0.0, 1.0 / float(pattern.frequency[0]), 200, endpoint=False)
        amp = np.abs(np.concatenate([pattern.at(float(t)) for t in ts])).max(axis=0)
    out = []
    for j, g in enumerate(groups):
        members = [i for i, m in enumerate(layout.muscle_names) if layout._pname(m) == g]
        out.append({"group": g, "amplitude": float(amp[members].max()), "time_simulated": float(res.time_simulated[j + 1]),
                    "fell": bool(res.fell[j + 1]), "cost": float(res.cost[j + 1]),
                    "mean_speed": float(res.terms["mean_speed"][j + 1])})
    out.sort(key=lambda r: (r["time_simulated"], -r["cost"]))
    return {"time_simulated": float(res.time_simulated[0]), "fell": bool(res.fell[0]),
            "mean_speed": float(res.terms["mean_speed"][0])}, out


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--fraction", type=float, default=0.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--fraction": 0.0 <= a.fraction < 1.0}):
        return 2
    done = replayed(a, lambda c, params: knockout_rows(c, params, a.fraction))
    if done is None:
        return 2
    params, c, (whole, rows) = done
    state = lambda fell, t: f"fell at {t:6.2f} s" if fell else f"alive  {t:6.2f} s"  # noqa: E731
    print(f"{params}: {c.simulation.duration:g} s at scale {c.controller.feedforward_scale:g}; as it is: "
          f"{state(whole['fell'], whole['time_simulated'])}, {whole['mean_speed']:.3f} m/s")
    print(f"  group (pattern x {a.fraction:g})   amplitude  outcome            mean speed")
    for r in rows:
        print(f"  {r['group']:22s} {r['amplitude']:8.3f}  {state(r['fell'], r['time_simulated'])}  {r['mean_speed']:.3f} m/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
