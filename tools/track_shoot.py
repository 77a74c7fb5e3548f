"""Multiple-shooting tracking: tune a pure controller to follow a reference gait from many mid-gait states.

    python tools/track_shoot.py SOURCE PURE_CAMPAIGN OUT_DIR --starts T1 T2 ... --window W
        [--source-campaign C] [--init PARAMS] [--generations G] [--popsize N] [--sigma S]
        [--seed SEED] [--workers 2] [--alive-cap A --speed-band B] [--hoof-scale H] [--method cma|lm]

Why: a pure (constant-gain) controller started from a fast walk's state falls within its first
step (session 30: 0.74 s from the hybrid walk at 1.54 m/s), and a horizon scored by time alive
and speed gives CMA-ES almost nothing to climb there. Here the score is dense instead: SOURCE (any
controller, typically a hybrid walk; a run folder or a parameter file) is replayed once, its
states at the K start times are saved (joint positions and velocities, activations: the form
``tools/save_state.py`` writes), and every candidate of PURE_CAMPAIGN's layout is rolled out from
each of them for W s. Each control sample scores min(1, mean over channels of ((x - x_ref) /
scale)^2), x_ref the source's own trajectory from the same start: the hinge joint angles
(TRACK_SCALE_ANGLE rad), the trunk height (TRACK_SCALE_HEIGHT m) and pitch (TRACK_SCALE_PITCH rad)
and the forward speed (TRACK_SCALE_SPEED m/s); samples after a fall score 1. The cost of a
candidate is the mean over its samples and starts, 0 for a perfect copy of the source, 1 for a
controller that falls at once. Short windows from many phases keep the rollouts short of the chaos
that makes long horizons rugged (multiple shooting); a longer window is a later stage started from
this one's best (``--init OUT/best.yaml``). With ``--alive-cap A`` < 1 a live sample scores at most
A while its forward speed stays within ``--speed-band`` m/s of the source's (else 1), so that once
a window is long enough to lose the track, staying up and going on still pays, and standing still
does not (session 31: without the band a 2 s stage learnt to stop). ``--hoof-scale H`` > 0 adds
8 channels at H m: each hoof's height and its fore-aft place relative to the trunk, so that a
controller whose joints roughly follow but whose hooves scuff the ground in swing (track83's hind
hooves) pays for it. ``--method lm`` replaces
CMA-ES by Levenberg-Marquardt on a smooth (Cauchy) form of the same errors (``_run_lm``); it prints
each trial step's loss beside the linear model's prediction.

PURE_CAMPAIGN must be the study's controller (no feedforward pattern, no gait state) and gives the
model, time steps, termination and layout; its x0 and spreads come from its init_file as in
``reflexctl optimize`` (``--init`` replaces x0). The init.* parameters (deltas to the start
state) are held at 0 and the campaign's initial-state rules (ground_contact, stance_at_rest,
joint_velocities) are off: each start is the source's own state.

OUT_DIR gets ``states/start_<k>.yaml``, ``campaign.yaml`` (PURE_CAMPAIGN from start 0, 20 s: replay
with ``reflexctl evaluate OUT/best.yaml --campaign OUT/campaign.yaml``), ``history.csv`` (per
generation: best, median, the CMA-ES mean's cost, sigma, the best's time alive per start),
``best.yaml``, ``mean.yaml`` and ``checkpoint.pkl``. Rerunning the same command resumes from the
checkpoint (bit for bit: resume == uninterrupted); a different command on the same OUT_DIR is
refused. Exit 2 with a message naming the input on any bad argument, before anything is written.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import multiprocessing as mp
import pickle
import sys
from dataclasses import replace
from pathlib import Path

import cma
import numpy as np
import yaml

from reflexctl.cli import _params_of, evaluate_file
from reflexctl.config import ConfigError
from reflexctl.optimize import layout_from_campaign, settings_from_campaign, start_point
from reflexctl.reflex import read_state_file
from reflexctl.results import atomic_write
from reflexctl.rollout import Evaluator, build_model

sys.path.insert(0, str(Path(__file__).resolve().parent))
from save_state import state_at  # noqa: E402

TRACK_SCALE_ANGLE = 0.1  # rad (~6 deg), hinge joints
TRACK_SCALE_HEIGHT = 0.03  # m, trunk (root_z)
TRACK_SCALE_PITCH = 0.05  # rad, trunk pitch
TRACK_SCALE_SPEED = 0.2  # m/s, forward speed (root_x velocity)
HISTORY_FIELDS = ["generation", "evaluations", "best", "median", "mean_cost", "sigma", "best_so_far",
                  "best_alive"]


class Channels:
    """What is tracked: qpos addresses, the root_x qvel address and, with hoof_scale > 0, the four
    hooves' height and fore-aft place relative to the trunk (root_x); scale (C,) of each channel,
    forward speed last. C = 15 (+ 8 with the hooves)."""

    def __init__(self, model, hoof_scale: float = 0.0):
        q, scale = [], []
        for j in range(model.njnt):
            name = model.joint(j).name
            if name == "root_x":
                continue
            q.append(model.jnt_qposadr[j])
            scale.append(TRACK_SCALE_HEIGHT if name == "root_z" else TRACK_SCALE_PITCH if name == "root_pitch"
                         else TRACK_SCALE_ANGLE)
        self.qadr = np.array(q, dtype=int)
        self.x_adr = int(model.jnt_qposadr[model.joint("root_x").id])
        self.vx_adr = int(model.jnt_dofadr[model.joint("root_x").id])
        self.hoof_scale = hoof_scale
        self.scale = np.array(scale + [hoof_scale] * (8 if hoof_scale > 0 else 0) + [TRACK_SCALE_SPEED])

    def of(self, qpos: np.ndarray, qvel: np.ndarray, hoof_pos: np.ndarray | None = None) -> np.ndarray:
        """(..., C) tracked values of (..., nq) positions, (..., nv) velocities and (..., 4, 3) hoof
        positions (m, world; needed only with hoof_scale > 0)."""
        parts = [qpos[..., self.qadr]]
        if self.hoof_scale > 0:
            parts += [hoof_pos[..., :, 2], hoof_pos[..., :, 0] - qpos[..., self.x_adr, None]]
        return np.concatenate(parts + [qvel[..., self.vx_adr, None]], axis=-1)


def tracking_scores(time: np.ndarray, values: np.ndarray, alive: np.ndarray, ref: np.ndarray,
                    scale: np.ndarray, alive_cap: float = 1.0, speed_band: float = 0.5) -> np.ndarray:
    """(N,) mean per-sample score of N rollouts against one reference.

    time (S,) s of the reference's S samples after t = 0; ref (S, C) the reference there; values
    (N, S', C) the rollouts' tracked channels at the first S' <= S of those times (a batch whose
    rows have all fallen stops early); alive (N,) s each lived; scale (C,). A sample scores
    min(alive_cap, mean_c ((x - ref) / scale)^2), 1 after the row's fall and where it was not
    simulated: with alive_cap < 1 a rollout that has parted from the reference still earns
    1 - alive_cap a sample for staying up, but only while it keeps going: a sample whose forward
    speed (the last channel) is more than speed_band m/s off the reference's scores 1 then (else
    standing still would pay)."""
    n, s_done = values.shape[0], values.shape[1]
    if s_done > len(time):
        raise ValueError(f"values: {s_done} samples, more than the reference's {len(time)}")
    score = np.ones((n, len(time)))
    err = np.mean(((values - ref[None, :s_done]) / scale) ** 2, axis=-1)  # (N, S')
    score[:, :s_done] = np.minimum(alive_cap, err)
    if alive_cap < 1.0:
        off = np.abs(values[:, :, -1] - ref[None, :s_done, -1]) > speed_band
        score[:, :s_done][off] = 1.0
    score[time[None, :] > alive[:, None] + 1e-9] = 1.0
    return score.mean(axis=1)


_EV: list | None = None
_REF: list | None = None
_CH: Channels | None = None
_TIME: np.ndarray | None = None
_ALIVE_CAP = 1.0
_SPEED_BAND = 0.5


def _init_worker(settings_list, layout, refs, alive_cap: float = 1.0, speed_band: float = 0.5,
                 hoof_scale: float = 0.0):
    global _EV, _REF, _CH, _TIME, _ALIVE_CAP, _SPEED_BAND
    _ALIVE_CAP, _SPEED_BAND = alive_cap, speed_band
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _EV = [Evaluator(s, layout, workers=1) for s in settings_list]
    _REF = refs
    _CH = Channels(_EV[0].model, hoof_scale)
    s = settings_list[0]
    _TIME = (np.arange(len(refs[0])) + 1) * s.dt * s.control_steps  # the samples' times, s


def robust_residuals(values: np.ndarray, ref: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """(N, S * C) residuals whose sum of squares is sum over samples of log(1 + E), E the sample's
    mean squared error in scale units (Cauchy loss: ~E while small, slowly saturating once the
    rollout has parted from the reference; smooth, so Levenberg-Marquardt can fit it). values
    (N, S', C) with S' <= S (a batch stopped early repeats its last sample); ref (S, C)."""
    n, s_done = values.shape[:2]
    if s_done < len(ref):
        values = np.concatenate([values, np.repeat(values[:, -1:], len(ref) - s_done, axis=1)], axis=1)
    r = (values - ref[None]) / scale  # (N, S, C)
    e = np.mean(r ** 2, axis=-1)
    w = np.sqrt(np.log1p(e) / np.maximum(e, 1e-300) / r.shape[-1])
    return (r * w[..., None]).reshape(n, -1)


def _score_task(args):
    k, x, with_residuals = args
    # a fallen row is not stepped on (its recording stays frozen at the fall; its samples from
    # then on score 1 whatever they hold): the live rows' rollouts are bit for bit the same, and
    # the physics of every fallen row to the window's end is saved
    res = _EV[k].evaluate(x, record=True, step_dead=False)
    alive = res.time_simulated
    values = np.stack([_CH.of(r.qpos, r.qvel, r.hoof_pos) for r in res.recordings])
    out = (tracking_scores(_TIME, values, alive, _REF[k], _CH.scale, _ALIVE_CAP, _SPEED_BAND), alive)
    return out + (robust_residuals(values, _REF[k], _CH.scale),) if with_residuals else out


class Scorer:
    """Scores (N, P) candidates from every start: (N, K) tracking costs, (N, K) time alive and,
    with residuals=True, (N, K * S * C) robust residuals (``robust_residuals``, start by start)."""

    def __init__(self, settings_list, layout, refs, workers: int, alive_cap: float = 1.0, speed_band: float = 0.5,
                 hoof_scale: float = 0.0):
        self.k, self.workers = len(settings_list), workers
        init = (settings_list, layout, refs, alive_cap, speed_band, hoof_scale)
        if workers > 1:
            self.pool = mp.get_context("fork").Pool(workers, initializer=_init_worker, initargs=init)
        else:
            self.pool = None
            _init_worker(*init)

    def __call__(self, x: np.ndarray, residuals: bool = False):
        n = x.shape[0]
        parts = [np.arange(n)[w::self.workers] for w in range(self.workers)] if n > 1 else [np.arange(n)]
        parts = [idx for idx in parts if len(idx)]
        tasks = [(k, x[idx], residuals) for k in range(self.k) for idx in parts]
        done = self.pool.map(_score_task, tasks) if self.pool else [_score_task(t) for t in tasks]
        cost, alive = np.zeros((n, self.k)), np.zeros((n, self.k))
        resid = [None] * self.k
        i = 0
        for k in range(self.k):
            for idx in parts:
                cost[idx, k], alive[idx, k] = done[i][:2]
                if residuals:
                    if resid[k] is None:
                        resid[k] = np.zeros((n, done[i][2].shape[1]))
                    resid[k][idx] = done[i][2]
                i += 1
        if residuals:
            return cost, alive, np.concatenate(resid, axis=1)
        return cost, alive

    def close(self):
        if self.pool is not None:
            self.pool.terminate()
            self.pool.join()


def _tracking_campaign(path: str):
    """(raw dict, Campaign) of the pure campaign with its start made the source's own state: no
    forward speed, pitch or joint offsets added (the init.* parameters are deltas to the state, and
    their layout means and bounds then centre on 0), no set-down, planted-hoof or fixed joint
    velocities. Raises ConfigError naming the file."""
    from reflexctl.config import FILE_KEY, campaign_from_dict
    from reflexctl.cli import model_names

    file = Path(path)
    try:
        raw = yaml.safe_load(file.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(str(file), FILE_KEY, f"cannot read: {exc}") from None
    if not isinstance(raw, dict):
        raise ConfigError(str(file), FILE_KEY, "not a mapping")
    sim = raw.setdefault("simulation", {})
    if not isinstance(sim, dict) or not isinstance(sim.setdefault("initial_state", {}), dict):
        raise ConfigError(str(file), "simulation.initial_state", "must be a mapping")
    sim["initial_state"].update(state_file=None, forward_speed=0.0, pitch=0.0, joint_offsets={},
                                ground_contact=False, stance_at_rest=False, joint_velocities={})
    muscles, joints = model_names()
    camp = campaign_from_dict(raw, file=str(file), base_dir=file.absolute().parent, muscles=muscles, joints=joints)
    return raw, camp


def _fail(msg: str) -> int:
    print(f"track_shoot: {msg}", file=sys.stderr)
    return 2


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("source")
    p.add_argument("pure_campaign")
    p.add_argument("out")
    p.add_argument("--source-campaign")
    p.add_argument("--starts", type=float, nargs="+", required=True, help="start times in the source's run, s")
    p.add_argument("--window", type=float, required=True, help="rollout length from each start, s")
    p.add_argument("--init", help="parameter file for x0 (default: the campaign's init_file)")
    p.add_argument("--generations", type=int, default=100, help="total generations (a resume goes on to it)")
    p.add_argument("--popsize", type=int, default=24)
    p.add_argument("--sigma", type=float, default=0.5, help="CMA-ES step size on the campaign's spreads")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--alive-cap", type=float, default=1.0,
                   help="most a sample scores while the rollout is up (< 1: staying up pays once tracking is lost)")
    p.add_argument("--speed-band", type=float, default=0.5,
                   help="with --alive-cap < 1: a live sample this far (m/s) off the reference's speed scores 1")
    p.add_argument("--hoof-scale", type=float, default=0.0,
                   help="> 0: also track each hoof's height and fore-aft place on the trunk, at this scale (m)")
    p.add_argument("--method", choices=("cma", "lm"), default="cma",
                   help="cma: CMA-ES on the capped score; lm: Levenberg-Marquardt on the robust residuals")
    p.add_argument("--fd-step", type=float, default=0.02, help="lm: finite-difference step, in spreads")
    p.add_argument("--lm-lambda", type=float, default=0.01, help="lm: initial damping (x diag(J^T J))")
    p.add_argument("--max-step", type=float, default=3.0, help="lm: largest step of any parameter, in spreads")
    a = p.parse_args(argv)

    if a.window <= 0:
        return _fail(f"--window: must be > 0 s, got {a.window}")
    if any(t < 0 for t in a.starts):
        return _fail(f"--starts: times must be >= 0 s, got {a.starts}")
    if a.popsize < 2 or a.generations < 1 or a.sigma <= 0 or a.workers < 1:
        return _fail("--popsize >= 2, --generations >= 1, --sigma > 0 and --workers >= 1 are needed")
    if not 0 < a.alive_cap <= 1:
        return _fail(f"--alive-cap: must be in (0, 1], got {a.alive_cap}")
    if a.speed_band <= 0:
        return _fail(f"--speed-band: must be > 0 m/s, got {a.speed_band}")
    if a.hoof_scale < 0:
        return _fail(f"--hoof-scale: must be >= 0 m (0: hooves not tracked), got {a.hoof_scale}")
    if a.fd_step <= 0 or a.lm_lambda <= 0 or a.max_step <= 0:
        return _fail("--fd-step, --lm-lambda and --max-step must be > 0")
    try:
        raw, camp = _tracking_campaign(a.pure_campaign)
        params, src_camp = _params_of(a.source)
    except (ConfigError, FileNotFoundError) as exc:
        return _fail(str(exc))
    src_camp = a.source_campaign or src_camp
    if camp.controller.feedforward_harmonics or camp.controller.gait_state:
        return _fail(f"{a.pure_campaign}: controller: must be the study's pure controller "
                     "(feedforward_harmonics 0, gait_state false)")
    inputs = (("source", params), ("source_campaign", src_camp), ("pure_campaign", a.pure_campaign),
              ("init_file", camp.controller.init_file), ("init", a.init))
    for name, f in inputs:
        if f is not None and not Path(f).is_file():
            return _fail(f"{'--init' if name == 'init' else name}: no such file: {f}")
    out = Path(a.out)
    key = {"source": str(Path(params).resolve()), "source_campaign": str(Path(src_camp).resolve()) if src_camp else None,
           "pure_campaign": str(Path(a.pure_campaign).resolve()), "starts": list(a.starts), "window": a.window,
           "init": str(Path(a.init).resolve()) if a.init else None, "popsize": a.popsize, "sigma": a.sigma,
           "seed": a.seed, "method": a.method, "alive_cap": a.alive_cap,
           "speed_band": a.speed_band,
           # a resume must see the same inputs: a changed file (an --init still being written by a
           # running optimisation, say) is refused rather than silently giving another x0
           "contents": {name: hashlib.sha256(Path(f).read_bytes()).hexdigest() for name, f in inputs if f}}
    if a.hoof_scale > 0:  # absent otherwise, so older checkpoints still resume
        key["hoof_scale"] = a.hoof_scale
    if a.method == "lm":
        key.update(fd_step=a.fd_step, lm_lambda=a.lm_lambda, max_step=a.max_step)
    ckpt = out / "checkpoint.pkl"
    state = None
    if ckpt.exists():
        state = pickle.loads(ckpt.read_bytes())
        made = {"alive_cap": 1.0, "speed_band": 0.5, **state["key"]}  # older checkpoints had neither
        if made != key:
            diff = [k for k in key if made.get(k) != key[k]]
            return _fail(f"{ckpt}: made by a different command ({', '.join(diff)} differ); use another OUT_DIR")

    layout = layout_from_campaign(camp)
    sp = start_point(camp, layout)
    x0, s0, free = sp.x0.copy(), sp.s0.copy(), sp.free.copy()
    if a.init:
        try:
            x0, _, _ = layout.read_file(a.init, base=x0)
        except (ValueError, OSError) as exc:
            return _fail(f"--init: {exc}")
    held = np.array([n.startswith("init.") for n in layout.names])
    x0[held] = 0.0
    free &= ~held
    lo, hi = layout.bounds()

    # the reference: the source replayed once, through the last window
    horizon = max(a.starts) + a.window + 0.05
    _, rec, _ = evaluate_file(str(params), src_camp, horizon)
    if rec.time[-1] < horizon - 0.05:
        return _fail(f"{a.source}: the source falls at {rec.time[-1]:.3f} s, before the last window ends")
    model = build_model(settings_from_campaign(camp))
    ch = Channels(model, a.hoof_scale)
    base = settings_from_campaign(camp)
    dtc = base.dt * base.control_steps
    n_samples = int(round(a.window / dtc))
    refs, states = [], []
    for t in a.starts:
        st = state_at(rec, model, t)
        i0 = int(np.searchsorted(rec.time, st["time"] - 1e-9))
        idx = i0 + 1 + np.arange(n_samples)
        refs.append(ch.of(rec.qpos[idx], rec.qvel[idx], rec.hoof_pos[idx]))
        states.append(st)

    out.mkdir(parents=True, exist_ok=True)
    (out / "states").mkdir(exist_ok=True)
    settings_list = []
    for k, st in enumerate(states):
        doc = {"source": {"parameters": key["source"], "campaign": key["source_campaign"], "time": st["time"]},
               **{f: st[f] for f in ("qpos", "qvel", "act")}}
        path = atomic_write(out / "states" / f"start_{k}.yaml", yaml.safe_dump(doc, sort_keys=False))
        # each start is read back the way a campaign's state_file is, so OUT/campaign.yaml replays it exactly
        qpos, qvel, act = read_state_file(path, model)
        settings_list.append(replace(base, duration=a.window, speed_start=0.0, state_qpos=tuple(qpos),
                                     state_qvel=tuple(qvel), state_act=tuple(act)))
    raw.pop("sweep", None)
    raw["name"] = f"{raw.get('name', 'track')}_track"
    raw["simulation"]["duration"] = 20.0
    raw["simulation"]["initial_state"]["state_file"] = "states/start_0.yaml"
    raw.setdefault("controller", {}).pop("init_file", None)
    raw["output"] = "../runs"
    atomic_write(out / "campaign.yaml", "# written by tools/track_shoot.py: " + json.dumps(key) + "\n"
                 + yaml.safe_dump(raw, sort_keys=False))

    # the search runs in z = (x - x0) / s0 over the free parameters, as reflexctl optimize's does
    zlo, zhi = (lo[free] - x0[free]) / s0[free], (hi[free] - x0[free]) / s0[free]
    if a.method == "lm":
        return _run_lm(a, state, key, out, layout, x0, s0, free, zlo, zhi,
                       Scorer(settings_list, layout, refs, a.workers, a.alive_cap, a.speed_band, a.hoof_scale))
    if state is None:
        np.random.seed(a.seed)
        es = cma.CMAEvolutionStrategy(np.zeros(int(free.sum())), a.sigma, {
            "popsize": a.popsize, "seed": a.seed, "bounds": [list(zlo), list(zhi)], "verbose": -9,
            "maxiter": 10**9, "tolflatfitness": 10**9, "tolfun": 0, "tolfunhist": 0, "tolx": 0,
            "tolstagnation": 10**9, "CMA_diagonal": bool(camp.optimizer.diagonal)})
        state = {"key": key, "es": es, "rng": np.random.get_state(), "generation": 0, "best_f": np.inf,
                 "best_x": None, "best_alive": None, "history": []}

    def full(z):
        x = np.tile(x0, (len(z), 1))
        x[:, free] = x0[free] + s0[free] * np.asarray(z)
        return layout.clip(x)

    scorer = Scorer(settings_list, layout, refs, a.workers, a.alive_cap, a.speed_band, a.hoof_scale)
    try:
        while state["generation"] < a.generations:
            es = state["es"]
            np.random.set_state(state["rng"])  # pycma samples from numpy's global generator
            zs = es.ask()
            cands = full(np.array(zs + [es.result.xfavorite]))  # the candidates, then the CMA-ES mean
            cost, alive = scorer(cands)
            f = cost.mean(axis=1)
            es.tell(zs, list(f[:-1]))
            state["rng"] = np.random.get_state()
            g = state["generation"] = state["generation"] + 1
            i = int(np.argmin(f))
            if f[i] < state["best_f"]:
                state["best_f"], state["best_x"], state["best_alive"] = float(f[i]), cands[i], alive[i].tolist()
                state["best_generation"] = g
            state["history"].append([g, g * (a.popsize + 1) * len(a.starts), float(f[:-1].min()),
                                     float(np.median(f[:-1])), float(f[-1]), float(es.sigma), state["best_f"],
                                     " ".join(f"{v:.3f}" for v in state["best_alive"])])
            sd = s0.copy()
            sd[free] = s0[free] * es.stds
            layout.write_file(out / "best.yaml", state["best_x"], extra={
                "tracking_cost": state["best_f"], "alive_per_start": state["best_alive"],
                "generation": state.get("best_generation", g), "written_at_generation": g,
                "window": a.window, "starts": list(a.starts), "source": key["source"], "std": layout.to_dict(sd)})
            layout.write_file(out / "mean.yaml", cands[-1], extra={
                "tracking_cost": float(f[-1]), "generation": g, "alive_per_start": alive[-1].tolist(),
                "std": layout.to_dict(sd)})
            atomic_write(out / "history.csv", ",".join(HISTORY_FIELDS) + "\n"
                         + "".join(",".join(str(v) for v in row) + "\n" for row in state["history"]))
            # continue from the checkpoint's bytes, as a resumed run does (pycma's state is not
            # bit-identical across a pickle round trip)
            blob = pickle.dumps(state)
            atomic_write(ckpt, blob)
            state = pickle.loads(blob)
            print(f"gen {g}: best {f[:-1].min():.4f} median {np.median(f[:-1]):.4f} mean {f[-1]:.4f} "
                  f"best so far {state['best_f']:.4f} alive {state['history'][-1][-1]}", flush=True)
    finally:
        scorer.close()
    return 0


LM_HISTORY_FIELDS = ["iteration", "evaluations", "loss", "tracking_cost", "lambda", "step", "accepted", "alive"]


def _run_lm(a, state, key, out: Path, layout, x0, s0, free, zlo, zhi, scorer) -> int:
    """Levenberg-Marquardt on the robust residuals: a forward-difference Jacobian (one rollout per
    free parameter, ``--fd-step`` spreads), then 5 damped Gauss-Newton steps (lambda x 10^-2 ..
    10^2, each capped at ``--max-step`` spreads and kept in the bounds) tried in one batch; the
    best is taken if it lowers the loss (lambda becomes its damping), else lambda x 100. Loss:
    sum over starts and samples of log(1 + E); history.csv also has the capped tracking cost of
    the CMA-ES method. Deterministic; the checkpoint holds z and lambda, so a resume is exact."""
    f_dim = int(free.sum())

    def full(z):
        x = np.tile(x0, (len(z), 1))
        x[:, free] = x0[free] + s0[free] * np.asarray(z)
        return layout.clip(x)

    if state is None:
        state = {"key": key, "z": np.zeros(f_dim), "lambda": a.lm_lambda, "generation": 0, "history": []}
    ckpt = out / "checkpoint.pkl"
    try:
        while state["generation"] < a.generations:
            z, lam = state["z"], state["lambda"]
            rows = np.vstack([z[None], z[None] + a.fd_step * np.eye(f_dim)])
            cost, alive, r = scorer(full(rows), residuals=True)
            r0, jac = r[0], (r[1:] - r[0]) / a.fd_step  # (D,), (F, D)
            loss0 = float(r0 @ r0)
            gram, grad = jac @ jac.T, jac @ r0
            diag = np.diag(gram) + 1e-9 * np.trace(gram) / f_dim
            lams = lam * 10.0 ** np.arange(-2, 3)
            steps = []
            for lj in lams:
                d = -np.linalg.solve(gram + lj * np.diag(diag), grad)
                d *= min(1.0, a.max_step / max(np.abs(d).max(), 1e-300))
                steps.append(np.clip(z + d, zlo, zhi))
            t_cost, t_alive, t_r = scorer(full(np.array(steps)), residuals=True)
            t_loss = np.einsum("ij,ij->i", t_r, t_r)
            predicted = [float(np.sum((r0 + (st - z) @ jac) ** 2)) for st in steps]  # the linear model's
            print("  trial losses " + " ".join(f"{v:.2f}" for v in t_loss) + " | predicted "
                  + " ".join(f"{v:.2f}" for v in predicted), flush=True)
            j = int(np.argmin(t_loss))
            accepted = bool(t_loss[j] < loss0)
            if accepted:
                state["z"], state["lambda"] = steps[j], float(lams[j])
                best_cost, best_alive, loss = float(t_cost[j].mean()), t_alive[j], float(t_loss[j])
            else:
                state["lambda"] = lam * 100.0
                best_cost, best_alive, loss = float(cost[0].mean()), alive[0], loss0
            g = state["generation"] = state["generation"] + 1
            state["history"].append([g, g * (f_dim + 6) * len(a.starts), loss, best_cost, state["lambda"],
                                     float(np.abs(steps[j] - z).max()), int(accepted),
                                     " ".join(f"{v:.3f}" for v in best_alive)])
            layout.write_file(out / "best.yaml", full(state["z"][None])[0], extra={
                "tracking_cost": best_cost, "tracking_loss": loss, "alive_per_start": [float(v) for v in best_alive],
                "iteration": g, "window": a.window, "starts": list(a.starts), "source": key["source"],
                "std": layout.to_dict(s0)})
            atomic_write(out / "history.csv", ",".join(LM_HISTORY_FIELDS) + "\n"
                         + "".join(",".join(str(v) for v in row) + "\n" for row in state["history"]))
            atomic_write(ckpt, pickle.dumps(state))
            print(f"iteration {g}: loss {loss0:.2f} -> {loss:.2f} tracking cost {best_cost:.4f} lambda "
                  f"{state['lambda']:.3g} {'accepted' if accepted else 'rejected'} alive {state['history'][-1][-1]}",
                  flush=True)
    finally:
        scorer.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
