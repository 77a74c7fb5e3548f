"""``python -m horse_mjcf.info [variant]``: tables of muscles and a model summary.

Per muscle: mass, anatomical fascicle length, tuned L0, F0, MTU length range, reflex delay
and the joints crossed with the sign of each moment arm at 'stand' (+ = the table's action).
Summary: mass, heights, degrees of freedom and the fore/hind support split of the horse
standing passively propped (limb joints welded at 'stand', settled for 1 s on the floor).
Support capacity: per limb joint, the largest vertical load (body weights) that limb alone
could carry in the 'stand' posture with every muscle on that side of the joint fully
active (isometric, force-length at 'stand'), joint limits not counted; and the coupled
capacity, where one activation pattern must balance all the limb's joints at once.
"""

from __future__ import annotations

import sys

import mujoco
import numpy as np

from . import load, spec
from .muscle_params import model_l0_f0
from .tables import load_tables
from .variants import HOOF_BODY, LIMB_ORDER, VARIANTS, check_variant


def moment_arms(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(M, nv) generalised force per newton of muscle tension (= -dL/dq), m or m/rad."""
    dense = np.zeros((model.nu, model.nv))
    mujoco.mju_sparse2dense(dense, data.actuator_moment, data.moment_rownnz, data.moment_rowadr, data.moment_colind)
    return -dense


def stand_data(model: mujoco.MjModel) -> mujoco.MjData:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("stand").id)
    mujoco.mj_forward(model, data)
    return data


def propped_support(variant: str, settle: float = 1.0) -> dict:
    """Vertical GRF per limb (N) of the horse with its limb joints welded at 'stand'."""
    from .build import rigid_horse

    s = rigid_horse(spec(variant))
    m = s.compile()
    d = mujoco.MjData(m)
    for _ in range(int(settle / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return {limb: float(d.sensor(f"{limb}_grf").data[2]) for limb in LIMB_ORDER}


def muscle_table(variant: str) -> str:
    t = load_tables()
    m = load(variant)
    d = stand_data(m)
    arms = moment_arms(m, d)
    l0, f0 = model_l0_f0(m)
    rows = [f"{'muscle':16s} {'mass kg':>8s} {'fasc m':>7s} {'L0 m':>7s} {'F0 N':>8s} {'MTU length range m':>19s} "
            f"{'delay ms':>8s}  joints (action: moment arm m at stand, + = as declared)"]
    for i in range(m.nu):
        name = m.actuator(i).name
        mus = t.muscles[name[2:]]
        cross = []
        for j, (action, _) in mus.crosses.items():
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{name[0]}_{j}")
            if jid < 0:
                cross.append(f"{j} {action}: locked")
                continue
            sign = t.joints[j].directions[action]
            cross.append(f"{j} {action}: {sign * arms[i, m.jnt_dofadr[jid]]:+.3f}")
        lr = m.actuator_lengthrange[i]
        tag = "*" if mus.mass.estimated else " "
        rows.append(f"{name:16s} {mus.mass.value:7.3f}{tag} {mus.fascicle.value:7.3f} {l0[i]:7.3f} {f0[i]:8.0f} "
                    f"{lr[0]:9.3f}-{lr[1]:.3f} {1000 * m.sensor_delay[m.sensor(name + '_len_delayed').id]:8.1f}  " + "; ".join(cross))
    rows.append("(* = mass estimated [E] in muscles.yaml)")
    return "\n".join(rows)


def limb_support_setup(model: mujoco.MjModel, limb: str):
    """'stand' data, moment arms (M, nv), active isometric force at full activation (M,) N,
    the limb's joints [(name, dof)] from hoof to trunk, and the generalised force per body
    weight of vertical GRF at the sole point (nv,) N m."""
    d = stand_data(model)
    arms = moment_arms(model, d)
    fmax = np.array([-mujoco.mju_muscleGain(d.actuator_length[i], 0.0, model.actuator_lengthrange[i],
                                            model.actuator_acc0[i], model.actuator_gainprm[i, :9])
                     for i in range(model.nu)])
    body = model.body(HOOF_BODY[limb]).id
    geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == body and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE]
    point = d.geom_xpos[geoms].mean(axis=0) - np.array([0.0, 0.0, model.geom_size[geoms[0], 0]])
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    mujoco.mj_jac(model, d, jacp, jacr, point, body)
    weight = model.body_subtreemass[0] * float(-model.opt.gravity[2])
    joints = []
    b = body
    while b > 0:
        for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
            if not model.joint(j).name.startswith("root_"):
                joints.append((model.joint(j).name, int(model.jnt_dofadr[j])))
        b = model.body_parentid[b]
    need = -jacp[2] * weight  # muscle torque that balances 1 BW pushing up at the hoof
    return arms, fmax, joints[::-1], need


def support_capacity(model: mujoco.MjModel, limb: str) -> dict:
    """Per limb joint of ``limb``: (N m per body weight of vertical GRF, muscle capacity in N m
    in the direction needed, body weights the muscles could carry) in 'stand'.

    The GRF acts at the centre of the hoof's sole (contact spheres' centre, one radius down);
    generalised force per newton from the Jacobian; capacity = sum over the muscles with the
    needed moment-arm sign of arm x active isometric force at full activation. Each joint is
    taken alone: a biarticular muscle counts at every joint where it helps, even where it
    hinders the next joint; :func:`coupled_support_capacity` removes that optimism.
    """
    arms, fmax, joints, need_all = limb_support_setup(model, limb)
    out = {}
    for name, dof in joints:
        need = float(need_all[dof])
        tau = arms[:, dof] * fmax
        cap = tau[tau > 0].sum() if need > 0 else -tau[tau < 0].sum()
        out[name] = (need, float(cap), float(cap / abs(need)) if need else float("inf"))
    return out


def coupled_support_capacity(model: mujoco.MjModel, limb: str, free: tuple[str, ...] = ()) -> tuple[float, dict]:
    """Largest vertical load (body weights) ``limb`` alone can carry in 'stand' with ONE set of
    activations a in [0, 1] that balances the moments at all its joints at once (isometric,
    force-length at 'stand', passive forces and joint limits not counted), and those
    activations {muscle: a} (> 0.01 only). Joints named in ``free`` (e.g. a carpus held by its
    extension limit) are left out of the balance. A linear programme (scipy)."""
    from scipy.optimize import linprog

    arms, fmax, joints, need = limb_support_setup(model, limb)
    dofs = [dof for name, dof in joints if name not in free]
    muscles = [i for i in range(model.nu) if np.any(np.abs(arms[i, dofs]) > 1e-9)]
    # unknowns: activations of the limb's muscles, then W; sum_i arm_i F_i a_i = need * W
    a_eq = np.array([[arms[i, dof] * fmax[i] for i in muscles] + [-need[dof]] for dof in dofs])
    cost = np.zeros(len(muscles) + 1)
    cost[-1] = -1.0
    res = linprog(cost, A_eq=a_eq, b_eq=np.zeros(len(dofs)), bounds=[(0.0, 1.0)] * len(muscles) + [(0.0, None)])
    if not res.success:
        raise RuntimeError(f"support LP for {limb} failed: {res.message}")
    active = {model.actuator(i).name: float(a) for i, a in zip(muscles, res.x[:-1]) if a > 0.01}
    return float(res.x[-1]), active


def support_table(variant: str) -> str:
    m = load(variant)
    lines = ["single-limb support capacity at 'stand' (muscles fully active, joint limits not counted):",
             f"{'limb':4s} {'joint':12s} {'N m/BW':>8s} {'capacity N m':>13s} {'max BW':>7s}"]
    for limb in ("LH", "LF"):
        for joint, (need, cap, bw) in support_capacity(m, limb).items():
            lines.append(f"{limb:4s} {joint:12s} {need:8.0f} {cap:13.0f} {bw:7.2f}")
    lines.append("coupled (one activation pattern balancing every joint of the limb at once; the carpus is")
    lines.append("held by its extension limit in stance and left out):")
    for limb, free in (("LH", ()), ("LF", ("l_wrist",))):
        bw, active = coupled_support_capacity(m, limb, free)
        lines.append(f"{limb:4s} max {bw:.2f} BW with " + ", ".join(f"{k} {v:.2f}" for k, v in active.items()))
    return "\n".join(lines)


def summary(variant: str) -> str:
    m = load(variant)
    d = stand_data(m)
    support = propped_support(variant)
    fore = support["LF"] + support["RF"]
    total = sum(support.values())
    hip = d.body("l_thigh").xpos[2]
    lines = [
        f"variant {variant}: nq {m.nq}, nv {m.nv}, muscles {m.nu}, contact spheres "
        f"{sum(1 for i in range(m.ngeom) if m.geom(i).name[:2] in LIMB_ORDER)}",
        f"mass {m.body_subtreemass[0]:.2f} kg; withers {d.site('withers').xpos[2]:.3f} m; hip joint {hip:.3f} m; "
        f"COM {d.subtree_com[0][2]:.3f} m high, {d.subtree_com[0][0]:+.3f} m fore of the origin",
        f"passively propped support: fore {100 * fore / total:.1f} %, hind {100 * (1 - fore / total):.1f} % "
        f"of {total:.0f} N (body weight {m.body_subtreemass[0] * 9.81:.0f} N)",
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    variant = argv[0] if argv else "17D50M"
    try:
        check_variant(variant)
    except ValueError as err:
        print(err, file=sys.stderr)
        return 2
    print(muscle_table(variant))
    print()
    print(summary(variant))
    print()
    print(support_table(variant))
    return 0


if __name__ == "__main__":
    sys.exit(main())
