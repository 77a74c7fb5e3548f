"""Run-folder files: atomic writes, history.csv, best.yaml, run metadata.

A run folder holds: ``campaign.yaml`` (resolved campaign, every default filled in),
``run.yaml`` (model variant and SHA-256 of its XML, package versions, seed, layout size),
``history.csv`` (one row per generation), ``best.yaml`` (named best parameters and their
measures; rewritten when the best improves), ``checkpoint.pkl`` (optimiser state, every
generation). Every file is written to a temporary name and renamed into place, so a
killed process leaves the previous complete version.
"""

from __future__ import annotations

import csv
import hashlib
import io
import os
import platform
from pathlib import Path

import yaml

from .costs import CORE_TERMS, SHAPING_TERMS

TERM_NAMES = CORE_TERMS + SHAPING_TERMS
BEST_MEASURES = TERM_NAMES + ("mean_speed", "time_simulated")  # of each generation's best, in history.csv
HISTORY_COLUMNS = ("generation", "evaluations", "best", "median", "mean", "sigma",
                   *(f"best_{t}" for t in BEST_MEASURES), "feedforward_scale", "wall_s", "evals_per_s",
                   "sim_fraction", "straggle")


def atomic_write(path: str | Path, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder, renamed over it only
    once fully written and synced: a crash or a full disk leaves the old file intact and no
    temporary file behind (an OSError is raised after the clean-up)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    mode = "wb" if isinstance(data, bytes) else "w"
    try:
        with open(tmp, mode, **({} if isinstance(data, bytes) else {"encoding": "utf-8"})) as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        tmp.replace(path)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise OSError(err.errno, err.strerror or str(err), str(path)) from err  # name the file being written
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def write_yaml(path: str | Path, doc: dict) -> Path:
    return atomic_write(path, yaml.safe_dump(doc, sort_keys=False))


def read_yaml(path: str | Path) -> dict:
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def history_text(rows: list[dict]) -> str:
    """history.csv text: a row per generation, only the columns some row has (HISTORY_COLUMNS order)."""
    present = {k for r in rows for k in r}
    columns = [k for k in HISTORY_COLUMNS if k in present] or list(HISTORY_COLUMNS[:6])
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: r.get(k, "") for k in columns})
    return buf.getvalue()


def read_history(path: str | Path) -> list[dict]:
    with open(path, encoding="utf-8") as fh:
        return [{k: float(v) if v not in ("", None) else None for k, v in row.items()} for row in csv.DictReader(fh)]


def model_hash(xml_path: str | Path) -> str:
    return hashlib.sha256(Path(xml_path).read_bytes()).hexdigest()


def package_versions() -> dict:
    import cma
    import mujoco
    import numpy

    from . import __version__

    return {"reflexctl": __version__, "mujoco": mujoco.__version__, "numpy": numpy.__version__,
            "cma": cma.__version__, "python": platform.python_version()}
