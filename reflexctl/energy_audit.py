"""Where a gait's energy goes: metabolic terms, muscle work, limit springs, co-contraction.

``energy_audit(campaign, params)`` replays one parameter file with a recording and, at every
recorded control step, evaluates the model at the recorded state (qpos, qvel, activations, the
step's excitations) with ``mj_forward``: muscle forces, lengths and velocities, moment arms and
joint-limit torques. From those (all in J per kg body mass per m of COM travel, J/(kg m), the
unit of MCOT):

- ``metabolic``: the metabolic cost split into its Bhargava terms (``energetics``): basal,
  activation heat, maintenance heat, shortening heat, positive fibre work, and the floor's top-up
  (where a muscle's rate is below ``min_muscle_rate``); their sum is the audit's MCOT. It is
  recomputed from the recorded state, so it can differ by a fraction of a per cent from the
  rollout's MCOT (which the engine evaluates before each step's integration).
- ``muscles``: per muscle (both sides summed): metabolic energy, positive and negative mechanical
  work (tension x shortening speed, integrated where positive / negative) and mean activation.
- ``limbs``: the same summed per limb pair (fore, hind).
- ``held``: the muscles held at ``HELD_ACTIVATION`` (half) or more of full activation on average,
  their summed metabolic energy and its share of the MCOT: the price of posture carried actively
  (a horse carries much of it passively, in tendons and ligaments).
- ``joints``: per limb joint (both sides): the limit spring's positive and negative work
  (``<joint>_limit`` tendon: stiffness x depth beyond the range, times joint speed), the fraction of
  the time beyond the spring range and at the rigid stop (within 0.5 degree of it), and the
  co-contraction index: over time, the share of the muscles' summed absolute joint torques that
  cancel, sum_t (sum_i |tau_i| - |sum_i tau_i|) / sum_t sum_i |tau_i| (0: all muscles crossing the
  joint pull one way; 1: their torques cancel exactly).

Shapes: T = recorded steps, M = muscles, J = limited joints.
"""

from __future__ import annotations

import math
from collections import defaultdict
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from .energetics import muscle_power_terms
from .gait.checks import at_hard_stop

if TYPE_CHECKING:
    from .config import Campaign

__all__ = ["HELD_ACTIVATION", "energy_audit", "format_audit"]

HELD_ACTIVATION = 0.5  # mean activation at or above which a muscle counts as held



def _base(name: str) -> str:
    """'l_vasti' -> 'vasti' (the side prefix dropped)."""
    return name.split("_", 1)[1] if name[:2] in ("l_", "r_") else name


def _dense_moments(m: mujoco.MjModel, d: mujoco.MjData) -> np.ndarray:
    """(M, nv) actuator moment arms from MuJoCo's sparse rows."""
    out = np.zeros((m.nu, m.nv))
    for i in range(m.nu):
        a, n = d.moment_rowadr[i], d.moment_rownnz[i]
        out[i, d.moment_colind[a: a + n]] = d.actuator_moment[a: a + n]
    return out


def _states(rollout, rec):
    """Per recorded step: (forces (M,) N tension, velocity (M,) m/s, fibre length (M,), muscle
    joint torques (M, nv) N m, limit torques (J,) N m)."""
    m = rollout.model
    d = mujoco.MjData(m)
    for k in range(len(rec.time)):
        d.qpos[:], d.qvel[:], d.act[:], d.ctrl[:] = rec.qpos[k], rec.qvel[k], rec.activation[k], rec.excitation[k]
        mujoco.mj_forward(m, d)
        tension = -d.actuator_force.copy()
        yield tension, d.actuator_velocity.copy(), rollout.sensors.fibre_length(d.actuator_length[None])[0], \
            _dense_moments(m, d) * d.actuator_force[:, None]


def energy_audit(campaign: Campaign, params_path: str, duration: float | None = None,
                 unknown_ok: bool = False) -> dict[str, Any]:
    """The audit of the module doc for one parameter file under ``campaign`` (``duration`` s;
    None: the campaign's). Raises ParameterFileError or ConfigError on bad input."""
    from .controllers import layout_from_campaign, read_parameter_file  # noqa: PLC0415
    from .costs.joint_limit import joint_limit_torque  # noqa: PLC0415
    from .engine import BatchRollout, muscle_passive_force  # noqa: PLC0415

    c = campaign if duration is None else campaign.with_value("simulation.duration", float(duration))
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path, unknown_ok=unknown_ok)
    x, _, _ = layout.from_dict(values)
    rollout = BatchRollout(c, layout)
    out = rollout.run(x[None], record=True)
    rec = out["recordings"][0]
    m, e = rollout.model, rollout.energetics
    T, M = rec.excitation.shape
    dt = np.diff(np.concatenate([[0.0], rec.time]))  # (T,) s each recorded step stands for
    mass = e.body_mass
    distance = float(rec.com[-1, 0] - rec.com[0, 0]) if T else 0.0
    per = 1.0 / (mass * distance) if distance > 0 else math.nan  # J -> J/(kg m)

    names = [m.actuator(i).name for i in range(M)]
    limit = [i for i in range(m.ntendon) if m.tendon(i).name.endswith("_limit")]
    joints = [m.joint(m.tendon(i).name[: -len("_limit")]) for i in limit]
    j_dof = np.array([m.jnt_dofadr[j.id] for j in joints])
    j_q = np.array([m.jnt_qposadr[j.id] for j in joints])
    lo = np.array([m.tendon_lengthspring[i][0] for i in limit])
    hi = np.array([m.tendon_lengthspring[i][1] for i in limit])
    stiff = np.array([m.tendon_stiffness[i] for i in limit])
    hard = np.array([m.jnt_range[j.id] for j in joints])

    terms = {k: np.zeros(M) for k in ("activation", "maintenance", "shortening", "work")}
    floor_extra = np.zeros(M)
    pos_work, neg_work = np.zeros(M), np.zeros(M)
    lim_pos, lim_neg = np.zeros(len(joints)), np.zeros(len(joints))
    past, at_stop = np.zeros(len(joints)), np.zeros(len(joints))
    tau_abs, tau_cancel = np.zeros(len(joints)), np.zeros(len(joints))
    act_sum = np.zeros(M)
    floor = e.min_muscle_rate * e.mass
    for k, (tension, vel, ln, tau) in enumerate(_states(rollout, rec)):
        h = dt[k]
        passive = muscle_passive_force(ln, rollout.f0)
        pt = muscle_power_terms(e, rec.excitation[k], rec.activation[k], ln, vel, tension,
                                np.maximum(tension - passive, 0.0))
        for key in terms:
            terms[key] += getattr(pt, key)[0] * h
        total = pt.total()[0]
        floor_extra += np.maximum(floor - total, 0.0) * h
        p = tension * -vel  # W: positive while the muscle shortens under tension
        pos_work += np.maximum(p, 0.0) * h
        neg_work += np.minimum(p, 0.0) * h
        act_sum += rec.activation[k] * h
        q, qd = rec.qpos[k, j_q], rec.qvel[k, j_dof]
        lt = joint_limit_torque(q[None], lo, hi, stiff)[0]
        lp = lt * qd
        lim_pos += np.maximum(lp, 0.0) * h
        lim_neg += np.minimum(lp, 0.0) * h
        past += ((q < lo) | (q > hi)) * h
        at_stop += at_hard_stop(q, hard[:, 0], hard[:, 1]) * h
        tj = tau[:, j_dof]  # (M, J)
        tau_abs += np.abs(tj).sum(axis=0) * h
        tau_cancel += (np.abs(tj).sum(axis=0) - np.abs(tj.sum(axis=0))) * h
    t_total = float(dt.sum())
    basal = e.basal_rate * mass * t_total
    metabolic_muscle = sum(terms.values()) + floor_extra
    metabolic = {"basal": basal * per, **{k: float(v.sum()) * per for k, v in terms.items()},
                 "floor": float(floor_extra.sum()) * per}
    metabolic["total"] = float(sum(metabolic.values()))

    limb_of = _limbs(m)
    muscles: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    limbs: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for i, name in enumerate(names):
        for table, key in ((muscles, _base(name)), (limbs, limb_of[i])):
            row = table[key]
            row["metabolic"] += float(metabolic_muscle[i]) * per
            row["positive_work"] += float(pos_work[i]) * per
            row["negative_work"] += float(neg_work[i]) * per
        muscles[_base(name)]["mean_activation"] += float(act_sum[i]) / t_total / 2.0 if t_total else 0.0
    jrows: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for j, jt in enumerate(joints):
        row = jrows[_base(jt.name)]
        row["limit_positive_work"] += float(lim_pos[j]) * per
        row["limit_negative_work"] += float(lim_neg[j]) * per
        row["beyond_range_fraction"] += float(past[j]) / t_total / 2.0 if t_total else 0.0
        row["at_rigid_stop_fraction"] += float(at_stop[j]) / t_total / 2.0 if t_total else 0.0
        row["_abs"] += float(tau_abs[j])
        row["_cancel"] += float(tau_cancel[j])
    joint_list = []
    for name, row in jrows.items():
        r = {k: v for k, v in row.items() if not k.startswith("_")}
        r["cocontraction"] = row["_cancel"] / row["_abs"] if row["_abs"] > 0 else 0.0
        joint_list.append({"joint": name, **r})
    muscle_rows = sorted(({"muscle": k, **v} for k, v in muscles.items()), key=lambda r: -r["metabolic"])
    held = [r for r in muscle_rows if r["mean_activation"] >= HELD_ACTIVATION]
    held_cost = float(sum(r["metabolic"] for r in held))
    return {"parameter_file": str(params_path), "duration": t_total, "fell": bool(out["fell"][0]),
            "distance": distance, "body_mass": mass, "mcot_rollout": float(out["terms"]["mcot"][0]),
            "metabolic": metabolic,
            "muscle_work": {"positive": float(pos_work.sum()) * per, "negative": float(neg_work.sum()) * per},
            "limit_work": {"positive": float(lim_pos.sum()) * per, "negative": float(lim_neg.sum()) * per},
            "muscles": muscle_rows,
            "held": {"threshold": HELD_ACTIVATION, "muscles": [r["muscle"] for r in held], "metabolic": held_cost,
                     "share": held_cost / metabolic["total"] if metabolic["total"] > 0 else 0.0},
            "limbs": [{"limbs": k, **v} for k, v in sorted(limbs.items())],
            "joints": joint_list}


def _limbs(m: mujoco.MjModel) -> list[str]:
    """(M,) 'fore' or 'hind' per muscle, from the limb it acts on."""
    from .controllers import muscle_limbs  # noqa: PLC0415
    from .controllers.layout import LIMB_ORDER  # noqa: PLC0415

    return ["fore" if LIMB_ORDER[k].endswith("F") else "hind" for k in muscle_limbs(m)]


def format_audit(a: dict[str, Any], top: int = 12) -> str:
    """The audit as plain-text tables (J/(kg m) throughout)."""
    met = a["metabolic"]
    out = [f"{a['parameter_file']}: {a['duration']:.2f} s, {a['distance']:.2f} m{' (fell)' if a['fell'] else ''}; "
           f"MCOT {met['total']:.2f} J/(kg m) from the recorded states (rollout: {a['mcot_rollout']:.2f})", "",
           "metabolic cost by term, J/(kg m)"]
    out += [f"  {k:12s} {v:7.3f}" for k, v in met.items() if k != "total"]
    mw, lw = a["muscle_work"], a["limit_work"]
    out += ["", f"muscle work: positive {mw['positive']:.3f}, negative {mw['negative']:.3f} J/(kg m); "
                f"limit springs: positive {lw['positive']:.3f}, negative {lw['negative']:.3f} J/(kg m)", "",
            f"{'limbs':8s} {'metabolic':>9s} {'+work':>7s} {'-work':>7s}"]
    out += [f"{r['limbs']:8s} {r['metabolic']:9.3f} {r['positive_work']:7.3f} {r['negative_work']:7.3f}"
            for r in a["limbs"]]
    h = a["held"]
    out += ["", f"held muscles (mean activation >= {h['threshold']:g}): {', '.join(h['muscles']) or 'none'}; "
                f"{h['metabolic']:.3f} J/(kg m), {100 * h['share']:.0f} % of the MCOT"]
    out += ["", f"muscles (both sides), the {top} costliest", f"{'muscle':16s} {'metabolic':>9s} {'+work':>7s} "
            f"{'-work':>7s} {'mean act':>8s}"]
    out += [f"{r['muscle']:16s} {r['metabolic']:9.3f} {r['positive_work']:7.3f} {r['negative_work']:7.3f} "
            f"{r['mean_activation']:8.3f}" for r in a["muscles"][:top]]
    out += ["", f"{'joint':10s} {'cocontr':>7s} {'beyond range':>12s} {'at stop':>7s} {'limit +work':>11s} "
                f"{'limit -work':>11s}"]
    out += [f"{r['joint']:10s} {r['cocontraction']:7.3f} {r['beyond_range_fraction']:12.3f} "
            f"{r['at_rigid_stop_fraction']:7.3f} {r['limit_positive_work']:11.3f} {r['limit_negative_work']:11.3f}"
            for r in a["joints"]]
    return "\n".join(out)
