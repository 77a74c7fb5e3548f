"""The warp backend: a whole generation (population x starts) as one batch of MuJoCo Warp worlds.

``WarpRollout(spec, device=...).run(params)`` rolls out (N, P) parameter rows as N worlds of
one ``mujoco_warp.Data`` on a Warp device (a GPU, or Warp's CPU device for checks). Per control
step, on the device: the delayed normalised signals F, L are read from MuJoCo Warp's native
sensor delays, the reflex law U = clip(C0 + KF F + KL L, 0, 1) is evaluated
(``engine.warp_kernels``), written to ``ctrl`` (0 for a fallen world), and the physics is
stepped ``control_dt / dt`` times. On CUDA the three are recorded once into a CUDA graph and
replayed each control step.

Measures: at every measure sample (``engine.rollout.MEASURE_DT``) a kernel gathers what the cost
terms read (qpos, qvel, act, ctrl, vertical GRFs, actuator length, velocity and force, COM, hoof
and hoof sphere positions: 323 numbers per world, ``SampleLayout``) into one row per world, which
is copied to the host; the fall test and the cost terms' meters (``reflexctl.costs``, the CPU
engine's own code) run there in float64 numpy. Every cost term, present and future, so has one
definition on all backends; the price is a copy per sample (10.6 MB at 8192 worlds) and the
host's numpy pass, which overlaps the device's work: the host scores sample j while the device
runs on to sample j + 1. The fall mask then reaches the device one sample later than on the CPU
engine: a fallen world gets ctrl 0 and is parked at its start pose, at rest
(``warp_kernels.park_fallen``), so it cannot blow up or pile up contacts while the others go
on. Nothing of a world after its fall enters a measure (its measures stop at the fall, as on
the CPU engine), so the lag changes no result. The run stops when every world has fallen.

Precision: MuJoCo Warp computes in float32 (the CPU engine in float64). After one step qpos
agrees with MuJoCo's to ~1e-7 (qvel to ~1e-4); a closed-loop trajectory drifts away from the CPU
engine's as any chaotic rollout does under rounding (docs/gpu.md gives the measured tolerances).
Costs are close to, not equal to, the CPU engine's. On Warp's CPU device a row's result is
repeatable and independent of the rows beside it (tested); on a GPU that is not yet checked.

Not on the device: the initial state of each row (``engine.starts``, MuJoCo on the host, as the
CPU engine does it) and recordings (``record=True`` is rolled out by the CPU engine, so a replay
is the CPU engine's). Add-on controllers (feedforward pattern, gait state) and motor noise are not
supported here: the campaign is refused with the reason before any work.

Shapes: N = worlds (rows), P = parameters, M = muscles, K = reflex pathways.
"""

from __future__ import annotations

import copy
import importlib.util
import time
from dataclasses import dataclass

import mujoco
import numpy as np

from ..config import ConfigError
from ..controllers import ReflexLayout, SparseGains, is_pure
from ..costs import Meter, RolloutEnd, RolloutInfo, Sample, build_meters, combine
from ..costs.joint_limit import joint_limit_torque
from .evaluator import EvaluationResult
from .model import muscle_passive_force
from .rollout import BLOWUP_VELOCITY, CONTACT_THRESHOLD_BW, BatchRollout, RolloutSpec

WARP_MISSING = ("warp needs MuJoCo Warp, an optional extra: pip install -e '.[gpu]' "
                "(mujoco-warp and warp-lang)")
CONTACTS_PER_WORLD = 24  # contact slots per world: the horse's 21 floor-touching geoms (a capsule gives 2)
ROWS_PER_CONTACT = 4  # constraint rows of a condim-3 contact with pyramidal friction cones


class WarpUnavailable(ConfigError):
    """The warp backend cannot run here: MuJoCo Warp is not installed, or the execution.device is
    not one this machine has. A ConfigError (file, key, reason), so the command line prints it as
    bad input, before any work."""

    def __init__(self, campaign_name: str, key: str, text: str) -> None:
        super().__init__(f"campaign {campaign_name}", key, text)


def warp_installed() -> bool:
    """Whether mujoco_warp and warp can be imported (without importing them)."""
    return importlib.util.find_spec("mujoco_warp") is not None and importlib.util.find_spec("warp") is not None


def require_warp(device: str, campaign_name: str = "<campaign>") -> tuple:
    """The ``(warp, mujoco_warp, warp.Device)`` for ``device`` ('cpu', 'cuda', 'cuda:N').

    WarpUnavailable (naming execution.backend or execution.device) when the package is missing,
    no CUDA device is visible, or the numbered device does not exist.
    """
    if not warp_installed():
        raise WarpUnavailable(campaign_name, "execution.backend", WARP_MISSING)
    import warp  # noqa: PLC0415  (imported only when this backend is used)

    warp.config.log_level = warp.LOG_WARNING  # no banner and no line per kernel module loaded
    import mujoco_warp  # noqa: PLC0415

    warp.init()
    if device.startswith("cuda"):
        count = warp.get_cuda_device_count()
        if count == 0:
            raise WarpUnavailable(campaign_name, "execution.device",
                                  f"{device}: Warp sees no CUDA GPU on this machine (no GPU or no NVIDIA driver); "
                                  "use device: cpu to check the backend on Warp's CPU device (slow), or backend: local")
        index = int(device.split(":")[1]) if ":" in device else 0
        if index >= count:
            raise WarpUnavailable(campaign_name, "execution.device",
                                  f"{device}: this machine has {count} CUDA device(s), cuda:0 to cuda:{count - 1}")
    return warp, mujoco_warp, warp.get_device(device)


def check_supported(campaign, layout: ReflexLayout) -> None:
    """ConfigError when the campaign asks for what this backend does not run on the device."""
    name = f"campaign {campaign.name}"
    if not is_pure(layout):
        raise ConfigError(name, "execution.backend",
                          "warp runs the study's reflex law only (no feedforward pattern, no gait state); this "
                          "campaign's controller has an add-on: use backend local or ray")
    if campaign.simulation.motor_noise > 0.0:
        raise ConfigError(name, "execution.backend",
                          "warp does not apply simulation.motor_noise; use backend local or ray, or motor_noise: 0")


@dataclass(frozen=True)
class SampleLayout:
    """Column blocks of one measure sample row (``warp_kernels.gather_sample``): name -> (start,
    stop). qpos (nq), qvel (nv), act (na), ctrl (M), grf_z (4), actuator_length, _velocity,
    _force (M each), com (3), hoof_pos (4 x 3), sphere_z (4 x S hoof spheres)."""

    blocks: dict
    width: int
    spheres: tuple  # (4, S)

    @classmethod
    def of(cls, model: mujoco.MjModel, hoof_sphere_grid: np.ndarray) -> "SampleLayout":
        sizes = [("qpos", model.nq), ("qvel", model.nv), ("act", model.na), ("ctrl", model.nu), ("grf_z", 4),
                 ("actuator_length", model.nu), ("actuator_velocity", model.nu), ("actuator_force", model.nu),
                 ("com", 3), ("hoof_pos", 12), ("sphere_z", hoof_sphere_grid.size)]
        blocks, c = {}, 0
        for name, size in sizes:
            blocks[name] = (c, c + size)
            c += size
        return cls(blocks, c, hoof_sphere_grid.shape)

    def split(self, rows: np.ndarray) -> dict:
        """(N, width) float32 rows -> name -> float64 (N, ...) arrays (hoof_pos (N, 4, 3), sphere_z (N, 4, S))."""
        out = {name: rows[:, a:b].astype(float) for name, (a, b) in self.blocks.items()}
        out["hoof_pos"] = out["hoof_pos"].reshape(-1, 4, 3)
        out["sphere_z"] = out["sphere_z"].reshape(-1, *self.spheres)
        return out


@dataclass
class _Worlds:
    """Device arrays of one batch size n: the MuJoCo Warp data and the controller's arrays."""

    n: int
    data: object
    F: object  # (n, M) delayed normalised force
    L: object  # (n, M) delayed normalised fibre length
    c0: object  # (n, M)
    kf: object  # (n, K)
    kl: object  # (n, K)
    l0ref: object  # (n, K), or (1, 1) unused without a length offset
    alive: object  # (n,) int32, 1 = alive
    qpos0: object  # (n, nq) start pose a fallen world is parked at
    stage: object  # (n, S) the last measure sample, on the device
    landing: tuple  # two (n, S) host arrays (pinned on CUDA) the samples are copied into in turn
    graph: object = None  # the CUDA graph of one control step (CUDA only)
    graph_key: tuple = ()


class WarpRollout:
    """Model and controller arrays on one Warp device; rolls out batches of rows as worlds.

    spec: a RolloutSpec or a Campaign; layout: the controller layout (default: the campaign's);
    device: a Warp device string ('cuda:0', 'cpu'). The CPU engine of the same spec
    (``self.host``, a BatchRollout) supplies the initial states, the meters' set-up and
    recordings. After each run, ``last_timing`` splits its wall time (s): "start" (initial
    states on the host, upload, forward), "host" (scoring the samples: fall test and meters,
    overlapping the device's work on CUDA) and "device" (the rest of the loop: launching the
    control steps and waiting for the device and the copies).
    """

    def __init__(self, spec: "RolloutSpec | object", layout: ReflexLayout | None = None, device: str = "cuda:0") -> None:
        campaign = spec.campaign if isinstance(spec, RolloutSpec) else spec
        self.wp, self.mjw, self.device = require_warp(device, campaign.name)
        self.host = host = BatchRollout(spec, layout)
        check_supported(host.campaign, host.layout)
        self.spec, self.campaign, self.layout, self.model = host.spec, host.campaign, host.layout, host.model
        self._mask = self.layout.pathway_mask()
        m = copy.copy(host.model)
        # MuJoCo Warp never resets an unstable world (a NaN stays visible, as the CPU engine has it
        # with mjDSBL_AUTORESET) and refuses the flag itself
        m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
        wp = self.wp
        with wp.ScopedDevice(self.device):
            self.mw = self.mjw.put_model(m)
            s = host.sensors
            i32 = lambda a: wp.array(np.asarray(a, dtype=np.int32), dtype=wp.int32)  # noqa: E731
            f32 = lambda a: wp.array(np.asarray(a, dtype=np.float32), dtype=wp.float32)  # noqa: E731
            self._sens = (i32(s.frc_adr), i32(s.len_adr), f32(-1.0 / s.f0), f32(1.0 / s.l0), f32(s.lr0),
                          f32(s.range0))
            self._gather_idx = (i32(host.grf_adr + 2), i32(host.hoof_body), i32(host.hoof_sphere_grid.reshape(-1)))
        self.samples = SampleLayout.of(host.model, host.hoof_sphere_grid)
        self._worlds: _Worlds | None = None
        self._source = self._starts = None
        self.last_timing: dict[str, float] = {}

    # ------------------------------------------------------------------ device arrays
    def release(self) -> None:
        """Free the worlds' device arrays (allocated again by the next run)."""
        self._worlds = None

    def _allocate(self, n: int, K: int) -> _Worlds:
        wp, m = self.wp, self.model
        if self._worlds is not None and self._worlds.n == n and self._worlds.kf.shape[1] == K:
            return self._worlds
        with wp.ScopedDevice(self.device):
            data = self.mjw.make_data(m, nworld=n, nconmax=CONTACTS_PER_WORLD,
                                      njmax=ROWS_PER_CONTACT * CONTACTS_PER_WORLD + m.njnt + m.ntendon)
            z = lambda *shape: wp.zeros(shape, dtype=wp.float32)  # noqa: E731
            width = self.samples.width
            landing = tuple(wp.zeros((n, width), dtype=wp.float32, device="cpu", pinned=self.device.is_cuda)
                            for _ in range(2))
            self._worlds = _Worlds(n, data, z(n, m.nu), z(n, m.nu), z(n, m.nu), z(n, K), z(n, K), z(n, K),
                                   wp.ones(n, dtype=wp.int32), z(n, m.nq), z(n, width), landing)
        return self._worlds

    def _control_step(self, w: _Worlds, length_offset: int, rectified: int, control_steps: int) -> None:
        """Signals, reflex law and control_steps physics steps on the device (one CUDA graph)."""
        wp, mjw, d, nu = self.wp, self.mjw, w.data, self.model.nu

        def launch() -> None:
            wp.launch(_kernels().delayed_signals, dim=(w.n, nu), inputs=[d.sensordata, *self._sens],
                      outputs=[w.F, w.L])
            wp.launch(_kernels().reflex_excitation, dim=(w.n, nu),
                      inputs=[w.F, w.L, w.c0, w.kf, w.kl, w.l0ref, self._source, self._starts, length_offset,
                              rectified, w.alive], outputs=[d.ctrl])
            for _ in range(control_steps):
                mjw.step(self.mw, d)

        if not self.device.is_cuda:
            launch()
            return
        key = (length_offset, rectified, control_steps, id(self._source))
        if w.graph is None or w.graph_key != key:
            with wp.ScopedCapture(device=self.device) as capture:
                launch()
            w.graph, w.graph_key = capture.graph, key
        wp.capture_launch(w.graph)

    def _upload_gains(self, w: _Worlds, gains: SparseGains) -> bool:
        """The rows' gains into the worlds' arrays (float32); whether they have length offsets."""
        wp = self.wp
        if self._source is None or len(gains.source) != self._source.shape[0]:
            self._source = wp.array(gains.source.astype(np.int32), dtype=wp.int32)
            self._starts = wp.array(np.append(gains.starts, len(gains.source)).astype(np.int32), dtype=wp.int32)
        w.c0.assign(gains.c0.astype(np.float32))
        w.kf.assign(gains.kf.astype(np.float32))
        w.kl.assign(gains.kl.astype(np.float32))
        if gains.l0ref is not None:
            w.l0ref.assign(gains.l0ref.astype(np.float32))
        return gains.l0ref is not None

    def excitation(self, params: np.ndarray, sensordata: np.ndarray, alive: np.ndarray | None = None) -> np.ndarray:
        """(N, M) excitation the device's reflex law gives (N, P) rows for sensordata (N,
        nsensordata) (the delayed sensors as MuJoCo writes them); alive (N,) bool, default all:
        a fallen row gets 0. The law alone, no physics step: for checks against the CPU law."""
        wp = self.wp
        params = np.atleast_2d(np.asarray(params, dtype=float))
        n = params.shape[0]
        sensordata = np.asarray(sensordata, dtype=float)
        if sensordata.shape != (n, self.model.nsensordata):
            raise ValueError(f"sensordata: expected ({n}, {self.model.nsensordata}), got {sensordata.shape}")
        gains = SparseGains.from_dense(self.layout.gains(params, "stance"), self._mask)
        w = self._allocate(n, len(gains.source))
        d = w.data
        with wp.ScopedDevice(self.device):
            offset = self._upload_gains(w, gains)
            w.alive.assign((np.ones(n, dtype=bool) if alive is None else np.asarray(alive, dtype=bool)).astype(np.int32))
            d.sensordata.assign(sensordata.astype(np.float32))
            wp.launch(_kernels().delayed_signals, dim=(n, self.model.nu), inputs=[d.sensordata, *self._sens],
                      outputs=[w.F, w.L])
            wp.launch(_kernels().reflex_excitation, dim=(n, self.model.nu),
                      inputs=[w.F, w.L, w.c0, w.kf, w.kl, w.l0ref, self._source, self._starts, int(offset),
                              int(gains.rectified), w.alive], outputs=[d.ctrl])
            return d.ctrl.numpy().astype(float)

    # ------------------------------------------------------------------ rollout
    def run(self, params: np.ndarray, *, start_ids: np.ndarray | None = None, stop_when_all_dead: bool = True,
            return_signals: bool = False, return_qpos: bool = False) -> dict:
        """Closed-loop rollout of (N, P) parameter rows as N worlds; each term and measure (N,).

        The dict has the CPU engine's keys (``BatchRollout.run``): "terms", "cost", "fell",
        "time_simulated". start_ids (N,): each row's start (default 0). stop_when_all_dead=False
        keeps stepping to the full duration (benchmarks). return_signals adds "F", "L" and "ctrl"
        (N, steps, M): the delayed signals and excitation of each control step, copied back every
        control step (for checks: slow). return_qpos adds "qpos" (N, samples, nq) and "t"
        (samples,) s, the state at each measure sample.
        """
        wp, host, c, m = self.wp, self.host, self.campaign, self.model
        t_start = time.perf_counter()
        sim, term = c.simulation, c.simulation.termination
        params = np.atleast_2d(np.asarray(params, dtype=float))
        n = params.shape[0]
        if params.shape[1] != self.layout.size:
            raise ValueError(f"expected (N, {self.layout.size}) parameters, got {params.shape}")
        ids = np.zeros(n, dtype=int) if start_ids is None else np.asarray(start_ids, dtype=int).reshape(-1)
        if ids.shape != (n,) or ids.min() < 0 or ids.max() >= len(self.spec.starts):
            raise ValueError(f"start_ids: expected ({n},) indices below {len(self.spec.starts)}, got {ids!r}")
        gains = SparseGains.from_dense(self.layout.gains(params, "stance"), self._mask)
        K = len(gains.source)
        w = self._allocate(n, K)
        d = w.data
        states = [host.initial_state(params[i], int(ids[i])) for i in range(n)]
        stack = lambda key: np.stack([s[key] for s in states])  # noqa: E731
        with wp.ScopedDevice(self.device):
            offset = self._upload_gains(w, gains)
            self.mjw.reset_data(self.mw, d)
            for name, value in (("qpos", stack("qpos")), ("qvel", stack("qvel")), ("act", stack("act")),
                                ("history", stack("history"))):
                getattr(d, name).assign(value.astype(np.float32))
            w.qpos0.assign(stack("qpos").astype(np.float32))
            w.alive.fill_(1)
            d.time.zero_()
            d.ctrl.zero_()
            self.mjw.forward(self.mw, d)
            wp.synchronize_device(self.device)
            self.last_timing = {"start": time.perf_counter() - t_start, "device": 0.0, "host": 0.0}
            return self._loop(w, ids, offset, bool(gains.rectified), stop_when_all_dead, return_signals,
                              return_qpos, sim, term, m)

    def _sample_to_host(self, w: _Worlds, slot: int):
        """Gather the sample on the device and start its copy into landing[slot]; the event to
        wait for before reading it (None on the CPU device, where the copy is done on return)."""
        wp, d = self.wp, w.data
        wp.launch(_kernels().gather_sample, dim=w.n,
                  inputs=[d.qpos, d.qvel, d.act, d.ctrl, d.sensordata, d.actuator_length, d.actuator_velocity,
                          d.actuator_force, d.subtree_com, d.xpos, d.geom_xpos, *self._gather_idx],
                  outputs=[w.stage])
        wp.copy(w.landing[slot], w.stage)
        return wp.record_event() if self.device.is_cuda else None

    def _read(self, w: _Worlds, slot: int, event) -> dict:
        """The sample in landing[slot] (waiting for its copy) as float64 host arrays."""
        if event is not None:
            self.wp.synchronize_event(event)
        return self.samples.split(w.landing[slot].numpy())

    def _loop(self, w: _Worlds, ids, offset, rectified, stop_when_all_dead, return_signals, return_qpos, sim,
              term, m) -> dict:
        """The control steps and samples of one run (``run``).

        The host works on sample j while the device runs the control steps up to sample j + 1:
        sample j is gathered on the device and copied into a host buffer, the next control steps
        are launched, and only then is sample j read and scored. The fall mask it yields reaches the
        device one sample later than on the CPU engine; that only delays when a fallen world gets
        ctrl 0 and is parked, and nothing of a world after its fall enters a measure.
        """
        wp, b, c, d, n = self.wp, self.host, self.campaign, w.data, w.n
        with wp.ScopedDevice(self.device):
            f = self._read(w, 0, self._sample_to_host(w, 0))
        com0 = f["com"].copy()
        fall_z = term.min_com_height * (com0[:, 2] if term.height_reference == "initial" else b.stand_com_z)
        last_com = com0.copy()
        hoof0 = f["hoof_pos"][:, :, 0].copy()
        last_hoof = hoof0.copy()
        every = b.measure_every(False)
        control_dt = sim.dt * b.control_steps
        sample_dt = control_dt * every
        contact_n = CONTACT_THRESHOLD_BW * b.weight
        info = RolloutInfo(n, sim.duration, sample_dt, control_dt, b.energetics.body_mass, b.weight, contact_n,
                           c.measures, self.spec.reference, ids, sim.dt, b.control_steps, model=b.model)
        meters = build_meters(info)
        controlled = [mt for mt in meters.values() if type(mt).control is not Meter.control]
        state = {"window_open": c.measures.speed_start <= 0, "com_x_window": com0[:, 0].copy(),
                 "hoof_window": hoof0.copy(), "last_com": last_com, "last_hoof": last_hoof, "elapsed": 0.0,
                 "time_alive": np.zeros(n), "alive": np.ones(n, dtype=bool), "died_at": np.full(n, sim.duration)}
        sig = ([], [], []) if return_signals else None
        traj, times = ([], []) if return_qpos else (None, None)
        timing = self.last_timing
        pending = None  # (slot, event, t) of the sample copied to the host and not yet scored
        slot, steps_done, t_now = 0, 0, 0.0
        t_loop = time.perf_counter()
        with wp.ScopedDevice(self.device):
            for step in range(b.n_control):
                self._control_step(w, int(offset), int(rectified), b.control_steps)
                steps_done = step + 1
                if sig is not None:
                    for store, arr in zip(sig, (w.F, w.L, d.ctrl)):
                        store.append(arr.numpy().astype(float))
                for meter in controlled:
                    meter.control(state["alive"], control_dt, {})
                t_now = (step + 1) * b.control_steps * sim.dt
                if (step + 1) % every and step + 1 < b.n_control:
                    continue
                slot ^= 1
                event = self._sample_to_host(w, slot)
                if pending is not None:
                    self._score(w, pending, meters, state, fall_z, sample_dt, term, traj, times, timing)
                    if stop_when_all_dead and not state["alive"].any():
                        pending = None  # every world fell by the sample before: this one is not needed
                        break
                pending = (slot, event, t_now)
            if pending is not None:
                self._score(w, pending, meters, state, fall_z, sample_dt, term, traj, times, timing)
            wp.synchronize_device(self.device)
        timing["device"] = time.perf_counter() - t_loop - timing["host"]
        overflow = d.overflow.numpy()
        if overflow.any():
            raise RuntimeError(f"MuJoCo Warp overflow (bitmask {int(np.bitwise_or.reduce(overflow))}) in "
                               f"{int((overflow != 0).sum())} of {n} worlds: more contacts or constraints than the "
                               f"{CONTACTS_PER_WORLD} contacts per world allocated")
        alive, time_alive = state["alive"], state["time_alive"]
        time_simulated = np.where(alive, sim.duration, state["died_at"])
        end = RolloutEnd(sim.duration, time_alive, time_simulated, com0[:, 0], state["last_com"][:, 0],
                         state["com_x_window"], state["hoof_window"], state["last_hoof"])
        terms = {name: meter.finish(end) for name, meter in meters.items()}
        cost = combine(terms, c.measures.weights, n)
        terms["distance"] = end.distance
        terms["mean_speed"] = np.divide(end.distance, time_alive, out=np.zeros(n), where=time_alive > 0)
        terms["time_simulated"] = time_alive.copy()
        out = {"terms": terms, "cost": cost, "fell": ~alive, "time_simulated": time_simulated,
               "steps": steps_done * b.control_steps}
        if sig is not None:
            out["F"], out["L"], out["ctrl"] = (np.stack(x, axis=1) for x in sig)
        if traj is not None:
            out["qpos"], out["t"] = np.stack(traj, axis=1), np.array(times)
        return out

    def _score(self, w: _Worlds, pending, meters, state, fall_z, sample_dt, term, traj, times, timing) -> None:
        """Read one sample, apply the fall test and feed the meters (as ``BatchRollout.run``);
        the new fall mask goes to the device and parks the worlds that fell."""
        slot, event, t_now = pending
        if event is not None:
            self.wp.synchronize_event(event)  # the copy has landed (the device has gone on)
        t0 = time.perf_counter()
        f = self.samples.split(w.landing[slot].numpy())
        b, alive = self.host, state["alive"]
        qpos, qvel, u = f["qpos"], f["qvel"], f["ctrl"]
        force = -f["actuator_force"]
        Ln = b.sensors.fibre_length(f["actuator_length"])
        passive = muscle_passive_force(Ln, b.f0)
        power = b.power(u, f["act"], Ln, f["actuator_velocity"], force, np.maximum(force - passive, 0.0))
        tau = joint_limit_torque(qpos[:, b.limit_qadr], b.limit_lo, b.limit_hi)
        com = f["com"]
        ok = (np.isfinite(qpos).all(1) & (np.abs(qvel) < BLOWUP_VELOCITY).all(1)
              & (com[:, 2] >= fall_z) & (np.abs(qpos[:, b.pitch_adr]) <= term.max_pitch))
        newly_fallen = alive & ~ok
        state["died_at"][newly_fallen] = t_now
        alive &= ok
        hoof_pos = f["hoof_pos"]
        hoof_x = hoof_pos[:, :, 0]
        clearance = (f["sphere_z"] - b.hoof_sphere_radius).min(axis=2)
        sample = Sample(t=t_now, dt=sample_dt, alive=alive, qpos=qpos, qvel=qvel, com=com, u=u,
                        power=np.where(alive, power, 0.0), com_vx=np.where(alive, qvel[:, 0], 0.0),
                        limit_torque=np.where(alive[:, None], tau, 0.0), grf_z=f["grf_z"],
                        hoof_x=hoof_x, hoof_rel_x=hoof_x - com[:, :1], hoof_clearance=clearance, hoof_pos=hoof_pos)
        for meter in meters.values():
            meter.sample(sample)
        if traj is not None:
            traj.append(qpos.copy())
            times.append(t_now)
        state["time_alive"] += np.where(alive, sample_dt, 0.0)
        state["elapsed"] += sample_dt
        state["last_com"] = np.where(alive[:, None], com, state["last_com"])
        state["last_hoof"] = np.where(alive[:, None], hoof_x, state["last_hoof"])
        if not state["window_open"] and state["elapsed"] >= self.campaign.measures.speed_start - 1e-9 * sample_dt:
            # the gait meter scores the samples after this one: measure distances from here
            state["com_x_window"], state["hoof_window"] = state["last_com"][:, 0].copy(), state["last_hoof"].copy()
            state["window_open"] = True
        if newly_fallen.any():
            w.alive.assign(alive.astype(np.int32))
            self.wp.launch(_kernels().park_fallen, dim=w.n, inputs=[w.alive, w.qpos0], outputs=[w.data.qpos, w.data.qvel])
        timing["host"] += time.perf_counter() - t0


def _kernels():
    """engine.warp_kernels, imported on first use (it imports warp)."""
    from . import warp_kernels  # noqa: PLC0415

    return warp_kernels


class WarpEvaluator:
    """The ``Evaluator`` of the warp backend: each evaluate is one batch of N worlds on ``device``.

    spec: a RolloutSpec or a Campaign; layout: the controller layout (default: the campaign's);
    device: a Warp device (default: the campaign's execution.device). ``record=True`` rows are
    rolled out by the CPU engine (a recording is the CPU engine's replay). ``step_dead`` changes
    nothing here: fallen worlds are always parked on the device (module docstring).
    """

    backend = "warp"

    def __init__(self, spec, layout: ReflexLayout | None = None, device: str | None = None) -> None:
        spec = spec if isinstance(spec, RolloutSpec) else RolloutSpec(spec)
        self.device_name = device or spec.campaign.execution.device
        self.rollout = WarpRollout(spec, layout, self.device_name)
        self.spec = self.rollout.spec

    @property
    def layout(self) -> ReflexLayout:
        return self.rollout.layout

    @property
    def model(self) -> mujoco.MjModel:
        return self.rollout.model

    def evaluate(self, params: np.ndarray, record: bool = False, start_ids: np.ndarray | None = None,
                 step_dead: bool | None = None) -> EvaluationResult:
        """(N, P) parameter rows -> per-row results (``Evaluator.evaluate``)."""
        params = np.atleast_2d(np.asarray(params, dtype=float))
        n = params.shape[0]
        ids = np.zeros(n, dtype=int) if start_ids is None else np.asarray(start_ids, dtype=int).reshape(-1)
        if ids.shape != (n,):
            raise ValueError(f"start_ids: expected ({n},) indices, got shape {ids.shape}")
        if record:
            out = self.rollout.host.run(params, True, start_ids=ids, step_dead=step_dead)
            return EvaluationResult(out["cost"], out["terms"], out["fell"], out["time_simulated"],
                                    out.get("recordings"))
        out = self.rollout.run(params, start_ids=ids)
        return EvaluationResult(out["cost"], out["terms"], out["fell"], out["time_simulated"])

    def close(self) -> None:
        """Free the worlds' device memory (the model stays until the evaluator is dropped)."""
        self.rollout.release()

    def __enter__(self) -> "WarpEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
