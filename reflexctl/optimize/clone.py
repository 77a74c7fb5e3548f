"""Behavioural cloning (an add-on of the curriculum, NOT the study's method): the constant reflex
gains that best reproduce another controller's excitations along its own rollout.

The reference (any controller; typically a hybrid with a feedforward pattern) is replayed,
recording at every control step the delayed normalised forces F and fibre lengths L it read and
the excitation u it applied. The study's law is linear in its gains, so for every group of
muscles that share parameters (left and right in a symmetric layout) the gains that best
reproduce u over the window are a bounded least-squares fit:

    min (1/n) sum (C0 + KF F + KL L - u)^2 + ridge |theta - theta_ref|^2,   theta within its bounds,

theta_ref the reference's values of the same names. A sample where u sits at the clip (0 or 1)
costs nothing while the fit lies beyond it (the loss stays convex; solved by active-set refits).
Shapes: T = samples, M = muscles, P = parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import lsq_linear

from ..controllers import ReflexLayout, layout_from_campaign, read_parameter_file

MAX_REFITS = 30  # active-set passes of the censored fit


@dataclass(frozen=True)
class CloneFit:
    """theta (P,) the fitted parameters; r2 (M,) the fit's R^2 per muscle over the window."""

    theta: np.ndarray
    r2: np.ndarray


def design(layout: ReflexLayout, F: np.ndarray, L: np.ndarray) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per group of muscles sharing parameters: (muscles (G,), parameter indices (C,), X (T*G, C)),
    rows muscle-major, from F and L (T, M)."""
    slots = layout.gain_slots()
    if "L0" in slots:
        raise ValueError("cloning needs a layout without a length offset")
    signal = {"C0": None, "KF": F, "KL": L}
    touches: dict[int, set] = {}  # parameter -> target muscles
    for kind, (t, _, k) in slots.items():
        for ti, ki in zip(t, k):
            touches.setdefault(int(ki), set()).add(int(ti))
    groups: list[set] = []  # muscles linked by shared parameters
    for muscles in touches.values():
        merged = [g for g in groups if g & muscles]
        for g in merged:
            groups.remove(g)
            muscles = muscles | g
        groups.append(set(muscles))
    T = F.shape[0]
    out = []
    for g in sorted(groups, key=min):
        muscles = np.array(sorted(g))
        params = np.array(sorted(k for k, ts in touches.items() if ts & g))
        col = {int(k): c for c, k in enumerate(params)}
        row_of = {int(m): r for r, m in enumerate(muscles)}
        X = np.zeros((T * len(muscles), len(params)))
        for kind, (t, s, k) in slots.items():
            for ti, si, ki in zip(t, s, k):
                if int(ti) in row_of:
                    rows = slice(row_of[int(ti)] * T, (row_of[int(ti)] + 1) * T)
                    X[rows, col[int(ki)]] += 1.0 if signal[kind] is None else signal[kind][:, si]
        out.append((muscles, params, X))
    return out


def fit_gains(layout: ReflexLayout, F: np.ndarray, L: np.ndarray, u: np.ndarray, ref: np.ndarray,
              ridge: float) -> CloneFit:
    """The censored bounded least-squares fit (module docstring) of u (T, M) from F, L (T, M);
    ref (P,) the ridge's reference and the values of every parameter that is not a gain."""
    if layout.gait_state or layout.feedforward_harmonics:
        raise ValueError("the cloned layout must be the study's controller (no gait state, no feedforward pattern)")
    lo, hi = layout.bounds()
    theta = np.clip(ref, lo, hi).astype(float)
    T = u.shape[0]
    r2 = np.zeros(u.shape[1])
    for muscles, params, X in design(layout, F, L):
        y = u[:, muscles].T.reshape(-1)
        ridge_rows = np.sqrt(ridge) * np.eye(len(params))
        active = np.ones(len(y), dtype=bool)
        for _ in range(MAX_REFITS):
            n = max(int(active.sum()), 1)
            A = np.vstack([X[active] / np.sqrt(n), ridge_rows])
            rhs = np.concatenate([y[active] / np.sqrt(n), np.sqrt(ridge) * theta[params]])
            sol = lsq_linear(A, rhs, bounds=(lo[params], hi[params]), method="bvls").x
            pred = X @ sol
            now = ~(((y <= 0.0) & (pred <= 0.0)) | ((y >= 1.0) & (pred >= 1.0)))
            if np.array_equal(now, active):
                break
            active = now
        theta[params] = np.clip(sol, lo[params], hi[params])
        fitted = np.clip(pred, 0.0, 1.0).reshape(len(muscles), T)
        target = u[:, muscles].T
        ss = ((target - target.mean(axis=1, keepdims=True)) ** 2).sum(axis=1)
        r2[muscles] = 1.0 - ((fitted - target) ** 2).sum(axis=1) / np.maximum(ss, 1e-12)
    return CloneFit(theta, r2)


def clone_start(campaign, layout: ReflexLayout, x0: np.ndarray) -> tuple[np.ndarray, str]:
    """(x0 (P,) with the gains fitted to ``controller.clone_from``'s reference, a note line)."""
    from ..config import ConfigError, load_campaign  # noqa: PLC0415
    from ..engine import BatchRollout  # noqa: PLC0415

    cfg = campaign.controller.clone_from
    where = campaign.context.file or f"campaign {campaign.name!r}"
    run = cfg.reference
    if not (run / "best.yaml").is_file() or not (run / "campaign.yaml").is_file():
        raise ConfigError(where, "controller.clone_from.reference", f"not a run folder (best.yaml, campaign.yaml): {run}")
    if cfg.start >= cfg.end:
        raise ConfigError(where, "controller.clone_from.start", f"must be < end ({cfg.end:g} s), got {cfg.start:g}")
    ref_c = load_campaign(run / "campaign.yaml").with_value("simulation.duration", float(cfg.end))
    ref_layout = layout_from_campaign(ref_c)
    x_ref, _, _ = ref_layout.from_dict(read_parameter_file(run / "best.yaml"))
    out = BatchRollout(ref_c, ref_layout).run(x_ref[None], return_signals=True)
    if out["fell"][0]:
        raise ConfigError(where, "controller.clone_from.end",
                          f"the reference falls at {out['time_simulated'][0]:.2f} s, before {cfg.end:g} s")
    dtc = ref_c.simulation.control_dt
    first = int(round(cfg.start / dtc))
    F, L, u = out["F"][0, first:], out["L"][0, first:], out["ctrl"][0, first:]
    # the reference's values for the names both layouts share are the ridge's target
    shared, _, _ = layout.from_dict(read_parameter_file(run / "best.yaml"), base=x0)
    fit = fit_gains(layout, F, L, u, shared, cfg.ridge)
    note = (f"{run}: gains cloned from its excitations over {cfg.start:g}-{cfg.end:g} s ({len(u)} samples): "
            f"R^2 median {np.median(fit.r2):.2f}, min {fit.r2.min():.2f}")
    return fit.theta, note
