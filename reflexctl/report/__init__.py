"""Run report: convergence, ground-contact, footfall, GRF, joint-angle and stride-speed figures plus
a markdown summary compared with horse reference data.

Layout written by ``write_report``: ``run_dir/report/report.md`` and the PNGs next to it
(``FIGURES``). A figure that does not apply to the run (the stride figures of a run without
steady strides, such as a standing run) is not drawn: report.md says in one line why.

Modules: ``convergence`` (history.csv, best so far, weighted cost terms), ``contacts`` (steady
strides, contact events, footfall, ground-contact and GRF figures), ``joints`` (joint angles,
flexion positive), ``references`` (horse data, stride length against speed), ``figures``
(Agg figures, atomic PNGs).
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..gait import LIMBS, GaitReport, froude
from ..recording import Recording
from .contacts import (AFTER_LIFTOFF, TRANSIENT_DROP_BW, TRANSIENT_TIME, LimbContacts, all_contact_events,
                       contact_events, contact_time_fraction, contact_window, plot_contacts, plot_footfalls, plot_grf,
                       report_strides, stance_mean_sd)
from .convergence import best_so_far, campaign_weights, plot_convergence, read_history, run_measures, weighted_terms
from .figures import DPI, LIMB_COLORS, fmt, new_figure, number, save_figure
from .joints import (flexion_sign, joint_angle_cycles, left_limb_joints, plot_joint_angles, steady_lh_bounds,
                     stride_cycles, stride_normalised)
from .references import (GALLOP_FROUDE, HIP_HEIGHT, HORSE_GROSS_COT, STUDY_TOLT, THOROUGHBRED_GALLOP, WALK_RUN_FROUDE,
                         WARMBLOOD, band_position, comparison_lines, percent_difference, plot_stride_vs_speed,
                         reference_stride_length, run_point, speed_at_froude, table)

__all__ = ["DPI", "FIGURES", "GALLOP_FROUDE", "HIP_HEIGHT", "HORSE_GROSS_COT", "LIMBS", "LIMB_COLORS",
           "NO_STRIDES", "STUDY_TOLT", "THOROUGHBRED_GALLOP", "TITLES", "WALK_RUN_FROUDE", "WARMBLOOD",
           "LimbContacts", "all_contact_events", "band_position", "check_lines", "best_so_far", "campaign_weights",
           "contact_events", "contact_time_fraction", "contact_window", "flexion_sign", "joint_angle_cycles",
           "left_limb_joints", "new_figure", "percent_difference", "plot_contacts", "plot_convergence",
           "plot_footfalls", "plot_grf", "plot_joint_angles", "plot_stride_vs_speed", "read_history",
           "reference_stride_length", "report_strides", "run_measures", "run_point", "save_figure",
           "speed_at_froude", "stance_mean_sd", "steady_lh_bounds", "stride_cycles", "stride_normalised",
           "weighted_terms", "write_report"]

FIGURES = {
    "convergence": "convergence.png",
    "contacts": "contacts.png",
    "footfalls": "footfalls.png",
    "grf": "grf.png",
    "joint_angles": "joint_angles.png",
    "stride_vs_speed": "stride_vs_speed.png",
}

TITLES = {
    "convergence": "Convergence",
    "contacts": "Ground contact per limb",
    "footfalls": "Footfall diagram",
    "grf": "Ground reaction forces",
    "joint_angles": "Joint angles",
    "stride_vs_speed": "Stride length vs speed",
}

NO_STRIDES = "the run has no steady strides (a standing run, or one that never settles into a gait)"


def _metrics_rows(metrics: Mapping[str, Any], report: GaitReport | None, froude_number: float) -> list[list[str]]:
    """Rows (quantity, value) of the metrics table."""
    g = report
    rows = [
        ["mean speed (whole run)", fmt(metrics.get("mean_speed"), ".3f", "m/s")],
        ["target speed", fmt(metrics.get("target_speed"), ".3f", "m/s")],
        ["steady-window speed", fmt(g.mean_speed if g else None, ".3f", "m/s")],
        ["stride length", fmt(g.stride_length if g else metrics.get("stride_length"), ".3f", "m")],
        ["stride frequency", fmt(g.stride_frequency if g else metrics.get("stride_frequency"), ".3f", "Hz")],
    ]
    for limb in LIMBS:
        duty = g.duty_factor.get(limb) if g else None
        n = g.strides.get(limb, 0) if g else None
        rows.append([f"duty factor {limb}", fmt(duty, ".3f") + (f" (n={n})" if n is not None else "")])
    rows += [
        ["gait class", g.gait if g else fmt(metrics.get("gait"))],
        ["MCOT", fmt(metrics.get("mcot"), ".3f", "J/(kg m)")],
        ["Froude number", fmt(froude_number, ".3f")],
        ["time simulated", fmt(metrics.get("time_simulated"), ".2f", "s")],
        ["fell", fmt(metrics.get("fell"))],
        ["cost", fmt(metrics.get("cost"), ".5g")],
    ]
    return rows


def contact_lines(recording: Recording | None, report: GaitReport | None) -> list[str]:
    """Markdown lines of the ground-contact section: per limb the contact events of its steady
    strides (contacts.contact_events) and the fraction of the rollout in stance."""
    if recording is None:
        return ["## Ground contact", "", "_Skipped: no recording._"]
    share = contact_time_fraction(recording)
    in_contact = ", ".join(f"{limb} {100 * share[limb]:.0f} %" for limb in LIMBS)
    lines = ["## Ground contact", ""]
    if report is None or not sum(len(s) for s in report_strides(report).values()):
        return lines + [f"No steady strides. Time in stance: {in_contact}."]
    events = all_contact_events(recording, report)
    rows = []
    for limb in LIMBS:
        ev = events[limb]
        found = ev.transient[np.isfinite(ev.transient[:, 0])]
        transient = (f"{ev.n_transients} (mean peak {found[:, 1].mean():.2f} BW, "
                     f"{1000 * found[:, 0].mean():.0f} ms after touchdown)" if ev.n_transients else "0")
        rows.append([limb, str(ev.n), transient, f"{int((ev.gaps > 0).sum())} ({int(ev.gaps.sum())})",
                     f"{ev.n_recontact_strides} ({ev.n_recontacts})", f"{100 * share[limb]:.0f} %"])
    lines += table(["limb", "steady strides", "touchdown transients", "strides with contact lost in stance "
                    "(losses)", "strides with re-contacts after lift-off (re-contacts)", "time in stance"], rows)
    lines += ["",
              f"- Touchdown transient: a vertical-GRF peak within {1000 * TRANSIENT_TIME:.0f} ms of touchdown "
              f"that falls by at least {TRANSIENT_DROP_BW:g} BW within the next {1000 * TRANSIENT_TIME:.0f} ms "
              f"(the recording has a sample every {1000 * recording.dt:.0f} ms: 0 ms is the first sample of the "
              "stance). It is part of the stance mean in grf.png and marked there.",
              "- Contact lost in stance: the vertical GRF drops below the contact threshold (0.02 BW) inside a "
              "stance (a bounce the gait analysis' 30 ms debouncing bridges); it stays in the stance mean.",
              "- Re-contact after lift-off: a contact between lift-off and the next touchdown too short to be a "
              f"stance (a toe dragging or tapping); not in the stance mean, drawn in grf.png up to "
              f"{AFTER_LIFTOFF:g} % of the stance past lift-off."]
    return lines


def _write_text(path: Path, text: str) -> None:
    """Write text atomically (temp file, then rename)."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _figure_jobs(recording: Recording | None, report: GaitReport | None, metrics: Mapping[str, Any],
                 history_path: Path, weights: Mapping[str, float] | None, hip_height: float
                 ) -> dict[str, Callable[[], Figure] | str]:
    """Per figure key: a callable making the figure, or the reason it is skipped."""
    has_strides = report is not None and sum(report.strides.values()) > 0
    stride_note = "no gait report" if report is None else NO_STRIDES
    jobs: dict[str, Callable[[], Figure] | str] = {}
    if history_path.is_file():
        target = number(metrics.get("target_speed"))
        jobs["convergence"] = lambda: plot_convergence(read_history(history_path), weights,
                                                       target if math.isfinite(target) else None)
    else:
        jobs["convergence"] = f"no history file at {history_path}"
    jobs["contacts"] = (lambda: plot_contacts(recording, report)) if recording is not None else "no recording"
    jobs["footfalls"] = (lambda: plot_footfalls(report)) if has_strides else stride_note
    for key, plot in (("grf", plot_grf), ("joint_angles", plot_joint_angles)):
        if recording is None:
            jobs[key] = "no recording"
        elif not has_strides:
            jobs[key] = stride_note
        else:
            jobs[key] = lambda plot=plot: plot(recording, report)
    speed, stride = run_point(metrics)
    if math.isfinite(speed) and math.isfinite(stride):
        jobs["stride_vs_speed"] = lambda: plot_stride_vs_speed(metrics, hip_height)
    else:
        jobs["stride_vs_speed"] = f"{NO_STRIDES}: no stride length to compare"
    return jobs


def _make_figures(jobs: Mapping[str, Callable[[], Figure] | str], out_dir: Path) -> list[str]:
    """Render and save each figure; markdown lines linking figures or giving notes.

    A figure that raises is reported in the markdown (and warned about) instead of aborting the
    whole report, which usually runs at the end of a long optimisation. Stale PNGs of skipped
    figures are removed so the folder matches report.md.
    """
    lines = ["## Figures", ""]
    for key, job in jobs.items():
        path = out_dir / FIGURES[key]
        note = job if isinstance(job, str) else None
        if note is None:
            try:
                save_figure(job(), path)
            except Exception as exc:  # noqa: BLE001 - reported, not swallowed silently
                note = f"failed: {type(exc).__name__}: {exc}"
                warnings.warn(f"report figure {key} {note}", RuntimeWarning, stacklevel=2)
        if note is None:
            lines += [f"### {TITLES[key]}", "", f"![{TITLES[key]}]({path.name})", ""]
        else:
            path.unlink(missing_ok=True)
            lines += [f"### {TITLES[key]}", "", f"_Skipped: {note}._", ""]
    return lines


def check_lines(checks: Mapping[str, Any] | None) -> list[str]:
    """The report's "Horse-gait checks" section (``gait.checks``): one row per check; [] without checks."""
    if not checks:
        return []
    rows = [[name, "n/a" if c["value"] is None else f"{c['value']:.3g}", c["target"], "pass" if c["pass"] else "FAIL"]
            for name, c in checks.items() if name != "walk"]
    verdict = "a true walk" if checks.get("walk") else "not a true walk"
    return (["## Horse-gait checks", "", f"By the checks of `reflexctl/gait/checks.py` this gait is {verdict}.", ""]
            + table(["check", "value", "target", "result"], rows) + [""])


def write_report(
    run_dir: str | Path,
    recording: Recording | None,
    gait_report: GaitReport | None,
    metrics: Mapping[str, Any],
    history_path: str | Path | None = None,
    hip_height: float = HIP_HEIGHT,
    weights: Mapping[str, float] | None = None,
) -> Path:
    """Write ``run_dir/report/report.md`` and its PNG figures.

    Args:
        run_dir: the run folder.
        recording: the best rollout, or None (ground-contact, GRF and joint-angle figures skipped).
        gait_report: its gait analysis, or None (footfall, GRF, joint-angle and stride-speed figures
            skipped; also skipped when it has zero steady strides).
        metrics: run metrics; keys used: mean_speed (m/s), target_speed (m/s), mcot (J/(kg m)),
            time_simulated (s), fell (bool), cost; optional stride_length (m), stride_frequency
            (Hz), gait, froude. Missing -> "n/a".
        history_path: optimiser history csv; default ``run_dir/history.csv``.
        hip_height: hip height for the Froude number, m.
        weights: the cost weights (term -> weight) the convergence figure multiplies the terms by;
            default: ``measures.weights`` of the run folder's campaign (convergence.campaign_weights).

    Returns:
        Path of report.md.
    """
    run_dir = Path(run_dir)
    out_dir = run_dir / "report"
    out_dir.mkdir(parents=True, exist_ok=True)
    history_path = Path(history_path) if history_path else run_dir / "history.csv"
    if weights is None:
        weights = campaign_weights(run_dir)

    speed, stride = run_point(metrics, gait_report)
    point = {**metrics, "mean_speed": speed, "stride_length": stride}
    froude_number = froude(speed, hip_height) if math.isfinite(speed) else number(metrics.get("froude"))

    lines = [f"# Run report: {run_dir.resolve().name}", ""]
    if recording is not None:
        lines += [f"Model variant {recording.variant}, body mass {fmt(recording.body_mass, '.0f', 'kg')}.", ""]
    lines += ["## Metrics", ""]
    lines += table(["quantity", "value"], _metrics_rows(metrics, gait_report, froude_number))
    steady = gait_report is not None and math.isfinite(number(gait_report.mean_speed))
    lines += ["", f"Froude number v²/(g h) with h = {hip_height} m and v the "
              f"{'steady-window' if steady else 'whole-run mean'} speed.", ""]
    if math.isfinite(stride):
        lines += comparison_lines(speed, stride, froude_number, number(metrics.get("mcot")), hip_height) + [""]
    else:
        lines += ["## Comparison with horse data", "", f"_Skipped: {NO_STRIDES}: no stride length to compare._", ""]
    lines += contact_lines(recording, gait_report) + [""]
    lines += check_lines(metrics.get("checks"))
    jobs = _figure_jobs(recording, gait_report, point, history_path, weights, hip_height)
    lines += _make_figures(jobs, out_dir)

    path = out_dir / "report.md"
    _write_text(path, "\n".join(lines).rstrip() + "\n")
    return path
