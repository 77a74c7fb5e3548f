"""Give a clocked hybrid walk the hoof-phase parameters of controller.feedforward_pll.

    python tools/pll_calibrate.py SOURCE OUT.yaml --pll-campaign C [--campaign SC] [--skip S]

SOURCE is a run folder or parameter file of a clocked hybrid (feedforward pattern, NOT the study's
controller). It is replayed for the PLL campaign's duration; from S s on (default 2) each girdle's
hoof phase centre ff.pll_x_<girdle> is the mean fore-aft position of its hooves relative to the
whole-body COM (m), and ff.pll_phase_<girdle> the circular mean of (clock angle - raw hoof phase),
rad, so that the loop's target is the clock angle the walk has, on average, at each hoof position
and velocity. OUT is SOURCE's parameters (and CMA-ES std, with spreads for the four new ones) plus
these, for C (a campaign with controller.feedforward_pll > 0). The tool replays OUT under C and
prints how long it lives and when it parts from the clocked walk by 1 cm: the hoof phase follows
the clock only on average (its within-stride deviation is printed), so a fragile walk may need
optimising under the loop before it walks again. Exit 2, nothing written, on bad input.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import campaign_for_output, ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.recording import LIMBS  # noqa: E402
from reflexctl.reflex import read_parameter_file  # noqa: E402
from reflexctl.rollout import Evaluator, hoof_phase  # noqa: E402

GIRDLES = {"fore": [LIMBS.index("LF"), LIMBS.index("RF")], "hind": [LIMBS.index("LH"), LIMBS.index("RH")]}


def hoof_phase_parameters(rec, frequency: float, skip: float = 2.0) -> tuple[dict, dict]:
    """({ff.pll_x_<girdle>: m, ff.pll_phase_<girdle>: rad}, {girdle: rms deviation of the
    calibrated hoof phase from the clock angle, rad}) from a clocked walk's Recording."""
    t = rec.time
    dt = float(np.median(np.diff(t)))
    rel = rec.hoof_pos[:, :, 0] - rec.com[:, None, 0]
    vel = np.vstack([np.zeros((1, rel.shape[1])), np.diff(rel, axis=0) / dt])  # backward, as the rollout
    sel = t >= skip
    if sel.sum() < 10:
        raise ValueError(f"the walk has fewer than 10 samples after {skip:g} s")
    side = np.array([np.pi if limb.startswith("R") else 0.0 for limb in LIMBS])
    values, spread = {}, {}
    for girdle, limbs in GIRDLES.items():
        centre = float(rel[sel][:, limbs].mean())
        raw = hoof_phase(rel[sel][:, limbs] - centre, vel[sel][:, limbs], frequency)
        clock = 2 * np.pi * frequency * t[sel][:, None] + side[limbs][None, :]
        shift = float(np.angle(np.exp(1j * (clock - raw)).mean()))
        dev = np.angle(np.exp(1j * (raw + shift - clock)))
        values[f"ff.pll_x_{girdle}"], values[f"ff.pll_phase_{girdle}"] = centre, shift
        spread[girdle] = float(np.sqrt((dev ** 2).mean()))
    return values, spread


def calibrate(source_campaign, params_path: str, pll_campaign, skip: float = 2.0):
    """(PLL layout, (P,) vector, std dict, summary) for the clocked walk params_path under
    source_campaign, made for pll_campaign. summary: 'values' (the four parameters), 'deviation'
    (girdle -> rad), 'alive' (s under pll_campaign), 'fell', 'parted_at' (s or None)."""
    if source_campaign.controller.feedforward_harmonics == 0:
        raise ConfigError(source_campaign.context.file, "controller.feedforward_harmonics",
                          "is 0: there is no clock to calibrate against")
    if source_campaign.controller.feedforward_reset or source_campaign.controller.feedforward_pll:
        raise ConfigError(source_campaign.context.file, "controller", "the source must be a clocked walk "
                          "(no feedforward_reset or feedforward_pll)")
    if pll_campaign.controller.feedforward_pll <= 0:
        raise ConfigError(pll_campaign.context.file, "controller.feedforward_pll",
                          "must be > 0 in the campaign the file is made for")
    c = source_campaign.with_value("simulation.duration", pll_campaign.simulation.duration)
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x = layout.from_dict(values)[0]
    with Evaluator(settings_from_campaign(c), layout, workers=1) as ev:
        plain = ev.evaluate(x[None], record=True)
    rec = plain.recordings[0]
    pll_values, deviation = hoof_phase_parameters(rec, float(layout.to_dict(x)["ff.frequency"]), skip)
    pll_layout = layout_from_campaign(pll_campaign)
    xp, missing, _ = pll_layout.from_dict({**layout.to_dict(x), **pll_values})
    if missing:
        raise ConfigError(pll_campaign.context.file, "controller", "its layout has parameters the source does not: "
                          + ", ".join(missing[:5]))
    with Evaluator(settings_from_campaign(pll_campaign), pll_layout, workers=1) as ev:
        run = ev.evaluate(xp[None], record=True)
    rec2 = run.recordings[0]
    n = min(len(rec.time), len(rec2.time))
    apart = np.abs(rec.qpos[:n] - rec2.qpos[:n]).max(axis=1) > 0.01
    doc = yaml.safe_load(Path(params_path).read_text(encoding="utf-8"))
    std = dict(doc["std"]) if isinstance(doc, dict) and isinstance(doc.get("std"), dict) else {}
    if std:
        for name in pll_values:
            std[name] = 0.005 if name.startswith("ff.pll_x") else 0.05
    summary = {"values": pll_values, "deviation": deviation, "alive": float(run.time_simulated[0]),
               "fell": bool(run.fell[0]), "parted_at": float(rec.time[np.argmax(apart)]) if apart.any() else None}
    return pll_layout, xp, std, summary


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("out", type=Path)
    p.add_argument("--pll-campaign", required=True)
    p.add_argument("--skip", type=float, default=2.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--skip": a.skip >= 0}):
        return 2
    try:
        pll_campaign, _ = campaign_for_output(a.pll_campaign)
    except (ConfigError, OSError) as err:
        print(err, file=sys.stderr)
        return 2
    done = replayed(a, lambda c, params: calibrate(c, params, pll_campaign, a.skip))
    if done is None:
        return 2
    params, _, (layout, xp, std, s) = done
    extra = {"pll_calibrated_from": str(params)}
    if std:
        extra["std"] = std
    layout.write_file(a.out, xp, extra=extra)
    v, d = s["values"], s["deviation"]
    print(f"wrote {a.out}: centre fore {v['ff.pll_x_fore']:+.3f} m, hind {v['ff.pll_x_hind']:+.3f} m; offset fore "
          f"{v['ff.pll_phase_fore']:+.3f}, hind {v['ff.pll_phase_hind']:+.3f} rad; hoof phase vs clock rms "
          f"fore {d['fore']:.3f}, hind {d['hind']:.3f} rad")
    parted = "never" if s["parted_at"] is None else f"at {s['parted_at']:.2f} s"
    print(f"  under {a.pll_campaign}: {'fell at' if s['fell'] else 'alive'} {s['alive']:.2f} s; 1 cm from the clocked "
          f"walk {parted}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
