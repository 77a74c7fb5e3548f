"""Fold a controller's excitations along its own rollout into pure reflex gains (behavioural cloning).

    python tools/clone_reflexes.py SOURCE PURE_CAMPAIGN OUT [--campaign C] [--start T0] [--end T1]
                                   [--ridge R] [--state STATE.yaml]

SOURCE is a run folder (best.yaml + campaign.yaml) or a parameter file with --campaign; its
controller may be any form, typically one that is NOT the study's (``feedforward_harmonics`` or
``gait_state``) but reaches a walk. PURE_CAMPAIGN may instead keep the source's feedforward pattern
(the same ``feedforward_harmonics``) at a smaller ``feedforward_scale``: then the pattern's
coefficients and frequency are copied from the source and the gains are fitted to reproduce u with
the campaign's pattern added before the clip, so that they absorb the part of the pattern that the
smaller scale takes away (one step of a fade, made as a fit rather than left to the optimiser; such
a campaign must start where the source does, so the two patterns keep their phase: from no state
file, or from the source's own state file with --start 0). It is replayed to T1 s (exit 2, nothing written, if it falls
before), recording at every control step the delayed normalised forces F and fibre lengths L the
controller read and the excitation u it applied. The pure layout of PURE_CAMPAIGN (constant gains:
no feedforward, no gait state, no length offset or a rectified one whose thresholds L0ref stay the
source's) is linear in its gains, so for every muscle the
gains that best reproduce u from F and L over [T0, T1] are a bounded least-squares fit:

    min (1/n) sum (C0 + KF F + KL L [+ pattern] - u)^2 + R |theta - theta_ref|^2,   theta within its bounds,

shared gains (symmetric layouts) fitted to both sides' samples at once, theta_ref the source's
value of the same name (else the layout default). A sample where u sits at the clip (0 or 1)
costs nothing while the fit lies beyond it (clip(fit) = u): the loss is convex and solved by
active-set refits. OUT is a parameter file for PURE_CAMPAIGN
(``init.*`` copied from the source where the names match, else the campaign's defaults; the
campaign's defaults when it starts from a state file other than the source's or from a window after
0 s, since they are then deltas to that other start) with a
``clone`` section: the window, the fit's RMS error and R^2 per limb; and the source file's CMA-ES
``std`` for the names the two share, so an optimisation started from the clone explores at the
source's scale (times ``controller.init_std_scale``) rather than at the layout's default spreads. --state writes the source's
state at T0 for ``simulation.initial_state.state_file``, so the pure controller can start mid-stride.
--dagger N then rolls the clone out from the state --state saves (else the pure campaign's own
start; for the window length T1 - T0 when the campaign starts from a state file), labels the forces and lengths it meets with the source's excitation there
(its pattern read at the matching source time), refits on all data, N times, and keeps the clone
that lived longest (its fit to the source's own window is what OUT reports) (dataset aggregation, Ross et al. 2011): a fit to the source's own trajectory
alone says nothing about the states the clone drifts into
(the pure campaign may already name OUT as its ``controller.init_file`` and the state as its
``state_file``: the fit is validated without them).
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from scipy.optimize import lsq_linear  # noqa: E402

from horse_mjcf import LIMB_ORDER  # noqa: E402
from reflexctl.cli import _campaign, _params_of, campaign_for_output, model_names  # noqa: E402
from reflexctl.config import ConfigError, campaign_from_dict, format_errors  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import ReflexLayout, excitation, read_parameter_file  # noqa: E402
from reflexctl.results import atomic_write  # noqa: E402
from reflexctl.rollout import _Worker, build_model  # noqa: E402

MAX_REFITS = 30  # active-set passes of the censored fit


def design(layout: ReflexLayout, F: np.ndarray, L: np.ndarray,
           ref: np.ndarray | None = None) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per group of muscles sharing parameters: (muscles (G,), parameter indices (C,), X (T*G, C)),
    rows muscle-major (all T samples of the first muscle, then the next), F and L (T, M).

    A rectified layout's length signal of pathway (target, source) is max(0, L_source - L0ref) with
    the threshold L0ref read from ref (P,), held fixed: the law is then linear in C0, KL and KF,
    and the L0 parameters are not fitted (they keep ref's values)."""
    slots = layout.gain_slots()
    rectified = layout.length_offset == "rectified"
    if rectified and ref is None:
        raise ValueError("a rectified layout needs ref for its length thresholds")
    threshold = {}
    if rectified:
        for ti, si, ki in zip(*slots["L0"]):
            threshold[(int(ti), int(si))] = float(ref[ki])
    signal = {"C0": None, "KF": F, "KL": L}
    touches: dict[int, set] = {}  # parameter -> target muscles
    for kind, (t, _, k) in slots.items():
        if kind == "L0":
            continue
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
        X = np.zeros((T * len(muscles), len(params)))
        row_of = {int(m): r for r, m in enumerate(muscles)}
        for kind, (t, s, k) in slots.items():
            if kind == "L0":
                continue
            for ti, si, ki in zip(t, s, k):
                if int(ti) not in row_of:
                    continue
                rows = slice(row_of[int(ti)] * T, (row_of[int(ti)] + 1) * T)
                if signal[kind] is None:
                    x = 1.0
                elif kind == "KL" and rectified:
                    x = np.maximum(L[:, si] - threshold[(int(ti), int(si))], 0.0)
                else:
                    x = signal[kind][:, si]
                X[rows, col[int(ki)]] += x
        out.append((muscles, params, X))
    return out


def fit_gains(layout: ReflexLayout, F: np.ndarray, L: np.ndarray, u: np.ndarray, ref: np.ndarray,
              ridge: float, bias: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Bounded least-squares gains (P,) reproducing u (T, M) from F, L (T, M), with bias (T, M)
    (a layout's own feedforward pattern at the samples' times, or None) added before the clip;
    also the fitted excitation (T, M), clipped to [0, 1]. ref (P,): the ridge's reference values,
    and the values every parameter that is not a gain keeps."""
    if layout.length_offset == "free" or layout.gait_state:
        raise ValueError("the fitted layout must have no free length offset and no gait state")
    if layout.feedforward_harmonics and bias is None:
        raise ValueError("a layout with a feedforward pattern needs that pattern as the bias")
    bias = np.zeros_like(u) if bias is None else bias
    lo, hi = layout.bounds()
    theta = np.clip(ref, lo, hi).astype(float)
    T = u.shape[0]
    fitted = np.zeros_like(u)
    for muscles, params, X in design(layout, F, L, theta):
        y = u[:, muscles].T.reshape(-1)
        b = bias[:, muscles].T.reshape(-1)
        ridge_rows = np.sqrt(ridge) * np.eye(len(params))
        active = np.ones(len(y), dtype=bool)
        for _ in range(MAX_REFITS):
            n = max(int(active.sum()), 1)
            A = np.vstack([X[active] / np.sqrt(n), ridge_rows])
            rhs = np.concatenate([(y - b)[active] / np.sqrt(n), np.sqrt(ridge) * theta[params]])
            sol = lsq_linear(A, rhs, bounds=(lo[params], hi[params]), method="bvls").x
            pred = X @ sol + b
            # a sample at the clip costs nothing while the fit is beyond it (clip(pred) == u)
            now = ~(((y <= 0.0) & (pred <= 0.0)) | ((y >= 1.0) & (pred >= 1.0)))
            if np.array_equal(now, active):
                break
            active = now
        theta[params] = np.clip(sol, lo[params], hi[params])  # bvls may step a rounding error outside
        fitted[:, muscles] = np.clip(pred, 0.0, 1.0).reshape(len(muscles), T).T
    return theta, fitted


def pattern_at(layout: ReflexLayout, x: np.ndarray, t: np.ndarray) -> np.ndarray | None:
    """The feedforward pattern of parameters x (P,) at times t (T,) s, (T, M) (zeros for a layout
    with the option at scale 0), or None for a layout without it."""
    if layout.feedforward_reset > 0:
        raise ValueError("controller.feedforward_reset: a touchdown-reset pattern depends on the landings, "
                         "not on time alone; cloning it is not supported")
    if layout.feedforward_pll > 0:
        raise ValueError("controller.feedforward_pll: a body-timed pattern depends on the hoof motion, "
                         "not on time alone; cloning it is not supported")
    if not layout.feedforward_harmonics:
        return None
    ff = layout.feedforward(x[None])
    if ff is None:
        return np.zeros((len(t), len(layout.muscle_names)))
    return np.concatenate([ff.at(float(ti)) for ti in t])


def source_excitation(layout: ReflexLayout, x: np.ndarray, F: np.ndarray, L: np.ndarray, t: np.ndarray) -> np.ndarray:
    """What the source controller (parameters x (P,)) sends, (T, M), given the signals F, L (T, M)
    at its own times t (T,) s (its feedforward pattern, if any, read at t)."""
    return excitation(layout.gains(x[None]), F, L, pattern_at(layout, x, t))


def dagger(pure: ReflexLayout, settings, src_layout: ReflexLayout, x_src: np.ndarray, data: list, theta: np.ndarray,
           ref: np.ndarray, ridge: float, rounds: int, t_offset: float) -> tuple[np.ndarray, list]:
    """Dataset aggregation (Ross, Gordon & Bagnell 2011): roll the clone out in closed loop, label
    the signals it meets with what the source would send there (at source time t + t_offset),
    add them to the data and refit; ``rounds`` times. data: (F, L, u, t) chunks, t the source
    times. Returns the clone that lived longest (the first fit included) and one line per round."""
    worker = _Worker(settings, pure)
    dtc = settings.dt * settings.control_steps
    best, best_t, log = theta, -1.0, []
    for r in range(rounds + 1):
        out = worker.run(theta[None], return_signals=True)
        lived = float(out["time_simulated"][0])
        log.append(f"round {r}: the clone lives {lived:.2f} s of {settings.duration:g} s"
                   f" ({sum(len(d[0]) for d in data)} samples fitted)")
        if lived > best_t:
            best, best_t = theta, lived
        if r == rounds or lived >= settings.duration:
            break
        n = out["ctrl"].shape[1]
        F, L = out["F"][0, :n], out["L"][0, :n]
        t = np.arange(n) * dtc + t_offset
        data.append((F, L, source_excitation(src_layout, x_src, F, L, t), t))
        F_all, L_all, u_all, t_all = (np.concatenate([d[k] for d in data]) for k in range(4))
        theta, _ = fit_gains(pure, F_all, L_all, u_all, ref, ridge, pattern_at(pure, ref, t_all))
    return best, log


def limb_fit(layout: ReflexLayout, u: np.ndarray, fitted: np.ndarray) -> dict:
    """limb -> {'rms': excitation RMS error, 'r2': 1 - SSE / SS about each muscle's mean}."""
    out = {}
    limb = np.array(layout.muscle_limb)
    for i, name in enumerate(LIMB_ORDER):
        cols = limb == i
        err = fitted[:, cols] - u[:, cols]
        ss = ((u[:, cols] - u[:, cols].mean(axis=0)) ** 2).sum()
        out[name] = {"rms": float(np.sqrt((err ** 2).mean())), "r2": float(1 - (err ** 2).sum() / ss) if ss > 0 else 1.0}
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("source")
    p.add_argument("pure_campaign")
    p.add_argument("out")
    p.add_argument("--campaign", help="the source's campaign (default: the run folder's campaign.yaml)")
    p.add_argument("--start", type=float, default=2.0, help="window start, s (default 2)")
    p.add_argument("--end", type=float, default=None, help="window end, s (default: the source campaign's duration)")
    p.add_argument("--ridge", type=float, default=1e-4, help="pull toward the source's gains (default 1e-4)")
    p.add_argument("--state", help="also write the source's state at --start to this state file")
    p.add_argument("--dagger", type=int, default=0, metavar="N",
                   help="N rounds of dataset aggregation: the clone's own closed-loop signals, labelled by the source")
    a = p.parse_args(argv)
    try:
        params_path, camp_path = _params_of(a.source)
        camp_path = a.campaign or camp_path
        if camp_path is None:
            raise ValueError(f"{a.source}: a parameter file needs --campaign")
        src_c = _campaign(camp_path)
        # validated without the files this tool writes (init_file, state_file), which may not exist yet
        pure_c, pure_state = campaign_for_output(a.pure_campaign, keep_state=False)
        pure_from_state = pure_state is not None
        # with its own state file, which a kept pattern or --dagger starts from (unless --state writes the
        # start): it must exist then, checked before any work
        needs_own = pure_from_state and not a.state and (pure_c.controller.feedforward_harmonics or a.dagger)
        pure_own = campaign_for_output(a.pure_campaign)[0] if needs_own else None
        end = src_c.simulation.duration if a.end is None else a.end
        if not 0.0 <= a.start < end:
            raise ValueError(f"--start {a.start} must be >= 0 and before the window end {end}")
        if a.ridge < 0:
            raise ValueError(f"--ridge {a.ridge} must be >= 0")
        if a.dagger < 0:
            raise ValueError(f"--dagger {a.dagger} must be >= 0")
        src_layout, pure = layout_from_campaign(src_c), layout_from_campaign(pure_c)
        if pure.length_offset == "free" or pure.gait_state:
            raise ValueError(f"{a.pure_campaign}: controller: the pure campaign must have length_offset none "
                             "or rectified (its thresholds then stay the source's) and gait_state false")
        if pure.feedforward_harmonics and pure.feedforward_harmonics != src_layout.feedforward_harmonics:
            raise ValueError(f"{a.pure_campaign}: controller.feedforward_harmonics: must be 0 (pure) or the "
                             f"source's ({src_layout.feedforward_harmonics}), whose pattern it keeps, "
                             f"got {pure.feedforward_harmonics}")
        # the clone starts where the source did: the same state file, the window from 0 (the source's
        # init.* are then deltas to that same state and are kept)
        src_state = src_c.simulation.initial_state.state_file
        same_start = (pure_from_state and not a.state and a.start == 0.0 and src_state is not None
                      and Path(src_state).resolve() == pure_state)
        if pure.feedforward_harmonics and (pure_from_state or a.state):
            if not same_start:
                raise ValueError(f"{a.pure_campaign}: simulation.initial_state.state_file: a campaign that keeps the "
                                 "source's pattern must start where the source does (no state file and no --state, "
                                 "or the source's own state file with --start 0), so that the two patterns keep "
                                 "their phase")
        if src_layout.muscle_names != pure.muscle_names:
            raise ValueError(f"{a.pure_campaign}: model.variant: its muscles differ from the source's")
        if a.dagger and src_layout.gait_state:
            raise ValueError(f"{camp_path}: controller.gait_state: --dagger cannot label with a gait-state source")
        values = read_parameter_file(params_path)
        x, _, _ = src_layout.from_dict(values)
    except (ValueError, FileNotFoundError, ConfigError) as err:
        print(format_errors(err) if isinstance(err, ConfigError) else err, file=sys.stderr)
        return 2
    settings = dataclasses.replace(settings_from_campaign(src_c), duration=end)
    worker = _Worker(settings, src_layout)
    out = worker.run(x[None], record=a.state is not None, return_signals=True)
    if out["fell"][0]:
        print(f"{params_path}: the source falls at {out['time_simulated'][0]:.3f} s, before {end} s; nothing written",
              file=sys.stderr)
        return 2
    dtc = settings.dt * settings.control_steps
    t = np.arange(out["ctrl"].shape[1]) * dtc  # time each control step's excitation was computed
    window = (t >= a.start - 1e-9) & (t < end - 1e-9)
    F, L, u = out["F"][0, window], out["L"][0, window], out["ctrl"][0, window]
    if pure_from_state and not same_start:  # init.* are deltas to another state: the campaign's
        values = {k: v for k, v in values.items() if not k.startswith("init.")}
    ref, _, _ = pure.from_dict(values)
    theta, fitted = fit_gains(pure, F, L, u, ref, a.ridge, pattern_at(pure, ref, t[window]))
    fit = limb_fit(pure, u, fitted)
    doc_extra = {"clone": {"source": str(Path(params_path).resolve()), "source_campaign": str(Path(camp_path).resolve()),
                           "window_s": [float(a.start), float(end)], "ridge": float(a.ridge), "fit": fit}}
    src_doc = yaml.safe_load(Path(params_path).read_text(encoding="utf-8"))
    if isinstance(src_doc, dict) and isinstance(src_doc.get("std"), dict):
        doc_extra["std"] = {k: float(v) for k, v in src_doc["std"].items() if k in pure.names}
    model = build_model(settings)
    state_doc = None
    if a.state:
        from save_state import state_at  # tools/ sibling

        st = state_at(out["recordings"][0], model, a.start)
        state_doc = {"source": {"parameters": str(Path(params_path).resolve()),
                                "campaign": str(Path(camp_path).resolve()), "time": st.pop("time")}, **st}
    if a.dagger:
        pure_settings = settings_from_campaign(pure_c)
        if state_doc is not None:  # start where the window starts: the state --state saves
            qpos, qvel = np.zeros(model.nq), np.zeros(model.nv)
            for j in range(model.njnt):
                name = model.joint(j).name
                qpos[model.jnt_qposadr[j]], qvel[model.jnt_dofadr[j]] = state_doc["qpos"][name], state_doc["qvel"][name]
            pure_settings = dataclasses.replace(pure_settings, state_qpos=tuple(qpos), state_qvel=tuple(qvel))
        elif pure_own is not None:  # the campaign's own state file
            pure_settings = settings_from_campaign(pure_own)
        if pure_from_state:
            pure_settings = dataclasses.replace(pure_settings, duration=end - a.start)
        # the clone's clock starts at the window start when it starts from a state
        theta, log = dagger(pure, pure_settings, src_layout, x, [(F, L, u, t[window])], theta, ref, a.ridge, a.dagger,
                            a.start if (pure_from_state or state_doc is not None) else 0.0)
        print("\n".join(log))
        doc_extra["clone"]["dagger"] = log
        fit = doc_extra["clone"]["fit"] = limb_fit(
            pure, u, excitation(pure.gains(theta[None]), F, L, pattern_at(pure, theta, t[window])))
    if state_doc is not None:  # files last, once everything has worked
        atomic_write(a.state, yaml.safe_dump(state_doc, sort_keys=False))
    pure.write_file(a.out, theta, extra=doc_extra)
    for limb, f in fit.items():
        print(f"{limb}: excitation RMS error {f['rms']:.4f}, R^2 {f['r2']:.3f}")
    print(f"wrote {a.out}" + (f" and {a.state}" if a.state else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
