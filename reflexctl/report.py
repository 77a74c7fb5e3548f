"""Run report: convergence, footfall, GRF, joint-angle and stride-speed figures plus a
markdown summary compared against horse reference data.

Figures use the object-oriented matplotlib API on an Agg canvas (no pyplot, no
display, no global figure registry), so this module is safe in headless workers.

Reference points (shared/reference/horse_data.md section 6):

- warmblood stride length ~1.84 m at 1.53 m/s and ~2.52 m at 3.25 m/s;
  thoroughbred gallop ~4.39 m at 8.75 m/s; the study's feedback tölt 1.61 m at 1.53 m/s;
- walk-to-run transition at Froude 0.4-0.6, gallop transition at Froude 2-3
  (Froude = v^2 / (g h), hip height h = 1.11 m);
- horse gross cost of transport ~2-2.5 J/(kg m) near preferred speeds.

Layout written by ``write_report``: ``run_dir/report/report.md`` and the PNGs next to it.
"""

from __future__ import annotations

import csv
import math
import os
import tempfile
import warnings
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from .gait import LIMBS, N_PROFILE, GaitReport, footfall_bars, froude, stance_mask
from .recording import Recording

HIP_HEIGHT = 1.11  # m
G = 9.81  # m/s^2
DPI = 120

# Reference data: (speed m/s, stride length m).
WARMBLOOD = ((1.53, 1.84), (3.25, 2.52))
THOROUGHBRED_GALLOP = (8.75, 4.39)
STUDY_TOLT = (1.53, 1.61)
WALK_RUN_FROUDE = (0.4, 0.6)
GALLOP_FROUDE = (2.0, 3.0)
HORSE_GROSS_COT = (2.0, 2.5)  # J/(kg m)

LIMB_COLORS = {"LH": "tab:blue", "LF": "tab:orange", "RF": "tab:green", "RH": "tab:red"}

FIGURES = {
    "convergence": "convergence.png",
    "contacts": "contacts.png",
    "footfalls": "footfalls.png",
    "grf": "grf.png",
    "joint_angles": "joint_angles.png",
    "stride_vs_speed": "stride_vs_speed.png",
}


# ------------------------------------------------------------------------- history


def _to_float(text: str) -> float:
    """Parse one csv cell as float; NaN for blanks and non-numbers."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_history(path: str | Path) -> dict[str, np.ndarray]:
    """Read a run's ``history.csv`` into columns.

    Args:
        path: csv file with a header row (generation, evaluations, best, median,
            sigma, wall_s, evals_per_s, best_<term>, ...).

    Returns:
        Dict column name -> float array, shape (G,) for G data rows; blank or
        non-numeric cells are NaN, short rows are padded with NaN. A header-only
        file gives empty arrays; a completely empty file gives an empty dict.
    """
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(fh) if r]
    if not rows:
        return {}
    header = [h.strip() for h in rows[0]]
    data = np.full((len(rows) - 1, len(header)), math.nan)
    for i, row in enumerate(rows[1:]):
        for j, cell in enumerate(row[: len(header)]):
            data[i, j] = _to_float(cell)
    return {name: data[:, j].copy() for j, name in enumerate(header)}


# ------------------------------------------------------------------------- figures


def new_figure(width: float, height: float) -> Figure:
    """A Figure of width x height inches on an Agg canvas."""
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save_figure(fig: Figure, path: str | Path, dpi: int = DPI) -> Path:
    """Save fig as PNG atomically (temp file in the same folder, then rename).

    Readers (a browser, a sync job) never see a half-written file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format="png", dpi=dpi)
        os.chmod(tmp, 0o644)  # mkstemp creates 0600; figures are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _message(ax: Axes, text: str) -> None:
    """Write a centred note in an otherwise empty axes."""
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes)


def _log_if_positive(ax: Axes, values: Sequence[np.ndarray]) -> None:
    """Use a log y axis when all finite values are > 0 (and there are some)."""
    finite = np.concatenate([np.asarray(v, float).ravel() for v in values] or [[]])
    finite = finite[np.isfinite(finite)]
    if finite.size and np.all(finite > 0):
        ax.set_yscale("log")


def _generations(history: Mapping[str, np.ndarray]) -> np.ndarray:
    """Generation axis: the 'generation' column, else 0..G-1."""
    if "generation" in history:
        return np.asarray(history["generation"], float)
    n = max((len(v) for v in history.values()), default=0)
    return np.arange(n, dtype=float)


def plot_convergence(history: Mapping[str, np.ndarray]) -> Figure:
    """Optimiser convergence: best and median cost, and per-term costs of the best.

    Args:
        history: columns as from read_history, each shape (G,). Uses 'best', 'median'
            and every 'best_<term>' column; missing columns are left out. A
            'feedforward_scale' column that changes (a fading run) is drawn dashed on a
            second axis of the cost panel.

    Returns:
        Figure with two panels (total cost; per-term cost), x = generation.
    """
    fig = new_figure(7.0, 6.0)
    ax_cost, ax_terms = fig.subplots(2, 1, sharex=True)
    gen = _generations(history)
    totals = [k for k in ("best", "median") if k in history and len(history[k])]
    for key in totals:
        ax_cost.plot(gen, history[key], label=key, lw=1.5)
    if totals:
        _log_if_positive(ax_cost, [history[k] for k in totals])
        ax_cost.legend()
    else:
        _message(ax_cost, "no cost history yet")
    ax_cost.set_ylabel("cost")
    ax_cost.set_title("CMA-ES convergence")
    scale = np.asarray(history.get("feedforward_scale", []), dtype=float)
    if len(scale) == len(gen) and len(np.unique(scale[np.isfinite(scale)])) > 1:  # a fading run
        ax_scale = ax_cost.twinx()
        ax_scale.step(gen, scale, where="mid", color="0.4", ls="--", lw=1.2)
        ax_scale.set_ylabel("feedforward_scale (dashed)")

    terms = sorted(k for k in history if k.startswith("best_") and len(history[k]))
    for key in terms:
        ax_terms.plot(gen, history[key], label=key[len("best_"):], lw=1.2)
    if terms:
        _log_if_positive(ax_terms, [history[k] for k in terms])
        ax_terms.legend(fontsize="small")
    else:
        _message(ax_terms, "no per-term columns")
    ax_terms.set_ylabel("term of the best")
    ax_terms.set_xlabel("generation")
    ax_terms.xaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in (ax_cost, ax_terms):
        ax.grid(True, alpha=0.3)
    return fig


def plot_footfalls(report: GaitReport, n_cycles: int = 2, average: bool = False) -> Figure:
    """Hildebrand footfall diagram: stance bars per limb over % of the LH gait cycle.

    Rows LH, LF, RF, RH from top to bottom; x from 0 to 100 * n_cycles % of the LH
    stride, starting at the first steady LH touchdown (see gait.footfall_bars).

    Args:
        report: gait analysis of the run.
        n_cycles: LH cycles shown.
        average: False: measured stances; True: idealised from mean phases/duties.
    """
    fig = new_figure(7.0, 3.0)
    ax = fig.subplots()
    bars = footfall_bars(report, n_cycles=n_cycles, average=average)
    for row, limb in enumerate(LIMBS):
        spans = [(100.0 * a, 100.0 * (b - a)) for a, b in bars[limb]]
        ax.broken_barh(spans, (row - 0.35, 0.7), color=LIMB_COLORS[limb])
    if not any(bars.values()):
        _message(ax, "no steady LH strides")
    for c in range(1, n_cycles):
        ax.axvline(100.0 * c, color="0.5", lw=0.8, ls="--")
    ax.set_yticks(range(len(LIMBS)), LIMBS)
    ax.set_ylim(len(LIMBS) - 0.5, -0.5)  # LH on top
    ax.set_xlim(0.0, 100.0 * n_cycles)
    ax.set_xlabel("% of LH gait cycle")
    duty = ", ".join(f"{lb} {_fmt(report.duty_factor.get(lb), '.2f')}" for lb in LIMBS)
    ax.set_title(f"Footfalls: {report.gait} (duty factor {duty})", fontsize="medium")
    return fig


def plot_contacts(recording: Recording, threshold_bw: float = 0.02) -> Figure:
    """Ground contact per limb against time (s) over the whole rollout, with the vertical GRF
    (BW) underneath: readable for any rollout, also irregular ones without strides.

    Stance = vertical GRF above threshold_bw body weights (debounced, gait.stance_mask).
    """
    fz = recording.grf[:, :, 2]
    weight = recording.body_mass * 9.81
    t = recording.time
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    mask = stance_mask(fz, weight, dt, threshold_bw)
    fig = new_figure(7.0, 4.2)
    ax_bar, ax_grf = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [1.0, 1.2]})
    for row, limb in enumerate(LIMBS):
        on = mask[:, row].astype(int)
        edges = np.flatnonzero(np.diff(np.r_[0, on, 0]))
        spans = [(t[a], (t[b - 1] - t[a]) + dt) for a, b in zip(edges[::2], edges[1::2])]
        ax_bar.broken_barh(spans, (row - 0.35, 0.7), color=LIMB_COLORS[limb])
        ax_grf.plot(t, fz[:, row] / weight, color=LIMB_COLORS[limb], lw=1.0, label=limb)
    ax_bar.set_yticks(range(len(LIMBS)), LIMBS)
    ax_bar.set_ylim(len(LIMBS) - 0.5, -0.5)
    ax_bar.set_title("Ground contact per limb", fontsize="medium")
    ax_grf.set_ylabel("vertical GRF (BW)")
    ax_grf.set_xlabel("time (s)")
    ax_grf.legend(ncol=4, fontsize="small", loc="upper right")
    ax_grf.grid(True, alpha=0.3)
    ax_grf.set_xlim(float(t[0]) - dt, float(t[-1]))
    return fig


def _band(ax: Axes, x: np.ndarray, mean: np.ndarray, sd: np.ndarray, color: str,
          label: str) -> None:
    """Mean line with a +/- 1 SD shaded band."""
    ax.plot(x, mean, color=color, lw=1.5, label=label)
    ax.fill_between(x, mean - sd, mean + sd, color=color, alpha=0.2, lw=0)


def plot_grf(report: GaitReport) -> Figure:
    """Vertical and fore-aft GRF per limb, body weights vs % stance, mean +/- 1 SD.

    Uses report.grf_{z,x}_{mean,std}, shape (4, 101), rows in LIMBS order; limbs
    without steady strides (NaN rows) are left out.
    """
    fig = new_figure(7.0, 6.0)
    axes = fig.subplots(2, 1, sharex=True)
    x = np.linspace(0.0, 100.0, N_PROFILE)
    panels = (
        (axes[0], report.grf_z_mean, report.grf_z_std, "vertical GRF (BW)"),
        (axes[1], report.grf_x_mean, report.grf_x_std, "fore-aft GRF (BW)"),
    )
    for ax, mean, sd, ylabel in panels:
        mean, sd = np.asarray(mean, float), np.asarray(sd, float)
        drawn = 0
        for j, limb in enumerate(LIMBS):
            if np.all(np.isfinite(mean[j])):
                n = report.strides.get(limb, 0)
                _band(ax, x, mean[j], np.nan_to_num(sd[j]), LIMB_COLORS[limb],
                      f"{limb} (n={n})")
                drawn += 1
        if drawn:
            ax.legend(fontsize="small", ncol=2)
        else:
            _message(ax, "no steady strides")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[1].axhline(0.0, color="0.3", lw=0.8)
    axes[1].set_xlabel("% stance")
    axes[0].set_title("Ground reaction forces (mean ± 1 SD over steady strides)")
    return fig


# ------------------------------------------------------------------- joint angles


def _body_descends(model: Any, body: int, ancestor: int) -> bool:
    """Whether body is ancestor or lies below it in the kinematic tree."""
    while body > 0:
        if body == ancestor:
            return True
        body = int(model.body_parentid[body])
    return False


def left_limb_joints(model: Any) -> dict[str, list[tuple[str, int]]]:
    """Left-limb hinge joints of a horse model split into fore and hind limbs.

    A joint belongs to the hind limb when its body is at or below the body of
    ``l_hip``; all other ``l_`` hinges are fore-limb joints. Model order is kept
    (proximal to distal).

    Args:
        model: a compiled mujoco.MjModel of a horse_mjcf variant.

    Returns:
        {"fore": [(name, qpos column), ...], "hind": [...]}.
    """
    import mujoco

    hip_body = int(model.jnt_bodyid[model.joint("l_hip").id])
    out: dict[str, list[tuple[str, int]]] = {"fore": [], "hind": []}
    for j in range(model.njnt):
        name = model.joint(j).name
        if not name.startswith("l_") or model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
            continue
        side = "hind" if _body_descends(model, int(model.jnt_bodyid[j]), hip_body) else "fore"
        out[side].append((name, int(model.jnt_qposadr[j])))
    return out


def steady_lh_bounds(report: GaitReport) -> np.ndarray:
    """LH touchdown times inside the steady window, s, shape (k + 1,) for k strides."""
    t0, t1 = report.steady_window
    lh = np.asarray(report.touchdowns["LH"], dtype=float)
    return lh[(lh >= t0 - 1e-9) & (lh <= t1 + 1e-9)]


def stride_normalised(
    time: np.ndarray, signal: np.ndarray, bounds: np.ndarray, n_points: int = N_PROFILE
) -> np.ndarray:
    """Signal over each stride [bounds[i], bounds[i+1]] resampled to n_points.

    Args:
        time: sample times, s, shape (T,).
        signal: one signal, any unit, shape (T,).
        bounds: stride boundaries (touchdowns), s, shape (k + 1,); strides not fully
            inside [time[0], time[-1]] are dropped.
        n_points: samples per stride, 0..100 % gait cycle.

    Returns:
        Resampled strides, shape (k', n_points), linear interpolation.
    """
    b = np.asarray(bounds, dtype=float)
    a, e = b[:-1], b[1:]
    keep = (a >= time[0]) & (e <= time[-1])
    a, e = a[keep], e[keep]
    s = np.linspace(0.0, 1.0, n_points)
    grid = a[:, None] + s[None, :] * (e - a)[:, None]
    return np.interp(grid, time, signal).reshape(-1, n_points)


def plot_joint_angles(recording: Recording, report: GaitReport) -> Figure:
    """Left fore and hind joint angles (deg) vs % LH gait cycle, mean +/- 1 SD.

    Each steady LH stride (touchdown to touchdown) is resampled to 101 points; the
    same LH cycle is used for the fore limb so both panels share one time base.

    Args:
        recording: the rollout; qpos (T, nq) in rad for hinges, time (T,) s.
        report: its gait analysis (steady LH touchdowns define the strides).
    """
    import horse_mjcf

    model = horse_mjcf.load(recording.variant)
    qpos = np.asarray(recording.qpos, float)
    if qpos.ndim != 2 or qpos.shape[1] != model.nq:
        raise ValueError(f"qpos shape {qpos.shape} does not match nq={model.nq}")
    time = np.asarray(recording.time, float)
    bounds = steady_lh_bounds(report)
    joints = left_limb_joints(model)
    x = np.linspace(0.0, 100.0, N_PROFILE)
    colors = [f"C{i}" for i in range(10)]

    n_strides = stride_normalised(time, time, bounds).shape[0]
    fig = new_figure(7.0, 6.0)
    axes = fig.subplots(2, 1, sharex=True)
    for ax, side in zip(axes, ("fore", "hind")):
        for (name, col), color in zip(joints[side], colors):
            cycles = np.degrees(stride_normalised(time, qpos[:, col], bounds))
            if n_strides:
                _band(ax, x, cycles.mean(axis=0), cycles.std(axis=0), color, name)
        if n_strides:
            ax.legend(fontsize="small", ncol=4)
        else:
            _message(ax, "no steady LH strides in the recording")
        ax.set_ylabel(f"left {side} limb angle (deg)")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("% of LH gait cycle")
    axes[0].set_title(f"Joint angles, mean ± 1 SD over {n_strides} LH strides")
    return fig


# ---------------------------------------------------------- reference comparisons


def speed_at_froude(fr: float, hip_height: float = HIP_HEIGHT) -> float:
    """Speed (m/s) with Froude number fr = v^2 / (g h) for hip height h (m)."""
    return math.sqrt(fr * G * hip_height)


def reference_stride_length(speed: float) -> tuple[float, bool]:
    """Warmblood stride length at a speed by linear interpolation.

    Line through 1.84 m @ 1.53 m/s and 2.52 m @ 3.25 m/s, extended as the same line
    outside that range.

    Args:
        speed: forward speed, m/s.

    Returns:
        (stride length, m; True when extrapolated outside 1.53-3.25 m/s). NaN for a
        non-finite speed.
    """
    (v0, s0), (v1, s1) = WARMBLOOD
    if not math.isfinite(speed):
        return math.nan, False
    value = s0 + (s1 - s0) * (speed - v0) / (v1 - v0)
    return float(value), not (v0 <= speed <= v1)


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


def _number(value: Any) -> float:
    """value as float; NaN for None, non-numbers and non-finite values."""
    try:
        out = float(np.asarray(value, dtype=float).reshape(()))
    except (TypeError, ValueError):
        return math.nan
    return out if math.isfinite(out) else math.nan


def run_point(metrics: Mapping[str, Any], report: GaitReport | None = None
              ) -> tuple[float, float]:
    """(speed m/s, stride length m) of the run for the reference comparisons.

    Prefers the gait report's steady-window speed (the window its stride length is
    measured over), falling back to metrics["mean_speed"]; stride length from the
    gait report, else metrics["stride_length"]. NaN where unknown.
    """
    speed = _number(report.mean_speed) if report is not None else math.nan
    if not math.isfinite(speed):
        speed = _number(metrics.get("mean_speed"))
    stride = _number(report.stride_length) if report is not None else math.nan
    if not math.isfinite(stride):
        stride = _number(metrics.get("stride_length"))
    return speed, stride


def plot_stride_vs_speed(metrics: Mapping[str, Any], hip_height: float = HIP_HEIGHT
                         ) -> Figure:
    """The run's (speed, stride length) against horse reference points.

    Args:
        metrics: uses "mean_speed" and "stride_length" (m/s, m); missing values leave
            the run point out. write_report fills them from the gait report.
        hip_height: hip height for the Froude bands, m.

    Returns:
        Figure: warmblood points with their line (dashed where extrapolated),
        thoroughbred gallop, the study's tölt, the run; walk-run (Froude 0.4-0.6) and
        gallop (Froude 2-3) bands shaded on the speed axis.
    """
    speed, stride = run_point(metrics)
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
    if math.isfinite(speed) and math.isfinite(stride):
        ax.plot(speed, stride, "*", color="tab:red", ms=14, label="this run")
    else:
        ax.text(0.02, 0.95, "run point unavailable", transform=ax.transAxes, va="top")
    ax.set_xlim(0.0, v_max)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("stride length (m)")
    ax.set_title("Stride length vs speed")
    ax.legend(fontsize="small", loc="lower right")
    ax.grid(True, alpha=0.3)
    return fig


# ------------------------------------------------------------------------ markdown


def _fmt(value: Any, spec: str = ".3g", unit: str = "") -> str:
    """Format a metric for markdown; 'n/a' for missing or non-finite numbers."""
    if value is None:
        return "n/a"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    number = _number(value)
    if not math.isfinite(number):
        return "n/a"
    return f"{number:{spec}}" + (f" {unit}" if unit else "")


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    """Markdown table lines."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def _metrics_rows(metrics: Mapping[str, Any], report: GaitReport | None,
                  froude_number: float) -> list[list[str]]:
    """Rows (quantity, value) of the metrics table."""
    g = report
    rows = [
        ["mean speed (whole run)", _fmt(metrics.get("mean_speed"), ".3f", "m/s")],
        ["target speed", _fmt(metrics.get("target_speed"), ".3f", "m/s")],
        ["steady-window speed", _fmt(g.mean_speed if g else None, ".3f", "m/s")],
        ["stride length", _fmt(g.stride_length if g else metrics.get("stride_length"),
                               ".3f", "m")],
        ["stride frequency", _fmt(g.stride_frequency if g else
                                  metrics.get("stride_frequency"), ".3f", "Hz")],
    ]
    for limb in LIMBS:
        duty = g.duty_factor.get(limb) if g else None
        n = g.strides.get(limb, 0) if g else None
        rows.append([f"duty factor {limb}", _fmt(duty, ".3f")
                     + (f" (n={n})" if n is not None else "")])
    rows += [
        ["gait class", g.gait if g else _fmt(metrics.get("gait"))],
        ["MCOT", _fmt(metrics.get("mcot"), ".3f", "J/(kg m)")],
        ["Froude number", _fmt(froude_number, ".3f")],
        ["time simulated", _fmt(metrics.get("time_simulated"), ".2f", "s")],
        ["fell", _fmt(metrics.get("fell"))],
        ["cost", _fmt(metrics.get("cost"), ".5g")],
    ]
    return rows


def _comparison_lines(speed: float, stride: float, froude_number: float,
                      mcot: float, hip_height: float) -> list[str]:
    """Markdown lines of the reference-comparison section."""
    ref, extrapolated = reference_stride_length(speed)
    ref_note = " (extrapolated)" if extrapolated else ""
    tolt_v, tolt_s = STUDY_TOLT
    rows = [
        [f"warmblood, linear in speed{ref_note}", _fmt(speed, ".2f"), _fmt(ref, ".2f"),
         _fmt(stride, ".2f"), _fmt(percent_difference(stride, ref), "+.1f")],
        ["study feedback tölt", _fmt(tolt_v, ".2f"), _fmt(tolt_s, ".2f"),
         _fmt(stride, ".2f"), _fmt(percent_difference(stride, tolt_s), "+.1f")],
    ]
    lines = ["## Comparison with horse data", ""]
    lines += _table(["reference", "speed (m/s)", "reference stride (m)",
                     "run stride (m)", "difference (%)"], rows)
    (v0, s0), (v1, s1) = WARMBLOOD
    lines += ["", f"- Warmblood reference: straight line through {s0} m @ {v0} m/s and "
              f"{s1} m @ {v1} m/s, evaluated at the run's steady-window speed."]
    if extrapolated:
        lines.append(f"- Note: {_fmt(speed, '.2f')} m/s lies outside {v0}-{v1} m/s; "
                     "the reference value is extrapolated and only indicative.")
    lines.append(f"- The study's feedback tölt was {tolt_s} m at {tolt_v} m/s "
                 f"(12.5 % short of the warmblood {s0} m).")
    lo, hi = (speed_at_froude(f, hip_height) for f in WALK_RUN_FROUDE)
    lines.append(
        f"- Froude {_fmt(froude_number, '.3f')} is "
        f"**{band_position(froude_number, WALK_RUN_FROUDE)}** the walk-run band "
        f"{WALK_RUN_FROUDE[0]}-{WALK_RUN_FROUDE[1]} ({lo:.2f}-{hi:.2f} m/s for hip "
        f"height {hip_height} m); gallop transition: "
        f"{band_position(froude_number, GALLOP_FROUDE)} Froude "
        f"{GALLOP_FROUDE[0]:g}-{GALLOP_FROUDE[1]:g}.")
    c0, c1 = HORSE_GROSS_COT
    lines.append(f"- MCOT {_fmt(mcot, '.2f', 'J/(kg m)')} is "
                 f"{band_position(mcot, HORSE_GROSS_COT)} the horse gross cost of "
                 f"transport of about {c0}-{c1} J/(kg m) near preferred speeds.")
    return lines


def _write_text(path: Path, text: str) -> None:
    """Write text atomically (temp file, then rename)."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


# ---------------------------------------------------------------------- the report


def _figure_jobs(recording: Recording | None, report: GaitReport | None,
                 metrics: Mapping[str, Any], history_path: Path, hip_height: float
                 ) -> dict[str, Callable[[], Figure] | str]:
    """Per figure key: a callable making the figure, or the reason it is skipped."""
    has_strides = report is not None and sum(report.strides.values()) > 0
    no_gait = "no gait report" if report is None else "the gait report has no strides"
    jobs: dict[str, Callable[[], Figure] | str] = {}
    if history_path.is_file():
        jobs["convergence"] = lambda: plot_convergence(read_history(history_path))
    else:
        jobs["convergence"] = f"no history file at {history_path}"
    jobs["contacts"] = (lambda: plot_contacts(recording)) if recording is not None else "no recording"
    jobs["footfalls"] = (lambda: plot_footfalls(report)) if has_strides else no_gait
    jobs["grf"] = (lambda: plot_grf(report)) if has_strides else no_gait
    if recording is None:
        jobs["joint_angles"] = "no recording"
    elif not has_strides:
        jobs["joint_angles"] = no_gait
    else:
        jobs["joint_angles"] = lambda: plot_joint_angles(recording, report)
    jobs["stride_vs_speed"] = lambda: plot_stride_vs_speed(metrics, hip_height)
    return jobs


_TITLES = {
    "convergence": "Convergence",
    "contacts": "Ground contact over time",
    "footfalls": "Footfall diagram",
    "grf": "Ground reaction forces",
    "joint_angles": "Joint angles",
    "stride_vs_speed": "Stride length vs speed",
}


def _make_figures(jobs: Mapping[str, Callable[[], Figure] | str], out_dir: Path
                  ) -> list[str]:
    """Render and save each figure; markdown lines linking figures or giving notes.

    A figure that raises is reported in the markdown (and warned about) instead of
    aborting the whole report, which usually runs at the end of a long optimisation.
    Stale PNGs of skipped figures are removed so the folder matches report.md.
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
            lines += [f"### {_TITLES[key]}", "", f"![{_TITLES[key]}]({path.name})", ""]
        else:
            path.unlink(missing_ok=True)
            lines += [f"### {_TITLES[key]}", "", f"_Skipped: {note}._", ""]
    return lines


def write_report(
    run_dir: str | Path,
    recording: Recording | None,
    gait_report: GaitReport | None,
    metrics: Mapping[str, Any],
    history_path: str | Path | None = None,
    hip_height: float = HIP_HEIGHT,
) -> Path:
    """Write ``run_dir/report/report.md`` and its PNG figures.

    Args:
        run_dir: the run folder.
        recording: the best rollout, or None (joint-angle figure skipped).
        gait_report: its gait analysis, or None (footfall, GRF and joint-angle figures
            skipped; also skipped when it has zero steady strides).
        metrics: run metrics; keys used: mean_speed (m/s), target_speed (m/s),
            mcot (J/(kg m)), time_simulated (s), fell (bool), cost; optional
            stride_length (m), stride_frequency (Hz), gait, froude. Missing -> "n/a".
        history_path: optimiser history csv; default ``run_dir/history.csv``.
        hip_height: hip height for the Froude number, m.

    Returns:
        Path of report.md.
    """
    run_dir = Path(run_dir)
    out_dir = run_dir / "report"
    out_dir.mkdir(parents=True, exist_ok=True)
    history_path = Path(history_path) if history_path else run_dir / "history.csv"

    speed, stride = run_point(metrics, gait_report)
    point = {**metrics, "mean_speed": speed, "stride_length": stride}
    froude_number = froude(speed, hip_height) if math.isfinite(speed) else _number(
        metrics.get("froude"))

    lines = [f"# Run report: {run_dir.resolve().name}", ""]
    if recording is not None:
        lines += [f"Model variant {recording.variant}, body mass "
                  f"{_fmt(recording.body_mass, '.0f', 'kg')}.", ""]
    lines += ["## Metrics", ""]
    lines += _table(["quantity", "value"], _metrics_rows(metrics, gait_report,
                                                         froude_number))
    steady = gait_report is not None and math.isfinite(_number(gait_report.mean_speed))
    lines += ["", f"Froude number v²/(g h) with h = {hip_height} m and v the "
              f"{'steady-window' if steady else 'whole-run mean'} speed.", ""]
    lines += _comparison_lines(speed, stride, froude_number,
                               _number(metrics.get("mcot")), hip_height) + [""]
    jobs = _figure_jobs(recording, gait_report, point, history_path, hip_height)
    lines += _make_figures(jobs, out_dir)

    path = out_dir / "report.md"
    _write_text(path, "\n".join(lines).rstrip() + "\n")
    return path
