"""Figure plumbing shared by the report's figures: Agg figures, atomic PNG saves, small helpers.

Figures use the object-oriented matplotlib API on an Agg canvas (no pyplot, no display, no global
figure registry), so the report is safe in headless workers.
"""

from __future__ import annotations

import io
import math
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

DPI = 120
LIMB_COLORS = {"LH": "tab:blue", "LF": "tab:orange", "RF": "tab:green", "RH": "tab:red"}


def new_figure(width: float, height: float) -> Figure:
    """A Figure of width x height inches on an Agg canvas, constrained layout."""
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save_figure(fig: Figure, path: str | Path, dpi: int = DPI) -> Path:
    """Save fig as PNG atomically (temp file in the same folder, then rename).

    The image is reduced to a 256-colour palette (line plots look the same at a third of the
    size, so committed figures stay small). Readers (a browser, a sync job) never see a
    half-written file.
    """
    from PIL import Image  # matplotlib's own dependency

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    buf.seek(0)
    image = Image.open(buf).convert("RGB").quantize(colors=256)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            image.save(fh, format="png", optimize=True)
        os.chmod(tmp, 0o644)  # mkstemp creates 0600; figures are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def message(ax: Axes, text: str) -> None:
    """Write a centred note in an otherwise empty axes."""
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes)


def log_if_positive(ax: Axes, values: Sequence[np.ndarray]) -> None:
    """Use a log y axis when all finite values are > 0 (and there are some)."""
    finite = np.concatenate([np.asarray(v, float).ravel() for v in values] or [[]])
    finite = finite[np.isfinite(finite)]
    if finite.size and np.all(finite > 0):
        ax.set_yscale("log")


def band(ax: Axes, x: np.ndarray, mean: np.ndarray, sd: np.ndarray, color: str, label: str) -> None:
    """Mean line (label) with a +/- 1 SD shaded band (unlabelled)."""
    ax.plot(x, mean, color=color, lw=1.5, label=label)
    ax.fill_between(x, mean - sd, mean + sd, color=color, alpha=0.25, lw=0)


def legend_outside(ax: Axes, **kwargs: Any) -> None:
    """The axes' legend to the right of it, outside the data area."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize="small", **kwargs)


def number(value: Any) -> float:
    """value as float; NaN for None, non-numbers and non-finite values."""
    try:
        out = float(np.asarray(value, dtype=float).reshape(()))
    except (TypeError, ValueError):
        return math.nan
    return out if math.isfinite(out) else math.nan


def fmt(value: Any, spec: str = ".3g", unit: str = "") -> str:
    """Format a metric for markdown or a title; 'n/a' for missing or non-finite numbers."""
    if value is None:
        return "n/a"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    x = number(value)
    if not math.isfinite(x):
        return "n/a"
    return f"{x:{spec}}" + (f" {unit}" if unit else "")
