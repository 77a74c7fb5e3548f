"""Where the search starts (x0, spreads, free mask) and the robust starts it is scored from.

The initial mean x0 and each parameter's spread s0 come from the layout's defaults or from the
campaign's ``controller.init_file`` (its ``mean`` or ``best`` column and its ``std``), s0 times
``controller.init_std_scale``. Robust starts (``optimizer.robust_starts`` = K > 1): every
candidate is rolled out K times, start 0 the campaign's own, the others with its init.*
parameters (speed, angles, velocities) moved by normal draws of the ``robust_*_sd`` spreads and,
with ``robust_parameter_sd``, every other parameter too; cost, terms and time alive are the
means over the K, ``fell`` true when any start fell. With ``robust_redraw`` the draws change
every generation (from robust_seed and the generation, so a resumed run draws the same ones).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import results
from ..controllers import ReflexLayout, read_parameter_file
from ..engine import EvaluationResult, Evaluator


@dataclass
class StartPoint:
    """Initial mean x0 (P,), spread s0 (P,), free mask (P,) and notes about the init file."""

    x0: np.ndarray
    s0: np.ndarray
    free: np.ndarray
    notes: list


def start_point(c, layout: ReflexLayout) -> StartPoint:
    """The campaign's x0, s0 and free mask (``controller.free`` globs)."""
    x0, s0, notes = layout.mean(), layout.std(), []
    if c.controller.init_file is not None:
        path = c.controller.init_file
        doc = results.read_yaml(path)
        column = "value"
        if isinstance(doc, dict) and isinstance(doc.get("parameters"), dict):
            first = next(iter(doc["parameters"].values()))
            if isinstance(first, dict):
                column = c.controller.init_use
        values = read_parameter_file(path, column=column)
        stds = ({k: float(v) for k, v in doc["std"].items()} if isinstance(doc, dict) and isinstance(doc.get("std"), dict)
                else {})
        if layout.gait_state:
            # a pure controller continued as a gait-state one starts with swing = stance
            copied = [n for n in layout.names if ".swing." in n and n not in values and n.replace(".swing.", ".") in values]
            for n in copied:
                values[n] = values[n.replace(".swing.", ".")]
                if n.replace(".swing.", ".") in stds:
                    stds[n] = stds[n.replace(".swing.", ".")]
            if copied:
                notes.append(f"{path}: {len(copied)} swing-phase parameters start at their stance values")
        x0, missing, unused = layout.from_dict(values, base=x0)
        if stds and c.controller.init_spread == "file":
            s0, _, _ = layout.from_dict(stds, base=s0)
        s0 = s0 * c.controller.init_std_scale
        if missing:
            notes.append(f"{path}: {len(missing)} parameters not in the file take their defaults: "
                         + ", ".join(missing[:8]) + (" ..." if len(missing) > 8 else ""))
        if unused:
            notes.append(f"{path}: {len(unused)} names not in this layout were ignored: " + ", ".join(unused[:8]))
    if c.controller.clone_from is not None:
        from .clone import clone_start  # noqa: PLC0415

        x0, note = clone_start(c, layout, x0)
        notes.append(note)
    return StartPoint(layout.clip(x0), np.maximum(s0, 1e-6), layout.select(c.controller.free), notes)


def start_spreads(o, layout: ReflexLayout) -> np.ndarray:
    """(P,) the robust_* spread of each parameter in its own units: speed, joint velocities and
    joint angles of the init.* parameters, robust_parameter_sd for every other parameter."""
    sd = np.full(layout.size, float(o.robust_parameter_sd))
    for i, n in enumerate(layout.names):
        if n == "init.forward_speed":
            sd[i] = o.robust_speed_sd
        elif n.startswith("init.") and n.endswith(".vel"):
            sd[i] = o.robust_velocity_sd
        elif n.startswith("init."):
            sd[i] = o.robust_angle_sd
    return sd


def start_perturbations(c, layout: ReflexLayout, generation: int | None = None) -> np.ndarray:
    """(K, P) offsets added to each candidate's parameters for its K starts: row 0 zero (the
    campaign's own start), the others normal draws x ``start_spreads``, from robust_seed or, with
    ``generation`` (robust_redraw), from (robust_seed, generation)."""
    o = c.optimizer
    seed = o.robust_seed if generation is None else [o.robust_seed, int(generation)]
    d = np.random.default_rng(seed).standard_normal((o.robust_starts, layout.size)) * start_spreads(o, layout)
    d[0] = 0.0
    return d


def evaluate_robust(ev: Evaluator, layout: ReflexLayout, x: np.ndarray, offsets: np.ndarray,
                    start_ids: np.ndarray | None = None) -> EvaluationResult:
    """Each (N, P) candidate from every start of the (K, P) offsets (bounds clipped); cost, terms
    and time alive are means over the K, fell is true when any start fell. start_ids (K,), if
    given, picks the evaluator start each of the K uses. K = 1 with a zero row and no start ids is
    a plain evaluation."""
    n, k = x.shape[0], offsets.shape[0]
    if k == 1 and not offsets.any() and start_ids is None:
        return ev.evaluate(x)
    rows = layout.clip((x[:, None, :] + offsets[None, :, :]).reshape(n * k, -1))
    ids = None if start_ids is None else np.tile(np.asarray(start_ids, dtype=int), n)
    return over_starts(ev.evaluate(rows, start_ids=ids), n, k)


def over_starts(r: EvaluationResult, n: int, k: int) -> EvaluationResult:
    """(N x K) rows, candidate-major, as (N,) candidates: cost, terms and time alive the means over
    each candidate's K starts, fell true when any start fell; the recordings, if any, and the
    timing kept as they are (N x K)."""
    mean = lambda a: np.asarray(a, dtype=float).reshape(n, k).mean(axis=1)  # noqa: E731
    return EvaluationResult(mean(r.cost), {t: mean(v) for t, v in r.terms.items()},
                            np.asarray(r.fell).reshape(n, k).any(axis=1), mean(r.time_simulated), r.recordings,
                            r.timing)
