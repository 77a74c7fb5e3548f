"""Does the pattern's clock set a hybrid walk's timing, or do its reflexes?

    python tools/entrainment.py RUN_DIR|PARAMS [--campaign C] [--duration T]
                                [--factors F1 F2 ...] [--skip S]

Replays a hybrid controller (one with a feedforward pattern, NOT the study's) once per factor F
with its pattern frequency ff.frequency x F and prints, per rollout, the clock period, each limb's
mean stride period (touchdown to touchdown, strides starting after S s, default 2), and the time
alive. A walk whose stride period follows the clock's is entrained by the pattern: its timing is
the clock's, not its reflexes'. Session 17: the fade's 0.29 walk (results/walk_stand10_rfade31_s0285)
strides at exactly the clock period (to 1 ms from x 0.99 to x 1.001), lives 20 s only within about
x 0.99-1.001, and falls within 4-8 s at x 0.97 and x 1.01: a pure reflex gait has a period of its own. Exit 2 with the reason on bad input.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.gait import LIMBS, footfalls, limb_strides, stance_mask  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import read_parameter_file  # noqa: E402
from reflexctl.rollout import Evaluator  # noqa: E402


def entrainment_rows(campaign, params_path: str, factors: list[float], skip: float = 2.0) -> list[dict]:
    """One dict per factor F: {'factor', 'clock_period' (s), 'stride_period' {limb: s or nan},
    'time_simulated' (s), 'fell'} of the rollout with ff.frequency x F."""
    if campaign.controller.feedforward_harmonics == 0:
        raise ConfigError(campaign.context.file, "controller.feedforward_harmonics",
                          "is 0: there is no feedforward pattern (no clock) to change")
    if not factors or min(factors) <= 0:
        raise ValueError("the factors must be > 0")
    layout = layout_from_campaign(campaign)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    f0 = float(layout.to_dict(layout.from_dict(values)[0])["ff.frequency"])  # the file's, or the layout's default
    rows = []
    for k in factors:
        v = dict(values)
        v["ff.frequency"] = f0 * k
        rows.append(layout.from_dict(v)[0])
    with Evaluator(settings_from_campaign(campaign), layout, workers=1) as ev:
        r = ev.evaluate(np.array(rows), record=True)
    out = []
    for k, rec, t_alive, fell in zip(factors, r.recordings, r.time_simulated, r.fell):
        dt = float(np.median(np.diff(rec.time)))
        mask = stance_mask(rec.grf[:, :, 2], rec.body_mass * 9.81, dt)
        td, lo = footfalls(mask, rec.time)
        period = {}
        for limb in LIMBS:
            s = limb_strides(td[limb], lo[limb])
            s = s[s[:, 0] >= skip]
            period[limb] = float(np.mean(s[:, 2] - s[:, 0])) if len(s) else float("nan")
        out.append({"factor": float(k), "clock_period": 1.0 / (f0 * k), "stride_period": period,
                    "time_simulated": float(t_alive), "fell": bool(fell)})
    return out


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--factors", type=float, nargs="+", default=[0.99, 1.0, 1.01])
    p.add_argument("--skip", type=float, default=2.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--factors": min(a.factors) > 0, "--skip": a.skip >= 0}):
        return 2
    done = replayed(a, lambda c, params: entrainment_rows(c, params, a.factors, a.skip))
    if done is None:
        return 2
    params, c, rows = done
    print(f"{params}: {c.simulation.duration:g} s; stride periods of strides after {a.skip:g} s")
    print("  factor  clock s  " + "  ".join(f"{limb:>6s}" for limb in LIMBS) + "  alive")
    for r in rows:
        per = "  ".join(f"{r['stride_period'][limb]:6.3f}" for limb in LIMBS)
        state = "fell at" if r["fell"] else "alive"
        print(f"  {r['factor']:<6g}  {r['clock_period']:7.3f}  {per}  {state} {r['time_simulated']:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
