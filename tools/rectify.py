"""Convert a plain reflex controller into the rectified-length form, exactly.

    python tools/rectify.py RUN_DIR|PARAMS OUT.yaml [--campaign C] [--duration T] [--margin D]

The plain law u = C0 + sum KF F + sum KL L (C0 in [0, 1]) cannot make a stretch reflex that is
silent until its muscle is stretched past a threshold; `controller.length_offset: rectified`
(KL max(0, L - L0ref) per length pathway, SCONE's MuscleReflex form) can. This replays the
controller (nominal start, the campaign's duration or T), puts every pathway's threshold L0ref
just below the shortest normalised fibre length its source muscle reached (minus D, default
0.02; over both sides for a shared pathway; never below 0) and moves each C0 by sum KL L0ref, so
that the rectified controller gives the same excitation as long as no length falls below its
threshold. It then replays the converted file under the rectified campaign and prints the largest
excitation difference and when the two trajectories part by 1 mm (rounding differences grow in a
walk, which amplifies any change). CMA-ES can then move the thresholds into the lengths' range.
Writes nothing and exits 2 with the reason on bad input (a campaign that already has a length
offset or the gait-state option, a converted C0 outside [-2, 2]).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import read_parameter_file  # noqa: E402
from reflexctl.rollout import Evaluator  # noqa: E402


def rectified_vector(layout, rect_layout, x: np.ndarray, min_length: np.ndarray, margin: float) -> np.ndarray:
    """(P',) rectified-layout vector equal in effect to the plain layout's x (P,) while every
    source muscle's normalised fibre length stays at or above min_length (M,) - margin."""
    values = layout.to_dict(x)
    out = dict(values)
    names = layout.muscle_names
    pname = rect_layout._pname
    source_min: dict[str, float] = {}
    for j, m in enumerate(names):  # a shared (symmetric) name takes the shorter side
        source_min[pname(m)] = min(source_min.get(pname(m), np.inf), float(min_length[j]))
    shift = {pname(m): 0.0 for m in names}
    for m in dict.fromkeys(pname(m) for m in names):
        l0 = max(0.0, source_min[m] - margin)
        out[f"{m}.L0"] = l0
        shift[m] += values[f"{m}.KL"] * l0
    for t, s in rect_layout.pathways:
        target, source = pname(names[t]), pname(names[s])
        key = f"{target}-{source}"
        if f"{key}.L0" in out:
            continue  # a shared pathway met again from the other side
        l0 = max(0.0, source_min[source] - margin)
        out[f"{key}.L0"] = l0
        shift[target] += values[f"{key}.KL"] * l0
    lo, hi = rect_layout.bounds()
    for m, d in shift.items():
        c0 = values[f"{m}.C0"] + d
        k = rect_layout.index(f"{m}.C0")
        if not lo[k] <= c0 <= hi[k]:
            raise ValueError(f"{m}.C0 would be {c0:.3f} after the conversion, outside [{lo[k]}, {hi[k]}]")
        out[f"{m}.C0"] = c0
    vec, missing, _ = rect_layout.from_dict(out)
    if missing:
        raise ValueError(f"the rectified layout has parameters the conversion did not set: {missing[:5]}")
    return vec


def rectified_std(rect_layout, xr: np.ndarray, std: dict) -> dict:
    """The CMA-ES spreads for the converted vector: the source file's ``std`` column as it is, and
    for each threshold the spread that shifts its target's excitation as much as the target's C0
    spread does (std(C0) / |KL|, within 0.002-0.05): a threshold inside every length's range acts as
    a constant, so a wider spread would shake a tuned walk harder than anything else in it."""
    values = rect_layout.to_dict(xr)
    out = dict(std)
    for name in rect_layout.names:
        if not name.endswith(".L0"):
            continue
        stem = name[:-3]
        target = stem.split("-")[0]
        c0_std = std.get(f"{target}.C0", rect_layout.params[rect_layout.index(f"{target}.C0")].std)
        out[name] = float(np.clip(c0_std / max(abs(values[f"{stem}.KL"]), 1e-3), 2e-3, 0.05))
    return out


def rectify(campaign, params_path: str, margin: float = 0.02):
    """(rectified campaign, rectified layout, (P',) vector, summary dict) for the plain controller
    in params_path under campaign. summary: 'max_excitation_diff' (over the first second),
    'parted_at' (s, first time any qpos differs by > 1 mm; None if never), 'fell' (plain, rectified),
    'time_simulated' (plain, rectified), 'thresholds' (min, max L0ref), 'std' (name -> CMA-ES
    spread, from the file's std column and rectified_std; empty when the file has none)."""
    ctl = campaign.controller
    if ctl.length_offset != "none":
        raise ConfigError(campaign.context.file, "controller.length_offset",
                          f"is {ctl.length_offset!r}: the controller already has length offsets")
    if ctl.gait_state:
        raise ConfigError(campaign.context.file, "controller.gait_state",
                          "is on: its swing gains would need offsets of their own (not converted)")
    if margin < 0:
        raise ValueError(f"--margin must be >= 0 (a threshold inside the range is no exact conversion), got {margin}")
    layout = layout_from_campaign(campaign)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x = layout.from_dict(values)[0]
    rect_campaign = campaign.with_value("controller.length_offset", "rectified")
    rect_layout = layout_from_campaign(rect_campaign)
    with Evaluator(settings_from_campaign(campaign), layout, workers=1) as ev:
        plain = ev.evaluate(x[None], record=True)
    rec = plain.recordings[0]
    xr = rectified_vector(layout, rect_layout, x, rec.fibre_length.min(axis=0), margin)
    with Evaluator(settings_from_campaign(rect_campaign), rect_layout, workers=1) as ev:
        conv = ev.evaluate(xr[None], record=True)
    rec2 = conv.recordings[0]
    n = min(len(rec.time), len(rec2.time))
    first = rec.time[:n] <= rec.time[0] + 1.0
    du = float(np.abs(rec.excitation[:n][first] - rec2.excitation[:n][first]).max())
    apart = np.abs(rec.qpos[:n] - rec2.qpos[:n]).max(axis=1) > 1e-3
    l0 = np.array([v for k, v in rect_layout.to_dict(xr).items() if k.endswith(".L0")])
    doc = yaml.safe_load(Path(params_path).read_text(encoding="utf-8"))
    std = doc.get("std") if isinstance(doc, dict) else None
    std = rectified_std(rect_layout, xr, {k: float(v) for k, v in std.items()}) if isinstance(std, dict) else {}
    summary = {"std": std, "max_excitation_diff": du, "parted_at": float(rec.time[np.argmax(apart)]) if apart.any() else None,
               "fell": (bool(plain.fell[0]), bool(conv.fell[0])),
               "time_simulated": (float(plain.time_simulated[0]), float(conv.time_simulated[0])),
               "thresholds": (float(l0.min()), float(l0.max()))}
    return rect_campaign, rect_layout, xr, summary


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("out", type=Path, help="parameter file to write (rectified layout)")
    p.add_argument("--margin", type=float, default=0.02, help="threshold below the shortest length (normalised)")
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--margin": a.margin >= 0}):
        return 2
    done = replayed(a, lambda c, params: rectify(c, params, a.margin))
    if done is None:
        return 2
    params, _, (_, rect_layout, xr, s) = done
    extra = {"rectified_from": str(params), "length_margin": a.margin}
    if s["std"]:
        extra["std"] = s["std"]
    rect_layout.write_file(a.out, xr, extra=extra)
    parted = "never" if s["parted_at"] is None else f"at {s['parted_at']:.2f} s"
    state = lambda fell, t: f"fell at {t:.2f} s" if fell else f"alive {t:.2f} s"
    print(f"wrote {a.out} (controller.length_offset: rectified; thresholds {s['thresholds'][0]:.3f}-"
          f"{s['thresholds'][1]:.3f})\n  largest excitation difference over the first second "
          f"{s['max_excitation_diff']:.2e}; trajectories 1 mm apart {parted}\n"
          f"  plain {state(s['fell'][0], s['time_simulated'][0])}, rectified "
          f"{state(s['fell'][1], s['time_simulated'][1])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
