"""Batched closed-loop rollouts of reflex controllers on the horse (``mujoco.batch``).

``Evaluator.evaluate(params)`` runs N simulations, each with its own controller and
initial state, applying the reflex law once per control step (the excitation is held
for ``control_dt / dt`` physics steps). Measures (metabolic power, speed score, joint-limit
torque, effort) and the termination tests are sampled every ``measure_dt`` (default 5 ms,
a whole number of control steps; every control step when recording) and integrated as
piecewise constant: muscle states change on 20-80 ms time constants, and sampling them
at every 1 ms control step cost more than the controller itself.
Simulations are sharded over worker processes; each worker steps its shard as one
``mujoco.batch.Batch`` with the controller vectorised over the shard.

Termination per simulation: COM below ``min_com_height`` x its initial height (or the
'stand' keyframe's, ``height_reference="stand"``), |root
pitch| above ``max_pitch``, a generalised velocity above ``BLOWUP_VELOCITY``, or a
non-finite state (MuJoCo's automatic reset after an
instability is disabled, so the NaN stays visible). A terminated simulation keeps its measures up to that time.

Determinism: every simulation's arithmetic is independent of the others (row-wise numpy,
one MjData each), so results are bit-identical whatever the worker count or batch mix.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
from dataclasses import dataclass, field

import mujoco
import mujoco.batch
import numpy as np

import horse_mjcf
from horse_mjcf.muscle_params import FPMAX, LMAX, model_l0_f0, muscle_mass_from

from .config import HEIGHT_REFERENCES, SPEED_SOURCES
from .energetics import BatchMetabolicPower, EnergeticsParams
from .measures import (ANTIPHASE_SIGNALS, AlternationMeter, GirdlePhaseMeter, GirdleSplitMeter, MeasureAccumulator,
                       PeriodicityMeter, StepCounter, alternation_term, antiphase_term, clearance_term, joint_limit_torque,
                       mirror_permutation, periodicity_term, pitch_term, split_term, stepping_term)
from .recording import LIMBS, Recording
from .reflex import ReflexLayout, SensorMap, SparseGains, excitation


BLOWUP_VELOCITY = 1e3  # m/s or rad/s: any generalised velocity beyond this is a numerical blow-up
PERIODICITY_SAMPLE_DT = 0.02  # s between the state samples of the periodicity term
PERIODICITY_VELOCITY_TIME = 0.1  # s: velocities enter the periodicity state as qvel x this (rad, m)


@dataclass(frozen=True)
class SimulationSettings:
    """Everything a rollout needs besides the parameters. Times in s, speeds in m/s."""

    variant: str = "17D50M"
    reciprocal_apparatus: bool = False  # couple each hind stifle and hock (horse_mjcf.add_reciprocal_apparatus)
    muscle_strength: float = 1.0  # F0 factor (horse_mjcf.scale_muscle_strength); 1 = the study's model
    duration: float = 10.0
    dt: float = 0.001
    control_dt: float = 0.005
    min_com_height: float = 0.75  # fraction of the reference COM height
    height_reference: str = "initial"  # "initial": each rollout's own start; "stand": the 'stand' keyframe on the floor
    max_pitch: float = 0.7  # rad
    delay_scale: float = 1.0
    delay_overrides: dict = field(default_factory=dict)  # muscle (actuator) name -> s
    v_min: float = 1.4
    v_max: float = 1.6
    weights: dict = field(default_factory=lambda: {"gait": 100.0, "mcot": 0.1, "joint_limit": 0.01, "effort": 0.0})
    effort_exponent: int = 2
    slow_twitch: float = 0.5
    basal_rate: float = 1.51  # W/kg
    limit_torque_threshold: float = 0.0  # N m
    measure_dt: float = 0.005  # s: measures and termination sampled this often (>= control_dt)
    ground_contact: bool = False  # shift the trunk so the lowest hoof sphere touches the floor at t = 0
    stance_at_rest: bool = False  # planted hooves start at rest: stance-limb joint velocities cancel the trunk's
    planted_height: float = 0.01  # m: a hoof whose lowest sphere is this close to the floor counts as planted
    joint_velocities: dict = field(default_factory=dict)  # joint -> rad/s at t = 0 (when the layout has no init.*.vel)
    step_rate: float = 0.8  # steps per limb per s that earn the full stepping credit
    min_swing: float = 0.15  # s: shortest swing that counts as a step
    min_advance: float = 0.2  # m: a step lands at least this far ahead of its lift-off
    step_needs_support: bool = True  # a step counts only if the other limb of its girdle was loaded at lift-off
    alternation_fraction: float = 0.3  # time alone in its girdle per limb (fraction of duration) for full credit
    periodicity_min_lag: float = 0.25  # s: shortest lag (half stride when mirrored) the periodicity term tries
    periodicity_max_lag: float = 1.0  # s: longest lag
    periodicity_start: float = 1.0  # s: the periodicity window runs from here to the end
    periodicity_scale: float = 0.2  # rms state difference (rad; m; velocities x 0.1 s) that scores 1
    periodicity_mirror: bool = True  # compare with the left-right mirror image (half-stride symmetry)
    antiphase_start: float = 1.0  # s: the antiphase window runs from here to the end
    antiphase_signal: str = "velocity"  # hoof fore-aft "velocity" or "position" relative to the COM
    antiphase_floor: float = 0.05  # m/s (velocity) or m (position): signal std below which a swing counts as small
    split_start: float = 1.0  # s: the split window runs from here to the end
    split_floor: float = 1e-6  # m/s: left-right hoof velocity difference floored here before the log
    split_target: float = 0.3  # m/s: log-average left-right difference that scores 0
    clearance_target: float = 0.08  # m: swing rise of a hoof above its lift-off height that scores 0 clearance shortfall
    speed_from: str = "com"  # "com": gait scores the COM speed; "support": min(COM, mean hoof) distance / time
    speed_start: float = 0.0  # s: the gait (speed) term scores the run from here on (a pushed start's coast is free)
    contact_threshold_bw: float = 0.02  # vertical GRF above this fraction of body weight is contact
    assist_height_stiffness: float = 0.0  # N/m: training aid, upward torso force toward the stand's root height
    assist_height_damping: float = 0.0  # N s/m
    assist_pitch_stiffness: float = 0.0  # N m/rad: training aid, torso torque toward the stand's pitch
    assist_pitch_damping: float = 0.0  # N m s/rad
    assist_max_force: float = 1.0  # body weights: the aid pushes up, never more than this
    assist_max_torque: float = 1.0  # body weights x 1 m: pitch torque limit
    state_qpos: tuple | None = None  # (nq,) start posture instead of 'stand' (from a state file)
    state_qvel: tuple | None = None  # (nv,) start velocities; with a state, init.* parameters are deltas
    state_act: tuple | None = None  # (M,) start activations (from a state file that has them)

    def __post_init__(self) -> None:
        if self.height_reference not in HEIGHT_REFERENCES:
            raise ValueError(f"height_reference must be one of {HEIGHT_REFERENCES}, got {self.height_reference!r}")
        if self.speed_from not in SPEED_SOURCES:
            raise ValueError(f"speed_from must be one of {SPEED_SOURCES}, got {self.speed_from!r}")
        if not 0 <= self.speed_start < self.duration:
            raise ValueError(f"speed_start must be in [0, duration ({self.duration:g} s)), got {self.speed_start!r}")
        if self.antiphase_signal not in ANTIPHASE_SIGNALS:
            raise ValueError(f"antiphase_signal must be one of {ANTIPHASE_SIGNALS}, got {self.antiphase_signal!r}")
        if not 0 < self.split_floor < self.split_target:
            raise ValueError(f"need 0 < split_floor < split_target, got {self.split_floor!r}, {self.split_target!r}")

    @property
    def assisted(self) -> bool:
        """Whether the training aid (torso force and torque) is on."""
        return any(v > 0 for v in (self.assist_height_stiffness, self.assist_height_damping,
                                   self.assist_pitch_stiffness, self.assist_pitch_damping))

    def measure_every(self, record: bool = False) -> int:
        """Control steps per measure sample (1 when recording)."""
        if record:
            return 1
        return max(1, int(round(self.measure_dt / (self.dt * self.control_steps))))

    @property
    def control_steps(self) -> int:
        return max(1, int(round(self.control_dt / self.dt)))

    @property
    def n_control(self) -> int:
        return int(round(self.duration / (self.dt * self.control_steps)))


def build_model(settings: SimulationSettings) -> mujoco.MjModel:
    """The horse variant with the settings' timestep and reflex delays."""
    spec = horse_mjcf.spec(settings.variant)
    if settings.reciprocal_apparatus:
        horse_mjcf.add_reciprocal_apparatus(spec)
    if settings.muscle_strength != 1.0:
        horse_mjcf.scale_muscle_strength(spec, settings.muscle_strength)
    overrides = {}
    for muscle, delay in settings.delay_overrides.items():
        overrides[f"{muscle}_len_delayed"] = delay
        overrides[f"{muscle}_frc_delayed"] = delay
    horse_mjcf.set_timestep(spec, settings.dt, settings.delay_scale, overrides)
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


@dataclass
class EvaluationResult:
    """Per-simulation measures, each (N,). ``terms`` holds the weighted cost terms."""

    cost: np.ndarray
    terms: dict
    fell: np.ndarray  # bool
    time_simulated: np.ndarray
    recordings: list | None = None

    def row(self, i: int) -> dict:
        out = {k: float(v[i]) for k, v in self.terms.items()}
        out.update(cost=float(self.cost[i]), fell=bool(self.fell[i]), time_simulated=float(self.time_simulated[i]))
        return out


class _Worker:
    """Model, sensor map and limits of one process; runs shards of simulations."""

    def __init__(self, settings: SimulationSettings, layout: ReflexLayout):
        self.s, self.layout = settings, layout
        self.model = build_model(settings)
        m = self.model
        self.sensors = SensorMap.from_model(m)
        l0, f0 = model_l0_f0(m)
        self.f0 = f0
        self.energetics = EnergeticsParams(mass=muscle_mass_from(f0, l0), body_mass=float(m.body_subtreemass[0]),
                                           slow_twitch=np.full(m.nu, settings.slow_twitch),
                                           basal_rate=settings.basal_rate)
        self.power = BatchMetabolicPower(self.energetics)
        limit = [m.tendon(i) for i in range(m.ntendon) if m.tendon(i).name.endswith("_limit")]
        self.limit_qadr = np.array([m.jnt_qposadr[m.joint(t.name[: -len("_limit")]).id] for t in limit])
        self.limit_lo = np.array([m.tendon_lengthspring[t.id][0] for t in limit])
        self.limit_hi = np.array([m.tendon_lengthspring[t.id][1] for t in limit])
        self.grf_adr = np.array([m.sensor_adr[m.sensor(f"{limb}_grf").id] for limb in LIMBS])
        self.hoof_body = np.array([m.body(horse_mjcf.HOOF_BODY[limb]).id for limb in LIMBS])
        self.delayed = [i for i in range(m.nsensor) if m.sensor_history[i, 0] > 0]
        self.pitch_adr = m.jnt_qposadr[m.joint("root_pitch").id]
        self.root_x_dof = m.jnt_dofadr[m.joint("root_x").id]
        # qpos address of each initial-state joint offset (-1: joint absent in this variant)
        self.offset_qadr = np.array([m.jnt_qposadr[m.joint(j).id] if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) >= 0
                                     else -1 for j in layout.init_joints], dtype=int)
        self.root_z_adr = m.jnt_qposadr[m.joint("root_z").id]
        self.hoof_geoms = hoof_spheres(m)
        self.hoof_geoms_of = [np.array([g for g in self.hoof_geoms if m.geom_bodyid[g] == b]) for b in self.hoof_body]
        if len({len(g) for g in self.hoof_geoms_of}) != 1:
            raise ValueError("every hoof needs the same number of contact spheres")
        self.hoof_sphere_grid = np.stack(self.hoof_geoms_of)  # (4, S) geom ids per limb
        self.hoof_sphere_radius = m.geom_size[self.hoof_sphere_grid, 0]  # (4, S) m
        self.limb_dofs = [self._chain_dofs(b) for b in self.hoof_body]
        # qvel address of each initial-state joint (-1: absent), for init.<joint>.vel
        self.offset_dadr = np.array([m.jnt_dofadr[m.joint(j).id] if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) >= 0
                                     else -1 for j in layout.init_joints], dtype=int)
        self.scratch = mujoco.MjData(m)
        # periodicity state: qpos without root_x, then qvel x PERIODICITY_VELOCITY_TIME
        qnames = [m.joint(j).name for j in range(m.njnt)]
        self.period_qadr = np.array([m.jnt_qposadr[j] for j in range(m.njnt) if qnames[j] != "root_x"])
        self.period_dadr = np.array([m.jnt_dofadr[j] for j in range(m.njnt)])
        names = [qnames[j] for j in range(m.njnt) if qnames[j] != "root_x"] + qnames
        self.period_mirror = mirror_permutation(names) if settings.periodicity_mirror else None
        stand = stand_on_floor(m)
        self.stand_com_z = float(stand.subtree_com[0, 2])
        self.weight = self.energetics.body_mass * float(-m.opt.gravity[2])  # N
        self.assist_ref = (float(stand.qpos[self.root_z_adr]), float(stand.qpos[self.pitch_adr]))  # m, rad
        self.stand_pitch = self.assist_ref[1]  # rad, the pitch term's reference
        self.torso = m.body("torso").id
        self.assist_dofs = (m.jnt_dofadr[m.joint("root_z").id], m.jnt_dofadr[self.model.joint("root_pitch").id])

    def grade_wrench(self, grades: np.ndarray) -> np.ndarray:
        """(N, nbody, 6) xfrc_applied that turns level ground into a slope of each row's grade.

        grades (N,): rise over run, positive downhill in the direction of travel (+x). Gravity
        tilted by theta = arctan(grade) differs from the level one by m_b g (sin theta, 0,
        1 - cos theta) on every body b, applied at its centre of mass (where MuJoCo applies
        xfrc_applied), so the floor stays level in the model and the horse walks on a slope.
        """
        m = self.model
        g = float(np.linalg.norm(m.opt.gravity))
        theta = np.arctan(np.asarray(grades, dtype=float))
        w = np.zeros((theta.size, m.nbody, 6))
        w[:, :, 0] = np.sin(theta)[:, None] * m.body_mass[None, :] * g
        w[:, :, 2] = (1.0 - np.cos(theta))[:, None] * m.body_mass[None, :] * g
        return w

    def assist_wrench(self, qpos: np.ndarray, qvel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Training aid on the torso: upward force, N, and pitch torque, N m, each (N,).

        Springs and dampers toward the stand's root height and pitch; the force only pushes up
        and is capped at assist_max_force body weights, the torque at +-assist_max_torque x m g x 1 m.
        """
        s, (z0, p0) = self.s, self.assist_ref
        za, pa = self.root_z_adr, self.pitch_adr
        zd, pd = self.assist_dofs
        force = s.assist_height_stiffness * (z0 - qpos[:, za]) - s.assist_height_damping * qvel[:, zd]
        torque = s.assist_pitch_stiffness * (p0 - qpos[:, pa]) - s.assist_pitch_damping * qvel[:, pd]
        return (np.clip(force, 0.0, s.assist_max_force * self.weight),
                np.clip(torque, -s.assist_max_torque * self.weight, s.assist_max_torque * self.weight))

    def periodicity_state(self, qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
        """(N, D) state the periodicity term compares: qpos without root_x, qvel x 0.1 s."""
        return np.concatenate([qpos[:, self.period_qadr], PERIODICITY_VELOCITY_TIME * qvel[:, self.period_dadr]], axis=1)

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
        """(4,) bool, LH LF RF RH: the hoof's lowest sphere within planted_height of the floor (kinematics done)."""
        m = self.model
        return np.array([(d.geom_xpos[g, 2] - m.geom_size[g, 0]).min() < self.s.planted_height for g in self.hoof_geoms_of])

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

    # -------------------------------------------------------------- initial states
    def initial_state(self, params_row: np.ndarray, gains=None) -> dict:
        """qpos, qvel, act, history rows of one simulation, sensor history prefilled.

        With ``gains`` (that row's ReflexGains), activation starts at the controller's own
        initial excitation (computed from the prefilled sensors, then prefilled again), as
        if the reflexes had been running before t = 0; without, activation starts at 0. A state
        file's activations (``state_act``), when it has them, are used instead of either.
        """
        if self.s.state_act is not None:  # a state saved in mid-gait carries its own activations
            return self._initial_state(params_row, np.asarray(self.s.state_act))
        state = self._initial_state(params_row, None)
        if gains is None:
            return state
        F, L = self.sensors.signals(self.scratch.sensordata[None])
        ff = self.layout.feedforward(params_row)
        return self._initial_state(params_row, excitation(gains, F, L, None if ff is None else ff.at(0.0))[0])

    def _initial_state(self, params_row: np.ndarray, act0) -> dict:
        m, d = self.model, self.scratch
        init = self.layout.initial_state(params_row[None])
        mujoco.mj_resetDataKeyframe(m, d, m.key("stand").id)
        if self.s.state_qpos is not None:
            d.qpos[:], d.qvel[:] = self.s.state_qpos, self.s.state_qvel
        d.qpos[self.pitch_adr] += init.pitch[0]
        present = self.offset_qadr >= 0
        d.qpos[self.offset_qadr[present]] += init.joint_offsets[0, present]
        if self.s.state_qpos is not None:
            d.qvel[self.root_x_dof] += init.forward_speed[0]
        else:
            d.qvel[self.root_x_dof] = init.forward_speed[0]
        if self.s.ground_contact:
            set_down(self.model, d)
        if self.s.stance_at_rest:
            self._stance_velocities(d)
        if self.layout.init_velocities:
            has = self.offset_dadr >= 0
            d.qvel[self.offset_dadr[has]] += init.joint_velocities[0, has]
        else:
            for j, v in self.s.joint_velocities.items():
                d.qvel[m.jnt_dofadr[m.joint(j).id]] += v
        if act0 is not None:
            d.act[:] = act0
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

    def hoof_floor_clearance(self, geom_xpos: np.ndarray) -> np.ndarray:
        """(N, 4) m: height of each hoof's lowest contact-sphere point above the floor (z = 0),
        from geom_xpos (N, ngeom, 3); slightly negative while a sphere presses into it."""
        return (geom_xpos[:, self.hoof_sphere_grid, 2] - self.hoof_sphere_radius).min(axis=2)

    # -------------------------------------------------------------- rollout
    def run(self, params: np.ndarray, record: bool = False, *, stop_when_all_dead: bool = True,
            return_ctrl: bool = False, return_signals: bool = False, grades: np.ndarray | None = None,
            step_dead: bool | None = None) -> dict:
        """Closed-loop rollout of (n, P) parameter rows; measures per row, each (n,).

        grades (n,), if given: each row walks on a slope of that grade (rise over run, + downhill
        in +x; ``grade_wrench``); None or all zero: level ground, exactly the plain rollout.

        stop_when_all_dead=False keeps stepping (dead rows with ctrl 0) to the full duration,
        for benchmarks. return_ctrl=True adds "ctrl" (n, steps, M), the excitation applied at
        each control step (held for control_steps physics steps), and "state0" (n, nstate),
        the batch's mjSTATE_INTEGRATION rows at t = 0, to replay the same run open loop (not
        with the training aid on: its torso wrench is not part of ctrl). return_signals=True adds
        "F" and "L" (n, steps, M), the delayed normalised forces and fibre lengths the controller
        read at each control step (what tools/clone_reflexes.py fits gains to), and "ctrl".

        step_dead: whether a row that fell is still stepped (with ctrl 0) while others live. None
        (default): only where its trajectory after the fall is returned (record, return_ctrl,
        return_signals, or stop_when_all_dead=False); otherwise only the live rows are stepped
        (``Batch.step(ids=...)``), which changes no measure, cost or term (each is accumulated
        over the time alive; tests/test_rollout.py checks it bit for bit) and saves the physics of
        every fallen row: in a fade generation most rows fall in the first seconds, and one
        survivor would otherwise keep its whole shard stepping for 20 s.
        """
        s, m = self.s, self.model
        if return_ctrl and s.assisted:
            raise ValueError("return_ctrl: an assisted rollout cannot be replayed open loop (the aid is not in ctrl)")
        params = np.atleast_2d(params)
        n = params.shape[0]
        if step_dead is None:
            step_dead = record or return_ctrl or return_signals or not stop_when_all_dead
        sloped = grades is not None and bool(np.any(np.asarray(grades) != 0))
        if sloped:
            grades = np.asarray(grades, dtype=float)
            if grades.shape != (n,) or not np.isfinite(grades).all():
                raise ValueError(f"grades: expected ({n},) finite values, got shape {grades.shape}")
            if return_ctrl:
                raise ValueError("return_ctrl: a rollout on a slope cannot be replayed open loop (the slope is not in ctrl)")
        gains = self.layout.gains(params)
        sparse = SparseGains.from_dense(gains, self.layout.pathway_mask())
        # gait-state layouts: swing-phase gains for the muscles of limbs without ground contact
        swing = (SparseGains.from_dense(self.layout.gains(params, "swing"), self.layout.pathway_mask())
                 if self.layout.gait_state else None)
        muscle_limb = np.array(self.layout.muscle_limb, dtype=int)
        ff = self.layout.feedforward(params)  # None unless the (non-study) feedforward option is on
        batch = mujoco.batch.Batch(m, n, nthread=1)
        fields = ("qpos", "qvel", "act", "ctrl", "history", "time", "sensordata", "actuator_length",
                  "actuator_velocity", "actuator_force", "subtree_com", "xpos", "geom_xpos") + (("xfrc_applied",) if s.assisted or sloped else ())
        f = {k: batch.bind(k) for k in fields}  # every bound output is copied after each step call
        slope = self.grade_wrench(grades) if sloped else None
        for i in range(n):
            st = self.initial_state(params[i], _row(gains, i))
            for k, v in st.items():
                f[k][i] = v
        f["time"][:] = 0.0
        batch.forward()
        com0 = f["subtree_com"][:, 0, :].copy()
        fall_z = s.min_com_height * (com0[:, 2] if s.height_reference == "initial" else self.stand_com_z)
        last_com = com0.copy()  # COM at termination; com0 for a row dead at its first control step
        hoof0 = f["xpos"][:, self.hoof_body, 0].copy()
        last_hoof = hoof0.copy()
        state0 = batch.state.copy() if return_ctrl else None
        ctrl_hist = np.zeros((n, s.n_control, m.nu)) if return_ctrl or return_signals else None
        sig_hist = (np.zeros((n, s.n_control, m.nu)), np.zeros((n, s.n_control, m.nu))) if return_signals else None
        every = s.measure_every(record)
        acc = MeasureAccumulator(n, s.dt * s.control_steps * every, s.v_min, s.v_max, s.limit_torque_threshold,
                                 speed_start=s.speed_start)
        # COM and hoof x where the speed window starts (the start itself unless speed_start > 0)
        com_x_window, hoof_window = com0[:, 0].copy(), hoof0.copy()
        window_open = s.speed_start <= 0
        steps = StepCounter(n, len(self.hoof_body), s.contact_threshold_bw * self.weight, s.min_swing, s.min_advance,
                            partner=(3, 2, 1, 0) if s.step_needs_support else None,  # LH-RH, LF-RF
                            clearance_target=s.clearance_target)
        grf_z_adr = self.grf_adr + 2
        contact_n = s.contact_threshold_bw * self.weight
        alone = AlternationMeter(n, contact_n)
        phase = GirdlePhaseMeter(n, s.antiphase_start, s.antiphase_signal)
        split = GirdleSplitMeter(n, s.split_start, s.split_floor)
        p_every = max(1, int(round(PERIODICITY_SAMPLE_DT / (s.dt * s.control_steps))))
        period = PeriodicityMeter(n, s.n_control // p_every + 1, len(self.period_qadr) + len(self.period_dadr), p_every)
        period.offer(lambda: self.periodicity_state(f["qpos"], f["qvel"]))
        assist_integral = np.zeros(n)  # s x body weights
        ff_integral = np.zeros(n)  # s x mean |feedforward excitation| over muscles
        pitch_sq_integral = np.zeros(n)  # rad^2 s, trunk pitch from the stand's
        alive = np.ones(n, dtype=bool)
        died_at = np.full(n, s.duration)
        rec = _Recorder(n, s.n_control) if record else None
        t_now = 0.0
        reset = ff is not None and self.layout.feedforward_reset > 0
        pll = ff is not None and self.layout.feedforward_pll > 0
        if reset or pll:  # per-limb clock offsets (n, 4), rad: 0 until a touchdown or the loop moves them
            side = np.array([np.pi if limb.startswith("R") else 0.0 for limb in LIMBS])
            offset = np.zeros((n, len(LIMBS)))
        if reset:
            td_angle = self.layout.touchdown_angles(params)
            in_contact = f["sensordata"][:, grf_z_adr] > contact_n
        if pll:
            pll_centre, pll_shift = self.layout.pll_parameters(params)
            dt_c = s.dt * s.control_steps
            hoof_rel = f["xpos"][:, self.hoof_body, 0] - f["subtree_com"][:, 0, 0][:, None]  # (n, 4) m
        for step in range(s.n_control):
            F, L = self.sensors.signals(f["sensordata"])
            if reset or pll:  # body-timed clocks: each limb's clock angle = clock + side + its offset
                clock = 2 * np.pi * ff.frequency[:, None] * t_now  # (n, 1)
                if reset:
                    contact = f["sensordata"][:, grf_z_adr] > contact_n
                    down = contact & ~in_contact & (t_now >= self.layout.feedforward_reset_after)
                    in_contact = contact
                    if down.any():
                        pull = np.angle(np.exp(1j * (td_angle - (clock + side + offset))))  # the short way round
                        offset = np.where(down, offset + self.layout.feedforward_reset * pull, offset)
                else:
                    rel = f["xpos"][:, self.hoof_body, 0] - f["subtree_com"][:, 0, 0][:, None]
                    vel, hoof_rel = (rel - hoof_rel) / dt_c, rel
                    if t_now >= self.layout.feedforward_pll_after:
                        target = hoof_phase(rel - pll_centre, vel, ff.frequency[:, None]) + pll_shift
                        offset = offset + self.layout.feedforward_pll * dt_c * np.angle(
                            np.exp(1j * (target - (clock + side + offset))))
                bias = ff.at_angle(clock + ff.phase[None, :] + offset[:, muscle_limb])
            else:
                bias = None if ff is None else ff.at(t_now)
            u = excitation(sparse, F, L, bias)
            if swing is not None:
                stance = f["sensordata"][:, grf_z_adr] > contact_n  # (n, 4), undelayed contact
                u = np.where(stance[:, muscle_limb], u, excitation(swing, F, L, bias))
            u[~alive] = 0.0
            if bias is not None:
                ff_integral += np.where(alive, np.abs(bias).mean(axis=1), 0.0) * s.dt * s.control_steps
            f["ctrl"][:] = u
            if ctrl_hist is not None:
                ctrl_hist[:, step] = u
            if sig_hist is not None:
                sig_hist[0][:, step], sig_hist[1][:, step] = F, L
            if slope is not None:
                f["xfrc_applied"][:] = slope
            if s.assisted:
                lift, torque = self.assist_wrench(f["qpos"], f["qvel"])
                lift, torque = np.where(alive, lift, 0.0), np.where(alive, torque, 0.0)
                base = slope[:, self.torso] if slope is not None else np.zeros((n, 6))
                f["xfrc_applied"][:, self.torso, 2] = base[:, 2] + lift
                f["xfrc_applied"][:, self.torso, 4] = base[:, 4] + torque  # about world y, the root_pitch axis
                assist_integral += (np.abs(lift) + np.abs(torque)) / self.weight * s.dt * s.control_steps
            if step_dead or alive.all():
                batch.step(nstep=s.control_steps)
            else:
                batch.step(ids=np.flatnonzero(alive), nstep=s.control_steps)
            t_now += s.control_steps * s.dt
            period.offer(lambda: self.periodicity_state(f["qpos"], f["qvel"]))
            if (step + 1) % every and step + 1 < s.n_control:
                continue
            qpos, qvel = f["qpos"], f["qvel"]
            force = -f["actuator_force"]
            Ln = self.sensors.fibre_length(f["actuator_length"])
            passive = muscle_passive_force(Ln, self.f0)
            power = self.power(u, f["act"], Ln, f["actuator_velocity"], force, np.maximum(force - passive, 0.0))
            tau = joint_limit_torque(qpos[:, self.limit_qadr], self.limit_lo, self.limit_hi)
            com = f["subtree_com"][:, 0, :]
            ok = (np.isfinite(qpos).all(1) & (np.abs(qvel) < BLOWUP_VELOCITY).all(1)
                  & (com[:, 2] >= fall_z) & (np.abs(qpos[:, self.pitch_adr]) <= s.max_pitch))
            newly_dead = alive & ~ok
            died_at[newly_dead] = t_now
            alive &= ok
            acc.update(alive, np.where(alive, power, 0.0), np.where(alive, qvel[:, 0], 0.0),
                       np.where(alive[:, None], tau, 0.0), u)
            steps.update(alive, t_now, f["sensordata"][:, grf_z_adr], f["xpos"][:, self.hoof_body, 0],
                         self.hoof_floor_clearance(f["geom_xpos"]))
            alone.update(alive, acc.dt, f["sensordata"][:, grf_z_adr])
            rel_hoof_x = f["xpos"][:, self.hoof_body, 0] - com[:, :1]
            phase.update(alive, t_now, rel_hoof_x)
            split.update(alive, t_now, rel_hoof_x)
            pitch_sq_integral += np.where(alive, (qpos[:, self.pitch_adr] - self.stand_pitch) ** 2, 0.0) * acc.dt
            last_com = np.where(alive[:, None], com, last_com)
            last_hoof = np.where(alive[:, None], f["xpos"][:, self.hoof_body, 0], last_hoof)
            if not window_open and acc.elapsed >= s.speed_start - 1e-9 * acc.dt:
                # the accumulator scores the steps after this sample: measure distances from here
                com_x_window, hoof_window, window_open = last_com[:, 0].copy(), last_hoof.copy(), True
            if rec is not None:
                rec.add(step, t_now, f, u, force, Ln, self.grf_adr, self.hoof_body, power)
            if stop_when_all_dead and not alive.any():
                ctrl_hist = ctrl_hist[:, : step + 1] if ctrl_hist is not None else None
                sig_hist = tuple(a[:, : step + 1] for a in sig_hist) if sig_hist is not None else None
                break
        time_simulated = np.where(alive, s.duration, died_at)
        if s.periodicity_start < s.duration:
            periodic, _ = periodicity_term(period.samples, p_every * s.control_steps * s.dt, time_simulated, s.duration,
                                           s.periodicity_min_lag, s.periodicity_max_lag, s.periodicity_start,
                                           s.periodicity_scale, self.period_mirror)
        else:  # too short to show a repeat (the campaign check refuses a weight on it)
            periodic = np.ones(n)
        antiphase = (antiphase_term(phase, time_simulated, s.duration, s.antiphase_floor)
                     if s.antiphase_start < s.duration else np.ones(n))  # likewise
        split_score = (split_term(split, time_simulated, s.duration, s.split_target)
                       if s.split_start < s.duration else np.ones(n))  # likewise
        res = acc.result(com0[:, 0], last_com[:, 0], s.duration, self.energetics.body_mass, s.weights,
                         effort_exponent=s.effort_exponent,
                         stepping=stepping_term(steps.steps, s.step_rate * s.duration),
                         alternation=alternation_term(alone.alone, s.duration, s.alternation_fraction),
                         periodicity=periodic, assist=assist_integral / s.duration, antiphase=antiphase,
                         feedforward=np.divide(ff_integral, time_simulated, out=np.zeros(n), where=time_simulated > 0),
                         pitch=pitch_term(pitch_sq_integral, time_simulated, s.duration, s.max_pitch),
                         split=split_score, clearance=clearance_term(steps.shortfall, steps.swings),
                         support_distance=(last_hoof - hoof_window).mean(axis=1) if s.speed_from == "support" else None,
                         com_x_speed_start=com_x_window)
        out = {"terms": {k: v for k, v in res.items() if k != "cost"}, "cost": res["cost"],
               "fell": ~alive, "time_simulated": time_simulated}
        if rec is not None:
            out["recordings"] = rec.finish(self, s)
        if return_ctrl:
            out["ctrl"], out["state0"] = ctrl_hist, state0
        if return_signals:
            out["ctrl"], (out["F"], out["L"]) = ctrl_hist, sig_hist
        return out


def hoof_phase(x: np.ndarray, v: np.ndarray, frequency) -> np.ndarray:
    """A hoof's own stride phase, rad: atan2(-v / (2 pi f), x), with x (m) its fore-aft position
    relative to the COM minus the stride's centre, v (m/s) its velocity and f (Hz) the stride
    frequency (controller.feedforward_pll; shapes broadcast). Forward in swing, back in stance."""
    return np.arctan2(-np.asarray(v) / (2 * np.pi * np.asarray(frequency)), x)


def _row(gains, i: int):
    """Row i of a ReflexGains as a batch of one."""
    from .reflex import ReflexGains

    pick = lambda a: None if a is None else a[i: i + 1]
    return ReflexGains(pick(gains.c0), pick(gains.kf), pick(gains.kl), pick(gains.l0ref), gains.rectified)


class _Recorder:
    """Per-control-step copies of what a Recording needs (for small N)."""

    def __init__(self, n: int, steps: int):
        self.rows: list = []

    def add(self, step, t, f, u, force, ln, grf_adr, hoof_body, power):
        sd = f["sensordata"]
        grf = np.stack([sd[:, a: a + 3] for a in grf_adr], axis=1)
        self.rows.append((t, f["qpos"].copy(), f["qvel"].copy(), u.copy(), f["act"].copy(), force.copy(), ln.copy(),
                          grf, f["xpos"][:, hoof_body, :].copy(), f["subtree_com"][:, 0, :].copy(), power.copy()))

    def finish(self, worker: "_Worker", s: SimulationSettings) -> list:
        if not self.rows:
            return []
        cols = list(zip(*self.rows))
        t = np.array(cols[0])
        arrays = [np.stack(c, axis=1) for c in cols[1:]]
        names = [worker.model.actuator(i).name for i in range(worker.model.nu)]
        out = []
        for i in range(arrays[0].shape[0]):
            a = [x[i] for x in arrays]
            out.append(Recording(variant=s.variant, muscle_names=names, time=t, qpos=a[0], qvel=a[1], excitation=a[2],
                                 activation=a[3], muscle_force=a[4], fibre_length=a[5], grf=a[6], hoof_pos=a[7],
                                 com=a[8], metabolic_power=a[9], body_mass=worker.energetics.body_mass,
                                 meta={"dt": s.dt, "control_dt": s.dt * s.control_steps}))
        return out


_WORKER: _Worker | None = None


def _init_worker(settings: SimulationSettings, layout: ReflexLayout) -> None:
    global _WORKER
    # ctrl-C in a terminal signals the whole process group: the parent alone decides (stop after
    # this generation, or abort on a second ctrl-C and terminate the pool); a forked worker would
    # otherwise run the parent's handler too, or die mid-task on the second one
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _WORKER = _Worker(settings, layout)


def _run_shard(args) -> dict:
    params, record, grades, step_dead = args
    return _WORKER.run(params, record, grades=grades, step_dead=step_dead)


class Evaluator:
    """Evaluates (N, P) parameter arrays; ``workers`` processes (1 = in this process)."""

    def __init__(self, settings: SimulationSettings, layout: ReflexLayout, workers: int | None = None):
        self.settings, self.layout = settings, layout
        self.workers = max(1, workers or os.cpu_count() or 1)
        self._pool = None
        self._local: _Worker | None = None

    def _ensure(self):
        if self.workers == 1:
            if self._local is None:
                self._local = _Worker(self.settings, self.layout)
        elif self._pool is None:
            ctx = mp.get_context("fork")
            self._pool = ctx.Pool(self.workers, initializer=_init_worker, initargs=(self.settings, self.layout))

    @property
    def model(self) -> mujoco.MjModel:
        if self._local is None:
            self._local = _Worker(self.settings, self.layout)
        return self._local.model

    def evaluate(self, params: np.ndarray, record: bool = False, grades: np.ndarray | None = None,
                 step_dead: bool | None = None) -> EvaluationResult:
        """(N, P) parameter rows -> per-row results; grades (N,): ground slope per row (None: level).
        step_dead as in ``_Worker.run``: None steps fallen rows on only when recording; False with
        record=True leaves each fallen row's recording frozen from its fall on (the same measures,
        less physics, for a caller that ignores what a row does after it fell)."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        if params.shape[1] != self.layout.size:
            raise ValueError(f"expected (N, {self.layout.size}) parameters, got {params.shape}")
        if grades is not None:
            grades = np.asarray(grades, dtype=float).reshape(-1)
            if grades.shape != (params.shape[0],):
                raise ValueError(f"grades: expected ({params.shape[0]},) values, got {grades.shape}")
        self._ensure()
        if self.workers == 1 or params.shape[0] == 1:
            worker = self._local or _Worker(self.settings, self.layout)
            self._local = worker
            parts = [worker.run(params, record, grades=grades, step_dead=step_dead)]
        else:
            # rows dealt out in a fixed shuffled order, not in blocks or in turn: a shard's time is
            # that of its rows still alive, a candidate's robust starts sit side by side and live or
            # fall together, and its nominal start (every K-th row) lives most often
            n_rows = params.shape[0]
            w = min(self.workers, n_rows)
            dealt = np.random.default_rng(n_rows).permutation(n_rows)
            idx = [dealt[k::w] for k in range(w)]
            parts = self._pool.map(_run_shard, [(params[c], record, None if grades is None else grades[c], step_dead)
                                                for c in idx])
        order = np.argsort(np.concatenate(idx)) if len(parts) > 1 else np.arange(params.shape[0])  # back to row order
        cat = lambda arrays: np.concatenate(arrays)[order]  # noqa: E731
        terms = {k: cat([p["terms"][k] for p in parts]) for k in parts[0]["terms"]}
        recs = [r for p in parts for r in p.get("recordings", [])] if record else None
        recs = [recs[i] for i in order] if recs else recs
        return EvaluationResult(cat([p["cost"] for p in parts]), terms, cat([p["fell"] for p in parts]),
                                cat([p["time_simulated"] for p in parts]), recs)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
            self._pool = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

