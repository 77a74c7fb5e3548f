"""Does a hybrid walk survive its pattern being turned down in mid-walk?

    python tools/scale_switch.py RUN_DIR|PARAMS [--campaign C] [--duration T] --at T0
                                 --scales S1 S2 ...

Replays the parameter file (a run folder's best.yaml and its campaign by default; the campaign
must have ``controller.feedforward_harmonics``) once per scale S: the pattern runs at the
campaign's ``feedforward_scale`` until T0 s and at S from then on (S / scale x the pattern; 0 is the
pure controller from T0 on). Prints, per S, the time alive and the mean forward COM speed over
every 2 s. A stable walk shrugs off a small cut once it is walking; session 14 found the fade's
0.42 step candidate walking 30 s at 0.42 but falling 4.9 s after a cut to 0.415 at 10 s (1.2 % of
the pattern): each fade step sits on the edge of its walk, not inside it. Exit 2 with the reason
on bad input.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from reflexctl.cli import ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import FeedforwardPattern, read_parameter_file  # noqa: E402
from reflexctl.rollout import _Worker  # noqa: E402
from speed_profile import speed_profile  # noqa: E402  (tools/ sibling)


class _SwitchedPattern(FeedforwardPattern):
    """A pattern times 1 before ``switch_time`` s and times ``factor`` from then on."""

    def __init__(self, base: FeedforwardPattern, switch_time: float, factor: float):
        super().__init__(base.frequency, base.a, base.b, base.phase)
        self.switch_time, self.factor = float(switch_time), float(factor)

    def at(self, t: float) -> np.ndarray:
        out = super().at(t)
        return out if t < self.switch_time - 1e-12 else out * self.factor


def switched_rollouts(campaign, params_path: str, switch_time: float, scales: list[float]) -> list[dict]:
    """One record per scale S: {'scale', 'time_simulated' (s), 'fell', 'time' (T,) s,
    'com' (T, 3) m} of the rollout whose pattern drops from the campaign's scale to S at
    ``switch_time`` s."""
    base_scale = campaign.controller.feedforward_scale
    if campaign.controller.feedforward_harmonics == 0 or base_scale <= 0:
        raise ValueError("controller.feedforward_harmonics: the campaign has no pattern to switch "
                         "(feedforward_harmonics 0 or feedforward_scale 0)")
    if campaign.controller.feedforward_reset > 0:
        raise ValueError("controller.feedforward_reset: switching a touchdown-reset pattern is not supported")
    if campaign.controller.feedforward_pll > 0:
        raise ValueError("controller.feedforward_pll: switching a body-timed pattern is not supported")
    if switch_time < 0 or any(s < 0 for s in scales):
        raise ValueError("the switch time and the scales must be >= 0")
    layout = layout_from_campaign(campaign)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x, _, _ = layout.from_dict(values)
    plain = layout.feedforward
    out = []
    for s in scales:
        layout.feedforward = lambda p, _f=s / base_scale: _SwitchedPattern(plain(p), switch_time, _f)
        try:
            r = _Worker(settings_from_campaign(campaign), layout).run(x[None], record=True)
        finally:
            layout.feedforward = plain
        rec = r["recordings"][0]
        out.append({"scale": s, "time_simulated": float(r["time_simulated"][0]), "fell": bool(r["fell"][0]),
                    "time": rec.time, "com": rec.com})
    return out


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--at", type=float, required=True)
    p.add_argument("--scales", type=float, nargs="+", required=True)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--at": a.at >= 0, "--scales": min(a.scales) >= 0}):
        return 2
    done = replayed(a, lambda c, params: switched_rollouts(c, params, a.at, a.scales))
    if done is None:
        return 2
    params, c, rows = done
    print(f"{params}: pattern at {c.controller.feedforward_scale:g} until {a.at:g} s, then at S; "
          f"{c.simulation.duration:g} s")
    for r in rows:
        speeds = speed_profile(r["time"], r["com"], 2.0)["speed"]
        state = f"falls at {r['time_simulated']:.2f} s" if r["fell"] else "no fall"
        print(f"  S {r['scale']:<6g} {state:16s} 2 s speeds " + " ".join(f"{v:.2f}" for v in speeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
