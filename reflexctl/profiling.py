"""``reflexctl profile``: where a rollout's wall time goes.

Four views of one workload (a batch of N controllers rolled out for ``duration`` s on one
core; a run folder's or parameter file's controller, or the bench's default population):

- ``physics_stages``: MuJoCo's own stage timers (``mjData.timer``, enabled through
  ``mujoco.set_mjcb_time``) over an open-loop replay of the batch's first row's excitations on
  one ``MjData``: microseconds per step and share of ``mj_step`` for position (kinematics,
  inertia, collision, constraint make/project), velocity, actuation, acceleration (the rest of
  forward), constraint solver and advance. The timer callback is a Python function, so each
  timed interval carries its call overhead; ``step_us_bare`` is the step without the timers,
  for comparison. Because the timers lump body kinematics and tendon paths together, the
  position functions are also timed one by one (``position_functions``: mj_kinematics,
  mj_comPos, mj_tendon, mj_transmission, mj_crb + mj_factorM, mj_collision, us per call on the
  replayed states).
- ``loop_shares``: the closed-loop ``BatchRollout.run`` wall time against the bare physics of
  the same steps (the recorded ctrl replayed in C, as ``reflexctl bench`` does); then the
  Python part split by what ``run`` calls (controller, sensors, motor noise, measures, start
  set-up, the loop's own array work), from ``cProfile`` (each callee's time when called from
  ``run``; shares of the profiled run, whose Python part the profiler inflates a little).
- ``fixed_costs``: per-process costs paid once: importing the engine in a fresh interpreter,
  building the model, building a ``BatchRollout``, and a ``LocalEvaluator`` with 1 and 2
  workers started, given one 10 ms evaluation (the bench campaign) and closed.
- ``wrap_engagement`` (``reflexctl profile --wraps``): per tendon and wrapping cylinder, the
  fraction of states in which the tendon's path actually wraps on it, over the workload's replay
  (every control step of row 0) and over random joint configurations within the joint ranges
  widened by 10 % each side, on the model with every cylinder. A wrap that never engages costs
  tendon time and changes nothing; those idle over the ranges widened by 25 % are dropped by
  default (``model.drop_idle_wraps``, horse_mjcf.wraps).
- ``workers``: closed-loop and bare-physics sim-s per wall-s per core at 1 and 2 workers
  (``bench.throughput``: the bench's default population at the workload's control step).
"""

from __future__ import annotations

import cProfile
import math
import os
import pstats
import subprocess
import sys
import time
from typing import Any

import mujoco
import numpy as np

from horse_mjcf.wraps import engagement_counts, range_samples

from .bench import bench_campaign, default_population, replay, throughput
from .bench import workload as bench_workload
from .controllers import layout_from_campaign
from .engine import BatchRollout, LocalEvaluator, build_model

__all__ = ["format_wraps", "wrap_engagement", "wraps_view", "fixed_costs", "format_profile", "loop_shares", "physics_stages", "position_functions", "profile",
           "workload"]

_T = mujoco.mjtTimer
STAGES = (  # (label, timer); POSITION's parts are indented in the table
    ("step", _T.mjTIMER_STEP), ("forward", _T.mjTIMER_FORWARD), ("position", _T.mjTIMER_POSITION),
    ("  kinematics + tendons", _T.mjTIMER_POS_KINEMATICS), ("  inertia", _T.mjTIMER_POS_INERTIA),
    ("  collision", _T.mjTIMER_POS_COLLISION), ("  constraint make", _T.mjTIMER_POS_MAKE),
    ("  constraint project", _T.mjTIMER_POS_PROJECT), ("velocity", _T.mjTIMER_VELOCITY),
    ("actuation", _T.mjTIMER_ACTUATION), ("constraint solver", _T.mjTIMER_CONSTRAINT),
    ("advance", _T.mjTIMER_ADVANCE),
)
POSITION_FUNCTIONS = (
    ("mj_kinematics", (mujoco.mj_kinematics,)), ("mj_comPos", (mujoco.mj_comPos,)),
    ("mj_tendon", (mujoco.mj_tendon,)), ("mj_transmission", (mujoco.mj_transmission,)),
    ("mj_crb + mj_factorM", (mujoco.mj_crb, mujoco.mj_factorM)), ("mj_collision", (mujoco.mj_collision,)),
)
# what BatchRollout.run calls, by the callee's file (a path fragment) or name -> category
_FILE_CATEGORIES = (("controllers" + os.sep + "sensors", "sensors"), ("controllers", "controller"),
                    ("engine" + os.sep + "noise", "motor noise"), ("costs", "measures"),
                    ("energetics", "measures"), ("engine" + os.sep + "starts", "start set-up"),
                    ("engine" + os.sep + "model", "measures"), ("engine" + os.sep + "recorder", "recording"))
_NAME_CATEGORIES = {"hoof_floor_clearance": "measures", "initial_state": "start set-up",
                    "measure_every": "loop (array work in run)"}


def workload(target: str | None = None, duration: float = 2.0, population: int = 8, seed: int = 0):
    """(campaign, layout, params (N, P)): ``bench.workload``'s rows, ``population`` of them."""
    c, layout, rows_of = bench_workload(target, duration, seed)
    return c, layout, rows_of(population)


def _replayed_states(rollout: BatchRollout, out: dict, every: int = 20):
    """(MjData, list of (qpos, qvel, act, ctrl)) along row 0's open-loop replay, every ``every``
    control steps, and the replay's step count."""
    m = rollout.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, out["state0"][0], mujoco.mjtState.mjSTATE_INTEGRATION)
    states = []
    for k, u in enumerate(out["ctrl"][0]):
        d.ctrl[:] = u
        if k % every == 0:
            states.append((d.qpos.copy(), d.qvel.copy(), d.act.copy(), u.copy()))
        mujoco.mj_step(m, d, nstep=rollout.control_steps)
    return d, states


def _timed_replay(rollout: BatchRollout, out: dict) -> tuple[float, int]:
    """Wall s and physics steps of row 0's open-loop replay on one MjData."""
    m = rollout.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, out["state0"][0], mujoco.mjtState.mjSTATE_INTEGRATION)
    t0 = time.perf_counter()
    for u in out["ctrl"][0]:
        d.ctrl[:] = u
        mujoco.mj_step(m, d, nstep=rollout.control_steps)
    return time.perf_counter() - t0, out["ctrl"].shape[1] * rollout.control_steps


def physics_stages(rollout: BatchRollout, out: dict) -> dict[str, Any]:
    """MuJoCo's stage timers over row 0's replay (see the module doc): per stage, us per step
    and share of the step; plus the bare step (no timers) in us."""
    bare, steps = _timed_replay(rollout, out)
    m = rollout.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, out["state0"][0], mujoco.mjtState.mjSTATE_INTEGRATION)
    previous = mujoco.get_mjcb_time()
    mujoco.set_mjcb_time(lambda: time.perf_counter() * 1e6)  # us
    try:
        for u in out["ctrl"][0]:
            d.ctrl[:] = u
            mujoco.mj_step(m, d, nstep=rollout.control_steps)
    finally:
        mujoco.set_mjcb_time(previous)
    step_us = d.timer[int(_T.mjTIMER_STEP)].duration / max(1, steps)
    rows = []
    for label, t in STAGES:
        us = d.timer[int(t)].duration / max(1, steps)
        rows.append({"stage": label, "us_per_step": us, "share": us / step_us if step_us else float("nan")})
    known = sum(r["us_per_step"] for r in rows if r["stage"] in ("velocity", "actuation", "position"))
    fwd = next(r for r in rows if r["stage"] == "forward")["us_per_step"]
    rows.insert(-2, {"stage": "acceleration (rest of forward)", "us_per_step": fwd - known,
                     "share": (fwd - known) / step_us if step_us else float("nan")})
    return {"steps": steps, "step_us_bare": bare / steps * 1e6, "step_us_timed": step_us, "stages": rows}


def position_functions(rollout: BatchRollout, out: dict, repeats: int = 20) -> list[dict[str, Any]]:
    """us per call of each position-stage function on states along row 0's replay (each state
    fully computed by mj_forward first, then the function called ``repeats`` times)."""
    m = rollout.model
    d, states = _replayed_states(rollout, out)
    total = {name: 0.0 for name, _ in POSITION_FUNCTIONS}
    calls = 0
    for qpos, qvel, act, ctrl in states:
        d.qpos[:], d.qvel[:], d.act[:], d.ctrl[:] = qpos, qvel, act, ctrl
        mujoco.mj_forward(m, d)
        for name, fns in POSITION_FUNCTIONS:
            t0 = time.perf_counter()
            for _ in range(repeats):
                for fn in fns:
                    fn(m, d)
            total[name] += time.perf_counter() - t0
        calls += repeats
    return [{"function": name, "us_per_call": total[name] / max(1, calls) * 1e6} for name, _ in POSITION_FUNCTIONS]


def wrap_engagement(m: mujoco.MjModel, replay_qpos: np.ndarray, samples: int = 2000,
                    seed: int = 0, margin: float = 0.1) -> list[dict[str, Any]]:
    """Per (tendon, cylinder): ``replay`` and ``ranges``, the fractions of the replay's (K, nq)
    states and of ``samples`` random configurations (every limited joint uniform in its range
    widened by ``margin`` each side, the rest as in the replay's first state) in which it engages."""
    qs = range_samples(m, replay_qpos[0], samples, margin, seed)
    walk, wide = engagement_counts(m, replay_qpos), engagement_counts(m, qs)
    rows = [{"tendon": m.tendon(t).name, "wrap": m.geom(g).name, "replay": walk[(t, g)] / len(replay_qpos),
             "ranges": wide[(t, g)] / samples} for (t, g) in walk]
    return sorted(rows, key=lambda r: (r["ranges"], r["replay"], r["tendon"]))


def wraps_view(target: str | None, duration: float = 20.0, samples: int = 2000) -> dict[str, Any]:
    """wrap_engagement over ``target``'s replay (its first row, ``duration`` s, recorded), with
    mj_tendon's time per call on the replayed states."""
    c, layout, params = workload(target, duration, 1)
    rollout = BatchRollout(c.with_values({"model.drop_idle_wraps": False}), layout)  # every cylinder
    rec = rollout.run(params[:1], record=True)["recordings"][0]
    rows = wrap_engagement(rollout.model, rec.qpos, samples)
    return {"target": target, "duration": float(rec.time[-1]) if len(rec.time) else 0.0, "states": len(rec.qpos),
            "samples": samples, "wraps": rows,
            "never_in_replay": sum(r["replay"] == 0 for r in rows), "never_in_ranges": sum(r["ranges"] == 0 for r in rows)}


def format_wraps(w: dict[str, Any]) -> str:
    out = [f"wrap engagement: {w['target'] or 'bench default population'} ({w['states']} states over "
           f"{w['duration']:.2f} s) and {w['samples']} configurations within the joint ranges (+-10 %)",
           f"{len(w['wraps'])} wrapping cylinders; never engaged: {w['never_in_replay']} in the replay, "
           f"{w['never_in_ranges']} anywhere in the ranges",
           f"{'tendon':24s} {'wrap':36s} {'replay':>7s} {'ranges':>7s}"]
    out += [f"{r['tendon']:24s} {r['wrap']:36s} {r['replay']:7.3f} {r['ranges']:7.3f}" for r in w["wraps"]]
    return "\n".join(out)


def _category(func: tuple[str, int, str]) -> str:
    file, _, name = func
    for fragment, label in _FILE_CATEGORIES:
        if fragment in file:
            return label
    if name in _NAME_CATEGORIES:
        return _NAME_CATEGORIES[name]
    if file.endswith(os.path.join("mujoco", "batch.py")) or "mujoco._batch" in name:
        return "physics (Batch.step)" if name in ("step", "forward") else "batch set-up"
    return "loop (array work in run)"


def loop_shares(campaign, layout, params: np.ndarray, repeats: int = 2) -> dict[str, Any]:
    """Closed loop vs bare physics of the same steps (the fastest of ``repeats`` runs of each),
    and the profiled split of ``run`` (see the module doc). Returns the rollout's output too
    (``out``) for the physics views."""
    rollout = BatchRollout(campaign, layout)
    closed = bare = math.inf
    for _ in range(repeats):  # the fastest of each: warm caches, the least interference
        t0 = time.perf_counter()
        out = rollout.run(params, stop_when_all_dead=False, return_ctrl=True)
        closed = min(closed, time.perf_counter() - t0)
        t0 = time.perf_counter()
        replay(rollout.model, out["state0"], out["ctrl"], rollout.control_steps)
        bare = min(bare, time.perf_counter() - t0)
    prof = cProfile.Profile()
    prof.enable()
    rollout.run(params, stop_when_all_dead=False)
    prof.disable()
    stats = pstats.Stats(prof).stats  # func -> (cc, nc, tt, ct, callers)
    run_key = next(k for k in stats if k[2] == "run" and k[0].endswith(os.path.join("engine", "rollout.py")))
    shares: dict[str, float] = {"loop (array work in run)": stats[run_key][2]}
    for func, (_, _, _, _, callers) in stats.items():
        if run_key in callers:
            cat = _category(func)
            shares[cat] = shares.get(cat, 0.0) + callers[run_key][3]
    total = stats[run_key][3]
    steps = out["ctrl"].shape[1] * rollout.control_steps
    sim_s = len(params) * steps * campaign.simulation.dt
    return {"rollout": rollout, "out": out, "rows": len(params), "closed_s": closed, "bare_s": bare,
            "ratio": closed / bare, "closed_sim_s_per_s": sim_s / closed, "bare_sim_s_per_s": sim_s / bare,
            "profiled_s": total,
            "categories": sorted(({"category": k, "s": v, "share": v / total} for k, v in shares.items()),
                                 key=lambda r: -r["s"])}


def _import_seconds() -> float:
    code = ("import time; t = time.perf_counter(); import reflexctl.engine, reflexctl.optimize; "
            "print(time.perf_counter() - t)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(res.stdout.strip().splitlines()[-1])


def fixed_costs(campaign, layout, params: np.ndarray, workers=(1, 2)) -> list[dict[str, Any]]:
    """Once-per-process costs (s), see the module doc."""
    rows = [{"what": "import reflexctl.engine + optimize (fresh interpreter)", "s": _import_seconds()}]
    t0 = time.perf_counter()
    build_model(campaign)
    rows.append({"what": "build the model (MJCF compile)", "s": time.perf_counter() - t0})
    t0 = time.perf_counter()
    BatchRollout(campaign, layout)
    rows.append({"what": "build a BatchRollout (model, layout, starts, energetics)", "s": time.perf_counter() - t0})
    tiny = bench_campaign(campaign.model.variant, duration=0.01)  # the pool's costs, not the campaign's
    tiny_layout = layout_from_campaign(tiny)
    for w in workers:
        t0 = time.perf_counter()
        with LocalEvaluator(tiny, tiny_layout, workers=w) as ev:
            ev.evaluate(default_population(tiny_layout, w))
        rows.append({"what": f"LocalEvaluator, {w} worker(s): start, one {tiny.simulation.duration:g} s "
                             f"evaluation of {max(w, 1)} row(s), close", "s": time.perf_counter() - t0})
    return rows


def profile(target: str | None = None, duration: float = 2.0, population: int = 8, workers=(1, 2),
            seed: int = 0) -> dict[str, Any]:
    """All four views (see the module doc) of one workload."""
    c, layout, params = workload(target, duration, population, seed)
    loop = loop_shares(c, layout, params)
    rollout, out = loop.pop("rollout"), loop.pop("out")
    return {"target": target, "duration": duration, "population": population,
            "dt": c.simulation.dt, "control_dt": c.simulation.control_dt, "mujoco": mujoco.__version__,
            "physics": physics_stages(rollout, out), "position_functions": position_functions(rollout, out),
            "loop": loop, "fixed_costs": fixed_costs(c, layout, params, workers),
            "workers": [{k: v for k, v in r.items() if not k.startswith("_")}
                        for r in throughput(duration, population, workers, seed,
                                            control_dts=(c.simulation.control_dt,))]}


def format_profile(p: dict[str, Any]) -> str:
    """The profile as plain-text tables."""
    ph = p["physics"]
    out = [f"workload: {p['target'] or 'bench default population'}, {p['population']} rows x {p['duration']:g} s, "
           f"dt {p['dt'] * 1e3:g} ms, control {p['control_dt'] * 1e3:g} ms, MuJoCo {p['mujoco']}", "",
           f"MuJoCo stage timers (one MjData, {ph['steps']} steps; step {ph['step_us_bare']:.1f} us bare, "
           f"{ph['step_us_timed']:.1f} us with the timers on)",
           f"{'stage':34s} {'us/step':>8s} {'share':>6s}"]
    out += [f"{r['stage']:34s} {r['us_per_step']:8.1f} {r['share']:6.1%}" for r in ph["stages"]]
    out += ["", "position functions one by one", f"{'function':34s} {'us/call':>8s}"]
    out += [f"{r['function']:34s} {r['us_per_call']:8.1f}" for r in p["position_functions"]]
    lp = p["loop"]
    out += ["", f"closed loop {lp['closed_s']:.2f} s vs bare physics {lp['bare_s']:.2f} s of the same steps: "
                f"ratio {lp['ratio']:.3f} ({lp['closed_sim_s_per_s']:.1f} vs {lp['bare_sim_s_per_s']:.1f} "
                "sim-s/s, one core)",
            f"BatchRollout.run under cProfile ({lp['profiled_s']:.2f} s): what it calls",
            f"{'category':34s} {'s':>8s} {'share':>6s}"]
    out += [f"{r['category']:34s} {r['s']:8.2f} {r['share']:6.1%}" for r in lp["categories"]]
    out += ["", "fixed costs per process", f"{'what':80s} {'s':>6s}"]
    out += [f"{r['what']:80s} {r['s']:6.2f}" for r in p["fixed_costs"]]
    out += ["", "workers (bench.throughput, default control step)",
            f"{'workers':>7s} {'closed sim-s/s/core':>19s} {'limit sim-s/s/core':>18s} {'ratio':>6s}"]
    out += [f"{r['workers']:7d} {r['closed_loop_sim_s_per_s']:19.2f} {r['limit_sim_s_per_s']:18.2f} "
            f"{r['ratio']:6.3f}" for r in p["workers"]]
    return "\n".join(out)
