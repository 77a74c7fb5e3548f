"""Horse reference data and the run's place among them: stride length against speed, Froude
bands, cost of transport (shared/reference/horse_data.md section 6).

- warmblood stride length ~1.84 m at 1.53 m/s and ~2.52 m at 3.25 m/s; thoroughbred gallop
  ~4.39 m at 8.75 m/s; the study's feedback tölt 1.61 m at 1.53 m/s;
- walk-to-run transition at Froude 0.4-0.6, gallop transition at Froude 2-3 (Froude = v^2 / (g h),
  hip height h = 1.11 m);
- horse gross cost of transport ~2-2.5 J/(kg m) near preferred speeds.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..gait import GaitReport
from ..gait.horse_reference import (G, GALLOP_FROUDE, HIP_HEIGHT, HORSE_GROSS_COT, STUDY_TOLT,  # noqa: F401
                                    THOROUGHBRED_GALLOP, WALK_RUN_FROUDE, WARMBLOOD, reference_stride_length,
                                    speed_at_froude)
from .figures import fmt, new_figure, number


def band_position(value: float, band: tuple[float, float]) -> str:
    """'below', 'inside' or 'above' band (inclusive); 'n/a' for a non-finite value."""
    if not math.isfinite(value):
        return "n/a"
    if value < band[0]:
        return "below"
    return "above" if value > band[1] else "inside"


def percent_difference(value: float, reference: float) -> float:
    """(value - reference) / reference * 100, %; NaN when either is not finite."""
    if not (math.isfinite(value) and math.isfinite(reference)) or reference == 0:
        return math.nan
    return 100.0 * (value - reference) / reference



def run_point(metrics: Mapping[str, Any], report: GaitReport | None = None
              ) -> tuple[float, float]:
    """(speed m/s, stride length m) of the run for the reference comparisons.

    Prefers the gait report's steady-window speed (the window its stride length is
    measured over), falling back to metrics["mean_speed"]; stride length from the
    gait report, else metrics["stride_length"]. NaN where unknown.
    """
    speed = number(report.mean_speed) if report is not None else math.nan
    if not math.isfinite(speed):
        speed = number(metrics.get("mean_speed"))
    stride = number(report.stride_length) if report is not None else math.nan
    if not math.isfinite(stride):
        stride = number(metrics.get("stride_length"))
    return speed, stride


def plot_stride_vs_speed(metrics: Mapping[str, Any], hip_height: float = HIP_HEIGHT
                         ) -> Figure:
    """The run's (speed, stride length) against horse reference points.

    Args:
        metrics: uses "mean_speed" and "stride_length" (m/s, m); write_report fills them
            from the gait report. Without both (a run without strides) there is nothing to
            compare: ValueError.
        hip_height: hip height for the Froude bands, m.

    Returns:
        Figure: warmblood points with their line (dashed where extrapolated),
        thoroughbred gallop, the study's tölt, the run; walk-run (Froude 0.4-0.6) and
        gallop (Froude 2-3) bands shaded on the speed axis.
    """
    speed, stride = run_point(metrics)
    if not (math.isfinite(speed) and math.isfinite(stride)):
        raise ValueError("no run point: the run has no speed and stride length to compare")
    v_max = max(10.0, 1.1 * speed) if math.isfinite(speed) else 10.0
    fig = new_figure(7.0, 4.5)
    ax = fig.subplots()

    lo, hi = (speed_at_froude(f, hip_height) for f in WALK_RUN_FROUDE)
    ax.axvspan(lo, hi, color="tab:orange", alpha=0.2,
               label=f"walk-run, Fr {WALK_RUN_FROUDE[0]}-{WALK_RUN_FROUDE[1]}")
    glo, ghi = (speed_at_froude(f, hip_height) for f in GALLOP_FROUDE)
    ax.axvspan(glo, ghi, color="tab:purple", alpha=0.1,
               label=f"gallop transition, Fr {GALLOP_FROUDE[0]:g}-{GALLOP_FROUDE[1]:g}")

    (v0, _), (v1, _) = WARMBLOOD
    v_line = np.linspace(0.0, v_max, 200)
    s_line = np.array([reference_stride_length(v)[0] for v in v_line])
    inside = (v_line >= v0) & (v_line <= v1)
    ax.plot(v_line, np.where(inside, np.nan, s_line), "k:", lw=1, label="extrapolated")
    ax.plot(v_line[inside], s_line[inside], "k-", lw=1)
    ax.plot(*zip(*WARMBLOOD), "ks", label="warmblood")
    ax.plot(*THOROUGHBRED_GALLOP, "k^", label="thoroughbred gallop")
    ax.plot(*STUDY_TOLT, "o", color="tab:gray", label="study feedback tölt")
    ax.plot(speed, stride, "*", color="tab:red", ms=14, label="this run")
    ax.set_xlim(0.0, v_max)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("stride length (m)")
    ax.set_title("Stride length vs speed")
    ax.legend(fontsize="small", loc="lower right")
    ax.grid(True, alpha=0.3)
    return fig


def table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    """Markdown table lines."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines



def comparison_lines(speed: float, stride: float, froude_number: float,
                      mcot: float, hip_height: float) -> list[str]:
    """Markdown lines of the reference-comparison section."""
    ref, extrapolated = reference_stride_length(speed)
    ref_note = " (extrapolated)" if extrapolated else ""
    tolt_v, tolt_s = STUDY_TOLT
    rows = [
        [f"warmblood, linear in speed{ref_note}", fmt(speed, ".2f"), fmt(ref, ".2f"),
         fmt(stride, ".2f"), fmt(percent_difference(stride, ref), "+.1f")],
        ["study feedback tölt", fmt(tolt_v, ".2f"), fmt(tolt_s, ".2f"),
         fmt(stride, ".2f"), fmt(percent_difference(stride, tolt_s), "+.1f")],
    ]
    lines = ["## Comparison with horse data", ""]
    lines += table(["reference", "speed (m/s)", "reference stride (m)",
                     "run stride (m)", "difference (%)"], rows)
    (v0, s0), (v1, s1) = WARMBLOOD
    lines += ["", f"- Warmblood reference: straight line through {s0} m @ {v0} m/s and "
              f"{s1} m @ {v1} m/s, evaluated at the run's steady-window speed."]
    if extrapolated:
        lines.append(f"- Note: {fmt(speed, '.2f')} m/s lies outside {v0}-{v1} m/s; "
                     "the reference value is extrapolated and only indicative.")
    lines.append(f"- The study's feedback tölt was {tolt_s} m at {tolt_v} m/s "
                 f"(12.5 % short of the warmblood {s0} m).")
    lo, hi = (speed_at_froude(f, hip_height) for f in WALK_RUN_FROUDE)
    lines.append(
        f"- Froude {fmt(froude_number, '.3f')} is "
        f"**{band_position(froude_number, WALK_RUN_FROUDE)}** the walk-run band "
        f"{WALK_RUN_FROUDE[0]}-{WALK_RUN_FROUDE[1]} ({lo:.2f}-{hi:.2f} m/s for hip "
        f"height {hip_height} m); gallop transition: "
        f"{band_position(froude_number, GALLOP_FROUDE)} Froude "
        f"{GALLOP_FROUDE[0]:g}-{GALLOP_FROUDE[1]:g}.")
    c0, c1 = HORSE_GROSS_COT
    lines.append(f"- MCOT {fmt(mcot, '.2f', 'J/(kg m)')} is "
                 f"{band_position(mcot, HORSE_GROSS_COT)} the horse gross cost of "
                 f"transport of about {c0}-{c1} J/(kg m) near preferred speeds.")
    return lines

