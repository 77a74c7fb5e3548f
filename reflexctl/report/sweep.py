"""Several results side by side against horse data: a speed sweep's table and figure.

``sweep_rows(targets)`` replays each run folder (or parameter file with its campaign) with
``runfolder.evaluate_file`` and keeps, per result: target and mean speed (m/s), gait class,
stride length (m) and frequency (Hz), the warmblood stride length at its speed (m), duty factor
of the hind and fore limbs (means of the two sides), the fore-hind lag (Hildebrand's
diagonality, cycles), the hind GRF dip (BW) and whether every walk check passes (``gait.checks``),
MCOT (J/(kg m)), Froude number, and whether it lived the duration.
``sweep_figure(rows)`` draws stride length, duty factor and MCOT against speed, with the
warmblood stride line, the study's tölt, the walk-run Froude band (0.4-0.6) and the horse's
gross cost of transport (references.py). ``write_sweep(rows, out)`` writes sweep.md, sweep.json
and sweep.png into ``out``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from .figures import new_figure, save_figure
from .references import (HORSE_GROSS_COT, STUDY_TOLT, WALK_RUN_FROUDE, WARMBLOOD, reference_stride_length,
                         speed_at_froude)

__all__ = ["format_sweep", "sweep_figure", "sweep_rows", "write_sweep"]

GAIT_COLOURS = {"walk": "tab:green", "pace": "tab:purple", "trot": "tab:blue", "tolt": "tab:olive",
                "running walk": "tab:olive", "canter": "tab:orange", "gallop": "tab:red"}


def _mean(d: dict | None, keys: Sequence[str]) -> float | None:
    v = [d[k] for k in keys if d and d.get(k) is not None]
    return float(np.mean(v)) if v else None


def sweep_rows(targets: Sequence[str], duration: float | None = None) -> list[dict[str, Any]]:
    """One row per target (see the module doc), sorted by mean speed. Raises ConfigError or
    ParameterFileError naming the file on bad input (checked for every target before any replay)."""
    from ..runfolder import evaluate_file, load_target  # noqa: PLC0415

    loaded = [(t, *load_target(t, None, duration)) for t in targets]
    rows = []
    for target, params, c in loaded:
        m, _, report = evaluate_file(str(params), c)
        speed = float(m["mean_speed"])
        rows.append({
            "target": str(target), "duration": c.simulation.duration, "lived": not m["fell"],
            "time_simulated": float(m["time_simulated"]), "target_speed": float(m["target_speed"]),
            "mean_speed": speed, "gait": m.get("gait"), "stride_length": m.get("stride_length"),
            "stride_frequency": m.get("stride_frequency"),
            "warmblood_stride_length": reference_stride_length(speed)[0] if speed > 0 else None,
            "duty_hind": _mean(m.get("duty_factor"), ("LH", "RH")),
            "duty_fore": _mean(m.get("duty_factor"), ("LF", "RF")),
            "lag_fore_hind": (None if report is None or not math.isfinite(report.phase_lag_fore_hind)
                              else float(report.phase_lag_fore_hind)),
            "mcot": float(m["mcot"]), "froude": m.get("froude"),
            "min_strides": int(min(m["strides"].values())) if m.get("strides") else 0,
            "true_walk": bool((m.get("checks") or {}).get("walk", False)),
            "hind_grf_dip": ((m.get("checks") or {}).get("hind_grf_dip") or {}).get("value")})
    return sorted(rows, key=lambda r: r["mean_speed"])


def _fmt(v: Any, spec: str) -> str:
    return "-" if v is None else format(v, spec)


def format_sweep(rows: Sequence[dict[str, Any]]) -> str:
    """The rows as a Markdown table."""
    head = ("| result | lived | target m/s | speed m/s | gait | stride m | warmblood m | stride Hz | duty hind "
            "| duty fore | fore-hind lag | hind GRF dip BW | true walk | MCOT J/(kg m) | Froude | strides |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        out.append(f"| {r['target']} | {'yes' if r['lived'] else 'fell at %.2f s' % r['time_simulated']} "
                   f"| {r['target_speed']:.2f} | {r['mean_speed']:.3f} | {r['gait'] or '-'} "
                   f"| {_fmt(r['stride_length'], '.3f')} | {_fmt(r['warmblood_stride_length'], '.2f')} "
                   f"| {_fmt(r['stride_frequency'], '.3f')} | {_fmt(r['duty_hind'], '.3f')} "
                   f"| {_fmt(r['duty_fore'], '.3f')} | {_fmt(r['lag_fore_hind'], '.3f')} "
                   f"| {_fmt(r['hind_grf_dip'], '.3f')} | {'yes' if r['true_walk'] else 'no'} | {r['mcot']:.2f} "
                   f"| {_fmt(r['froude'], '.3f')} | {r['min_strides']} |")
    return "\n".join(out)


def sweep_figure(rows: Sequence[dict[str, Any]]) -> Figure:
    """Stride length, duty factor and MCOT against mean speed (see the module doc)."""
    fig = new_figure(12.0, 3.8)
    axes = fig.subplots(1, 3)
    speeds = [r["mean_speed"] for r in rows] or [1.0]
    lo = min(0.5, min(speeds) - 0.25)
    hi = max(speed_at_froude(WALK_RUN_FROUDE[1]) + 0.5, max(speeds) + 0.25)
    band = [speed_at_froude(f) for f in WALK_RUN_FROUDE]
    v = np.linspace(lo, hi, 50)
    for ax in axes:
        ax.axvspan(*band, color="0.85", lw=0, label=f"walk-run, Froude {WALK_RUN_FROUDE[0]}-{WALK_RUN_FROUDE[1]}")
        ax.set_xlim(lo, hi)
        ax.set_xlabel("mean speed (m/s)")
    axes[0].plot(v, [reference_stride_length(s)[0] for s in v], "k--", lw=1, label="warmblood (line through data)")
    axes[0].plot(*zip(*WARMBLOOD), "ks", ms=5, label="warmblood data")
    axes[0].plot(*STUDY_TOLT, "x", color="tab:brown", ms=8, label="the study's tölt")
    axes[2].axhspan(*HORSE_GROSS_COT, color="tab:green", alpha=0.2, lw=0, label="horse gross COT")
    for r in rows:
        colour = GAIT_COLOURS.get(r["gait"] or "", "0.4")
        marker = "o" if r["lived"] else "x"
        label = r["gait"] or "irregular"
        if r["stride_length"] is not None:
            axes[0].plot(r["mean_speed"], r["stride_length"], marker, color=colour, label=label)
        for value, m in ((r["duty_hind"], "^"), (r["duty_fore"], "v")):
            if value is not None:
                axes[1].plot(r["mean_speed"], value, m, color=colour)
        axes[2].plot(r["mean_speed"], r["mcot"], marker, color=colour, label=label)
    axes[1].plot([], [], "^", color="0.4", label="hind")
    axes[1].plot([], [], "v", color="0.4", label="fore")
    axes[1].axhline(0.5, color="k", lw=0.8, ls=":", label="0.5: walk / run")
    axes[0].set_ylabel("stride length (m)")
    axes[1].set_ylabel("duty factor")
    axes[2].set_ylabel("MCOT (J/(kg m))")
    for ax in axes:
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles))
        ax.legend(unique.values(), unique.keys(), fontsize=7, loc="best")
    return fig


def write_sweep(rows: Sequence[dict[str, Any]], out: str | Path) -> list[Path]:
    """sweep.md, sweep.json and sweep.png in ``out`` (made if missing); the paths written."""
    from ..results import atomic_write  # noqa: PLC0415

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    md = out / "sweep.md"
    atomic_write(md, "# Results against speed\n\nMeasures from `reflexctl evaluate`; figure: sweep.png.\n\n"
                     + format_sweep(rows) + "\n")
    js = out / "sweep.json"
    atomic_write(js, json.dumps(list(rows), indent=1) + "\n")
    png = save_figure(sweep_figure(rows), out / "sweep.png")
    return [md, js, Path(png)]
