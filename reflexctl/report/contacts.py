"""Ground contact of a rollout: steady strides, contact events the stride averages would hide, and
the footfall, ground-contact and GRF figures.

Stance is what the gait analysis counts (``reflexctl.gait.stance_mask``: vertical GRF above
``threshold_bw`` body weights, runs under 30 ms debounced away). Raw contact is the same
threshold without the debouncing. Events, per steady stride of a limb (``contact_events``):

- **touchdown transient**: a vertical-GRF peak within ``TRANSIENT_TIME`` s of touchdown from which
  the force falls by at least ``TRANSIENT_DROP_BW`` BW within the next ``TRANSIENT_TIME`` s;
- **contact lost in stance**: a raw gap inside the stance (the hoof bounced off and landed again);
- **re-contact after lift-off**: a raw contact in the swing, between lift-off and the next
  touchdown (a toe dragging or tapping), too short to count as a stance.

One body weight (BW) = ``recording.body_mass * 9.81`` N. Limbs in LIMBS order (LH, LF, RF, RH).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..gait import G, LIMBS, N_PROFILE, GaitReport, footfall_bars, limb_strides, stance_mask, steady_strides
from ..recording import Recording
from .figures import LIMB_COLORS, band, fmt, message, new_figure

SKIP_TIME = 2.0  # s, the start-up time gait.analyze skips by default (its steady-stride rule)
THRESHOLD_BW = 0.02  # contact threshold of the gait analysis, BW
TRANSIENT_TIME = 0.04  # s
TRANSIENT_DROP_BW = 0.05  # BW
AFTER_LIFTOFF = 30.0  # % of stance shown after lift-off in the GRF figure
CONTACT_STRIDES = 3  # LH strides shown by the ground-contact figure
CONTACT_WINDOW = 5.0  # s shown by the ground-contact figure of a run without strides


@dataclass(frozen=True)
class LimbContacts:
    """Contact events of one limb's k steady strides.

    Attributes:
        strides: touchdown, lift-off, next touchdown, s, shape (k, 3).
        transient: (time after touchdown s, peak BW) of each stride's touchdown transient, NaN
            rows where it has none, shape (k, 2).
        gaps: raw losses of contact inside each stance, shape (k,), int.
        recontacts: per stride, (time after lift-off s, peak BW) of each raw contact in its
            swing, shape (n_i, 2).
    """

    strides: np.ndarray
    transient: np.ndarray
    gaps: np.ndarray
    recontacts: list[np.ndarray]

    @property
    def n(self) -> int:
        return int(self.strides.shape[0])

    @property
    def n_transients(self) -> int:
        return int(np.isfinite(self.transient[:, 0]).sum())

    @property
    def n_recontacts(self) -> int:
        return int(sum(len(r) for r in self.recontacts))

    @property
    def n_recontact_strides(self) -> int:
        return int(sum(len(r) > 0 for r in self.recontacts))


def body_weight(recording: Recording) -> float:
    """One body weight, N."""
    return float(recording.body_mass * G)


def report_strides(report: GaitReport, skip_time: float = SKIP_TIME) -> dict[str, np.ndarray]:
    """The steady strides of each limb behind a gait report (touchdown, lift-off, next touchdown,
    s, shape (k, 3)): its touchdowns and lift-offs under the gait analysis' steady-stride rule."""
    return {limb: steady_strides(limb_strides(report.touchdowns[limb], report.liftoffs[limb]), skip_time)
            for limb in LIMBS}


def _runs(x: np.ndarray) -> np.ndarray:
    """(start, end exclusive) index pairs of the True runs of a 1-D bool array, shape (r, 2)."""
    edges = np.flatnonzero(np.diff(np.r_[0, x.astype(np.int8), 0]))
    return edges.reshape(-1, 2)


def _transient(t: np.ndarray, f: np.ndarray) -> tuple[float, float]:
    """(time s, peak BW) of a touchdown transient in one stance (t from touchdown, f in BW), or
    NaNs."""
    head = np.flatnonzero(t <= TRANSIENT_TIME + 1e-9)
    if not head.size:
        return math.nan, math.nan
    p = int(head[np.argmax(f[head])])
    after = np.flatnonzero((t > t[p]) & (t <= t[p] + TRANSIENT_TIME + 1e-9))
    if after.size and f[p] - f[after].min() >= TRANSIENT_DROP_BW:
        return float(t[p]), float(f[p])
    return math.nan, math.nan


def contact_events(recording: Recording, strides: np.ndarray, limb: str,
                   threshold_bw: float = THRESHOLD_BW) -> LimbContacts:
    """Touchdown transients, contact lost in stance and re-contacts after lift-off of one limb's
    strides (see the module docstring).

    Args:
        recording: the rollout (time (T,) s, grf (T, 4, 3) N).
        strides: that limb's strides, s, shape (k, 3) as from report_strides.
        limb: one of LIMBS.
        threshold_bw: raw contact threshold, BW.
    """
    j = LIMBS.index(limb)
    time = np.asarray(recording.time, float)
    fz = np.asarray(recording.grf[:, j, 2], float) / body_weight(recording)
    raw = fz > threshold_bw
    transient = np.full((len(strides), 2), math.nan)
    gaps = np.zeros(len(strides), dtype=int)
    recontacts = []
    for k, (td, lo, nxt) in enumerate(strides):
        i0, i1, i2 = np.searchsorted(time, (td - 1e-9, lo - 1e-9, nxt - 1e-9))
        transient[k] = _transient(time[i0:i1] - td, fz[i0:i1])
        gaps[k] = len(_runs(~raw[i0:i1]))
        runs = _runs(raw[i1:i2]) + i1
        recontacts.append(np.array([(time[a] - lo, fz[a:b].max()) for a, b in runs]).reshape(-1, 2))
    return LimbContacts(np.asarray(strides, float).reshape(-1, 3), transient, gaps, recontacts)


def all_contact_events(recording: Recording, report: GaitReport) -> dict[str, LimbContacts]:
    """contact_events of every limb's steady strides."""
    strides = report_strides(report)
    return {limb: contact_events(recording, strides[limb], limb) for limb in LIMBS}


def contact_time_fraction(recording: Recording, threshold_bw: float = THRESHOLD_BW) -> dict[str, float]:
    """Fraction of the recording each hoof is in stance (debounced, as the gait analysis)."""
    mask = stance_mask(recording.grf[:, :, 2], body_weight(recording), _dt(recording), threshold_bw)
    return {limb: float(mask[:, j].mean()) if len(mask) else math.nan for j, limb in enumerate(LIMBS)}


def _dt(recording: Recording) -> float:
    t = np.asarray(recording.time, float)
    return float(np.median(np.diff(t))) if len(t) > 1 else 1.0


# ----------------------------------------------------------------------- figures


def plot_footfalls(report: GaitReport, n_cycles: int = 2, average: bool = False) -> Figure:
    """Hildebrand footfall diagram: stance bars per limb over % of the LH gait cycle.

    Rows LH, LF, RF, RH from top to bottom; x from 0 to 100 * n_cycles % of the LH stride,
    starting at the first steady LH touchdown (see gait.footfall_bars).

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
        message(ax, "no steady LH strides")
    for c in range(1, n_cycles):
        ax.axvline(100.0 * c, color="0.5", lw=0.8, ls="--")
    ax.set_yticks(range(len(LIMBS)), LIMBS)
    ax.set_ylim(len(LIMBS) - 0.5, -0.5)  # LH on top
    ax.set_xlim(0.0, 100.0 * n_cycles)
    ax.set_xlabel("% of LH gait cycle")
    duty = ", ".join(f"{lb} {fmt(report.duty_factor.get(lb), '.2f')}" for lb in LIMBS)
    ax.set_title(f"Footfalls: {report.gait} (duty factor {duty})", fontsize="medium")
    return fig


def contact_window(recording: Recording, report: GaitReport | None, n_strides: int = CONTACT_STRIDES,
                   seconds: float = CONTACT_WINDOW) -> tuple[float, float]:
    """(t0, t1) s shown by plot_contacts: n_strides LH strides from the first steady LH
    touchdown, or, without steady LH strides, the first ``seconds`` s of the recording."""
    time = np.asarray(recording.time, float)
    strides = report_strides(report)["LH"] if report is not None else np.empty((0, 3))
    if len(strides):
        k = min(n_strides, len(strides)) - 1
        return float(strides[0, 0]), float(strides[k, 2])
    return float(time[0]), float(min(time[-1], time[0] + seconds))


def plot_contacts(recording: Recording, report: GaitReport | None = None,
                  threshold_bw: float = THRESHOLD_BW, n_strides: int = CONTACT_STRIDES,
                  seconds: float = CONTACT_WINDOW) -> Figure:
    """Ground contact over a few strides (contact_window): a footfall diagram against time (one
    bar row per limb, LH on top), then one panel per limb with its vertical GRF (BW), its
    stances shaded and raw contacts outside them marked. Left and right never share a panel, so
    a symmetric gait hides nothing. The whole rollout is in the rerun replay (plots/contact).

    Stance = vertical GRF above threshold_bw body weights, debounced (gait.stance_mask).
    """
    fz = np.asarray(recording.grf[:, :, 2], float) / body_weight(recording)
    t = np.asarray(recording.time, float)
    dt = _dt(recording)
    mask = stance_mask(fz, 1.0, dt, threshold_bw)
    t0, t1 = contact_window(recording, report, n_strides, seconds)
    start = max(float(t[0]), t0 - 0.03 * (t1 - t0))  # a little before the first touchdown
    inside = (t >= start - 1e-9) & (t <= t1 + 1e-9)
    fig = new_figure(8.0, 7.0)
    axes = fig.subplots(1 + len(LIMBS), 1, sharex=True, gridspec_kw={"height_ratios": [1.4] + [1.0] * len(LIMBS)})
    ax_bar = axes[0]
    top = max(float(fz[inside].max()) if inside.any() else 0.0, threshold_bw) * 1.1
    for row, limb in enumerate(LIMBS):
        runs = _runs(mask[:, row])
        spans = [(t[a], t[b - 1] - t[a] + dt) for a, b in runs]
        ax_bar.broken_barh(spans, (row - 0.35, 0.7), color=LIMB_COLORS[limb])
        ax = axes[1 + row]
        for a, b in spans:
            ax.axvspan(a, a + b, color=LIMB_COLORS[limb], alpha=0.15, lw=0)
        ax.plot(t[inside], fz[inside, row], color=LIMB_COLORS[limb], lw=1.2)
        outside = (fz[:, row] > threshold_bw) & ~mask[:, row] & inside
        if outside.any():
            ax.plot(t[outside], fz[outside, row], "x", color="black", ms=4)
        ax.set_ylim(0.0, top)
        ax.set_ylabel(f"{limb}\nGRF (BW)")
        ax.grid(True, alpha=0.3)
    ax_bar.set_yticks(range(len(LIMBS)), LIMBS)
    ax_bar.set_ylim(len(LIMBS) - 0.5, -0.5)
    n_lh = len(report_strides(report)["LH"]) if report is not None else 0
    what = f"{min(n_strides, n_lh)} LH strides" if n_lh else f"no steady strides: the first {t1 - t0:.0f} s"
    ax_bar.set_title(f"Ground contact, {t0:.2f}-{t1:.2f} s ({what}); the whole rollout: reflexctl replay",
                     fontsize="medium")
    handles = [Patch(color="0.5", alpha=0.3, label="stance (gait analysis)"),
               Line2D([], [], color="0.3", lw=1.2, label="vertical GRF"),
               Line2D([], [], ls="", marker="x", color="black", ms=4,
                      label=f"contact outside a stance (> {threshold_bw:g} BW)")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize="small")
    axes[-1].set_xlabel("time (s)")
    axes[-1].set_xlim(start, t1)
    return fig


def _stride_trace(time: np.ndarray, force: np.ndarray, stride: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One stride's force samples against % of its stance, from touchdown to AFTER_LIFTOFF % past
    lift-off (or the next touchdown, if sooner)."""
    td, lo, nxt = stride
    stance = lo - td
    end = min(nxt, lo + AFTER_LIFTOFF / 100.0 * stance)
    i0, i1 = np.searchsorted(time, (td - 1e-9, end + 1e-9))
    return 100.0 * (time[i0:i1] - td) / stance, force[i0:i1]


def stance_mean_sd(time: np.ndarray, force: np.ndarray, strides: np.ndarray, n_points: int = N_PROFILE
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Mean and SD over strides of a force resampled to 0..100 % of each stance, shape (n_points,)
    each (as gait.stance_profiles); NaN without strides."""
    if not len(strides):
        return np.full(n_points, math.nan), np.full(n_points, math.nan)
    s = np.linspace(0.0, 1.0, n_points)
    grid = strides[:, :1] + s[None, :] * (strides[:, 1:2] - strides[:, :1])
    profiles = np.interp(grid, time, force).reshape(-1, n_points)
    return profiles.mean(axis=0), profiles.std(axis=0)


def plot_grf(recording: Recording, report: GaitReport) -> Figure:
    """GRF per limb (columns LH, LF, RF, RH) over % stance, BW: vertical (top row) and fore-aft
    (bottom row, + forward).

    Each panel: every steady stride's samples (thin grey, from touchdown to AFTER_LIFTOFF % of the
    stance past lift-off, that part shaded), the mean +/- 1 SD over the strides of the stance
    resampled to 0..100 %, and in the vertical row the touchdown transients (black triangles) and
    re-contacts after lift-off (red crosses; those later than the shaded part are counted in the
    title only). Definitions in the module docstring.
    """
    time = np.asarray(recording.time, float)
    weight = body_weight(recording)
    events = all_contact_events(recording, report)
    fig = new_figure(11.0, 6.0)
    axes = fig.subplots(2, len(LIMBS), sharex=True, sharey="row", squeeze=False)
    x = np.linspace(0.0, 100.0, N_PROFILE)
    for col, limb in enumerate(LIMBS):
        ev = events[limb]
        for row, comp in enumerate((2, 0)):
            ax = axes[row, col]
            force = np.asarray(recording.grf[:, col, comp], float) / weight
            ax.axvspan(100.0, 100.0 + AFTER_LIFTOFF, color="0.93", lw=0)
            for k, stride in enumerate(ev.strides):
                ax.plot(*_stride_trace(time, force, stride), color="0.55", lw=0.5, alpha=0.6,
                        label="each stride" if k == 0 else None)
            if ev.n:
                mean, sd = stance_mean_sd(time, force, ev.strides)
                band(ax, x, mean, sd, LIMB_COLORS[limb], "mean ± 1 SD")
            else:
                message(ax, "no steady strides")
            ax.grid(True, alpha=0.3)
            if comp == 0:
                ax.axhline(0.0, color="0.3", lw=0.8)
                continue
            stance = ev.strides[:, 1] - ev.strides[:, 0]
            pct = 100.0 * ev.transient[:, 0] / np.where(stance > 0, stance, np.nan)
            if ev.n_transients:
                ax.plot(pct, ev.transient[:, 1], "v", color="black", ms=5, label="touchdown transient")
            re = [(100.0 + 100.0 * r[:, 0] / s, r[:, 1]) for r, s in zip(ev.recontacts, stance) if len(r)]
            if re:
                rx, ry = np.concatenate([a for a, _ in re]), np.concatenate([b for _, b in re])
                shown = rx <= 100.0 + AFTER_LIFTOFF
                ax.plot(rx[shown], ry[shown], "x", color="tab:red", ms=5, label="re-contact after lift-off")
            ax.set_title(f"{limb}: n={ev.n}, {ev.n_transients} touchdown transients,\n"
                         f"{ev.n_recontacts} re-contacts after lift-off in {ev.n_recontact_strides} strides",
                         fontsize="small")
    axes[0, 0].set_ylabel("vertical GRF (BW)")
    axes[1, 0].set_ylabel("fore-aft GRF (BW, + forward)")
    for ax in axes[1]:
        ax.set_xlabel("% stance (shaded: after lift-off)")
    axes[1, 0].set_xlim(-3.0, 100.0 + AFTER_LIFTOFF)
    handles = {}
    for ax in axes[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncol=len(handles),
               fontsize="small")
    fig.suptitle("Ground reaction forces over steady strides", fontsize="medium")
    return fig
