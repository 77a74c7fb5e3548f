"""Batched closed-loop rollouts on ``mujoco.batch.Batch``: N simulations in one process.

``BatchRollout(spec).run(params)`` rolls out (N, P) parameter rows, each with its own
controller row and initial state, applying the controller once per control step (the
excitation is held for ``control_dt / dt`` physics steps). Measures and the fall test are
sampled every ``MEASURE_DT`` (a whole number of control steps; every control step when
recording) and integrated as piecewise constant by the cost terms' meters (``reflexctl.costs``).

Fall, per row: COM below ``termination.min_com_height`` x its initial height (or the 'stand'
keyframe's, ``height_reference: stand``), |root pitch| above ``termination.max_pitch``, a
generalised velocity above ``BLOWUP_VELOCITY``, or a non-finite state (MuJoCo's automatic reset
after an instability is disabled, so the NaN stays visible). A fallen row keeps its measures up
to its fall and is not stepped on (unless its trajectory after the fall is asked for).

Determinism: every row's arithmetic is independent of the others (row-wise numpy, one MjData
each), so results are bit-identical whatever the batch size, mix or worker count. Motor noise
(``simulation.motor_noise``, ``engine.noise``) keeps this: its draws are keyed by the row's start.
Shapes: N = rows, P = parameters, M = muscles.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import mujoco.batch
import numpy as np

import horse_mjcf
from horse_mjcf.muscle_params import model_l0_f0, muscle_mass_from

from ..controllers import ControlInput, ReflexLayout, SensorMap, build_controller, layout_from_campaign
from ..costs import Meter, RolloutEnd, RolloutInfo, Sample, build_meters, combine
from ..costs.joint_limit import joint_limit_torque
from ..energetics import BatchMetabolicPower, EnergeticsParams
from .noise import MotorNoise
from .model import LIMBS, build_model, hoof_spheres, muscle_passive_force, stand_on_floor
from .recorder import Recorder
from .starts import StartBuilder, campaign_start

BLOWUP_VELOCITY = 1e3  # m/s or rad/s: any generalised velocity beyond this is a numerical blow-up
MEASURE_DT = 0.005  # s between measure samples (a whole number of control steps)
CONTACT_THRESHOLD_BW = 0.02  # vertical GRF above this fraction of body weight is ground contact


@dataclass(frozen=True)
class RolloutSpec:
    """Everything a rollout needs besides the parameters: the campaign (typed), the starts the
    rows may run from (default: the campaign's own) and the tracking reference, if any."""

    campaign: object
    starts: tuple = field(default=None)
    reference: object = None

    def with_starts(self, model: mujoco.MjModel) -> "RolloutSpec":
        """This spec with its default start filled in (the campaign's state file read)."""
        if self.starts is not None:
            return self
        return RolloutSpec(self.campaign, (campaign_start(self.campaign, model),), self.reference)


class BatchRollout:
    """Model, controller and meters' set-up of one process; rolls out batches of rows."""

    def __init__(self, spec: "RolloutSpec | object", layout: ReflexLayout | None = None) -> None:
        if not isinstance(spec, RolloutSpec):
            spec = RolloutSpec(spec)
        c = spec.campaign
        self.model = m = build_model(c)
        self.spec = spec = spec.with_starts(m)
        self.campaign = c
        self.layout = layout if layout is not None else layout_from_campaign(c, m)
        self.controller = build_controller(self.layout)
        self.starts = StartBuilder(m, self.layout, c)
        self.sensors = SensorMap.from_model(m)
        l0, f0 = model_l0_f0(m)
        self.f0 = f0
        self.energetics = EnergeticsParams(mass=muscle_mass_from(f0, l0), body_mass=float(m.body_subtreemass[0]),
                                           slow_twitch=np.full(m.nu, c.measures.slow_twitch),
                                           basal_rate=c.measures.basal_rate)
        self.power = BatchMetabolicPower(self.energetics)
        limit = [m.tendon(i) for i in range(m.ntendon) if m.tendon(i).name.endswith("_limit")]
        self.limit_qadr = np.array([m.jnt_qposadr[m.joint(t.name[: -len("_limit")]).id] for t in limit])
        self.limit_lo = np.array([m.tendon_lengthspring[t.id][0] for t in limit])
        self.limit_hi = np.array([m.tendon_lengthspring[t.id][1] for t in limit])
        self.grf_adr = np.array([m.sensor_adr[m.sensor(f"{limb}_grf").id] for limb in LIMBS])
        self.hoof_body = np.array([m.body(horse_mjcf.HOOF_BODY[limb]).id for limb in LIMBS])
        self.pitch_adr = m.jnt_qposadr[m.joint("root_pitch").id]
        geoms = hoof_spheres(m)
        grid = [np.array([g for g in geoms if m.geom_bodyid[g] == b]) for b in self.hoof_body]
        if len({len(g) for g in grid}) != 1:
            raise ValueError("every hoof needs the same number of contact spheres")
        self.hoof_sphere_grid = np.stack(grid)  # (4, S) geom ids per limb
        self.hoof_sphere_radius = m.geom_size[self.hoof_sphere_grid, 0]  # (4, S) m
        self.stand_com_z = float(stand_on_floor(m).subtree_com[0, 2])
        self.weight = self.energetics.body_mass * float(-m.opt.gravity[2])  # N
        sim = c.simulation
        self.control_steps = max(1, int(round(sim.control_dt / sim.dt)))
        self.n_control = int(round(sim.duration / (sim.dt * self.control_steps)))

    def hoof_floor_clearance(self, geom_xpos: np.ndarray) -> np.ndarray:
        """(N, 4) m: height of each hoof's lowest contact-sphere point above the floor (z = 0),
        from geom_xpos (N, ngeom, 3); slightly negative while a sphere presses into it."""
        return (geom_xpos[:, self.hoof_sphere_grid, 2] - self.hoof_sphere_radius).min(axis=2)

    def initial_state(self, params_row: np.ndarray, start: int = 0, with_controller: bool = True) -> dict:
        """qpos, qvel, act, history of one (P,) row from start ``start``."""
        return self.starts.state(np.asarray(params_row, dtype=float), self.spec.starts[start],
                                 self.controller if with_controller else None)

    def measure_every(self, record: bool = False) -> int:
        """Control steps per measure sample (1 when recording)."""
        if record:
            return 1
        return max(1, int(round(MEASURE_DT / (self.campaign.simulation.dt * self.control_steps))))

    def run(self, params: np.ndarray, record: bool = False, *, start_ids: np.ndarray | None = None,
            stop_when_all_dead: bool = True, return_ctrl: bool = False, return_signals: bool = False,
            step_dead: bool | None = None) -> dict:
        """Closed-loop rollout of (N, P) parameter rows; each term and measure (N,).

        start_ids (N,): the start of each row (index into spec.starts; default all 0).
        stop_when_all_dead=False keeps stepping (dead rows with ctrl 0) to the full duration, for
        benchmarks. return_ctrl adds "ctrl" (N, steps, M), the excitation of each control step,
        and "state0" (N, nstate), the batch's mjSTATE_INTEGRATION rows at t = 0, to replay the run
        open loop. return_signals adds "F" and "L" (N, steps, M), the delayed normalised forces and
        fibre lengths the controller read, and "ctrl". step_dead: whether a fallen row is still
        stepped (ctrl 0) while others live; None: only where its trajectory after the fall is
        returned (record, return_ctrl, return_signals or stop_when_all_dead=False). Skipping them
        changes no measure (each is accumulated over the time alive).
        """
        c, m = self.campaign, self.model
        sim, term = c.simulation, c.simulation.termination
        params = np.atleast_2d(params)
        n = params.shape[0]
        ids = np.zeros(n, dtype=int) if start_ids is None else np.asarray(start_ids, dtype=int).reshape(-1)
        if ids.shape != (n,) or ids.min() < 0 or ids.max() >= len(self.spec.starts):
            raise ValueError(f"start_ids: expected ({n},) indices below {len(self.spec.starts)}, got {ids!r}")
        if step_dead is None:
            step_dead = record or return_ctrl or return_signals or not stop_when_all_dead
        self.controller.reset(params)
        batch = mujoco.batch.Batch(m, n, nthread=1)
        names = ("qpos", "qvel", "act", "ctrl", "history", "time", "sensordata", "actuator_length",
                 "actuator_velocity", "actuator_force", "subtree_com", "xpos", "geom_xpos")
        f = {k: batch.bind(k) for k in names}  # every bound output is copied after each step call
        for i in range(n):
            st = self.initial_state(params[i], int(ids[i]))
            for k, v in st.items():
                f[k][i] = v
        f["time"][:] = 0.0
        batch.forward()
        com0 = f["subtree_com"][:, 0, :].copy()
        fall_z = term.min_com_height * (com0[:, 2] if term.height_reference == "initial" else self.stand_com_z)
        last_com = com0.copy()  # COM at the fall; com0 for a row dead at its first sample
        hoof0 = f["xpos"][:, self.hoof_body, 0].copy()
        last_hoof = hoof0.copy()
        state0 = batch.state.copy() if return_ctrl else None
        ctrl_hist = np.zeros((n, self.n_control, m.nu)) if return_ctrl or return_signals else None
        sig_hist = (np.zeros((n, self.n_control, m.nu)), np.zeros((n, self.n_control, m.nu))) if return_signals else None
        every = self.measure_every(record)
        control_dt = sim.dt * self.control_steps
        sample_dt = control_dt * every
        contact_n = CONTACT_THRESHOLD_BW * self.weight
        info = RolloutInfo(n, sim.duration, sample_dt, control_dt, self.energetics.body_mass, self.weight,
                           contact_n, c.measures, self.spec.reference, ids, sim.dt, self.control_steps,
                           model=self.model)
        meters = build_meters(info)
        controlled = [m for m in meters.values() if type(m).control is not Meter.control]  # per control step
        speed_start = c.measures.speed_start
        com_x_window, hoof_window = com0[:, 0].copy(), hoof0.copy()  # where the speed window opens
        window_open = speed_start <= 0
        grf_z_adr = self.grf_adr + 2
        time_alive, elapsed = np.zeros(n), 0.0
        alive = np.ones(n, dtype=bool)
        died_at = np.full(n, sim.duration)
        rec = Recorder() if record else None
        t_now = 0.0
        noise = MotorNoise(sim.motor_noise, sim.motor_noise_seed, ids, m.nu)
        for step in range(self.n_control):
            F, L = self.sensors.signals(f["sensordata"])
            stance = f["sensordata"][:, grf_z_adr] > contact_n  # (N, 4), undelayed contact
            u = noise.apply(self.controller.step(ControlInput(t_now, F, L, stance)))
            u[~alive] = 0.0
            if controlled:
                outputs = self.controller.outputs()
                for meter in controlled:
                    meter.control(alive, control_dt, outputs)
            f["ctrl"][:] = u
            if ctrl_hist is not None:
                ctrl_hist[:, step] = u
            if sig_hist is not None:
                sig_hist[0][:, step], sig_hist[1][:, step] = F, L
            if step_dead or alive.all():
                batch.step(nstep=self.control_steps)
            else:
                batch.step(ids=np.flatnonzero(alive), nstep=self.control_steps)
            t_now += self.control_steps * sim.dt
            if (step + 1) % every and step + 1 < self.n_control:
                continue
            qpos, qvel = f["qpos"], f["qvel"]
            force = -f["actuator_force"]
            Ln = self.sensors.fibre_length(f["actuator_length"])
            passive = muscle_passive_force(Ln, self.f0)
            power = self.power(u, f["act"], Ln, f["actuator_velocity"], force, np.maximum(force - passive, 0.0))
            tau = joint_limit_torque(qpos[:, self.limit_qadr], self.limit_lo, self.limit_hi)
            com = f["subtree_com"][:, 0, :]
            ok = (np.isfinite(qpos).all(1) & (np.abs(qvel) < BLOWUP_VELOCITY).all(1)
                  & (com[:, 2] >= fall_z) & (np.abs(qpos[:, self.pitch_adr]) <= term.max_pitch))
            died_at[alive & ~ok] = t_now
            alive &= ok
            hoof_pos = f["xpos"][:, self.hoof_body, :]
            hoof_x = hoof_pos[:, :, 0]
            sample = Sample(t=t_now, dt=sample_dt, alive=alive, qpos=qpos, qvel=qvel, com=com, u=u,
                            power=np.where(alive, power, 0.0), com_vx=np.where(alive, qvel[:, 0], 0.0),
                            limit_torque=np.where(alive[:, None], tau, 0.0), grf_z=f["sensordata"][:, grf_z_adr],
                            hoof_x=hoof_x, hoof_rel_x=hoof_x - com[:, :1],
                            hoof_clearance=self.hoof_floor_clearance(f["geom_xpos"]), hoof_pos=hoof_pos)
            for meter in meters.values():
                meter.sample(sample)
            time_alive += np.where(alive, np.ones(n) * sample_dt, 0.0)
            elapsed += sample_dt
            last_com = np.where(alive[:, None], com, last_com)
            last_hoof = np.where(alive[:, None], hoof_x, last_hoof)
            if not window_open and elapsed >= speed_start - 1e-9 * sample_dt:
                # the gait meter scores the samples after this one: measure distances from here
                com_x_window, hoof_window, window_open = last_com[:, 0].copy(), last_hoof.copy(), True
            if rec is not None:
                grf = np.stack([f["sensordata"][:, a: a + 3] for a in self.grf_adr], axis=1)
                rec.add(t_now, qpos, qvel, u, f["act"], force, Ln, grf, hoof_pos, com, power)
            if stop_when_all_dead and not alive.any():
                ctrl_hist = ctrl_hist[:, : step + 1] if ctrl_hist is not None else None
                sig_hist = tuple(a[:, : step + 1] for a in sig_hist) if sig_hist is not None else None
                break
        time_simulated = np.where(alive, sim.duration, died_at)
        end = RolloutEnd(sim.duration, time_alive, time_simulated, com0[:, 0], last_com[:, 0], com_x_window,
                         hoof_window, last_hoof)
        terms = {name: meter.finish(end) for name, meter in meters.items()}
        cost = combine(terms, c.measures.weights, n)
        terms["distance"] = end.distance
        terms["mean_speed"] = np.divide(end.distance, time_alive, out=np.zeros(n), where=time_alive > 0)
        terms["time_simulated"] = time_alive.copy()
        out = {"terms": terms, "cost": cost, "fell": ~alive, "time_simulated": time_simulated}
        if rec is not None:
            out["recordings"] = rec.finish(c.model.variant, [m.actuator(i).name for i in range(m.nu)],
                                           self.energetics.body_mass, {"dt": sim.dt, "control_dt": control_dt})
        if return_ctrl:
            out["ctrl"], out["state0"] = ctrl_hist, state0
        if return_signals:
            out["ctrl"], (out["F"], out["L"]) = ctrl_hist, sig_hist
        return out
