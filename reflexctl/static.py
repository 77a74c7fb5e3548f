"""Static optimisation of standing: constant activations that hold the 'stand' pose.

Finds a in [0, 1]^M minimising ||B a - r||^2 + w^2 ||a||^2, where B a is the joint torque
of the muscles' active force at 'stand' (F0 x force-length at v = 0, times moment arms)
and r the torque the limb joints need for static equilibrium with the hooves carrying
the body weight split by the COM position (equal left/right), minus the passive muscle
torque. Solved by projected gradient descent (a small convex QP; numpy only).

Used to seed a standing optimisation: ``reflexctl static`` writes a parameter file with
C0 = a and zero gains, a starting point from which CMA-ES tunes the reflexes.
"""

from __future__ import annotations

import mujoco
import numpy as np

from horse_mjcf import HOOF_BODY
from horse_mjcf.info import moment_arms, stand_data

HOOVES = tuple(HOOF_BODY.items())  # (limb, hoof body) in LIMB_ORDER


def standing_loads(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(nv,) generalised force the muscles must supply at 'stand' (gravity minus GRF, limits)."""
    W = model.body_subtreemass[0] * -model.opt.gravity[2]
    soles = {lab: 0.5 * (data.geom(f"{lab}_toe").xpos + data.geom(f"{lab}_heel_left").xpos) for lab, _ in HOOVES}
    xh, xf = soles["LH"][0], soles["LF"][0]
    fore = W * (data.subtree_com[0][0] - xh) / (xf - xh)
    load = {"LH": (W - fore) / 2, "RH": (W - fore) / 2, "LF": fore / 2, "RF": fore / 2}
    tau = np.zeros(model.nv)
    for lab, body in HOOVES:
        jac = np.zeros((3, model.nv))
        point = soles[lab] - np.array([0.0, 0.0, model.geom_size[model.geom(f"{lab}_toe").id][0]])
        mujoco.mj_jac(model, data, jac, None, point, model.body(body).id)
        tau += jac.T @ np.array([0.0, 0.0, load[lab]])
    return data.qfrc_bias - tau - data.qfrc_passive


def standing_activations(model: mujoco.MjModel, weight: float = 1e-3, iterations: int = 20000) -> tuple[np.ndarray, np.ndarray]:
    """(activations (M,), residual joint torque (nv - 3,) N m) holding 'stand' statically."""
    d = stand_data(model)
    need = standing_loads(model, d)
    arms = moment_arms(model, d)[:, 3:]  # limb dofs only; the root balances by the GRF split
    gain = np.array([-mujoco.mju_muscleGain(d.actuator_length[i], 0.0, model.actuator_lengthrange[i],
                                             model.actuator_acc0[i], model.actuator_gainprm[i, :9])
                     for i in range(model.nu)])
    passive = np.array([-mujoco.mju_muscleBias(d.actuator_length[i], model.actuator_lengthrange[i],
                                                model.actuator_acc0[i], model.actuator_biasprm[i, :9])
                        for i in range(model.nu)])
    B = (arms * gain[:, None]).T
    r = need[3:] - arms.T @ passive
    H = B.T @ B + weight**2 * np.eye(model.nu)
    g0 = B.T @ r
    step = 1.0 / np.linalg.eigvalsh(H).max()
    a = np.zeros(model.nu)
    for _ in range(iterations):
        a = np.clip(a - step * (H @ a - g0), 0.0, 1.0)
    return a, B @ a - r
