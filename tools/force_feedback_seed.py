"""Write a parameter file with positive force feedback in chosen muscles, standing excitation kept.

    python tools/force_feedback_seed.py BASE.yaml --campaign C.yaml --kf 1.0 \
        --muscles vasti gastroc triceps_short ... --out SEED.yaml

For each named (symmetric) muscle, KF is set to --kf and C0 is lowered by
(KF_new - KF_old) * F*, where F* is its normalised force at the base controller's standing
fixed point: the excitation u* = C0 + KF F(u*) + KL L in the 'stand' posture at rest (every
init.* parameter at 0, activation = excitation, undelayed signals; ``standing_fixed_point``).
u* is then a fixed point of the seed too, up to the [0, 1] clip of C0 (printed). The
campaign gives the layout (names) and the settings; the seed keeps the base's init.* values.
Stance held by positive force feedback lets a limb that is unloaded switch its extensors
off by itself, the pure-reflex route to a swing phase; the standing controllers CMA-ES
finds use negative KF, and the step between the two basins is too large for its spreads.
``--pathway TARGET-SOURCE=KF`` (repeatable) sets an antagonistic force pathway the same way:
TARGET's C0 moves by -(KF_new - KF_old) x SOURCE's F*, so with a negative KF a flexor stays
at its standing excitation while the extensor it is inhibited by carries load, and rises by
|KF| x F* when that extensor unloads (a load-driven swing switch without phase switching),
e.g. ``--pathway iliopsoas-glut_med=-1.5``.
Writes ``parameters`` (the seed) and ``std`` (the base file's spreads, where it has them, with
``--kf-std`` for the changed KF).
"""
from __future__ import annotations

import argparse
import sys

import numpy as np
import yaml

from reflexctl.cli import _campaign
from reflexctl.optimize import layout_from_campaign, settings_from_campaign
from reflexctl.reflex import excitation, read_parameter_file
from reflexctl.rollout import _Worker


def standing_fixed_point(worker: _Worker, layout, vec: np.ndarray, iterations: int = 200):
    """Excitation u* (M,) with u* = excitation(F(u*), L) in 'stand' at rest, activation = u*.

    Returns (u*, F (M,), L (M,), last change): plain fixed-point iteration from u = 0 with
    undelayed normalised force and fibre length.
    """
    import mujoco

    at_stand = vec.copy()
    at_stand[[layout.index(n) for n in layout.names if n.startswith("init.")]] = 0.0
    gains = layout.gains(at_stand[None])
    st = worker.initial_state(at_stand)
    m, d = worker.model, worker.scratch
    d.qpos[:], d.qvel[:] = st["qpos"], st["qvel"]
    u = np.zeros(m.nu)
    change = np.inf
    for _ in range(iterations):
        d.act[:] = u
        mujoco.mj_forward(m, d)
        F = -d.actuator_force / worker.f0
        L = worker.sensors.fibre_length(d.actuator_length[None])[0]
        new = excitation(gains, F[None], L[None])[0]
        change, u = float(np.abs(new - u).max()), new
        if change < 1e-12:
            break
    return u, F, L, change


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("base")
    p.add_argument("--campaign", required=True)
    p.add_argument("--kf", type=float, default=1.0)
    p.add_argument("--muscles", nargs="+", default=[])
    p.add_argument("--pathway", action="append", default=[], metavar="TARGET-SOURCE=KF",
                   help="antagonistic force pathway gain (source's force onto target), fixed point kept")
    p.add_argument("--kf-std", type=float, default=0.3, help="spread written for the changed KF")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    c = _campaign(a.campaign)
    layout = layout_from_campaign(c)
    values = read_parameter_file(a.base)
    vec, _, _ = layout.from_dict(values)
    worker = _Worker(settings_from_campaign(c), layout)
    _, F, _, err = standing_fixed_point(worker, layout, vec)
    if err > 1e-6:
        print(f"warning: the base's standing excitation did not converge (change {err:.2g})", file=sys.stderr)
    left = {worker.model.actuator(i).name: i for i in range(worker.model.nu)}
    changes = []  # (KF parameter, C0 parameter, source muscle, new KF)
    for muscle in a.muscles:
        changes.append((f"{muscle}.KF", f"{muscle}.C0", muscle, a.kf))
    for item in a.pathway:
        try:
            pair, value = item.split("=")
            target, source = pair.split("-")
            kf = float(value)
        except ValueError:
            print(f"--pathway {item}: expected TARGET-SOURCE=KF", file=sys.stderr)
            return 2
        changes.append((f"{target}-{source}.KF", f"{target}.C0", source, kf))
    if not changes:
        print("nothing to change: give --muscles and/or --pathway", file=sys.stderr)
        return 2
    for kf_name, c0_name, source, kf_new in changes:
        if kf_name not in layout.names or f"l_{source}" not in left:
            print(f"{kf_name}: not a parameter of this (symmetric) layout", file=sys.stderr)
            return 2
        # the left source muscle's force (symmetric layouts share the parameter; sides differ only by the posture)
        f_stand = float(F[left[f"l_{source}"]])
        kf_old = vec[layout.index(kf_name)]
        c0 = vec[layout.index(c0_name)] - (kf_new - kf_old) * f_stand
        vec[layout.index(kf_name)] = kf_new
        vec[layout.index(c0_name)] = float(np.clip(c0, 0.0, 1.0))
        clip = "  (C0 clipped)" if not 0.0 <= c0 <= 1.0 else ""
        print(f"{kf_name:24s} F*({source}) {f_stand:.3f}  KF {kf_old:+.3f} -> {kf_new:+.3f}  "
              f"{c0_name} -> {vec[layout.index(c0_name)]:.3f}{clip}")
    doc = {"parameters": layout.to_dict(vec)}
    base_doc = yaml.safe_load(open(a.base, encoding="utf-8"))
    if isinstance(base_doc, dict) and isinstance(base_doc.get("std"), dict):
        doc["std"] = dict(base_doc["std"])
        for kf_name, _, _, _ in changes:
            doc["std"][kf_name] = a.kf_std
    with open(a.out, "w", encoding="utf-8") as fh:
        yaml.safe_dump(doc, fh, sort_keys=False)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
