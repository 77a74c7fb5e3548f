"""The optimiser's history: reading history.csv, the best so far, the weighted cost terms, and the
convergence figure.

history.csv has a row per generation: generation, evaluations, best and median cost of the
generation (and ``mean``, the cost of the search mean, with optimizer.evaluate_mean), sigma,
``best_<term>`` (each cost term of the generation's best, unweighted), ``best_mean_speed`` (m/s),
``best_time_simulated`` (s), feedforward_scale, wall_s, evals_per_s. A run's cost is the sum of
``measures.weights[term] x term`` (``reflexctl.costs.combine``), so the weights come from the
run's campaign.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from .. import results
from ..runfolder import RUN_CAMPAIGNS
from .figures import legend_outside, log_if_positive, message, new_figure

LINE_STYLES = ("-", "--", "-.", ":")  # of the cost terms, in turn
#: history columns of the generation's best that are measures, not cost terms: (column, label, unit)
MEASURES = (("best_mean_speed", "mean speed", "m/s"), ("best_time_simulated", "time simulated", "s"))


def _to_float(text: str) -> float:
    """Parse one csv cell as float; NaN for blanks and non-numbers."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_history(path: str | Path) -> dict[str, np.ndarray]:
    """Read a run's ``history.csv`` into columns.

    Args:
        path: csv file with a header row (generation, evaluations, best, median, sigma, wall_s,
            evals_per_s, best_<term>, ...).

    Returns:
        Dict column name -> float array, shape (G,) for G data rows; blank or non-numeric cells
        are NaN, short rows are padded with NaN. A header-only file gives empty arrays; a
        completely empty file gives an empty dict.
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


def run_measures(run_dir: str | Path) -> dict[str, Any]:
    """The ``measures`` section of a run folder's campaign (best_campaign.yaml, else campaign.yaml,
    read as plain YAML so that an old campaign with retired keys still gives its weights); {} when
    the folder has neither or the file has no such mapping."""
    for name in RUN_CAMPAIGNS:
        path = Path(run_dir) / name
        if path.is_file():
            doc = results.read_yaml(path)
            measures = doc.get("measures") if isinstance(doc, dict) else None
            return dict(measures) if isinstance(measures, dict) else {}
    return {}


def campaign_weights(run_dir: str | Path) -> dict[str, float] | None:
    """``measures.weights`` of a run folder's campaign (term -> weight), None when unknown."""
    weights = run_measures(run_dir).get("weights")
    if not isinstance(weights, dict):
        return None
    return {str(k): float(v) for k, v in weights.items() if isinstance(v, (int, float))}


def _generations(history: Mapping[str, np.ndarray]) -> np.ndarray:
    """Generation axis: the 'generation' column, else 0..G-1."""
    if "generation" in history:
        return np.asarray(history["generation"], float)
    n = max((len(v) for v in history.values()), default=0)
    return np.arange(n, dtype=float)


def best_so_far(best: np.ndarray, scale: np.ndarray | None = None) -> np.ndarray:
    """Running minimum of the generation best costs, shape (G,); NaN cells are skipped (NaN until
    the first finite one).

    A fading run changes controller.feedforward_scale, and with it the cost: where ``scale``
    (shape (G,)) changes, the running minimum starts again, since costs at two scales do not
    compare.
    """
    best = np.asarray(best, dtype=float)
    out = np.full(best.shape, math.nan)
    current, last_scale = math.inf, None
    for g, value in enumerate(best):
        s = None if scale is None or len(scale) != len(best) else float(scale[g])
        if s is not None and last_scale is not None and s != last_scale and math.isfinite(s):
            current = math.inf
        if s is not None and math.isfinite(s):
            last_scale = s
        if math.isfinite(value):
            current = min(current, value)
        out[g] = current if math.isfinite(current) else math.nan
    return out


def weighted_terms(history: Mapping[str, np.ndarray], weights: Mapping[str, float]
                   ) -> tuple[dict[str, np.ndarray], list[str]]:
    """Each cost term of the generation's best as it entered the cost: weight x best_<term>.

    Returns:
        ({term: (G,) array} for every term with a non-zero weight and a best_<term> column, in
        the weights' order; the terms with a non-zero weight but no column).
    """
    out, missing = {}, []
    for term, w in weights.items():
        if float(w) == 0.0:
            continue
        column = history.get(f"best_{term}")
        if column is None or not len(column):
            missing.append(term)
        else:
            out[term] = float(w) * np.asarray(column, dtype=float)
    return out, missing


def _term_color(term: str) -> str:
    """A fixed colour per cost term (the same term has the same colour in every report)."""
    names = results.TERM_NAMES
    i = names.index(term) if term in names else len(names) + sum(map(ord, term))
    return f"tab:{('blue orange green red purple brown pink gray olive cyan').split()[i % 10]}"


def _is_fading(history: Mapping[str, np.ndarray], n: int) -> np.ndarray | None:
    """The feedforward_scale column when it changes over the run (a fading run), else None."""
    scale = np.asarray(history.get("feedforward_scale", []), dtype=float)
    if len(scale) == n and len(np.unique(scale[np.isfinite(scale)])) > 1:
        return scale
    return None


def plot_convergence(history: Mapping[str, np.ndarray], weights: Mapping[str, float] | None = None,
                     target_speed: float | None = None) -> Figure:
    """Optimiser convergence against generation.

    Panels, top to bottom:

    1. cost: the best so far (black step line, its final value marked), each generation's best
       and median (markers; also the cost of the search mean when history has a ``mean``
       column). Log scale when every value is positive. A fading run's feedforward_scale is
       drawn dashed on a second axis, and the best so far restarts at each of its steps.
    2. the cost terms of each generation's best, each multiplied by its weight (what the
       optimiser summed); only terms with a non-zero weight; distinct colours and, in turn,
       solid, dashed, dash-dot and dotted lines, so that two terms that coincide both show. Without ``weights`` every
       best_<term> column is drawn unweighted, and the panel says so.
    3. measures of each generation's best that are not costs: mean speed (m/s, with the target
       speed dashed) and time simulated (s, second axis). Left out when history has neither.

    Args:
        history: columns as from read_history, each shape (G,); missing columns are left out.
        weights: the campaign's measures.weights (term -> weight), or None.
        target_speed: the campaign's target speed, m/s, or None.

    Returns:
        The figure; legends sit to the right of their panels.
    """
    gen = _generations(history)
    measures = [m for m in MEASURES if len(history.get(m[0], []))]
    fig = new_figure(8.0, 7.5 if measures else 5.8)
    ratios = [1.3, 1.0] + ([0.6] if measures else [])
    axes = fig.subplots(len(ratios), 1, sharex=True, gridspec_kw={"height_ratios": ratios})
    ax_cost, ax_terms = axes[0], axes[1]

    scale = _is_fading(history, len(gen))
    series = []
    if len(history.get("best", [])):
        best = np.asarray(history["best"], float)
        so_far = best_so_far(best, scale)
        series += [best, so_far]
        ax_cost.plot(gen, best, "o", ms=3, color="tab:blue", alpha=0.7, label="generation best")
        ax_cost.step(gen, so_far, where="post", color="black", lw=1.8,
                     label="best so far" + (" (per feedforward_scale)" if scale is not None else ""))
        final = int(np.nanargmin(best)) if np.isfinite(best).any() else None
        if final is not None and scale is None:
            ax_cost.plot(gen[final], best[final], "*", ms=12, color="black", zorder=5,
                         label=f"best {best[final]:.4g} (generation {gen[final]:g})")
    for key, style, color, label in (("median", "s", "tab:orange", "generation median"),
                                     ("mean", "^", "0.5", "search mean")):
        if len(history.get(key, [])) and np.isfinite(history[key]).any():
            ax_cost.plot(gen, history[key], style, ms=3, color=color, alpha=0.7, label=label)
            series.append(history[key])
    if series:
        log_if_positive(ax_cost, series)
        legend_outside(ax_cost)
    else:
        message(ax_cost, "no cost history yet")
    ax_cost.set_ylabel("cost")
    ax_cost.set_title("CMA-ES convergence")
    if scale is not None:
        ax_scale = ax_cost.twinx()
        ax_scale.step(gen, scale, where="mid", color="0.4", ls="--", lw=1.2)
        ax_scale.set_ylabel("feedforward_scale (dashed)")

    if weights is not None:
        terms, missing = weighted_terms(history, weights)
        labels = {t: f"{t} × {float(weights[t]):g}" for t in terms}
        ax_terms.set_ylabel("weighted term\nof the generation best")
    else:
        terms = {k[len("best_"):]: np.asarray(v, float) for k, v in sorted(history.items())
                 if k.startswith("best_") and len(v) and k not in {m[0] for m in MEASURES}}
        missing, labels = [], {t: t for t in terms}
        ax_terms.set_ylabel("term of the generation best\n(unweighted: no campaign)")
    for k, (term, values) in enumerate(terms.items()):  # dashes keep coinciding terms visible
        style = LINE_STYLES[k % len(LINE_STYLES)]
        ax_terms.plot(gen, values, color=_term_color(term), lw=1.4, ls=style, label=labels[term],
                      zorder=2.0 if style == "-" else 2.5)  # broken lines over solid ones
    if terms:
        legend_outside(ax_terms, title="term × weight" if weights is not None else None)
    else:
        message(ax_terms, "no cost-term columns")
    if missing:
        ax_terms.text(0.01, 0.97, "no history column: " + ", ".join(missing), transform=ax_terms.transAxes,
                      va="top", fontsize="small")

    if measures:
        _plot_measures(axes[2], gen, history, measures, target_speed)
    axes[-1].set_xlabel("generation")
    axes[-1].xaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig


def _plot_measures(ax: Any, gen: np.ndarray, history: Mapping[str, np.ndarray],
                   measures: list[tuple[str, str, str]], target_speed: float | None) -> None:
    """Mean speed (left axis) and time simulated (right axis) of each generation's best."""
    handles = []
    for k, (column, label, unit) in enumerate(measures):
        axis = ax if k == 0 else ax.twinx()
        color = "black" if column == "best_mean_speed" else "0.5"
        handles += axis.plot(gen, history[column], color=color, lw=1.3, label=f"{label} ({unit})")
        axis.set_ylabel(f"{label} ({unit})", color=color)
        if column == "best_mean_speed" and target_speed is not None and math.isfinite(target_speed):
            handles.append(axis.axhline(target_speed, color=color, ls=":", lw=1.0,
                                        label=f"target speed {target_speed:g} m/s"))
    ax.set_title("measures of the generation best (not costs)", fontsize="small")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.12 if len(measures) > 1 else 1.01, 1.0),
              borderaxespad=0.0, fontsize="small")
