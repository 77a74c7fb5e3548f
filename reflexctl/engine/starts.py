"""Where rollouts start: the base states, and one row's initial MuJoCo state from its parameters.

A ``StartState`` is a base posture and velocity (and optionally muscle activations): the
'stand' keyframe at rest by default, a state file's (``simulation.initial_state.state_file``), or
one of a tracking reference's states. A row's initial state is its start's base plus the row's
initial-state parameters (init.*: forward speed, pitch, joint offsets and velocities) and the
campaign's initial-state rules (ground contact, planted hooves at rest, fixed joint velocities);
the delayed sensors' histories are prefilled with the undelayed values, as if the horse had
been in that state for the longest delay.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

import horse_mjcf

from ..controllers import ReflexLayout, SensorMap, read_state_file
from .model import LIMBS, hoof_spheres, set_down

PLANTED_HEIGHT = 0.01  # m: a hoof whose lowest sphere is this close to the floor counts as planted


@dataclass(frozen=True)
class StartState:
    """qpos (nq,), qvel (nv,) and act (M,) or None; None qpos: the 'stand' keyframe at rest."""

    qpos: np.ndarray | None = None
    qvel: np.ndarray | None = None
    act: np.ndarray | None = None

    @classmethod
    def from_file(cls, path, model: mujoco.MjModel) -> "StartState":
        """The state of a state YAML (``reflexctl save-state``; ParameterFileError when bad)."""
        qpos, qvel, act = read_state_file(path, model)
        return cls(qpos, qvel, act)


def campaign_start(campaign, model: mujoco.MjModel) -> StartState:
    """The campaign's own start: its state file's state, or the 'stand' keyframe at rest."""
    path = campaign.simulation.initial_state.state_file
    return StartState() if path is None else StartState.from_file(path, model)


class StartBuilder:
    """Builds one row's initial (qpos, qvel, act, history) for a model, layout and campaign."""

    def __init__(self, model: mujoco.MjModel, layout: ReflexLayout, campaign) -> None:
        m = self.model = model
        self.layout, self.init = layout, campaign.simulation.initial_state
        self.d = mujoco.MjData(m)
        self.pitch_adr = m.jnt_qposadr[m.joint("root_pitch").id]
        self.root_x_dof = m.jnt_dofadr[m.joint("root_x").id]
        self.root_z_dof = m.jnt_dofadr[m.joint("root_z").id]
        self.root_z_adr = m.jnt_qposadr[m.joint("root_z").id]
        self.pitch_dof = m.jnt_dofadr[m.joint("root_pitch").id]

        def adr(table, j):  # -1: joint absent in this variant
            return table[m.joint(j).id] if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) >= 0 else -1

        self.offset_qadr = np.array([adr(m.jnt_qposadr, j) for j in layout.init_joints], dtype=int)
        self.offset_dadr = np.array([adr(m.jnt_dofadr, j) for j in layout.init_joints], dtype=int)
        self.hoof_body = np.array([m.body(horse_mjcf.HOOF_BODY[limb]).id for limb in LIMBS])
        geoms = hoof_spheres(m)
        self.hoof_geoms_of = [np.array([g for g in geoms if m.geom_bodyid[g] == b]) for b in self.hoof_body]
        self.limb_dofs = [self._chain_dofs(b) for b in self.hoof_body]
        self.delayed = [i for i in range(m.nsensor) if m.sensor_history[i, 0] > 0]
        self.sensors = SensorMap.from_model(m)
        acts = {} if layout.init_activations else dict(self.init.activations)
        self.fixed_act = (np.array([m.actuator(k).id for k in acts], dtype=int), np.array(list(acts.values()), dtype=float))

    def _chain_dofs(self, body: int) -> np.ndarray:
        """qvel addresses of the limb joints between the trunk and ``body`` (root joints excluded)."""
        m, dofs = self.model, []
        while body > 0:
            for j in range(m.body_jntadr[body], m.body_jntadr[body] + m.body_jntnum[body]):
                if not m.joint(j).name.startswith("root_"):
                    dofs.append(m.jnt_dofadr[j])
            body = m.body_parentid[body]
        return np.array(sorted(dofs), dtype=int)

    def planted_limbs(self, d: mujoco.MjData) -> np.ndarray:
        """(4,) bool, LIMB_ORDER: the hoof's lowest sphere within PLANTED_HEIGHT of the floor."""
        m = self.model
        return np.array([(d.geom_xpos[g, 2] - m.geom_size[g, 0]).min() < PLANTED_HEIGHT for g in self.hoof_geoms_of])

    def _stance_velocities(self, d: mujoco.MjData) -> None:
        """Set each planted limb's joint velocities so that its hoof's lowest contact point has
        zero horizontal and vertical velocity and the hoof does not rotate (3 equations;
        least-norm solution over the limb's 3-4 joints), given the trunk's velocity in d.qvel."""
        m = self.model
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        for limb, planted in enumerate(self.planted_limbs(d)):
            if not planted:
                continue
            g = self.hoof_geoms_of[limb]
            low = g[np.argmin(d.geom_xpos[g, 2])]
            point = d.geom_xpos[low] - np.array([0.0, 0.0, m.geom_size[low, 0]])
            mujoco.mj_jac(m, d, jacp, jacr, point, self.hoof_body[limb])
            rows = np.stack([jacp[0], jacp[2], jacr[1]])
            dofs = self.limb_dofs[limb]
            others = np.setdiff1d(np.arange(m.nv), dofs)
            rhs = -rows[:, others] @ d.qvel[others]
            d.qvel[dofs] = np.linalg.lstsq(rows[:, dofs], rhs, rcond=None)[0]

    def state(self, params_row: np.ndarray, start: StartState, controller=None) -> dict:
        """qpos, qvel, act, history of one row, sensor history prefilled.

        With a ``controller``, activation starts at its own initial excitation (from the
        prefilled sensors, then prefilled again), as if it had been running before t = 0; a
        start with activations uses those instead; otherwise activation starts at 0. The row's
        init.<muscle>.act parameters, when the layout has them, come before all of these, and the
        campaign's fixed ``initial_state.activations`` replace the muscles they name.
        """
        acts = self.layout.initial_activations(params_row[None])
        if acts is not None:
            return self._state(params_row, start, acts[0])
        if start.act is not None:
            return self._state(params_row, start, np.asarray(start.act))
        st = self._state(params_row, start, None)
        if controller is None:
            return st
        F, L = self.sensors.signals(self.d.sensordata[None])
        return self._state(params_row, start, controller.initial_excitation(params_row, F, L)[0])

    def _state(self, params_row: np.ndarray, start: StartState, act0) -> dict:
        m, d, init = self.model, self.d, self.init
        offsets = self.layout.initial_state(params_row[None])
        mujoco.mj_resetDataKeyframe(m, d, m.key("stand").id)
        if start.qpos is not None:
            d.qpos[:], d.qvel[:] = start.qpos, start.qvel
        d.qpos[self.pitch_adr] += offsets.pitch[0]
        d.qpos[self.root_z_adr] += offsets.height[0]
        present = self.offset_qadr >= 0
        d.qpos[self.offset_qadr[present]] += offsets.joint_offsets[0, present]
        if start.qpos is not None:
            d.qvel[self.root_x_dof] += offsets.forward_speed[0]
        else:
            d.qvel[self.root_x_dof] = offsets.forward_speed[0]
        d.qvel[self.root_z_dof] += offsets.vertical_speed[0]
        d.qvel[self.pitch_dof] += offsets.pitch_rate[0]
        d.qvel[self.root_x_dof] *= init.perturb_speed_scale
        d.qpos[self.pitch_adr] += init.perturb_pitch
        if init.ground_contact:
            set_down(m, d)
        if init.stance_at_rest:
            self._stance_velocities(d)
        if self.layout.init_velocities:
            has = self.offset_dadr >= 0
            d.qvel[self.offset_dadr[has]] += offsets.joint_velocities[0, has]
        else:
            for j, v in init.joint_velocities.items():
                d.qvel[m.jnt_dofadr[m.joint(j).id]] += v
        if act0 is not None:
            d.act[:] = act0
        d.act[self.fixed_act[0]] = self.fixed_act[1]
        mujoco.mj_forward(m, d)
        # Prefill with the *undelayed* quantity: the delayed sensor's own sensordata still reads
        # the empty (zero) history here.
        undelayed = {int(mujoco.mjtSensor.mjSENS_ACTUATORPOS): d.actuator_length,
                     int(mujoco.mjtSensor.mjSENS_ACTUATORFRC): d.actuator_force}
        for i in self.delayed:
            src = undelayed.get(int(m.sensor_type[i]))
            if src is None or m.sensor_dim[i] != 1:
                raise NotImplementedError(f"prefill of delayed sensor {m.sensor(i).name!r} (type {m.sensor_type[i]})")
            ns = m.sensor_history[i, 0]
            mujoco.mj_initSensorHistory(m, d, i, None, np.full((ns, 1), src[m.sensor_objid[i]]), 0.0)
        mujoco.mj_forward(m, d)
        return {"qpos": d.qpos.copy(), "qvel": d.qvel.copy(), "act": d.act.copy(), "history": d.history.copy()}
