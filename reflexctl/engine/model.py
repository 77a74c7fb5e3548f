"""The MuJoCo model a campaign simulates, and facts about it the engine needs.

``build_model`` compiles the campaign's horse variant with its physics step and reflex delays;
the helpers find the hoof contact spheres and put the horse on the floor.
"""

from __future__ import annotations

import mujoco
import numpy as np

import horse_mjcf
from horse_mjcf.muscle_params import FPMAX, LMAX

LIMBS = horse_mjcf.LIMB_ORDER  # LH, LF, RF, RH


def build_model(campaign) -> mujoco.MjModel:
    """The campaign's horse variant (model section: idle wrapping cylinders dropped unless
    model.drop_idle_wraps is false) with its time step (simulation.dt) and reflex
    delays (controller.delay_scale, controller.delay_overrides)."""
    spec = horse_mjcf.spec(campaign.model.variant, drop_idle_wraps=campaign.model.drop_idle_wraps)
    if campaign.model.reciprocal_apparatus:
        horse_mjcf.add_reciprocal_apparatus(spec)
    if campaign.model.muscle_strength != 1.0:
        horse_mjcf.scale_muscle_strength(spec, campaign.model.muscle_strength)
    overrides = {}
    for muscle, delay in campaign.controller.delay_overrides.items():
        overrides[f"{muscle}_len_delayed"] = delay
        overrides[f"{muscle}_frc_delayed"] = delay
    horse_mjcf.set_timestep(spec, campaign.simulation.dt, campaign.controller.delay_scale, overrides)
    model = spec.compile()
    # an unstable simulation keeps its non-finite state (caught as a termination) instead of
    # being silently reset to qpos0 by MuJoCo
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
    return model


def hoof_spheres(model: mujoco.MjModel) -> np.ndarray:
    """Geom ids of the hoof contact spheres (all limbs)."""
    hoofs = {model.body(horse_mjcf.HOOF_BODY[limb]).id for limb in LIMBS}
    return np.array([g for g in range(model.ngeom) if model.geom_bodyid[g] in hoofs
                     and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE])


def set_down(model: mujoco.MjModel, d: mujoco.MjData) -> None:
    """Shift the trunk vertically so that the lowest hoof sphere touches the floor."""
    mujoco.mj_kinematics(model, d)
    spheres = hoof_spheres(model)
    d.qpos[model.jnt_qposadr[model.joint("root_z").id]] -= (d.geom_xpos[spheres, 2] - model.geom_size[spheres, 0]).min()


def stand_on_floor(model: mujoco.MjModel) -> mujoco.MjData:
    """Data at the 'stand' keyframe with its lowest hoof sphere on the floor (kinematics done)."""
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, model.key("stand").id)
    set_down(model, d)
    mujoco.mj_forward(model, d)
    return d


def muscle_passive_force(l_norm: np.ndarray, f0: np.ndarray, lmax: float = LMAX, fpmax: float = FPMAX) -> np.ndarray:
    """MuJoCo's passive muscle force magnitude (N), same shape as l_norm (mju_muscleBias)."""
    b = 0.5 * (1.0 + lmax)
    x1 = (l_norm - 1.0) / (b - 1.0)
    x2 = (l_norm - b) / (b - 1.0)
    fp = np.where(l_norm <= 1.0, 0.0, np.where(l_norm <= b, 0.5 * x1 * x1, 0.5 + x2))
    return f0 * fpmax * fp
