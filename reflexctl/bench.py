"""``reflexctl bench``: closed-loop throughput against the bare-physics limit, and accuracy.

Throughput (``main`` / :func:`throughput`): a batch of ``population`` controllers drawn
from the layout's default distribution (``layout.mean() + layout.std() * N(0, 1)``,
clipped to the bounds, fixed seed) runs ``duration`` s of simulated time on the horse,
for control_dt = dt and for the default control_dt:

- closed loop: ``engine.BatchRollout.run`` with the reflex controller and the cost meters, run to
  the full duration even after falls (``stop_when_all_dead=False``; dead rows get ctrl 0);
- limit (bare physics): the ctrl sequence that closed loop applied, replayed open loop in
  C (``mujoco.batch.Batch.rollout`` with ``control_spec=mjSTATE_CTRL``, each excitation
  held for ``control_steps`` physics steps) from the same initial state rows, the same
  number of steps, no Python work between steps.

With W workers, W processes each run a 1/W share of the batch at the same time (a
barrier starts them together); the wall time is that of the whole, first start to last
end. Reported per configuration (sim-s = simulated seconds summed over simulations):

- ``limit_sim_s_per_s`` / ``closed_loop_sim_s_per_s``: sim-s per wall-s per core (/ W);
- ``ratio``: closed-loop wall time / limit wall time (1 = no controller overhead);
- ``limit_x_realtime`` / ``closed_loop_x_realtime``: sim-s per wall-s of the whole
  machine (all W workers), i.e. how many times faster than real time the batch runs.

Backends (``reflexctl bench --backend local,ray`` / :func:`backend_throughput`): evaluations
per second of the execution backends at one worker count, and the fraction of the workers'
wall time spent simulating.

Warp (``reflexctl bench --backend warp`` / :func:`warp_throughput`): for each nworld (default
256, 1024, 4096, 8192), one generation of nworld rows rolled out as one MuJoCo Warp batch on
``--device``, every world the full duration; aggregate x real time (nworld x duration / wall)
and the wall time per generation, split into start (initial states on the host), host (fall
test and cost terms on the samples, overlapping the device on CUDA) and device (the rest:
launching the control steps, waiting for the device and the copies). The baseline in the same
run is the CPU engine at W workers (closed loop, full duration, as above) on ``cpu_rows`` rows:
its x real time does not depend on the batch size (rows are independent), so its wall time per
generation of nworld rows is nworld x duration / its x real time.

Settings (``reflexctl bench --setting K=V --setting K=V ...`` / :func:`settings_throughput`): the
same rows under each campaign setting (e.g. ``model.drop_idle_wraps=false`` against ``true``, or
``simulation.dt=0.002,simulation.control_dt=0.006``), measured in turn: closed-loop throughput,
the speedup over the first setting, and how far each setting's gait measures (cost, mean speed,
MCOT, falls) are from the first's, so that a faster setting is kept only when its gait holds.

Accuracy (``reflexctl bench --accuracy`` / :func:`accuracy_study`): 8 fixed controllers for
2 s at dt in {0.00025 (reference), 0.0005, 0.001, 0.002} s and control_dt in {dt, 0.002,
0.005, 0.01} s (a control_dt is rounded to a whole number of steps, and skipped when
below dt or a duplicate). Per combination: RMS COM distance from the reference (mm),
max |cost - reference cost|, Spearman rank correlation of the 8 costs with the
reference's, and the wall time.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import sys
import time

import mujoco
import mujoco.batch
import numpy as np

from .config import campaign_from_dict
from .controllers import ReflexLayout, layout_from_campaign, read_parameter_file
from .engine import BatchRollout, LocalEvaluator

MEASURE_KEYS = ("mean_speed", "mcot", "time_simulated")  # gait measures compared across settings
ACCURACY_DTS = (0.00025, 0.0005, 0.001, 0.002)  # s; the first is the reference
ACCURACY_CONTROL_DTS = (None, 0.002, 0.005, 0.01)  # s; None = control_dt = dt
_BARRIER_TIMEOUT = 900.0  # s, so that a crashed worker cannot hang the others forever


def bench_campaign(variant: str = "17D50M", duration: float = 10.0):
    """The campaign the bench runs: every default, the given variant and duration (s)."""
    return campaign_from_dict({"name": "bench", "model": {"variant": variant}, "simulation": {"duration": duration}})


def default_population(layout: ReflexLayout, n: int, seed: int = 0) -> np.ndarray:
    """(n, P) parameters: layout.mean() + layout.std() * N(0, 1), clipped to the bounds."""
    rng = np.random.default_rng(seed)
    return layout.clip(layout.mean() + layout.std() * rng.standard_normal((n, layout.size)))


def workload(target: str | None = None, duration: float = 10.0, seed: int = 0):
    """(campaign, layout, rows_of): rows_of(n) gives (n, P) copies of ``target``'s parameters (a
    run folder or a parameter file, under its campaign) or, without a target, n rows of the default
    population under the bench campaign; ``duration`` s rollouts."""
    if target is not None:
        from .runfolder import load_target  # noqa: PLC0415

        path, c = load_target(target, duration=duration)
        layout = layout_from_campaign(c)
        x, _, _ = layout.from_dict(read_parameter_file(path))
        return c, layout, lambda n: np.tile(x, (n, 1))
    c = bench_campaign(duration=duration)
    layout = layout_from_campaign(c)
    return c, layout, lambda n: default_population(layout, n, seed)


def replay(model: mujoco.MjModel, state0: np.ndarray, ctrl: np.ndarray, control_steps: int,
           chunk: int = 1000) -> np.ndarray:
    """Open-loop replay in C of a recorded ctrl sequence; returns the final qpos (n, nq).

    Args:
        model: the model the sequence was recorded on.
        state0: (n, nstate) mjSTATE_INTEGRATION rows at t = 0 (``BatchRollout.run`` "state0").
        ctrl: (n, steps, nu) ctrl per control step, each held for control_steps physics steps.
        control_steps: physics steps per control step.
        chunk: physics steps per ``Batch.rollout`` call (bounds the control/record memory).
    """
    n, steps, nu = ctrl.shape
    batch = mujoco.batch.Batch(model, n, nthread=1)
    batch.state[:] = state0
    spec = mujoco.mjtState.mjSTATE_CTRL
    per = max(1, chunk // control_steps)  # control steps per rollout call
    qpos = None
    for k in range(0, steps, per):
        c = np.repeat(ctrl[:, k: k + per], control_steps, axis=1)
        qpos = batch.rollout(c.shape[1], control=c, control_spec=spec, record=("qpos",))["qpos"]
    return qpos[:, -1] if qpos is not None else batch.bind("qpos").copy()


def _shard(campaign, layout: ReflexLayout, params: np.ndarray, barrier, conn) -> None:
    """One worker process: closed loop, then the open-loop replay of its ctrl, both timed."""
    try:
        worker = BatchRollout(campaign, layout)
        barrier.wait(_BARRIER_TIMEOUT)
        t0 = time.perf_counter()
        out = worker.run(params, stop_when_all_dead=False, return_ctrl=True)
        t1 = time.perf_counter()
        barrier.wait(_BARRIER_TIMEOUT)
        t2 = time.perf_counter()
        replay(worker.model, out["state0"], out["ctrl"], worker.control_steps)
        t3 = time.perf_counter()
        conn.send({"closed": (t0, t1), "limit": (t2, t3), "n": len(params),
                   "steps": out["ctrl"].shape[1] * worker.control_steps,
                   "measures": {"cost": out["cost"], "fell": out["fell"],
                                **{k: out["terms"][k] for k in MEASURE_KEYS if k in out["terms"]}}})
    except BaseException as err:  # report, and let the parent raise
        barrier.abort()
        conn.send({"error": f"{type(err).__name__}: {err}"})
    finally:
        conn.close()


def _measure(campaign, layout: ReflexLayout, params: np.ndarray, workers: int) -> dict:
    """Run the batch as ``workers`` processes at once; one result row (see the module doc)."""
    ctx = mp.get_context("fork")
    barrier = ctx.Barrier(workers)
    procs, conns = [], []
    for part in np.array_split(params, workers):
        rx, tx = ctx.Pipe(duplex=False)
        p = ctx.Process(target=_shard, args=(campaign, layout, part, barrier, tx))
        p.start()
        tx.close()
        procs.append(p)
        conns.append(rx)
    parts = [c.recv() for c in conns]
    for p in procs:
        p.join()
    errors = [r["error"] for r in parts if "error" in r]
    if errors:
        raise RuntimeError("bench worker failed: " + "; ".join(errors))
    dt = campaign.simulation.dt
    sim_s = sum(r["n"] * r["steps"] for r in parts) * dt
    wall = {k: max(r[k][1] for r in parts) - min(r[k][0] for r in parts) for k in ("closed", "limit")}
    control_steps = max(1, int(round(campaign.simulation.control_dt / dt)))
    measures = {k: np.concatenate([r["measures"][k] for r in parts]) for k in parts[0]["measures"]}
    return {"dt": dt, "control_dt": dt * control_steps, "workers": workers, "_measures": measures,
            "limit_sim_s_per_s": sim_s / wall["limit"] / workers,
            "closed_loop_sim_s_per_s": sim_s / wall["closed"] / workers,
            "ratio": wall["closed"] / wall["limit"],
            "limit_x_realtime": sim_s / wall["limit"], "closed_loop_x_realtime": sim_s / wall["closed"],
            "_wall_s": wall}


def throughput(duration: float = 10.0, population: int = 32, workers=(1, 2), seed: int = 0,
               variant: str = "17D50M", control_dts=None) -> list[dict]:
    """Result rows (see the module doc) for each control_dt (default: dt and the default) x workers."""
    base = bench_campaign(variant, duration)
    layout = layout_from_campaign(base)
    params = default_population(layout, population, seed)
    rows = []
    for cdt in control_dts or (base.simulation.dt, base.simulation.control_dt):
        s = base.with_value("simulation.control_dt", cdt)
        for w in workers:
            rows.append(_measure(s, layout, params, min(int(w), population)))
    return rows


def format_table(rows: list[dict]) -> str:
    head = (f"{'dt ms':>6s} {'ctrl ms':>7s} {'workers':>7s} {'limit sim-s/s/core':>18s} "
            f"{'closed sim-s/s/core':>19s} {'ratio':>6s} {'limit x RT':>10s} {'closed x RT':>11s} "
            f"{'wall limit s':>12s} {'wall closed s':>13s}")
    out = [head]
    for r in rows:
        out.append(f"{1000 * r['dt']:6.3g} {1000 * r['control_dt']:7.3g} {r['workers']:7d} "
                   f"{r['limit_sim_s_per_s']:18.2f} {r['closed_loop_sim_s_per_s']:19.2f} {r['ratio']:6.3f} "
                   f"{r['limit_x_realtime']:10.2f} {r['closed_loop_x_realtime']:11.2f} "
                   f"{r['_wall_s']['limit']:12.2f} {r['_wall_s']['closed']:13.2f}")
    return "\n".join(out)


# ---------------------------------------------------------------------------- settings
def parse_setting(text: str) -> dict:
    """``"key.path=value,key.path=value"`` -> {dotted key: value}; values are YAML scalars."""
    import yaml  # noqa: PLC0415

    out = {}
    for item in (t.strip() for t in text.split(",")):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ValueError(f"expected key.path=value, got {item!r}")
        out[key.strip()] = yaml.safe_load(value)
    return out


def settings_throughput(settings: list[dict], target: str | None = None, duration: float = 10.0,
                        population: int = 16, workers: int = 1, rounds: int = 2, seed: int = 0) -> list[dict]:
    """The same rows (``target``'s parameters, or the default population) under each of ``settings``
    (dotted campaign key -> value, applied together; ``{}`` = the campaign as it is), measured in
    turn ``rounds`` times so that a drift of the machine's speed falls on every setting alike.
    One row per setting: its best round's throughput (as ``throughput``), ``speedup`` (its
    closed-loop sim-s/s over the first setting's) and the gait measures of its rows against the
    first setting's: ``max_abs_dcost``, ``max_rel_dspeed``, ``max_rel_dmcot``, ``fell``
    (rows that fell) and ``bit_equal`` (every measure identical). Raises ConfigError (naming
    the key) for a setting the campaign refuses, before anything runs."""
    base, layout, rows_of = workload(target, duration, seed)
    campaigns = [base.with_values(st) for st in settings]
    params = rows_of(population)
    best: list[dict | None] = [None] * len(campaigns)
    for _ in range(rounds):
        for i, c in enumerate(campaigns):
            r = _measure(c, layout, params, min(workers, population))
            if best[i] is None or r["closed_loop_sim_s_per_s"] > best[i]["closed_loop_sim_s_per_s"]:
                best[i] = r
    ref = best[0]["_measures"]
    out = []
    for st, r in zip(settings, best):
        m = r["_measures"]
        rel = lambda k: float(np.max(np.abs(m[k] - ref[k]) / np.maximum(np.abs(ref[k]), 1e-12)))  # noqa: E731
        out.append({"setting": ", ".join(f"{k}={v}" for k, v in st.items()) or "as the campaign",
                    **{k: r[k] for k in ("dt", "control_dt", "workers", "limit_sim_s_per_s",
                                         "closed_loop_sim_s_per_s", "ratio")},
                    "speedup": r["closed_loop_sim_s_per_s"] / best[0]["closed_loop_sim_s_per_s"],
                    "max_abs_dcost": float(np.max(np.abs(m["cost"] - ref["cost"]))),
                    "max_rel_dspeed": rel("mean_speed"), "max_rel_dmcot": rel("mcot"),
                    "fell": int(m["fell"].sum()),
                    "bit_equal": all(np.array_equal(m[k], ref[k]) for k in ref)})
    return out


def format_settings(rows: list[dict]) -> str:
    out = [f"{'setting':58s} {'dt ms':>5s} {'ctrl ms':>7s} {'closed sim-s/s/core':>19s} {'speedup':>7s} "
           f"{'ratio':>6s} {'|dcost|':>8s} {'dspeed':>7s} {'dMCOT':>7s} {'fell':>4s} {'bit-equal':>9s}"]
    for r in rows:
        out.append(f"{r['setting'][:58]:58s} {1000 * r['dt']:5.3g} {1000 * r['control_dt']:7.3g} "
                   f"{r['closed_loop_sim_s_per_s']:19.2f} {r['speedup']:7.3f} {r['ratio']:6.3f} "
                   f"{r['max_abs_dcost']:8.2g} {100 * r['max_rel_dspeed']:6.2f}% {100 * r['max_rel_dmcot']:6.2f}% "
                   f"{r['fell']:4d} {'yes' if r['bit_equal'] else 'no':>9s}")
    return "\n".join(out)


# ---------------------------------------------------------------------------- backends
def backend_throughput(backends=("local", "ray"), workers: int = 2, population: int = 8, duration: float = 20.0,
                       generations: int = 2, rounds: int = 1, seed: int = 0, target: str | None = None,
                       address: str | None = None) -> list[dict]:
    """Evaluations per second of the execution backends at the same worker (actor) count.

    The batch is ``population`` rows: copies of ``target``'s parameters (a run folder or a
    parameter file, scored under its campaign: a gait that lives the whole ``duration``), or
    the default population, every row stepped the full duration. Each backend's evaluator is
    started and warmed up by one evaluation (pool forked, actors started, rollouts built), then
    times ``generations`` evaluations; ``rounds`` repeats the backends in turn. The reference is
    the same rows rolled out in this process, one shard at a time, as the workers would: the
    simulation time the work needs. Per row: ``evals_per_s``; ``sim_fraction`` = reference /
    (workers x wall), the fraction of the workers' wall time spent simulating (1: no overhead
    and no idle worker); for ray, ``actor_busy_fraction`` = the time the actors report in their
    rollouts / (actors x wall)."""
    from .engine import make_evaluator  # noqa: PLC0415
    from .engine.local import deal  # noqa: PLC0415
    from .optimize import rollout_spec  # noqa: PLC0415

    c, layout, rows_of = workload(target, duration, seed)
    params = rows_of(population)
    if address is not None:
        c = c.with_value("execution.address", address)
    spec = rollout_spec(c)
    local = BatchRollout(spec, layout)
    t0 = time.perf_counter()
    for rows in deal(population, min(workers, population)):
        local.run(params[rows], step_dead=True)
    reference = time.perf_counter() - t0
    out = []
    for _ in range(rounds):
        for backend in backends:
            with make_evaluator(spec, layout, workers, backend) as ev:
                ev.evaluate(params, step_dead=True)
                busy, t0 = 0.0, time.perf_counter()
                for _ in range(generations):
                    timing = ev.evaluate(params, step_dead=True).timing
                    busy += sum(timing.busy_s) if timing is not None else float("nan")
                wall = (time.perf_counter() - t0) / generations
            row = {"backend": backend, "workers": workers, "population": population, "duration": duration,
                   "wall_s_per_generation": wall, "evals_per_s": population / wall,
                   "sim_fraction": reference / (workers * wall), "reference_s": reference}
            if backend == "ray":
                row["actor_busy_fraction"] = busy / generations / (workers * wall)
            out.append(row)
    return out


def format_backends(rows: list[dict]) -> str:
    out = [f"{'backend':>7s} {'workers':>7s} {'eval/s':>7s} {'s/generation':>12s} {'sim fraction':>12s} "
           f"{'actor busy':>10s}"]
    for r in rows:
        busy = f"{r['actor_busy_fraction']:10.3f}" if "actor_busy_fraction" in r else f"{'-':>10s}"
        out.append(f"{r['backend']:>7s} {r['workers']:7d} {r['evals_per_s']:7.3f} {r['wall_s_per_generation']:12.2f} "
                   f"{r['sim_fraction']:12.3f} {busy}")
    return "\n".join(out)


# ---------------------------------------------------------------------------- warp
WARP_NWORLDS = (256, 1024, 4096, 8192)


def warp_throughput(nworlds=WARP_NWORLDS, duration: float = 2.0, device: str = "cuda:0", workers: int = 2,
                    cpu_rows: int | None = None, target: str | None = None, seed: int = 0) -> list[dict]:
    """Rows (see the module doc): the CPU engine's, then one per nworld on the warp backend.

    The rows are copies of ``target``'s parameters (a run folder or parameter file, under its
    campaign) or the default population; cpu_rows (default 8 x workers) of them for the CPU
    engine. warp_backend.WarpUnavailable without MuJoCo Warp or the device.
    """
    from .engine.warp_backend import WarpRollout, require_warp  # noqa: PLC0415  (imports warp)
    from .optimize import rollout_spec  # noqa: PLC0415

    require_warp(device)  # the package and the device, before any work

    c, layout, rows_of = workload(target, duration, seed)
    cpu_rows = cpu_rows or 8 * workers
    base = _measure(c, layout, rows_of(cpu_rows), min(workers, cpu_rows))
    x_cpu = base["closed_loop_x_realtime"]
    out = [{"backend": "local", "device": f"{base['workers']} workers", "nworld": cpu_rows, "duration": duration,
            "wall_s_per_generation": base["_wall_s"]["closed"], "x_realtime": x_cpu,
            "limit_x_realtime": base["limit_x_realtime"]}]
    warp = WarpRollout(rollout_spec(c), layout, device)
    warp.run(rows_of(min(8, min(nworlds))), stop_when_all_dead=False)  # compiles (or loads) the kernels
    for n in nworlds:
        params = rows_of(n)
        t0 = time.perf_counter()
        res = warp.run(params, stop_when_all_dead=False)
        wall = time.perf_counter() - t0
        t = warp.last_timing
        out.append({"backend": "warp", "device": device, "nworld": n, "duration": duration,
                    "wall_s_per_generation": wall, "x_realtime": n * duration / wall,
                    "cpu_engine_wall_s_per_generation": n * duration / x_cpu, "speedup": n * duration / wall / x_cpu,
                    "start_s": t["start"], "device_s": t["device"], "host_s": t["host"],
                    "fell": int(res["fell"].sum())})
        warp.release()
    return out


def format_warp(rows: list[dict]) -> str:
    out = [f"{'backend':>7s} {'device':>10s} {'nworld':>6s} {'x RT':>8s} {'s/gen':>8s} {'CPU s/gen':>9s} "
           f"{'speedup':>7s} {'start s':>7s} {'device s':>8s} {'host s':>7s} {'fell':>5s}"]
    for r in rows:
        if r["backend"] == "local":
            out.append(f"{'local':>7s} {r['device']:>10s} {r['nworld']:6d} {r['x_realtime']:8.2f} "
                       f"{r['wall_s_per_generation']:8.2f} {r['wall_s_per_generation']:9.2f} {'1':>7s} "
                       f"{'-':>7s} {'-':>8s} {'-':>7s} {'-':>5s}")
            continue
        out.append(f"{'warp':>7s} {r['device']:>10s} {r['nworld']:6d} {r['x_realtime']:8.2f} "
                   f"{r['wall_s_per_generation']:8.2f} {r['cpu_engine_wall_s_per_generation']:9.2f} "
                   f"{r['speedup']:7.3f} {r['start_s']:7.2f} {r['device_s']:8.2f} {r['host_s']:7.2f} {r['fell']:5d}")
    return "\n".join(out)


# ---------------------------------------------------------------------------- accuracy
def _ranks(x: np.ndarray) -> np.ndarray:
    """Ranks 1..n, ties sharing their mean rank."""
    x = np.asarray(x, dtype=float)
    order = np.argsort(x, kind="stable")
    r = np.empty(len(x))
    r[order] = np.arange(1, len(x) + 1)
    for v in np.unique(x):
        tie = x == v
        r[tie] = r[tie].mean()
    return r


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    """Spearman rank correlation of two (n,) samples (nan if either is constant)."""
    ra, rb = _ranks(a), _ranks(b)
    if ra.std() == 0 or rb.std() == 0:
        return float("nan")
    return float(np.corrcoef(ra, rb)[0, 1])


def _com_track(rec, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(times (T,), COM (T, 3)) of a recording; a sample taken after the step to t describes t - dt."""
    return rec.time - dt, rec.com


def accuracy_study(duration: float = 2.0, n: int = 8, seed: int = 1, dts=ACCURACY_DTS,
                   control_dts=ACCURACY_CONTROL_DTS, variant: str = "17D50M",
                   params_file: str | None = None, spread: float = 0.2) -> list[dict]:
    """Rows {dt, control_dt, rms_com_mm, max_abs_dcost, spearman, n_fell, wall_s} vs the reference.

    The reference is dts[0] with control_dt = dt. COM distances are taken over each
    simulation's time alive in both runs (the candidate's COM linearly interpolated at the
    reference's sample times) and pooled over the n controllers as one RMS.
    """
    base = bench_campaign(variant, duration)
    layout = layout_from_campaign(base)
    if params_file is None:
        params = default_population(layout, n, seed)
    else:  # controllers that do not fall at once: a parameter file and n - 1 perturbations of it
        x, _, _ = layout.from_dict(read_parameter_file(params_file))
        rng = np.random.default_rng(seed)
        noise = rng.standard_normal((n, layout.size)) * layout.std() * spread
        noise[0] = 0.0
        params = layout.clip(x + noise)
    combos = []
    for dt in dts:
        seen = set()
        for cdt in control_dts:
            steps = max(1, int(round((dt if cdt is None else cdt) / dt)))
            if (cdt is not None and cdt < dt) or steps in seen:
                continue
            seen.add(steps)
            combos.append(base.with_value("simulation.dt", dt).with_value("simulation.control_dt", dt * steps))
    rows, ref = [], None
    for s in combos:
        t0 = time.perf_counter()
        with LocalEvaluator(s, layout, workers=1) as ev:
            res = ev.evaluate(params, record=True)
        wall = time.perf_counter() - t0
        dt = s.simulation.dt
        tracks = [_com_track(r, dt) for r in res.recordings]
        if ref is None:
            ref = (res, tracks)
        rres, rtracks = ref
        sq, count = 0.0, 0
        for i in range(n):
            (tr, cr), (tc, cc) = rtracks[i], tracks[i]
            t_end = min(rres.time_simulated[i], res.time_simulated[i])
            keep = (tr <= t_end) & (tr >= tc[0]) & (tr <= tc[-1])
            if not keep.any():
                continue
            ci = np.stack([np.interp(tr[keep], tc, cc[:, k]) for k in range(3)], axis=1)
            sq += float(((ci - cr[keep]) ** 2).sum())
            count += int(keep.sum())
        rows.append({"dt": dt, "control_dt": s.simulation.control_dt,
                     "rms_com_mm": 1000 * np.sqrt(sq / count) if count else float("nan"),
                     "max_abs_dcost": float(np.max(np.abs(res.cost - rres.cost))),
                     "spearman": spearman(res.cost, rres.cost), "n_fell": int(res.fell.sum()),
                     "mean_time_simulated": float(res.time_simulated.mean()), "wall_s": wall})
    return rows


def format_accuracy(rows: list[dict]) -> str:
    out = [f"{'dt ms':>6s} {'ctrl ms':>7s} {'RMS COM mm':>10s} {'max|dcost|':>10s} {'spearman':>8s} "
           f"{'fell':>4s} {'mean t s':>8s} {'wall s':>7s}"]
    for r in rows:
        out.append(f"{1000 * r['dt']:6.3g} {1000 * r['control_dt']:7.3g} {r['rms_com_mm']:10.3f} "
                   f"{r['max_abs_dcost']:10.4f} {r['spearman']:8.4f} {r['n_fell']:4d} "
                   f"{r['mean_time_simulated']:8.3f} {r['wall_s']:7.2f}")
    return "\n".join(out)


# ---------------------------------------------------------------------------- command
def _bench_warp(p: argparse.ArgumentParser, a: argparse.Namespace, backends: list[str], workers: int) -> int:
    """``--backend warp``: the warp table (the CPU engine in it as the baseline)."""
    import re  # noqa: PLC0415

    from .config import ConfigError  # noqa: PLC0415

    if set(backends) - {"local", "warp"}:
        p.error("--backend warp: compare it with local only (the CPU engine is its baseline in the same run)")
    try:
        nworlds = [int(n) for n in a.nworld.split(",") if n.strip()]
    except ValueError:
        p.error(f"--nworld: expected comma-separated integers, got {a.nworld!r}")
    if not nworlds or min(nworlds) < 1 or workers < 1 or a.duration <= 0 or (a.cpu_rows is not None and a.cpu_rows < 1):
        p.error("--nworld, --workers, --cpu-rows and --duration must be positive")
    if not re.fullmatch(r"cpu|cuda(:[0-9]{1,2})?", a.device):
        p.error(f"--device: expected cpu, cuda or cuda:N, got {a.device!r}")
    try:
        rows = warp_throughput(nworlds, a.duration, a.device, workers, a.cpu_rows, a.target, a.seed)
    except ConfigError as err:  # MuJoCo Warp missing, or no such device
        print(f"reflexctl bench: {err.key}: {err.reason}", file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps({"warp": rows}))
    else:
        print(f"{a.duration:g} s rollouts{' of ' + a.target if a.target else ''}, every world the full duration; "
              "x RT = simulated s per wall s of the whole batch; CPU s/gen: the CPU engine's time for the same "
              "nworld at its measured x RT")
        print(format_warp(rows))
    return 0


def _bench_settings(p: argparse.ArgumentParser, a: argparse.Namespace) -> int:
    from .config import ConfigError, format_errors  # noqa: PLC0415

    if len(a.setting) < 2:
        p.error("--setting: give at least two settings to compare (the first is the baseline)")
    try:
        settings = [parse_setting(t) for t in a.setting]
    except ValueError as err:
        p.error(f"--setting: {err}")
    try:
        w = int(a.workers.split(",")[0])
    except ValueError:
        p.error(f"--workers: expected an integer, got {a.workers!r}")
    if w < 1 or a.population < 1 or a.duration <= 0 or a.rounds < 1:
        p.error("--workers, --population, --duration and --rounds must be positive")
    try:
        rows = settings_throughput(settings, a.target, a.duration, a.population, w, a.rounds, a.seed)
    except ConfigError as err:
        print("reflexctl bench: --setting refused by the campaign:\n" + format_errors(err), file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps({"settings": rows}))
    else:
        print(f"{a.population} rollouts of {a.duration:g} s{' of ' + a.target if a.target else ''}, full duration, "
              f"{w} worker(s), best of {a.rounds} round(s); differences against the first setting")
        print(format_settings(rows))
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="reflexctl bench", description=__doc__.split("\n\n")[0])
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--duration", type=float, default=10.0, help="simulated s per rollout (default 10)")
    p.add_argument("--population", type=int, default=32, help="simulations in the batch (default 32)")
    p.add_argument("--workers", default="1,2", help="comma-separated worker counts (default 1,2)")
    p.add_argument("--seed", type=int, default=0, help="seed of the controller draw (default 0)")
    p.add_argument("--accuracy", action="store_true",
                   help="run the dt / control_dt accuracy study (2 s, 8 controllers) instead")
    p.add_argument("--params", help="with --accuracy: perturb this parameter file instead of the defaults")
    p.add_argument("--accuracy-duration", type=float, default=2.0, help="with --accuracy: simulated s (default 2)")
    p.add_argument("--backend", help="compare execution backends instead (comma-separated, e.g. local,ray): "
                                     "evaluations per second at the first --workers count, --duration s rollouts; "
                                     "warp: x real time per --nworld on --device, the CPU engine as the baseline")
    p.add_argument("--target", help="with --backend or --setting: population copies of this run folder's or parameter file's "
                                    "parameters, under its campaign (default: the default population)")
    p.add_argument("--generations", type=int, default=2, help="with --backend: timed evaluations (default 2)")
    p.add_argument("--rounds", type=int, default=1, help="with --backend or --setting: times the backends (settings) are run in turn")
    p.add_argument("--address", help="with --backend ray: the cluster (default: a private Ray on this machine)")
    p.add_argument("--nworld", default=",".join(map(str, WARP_NWORLDS)),
                   help="with --backend warp: comma-separated batch sizes (default 256,1024,4096,8192; smaller "
                        "ones on Warp's cpu device, e.g. 16,64,256)")
    p.add_argument("--device", default="cuda:0", help="with --backend warp: the Warp device (default cuda:0; cpu)")
    p.add_argument("--cpu-rows", type=int, help="with --backend warp: rows the CPU engine baseline rolls out "
                                                "(default 8 per worker)")
    p.add_argument("--setting", action="append", metavar="KEY=VALUE[,KEY=VALUE]",
                   help="compare campaign settings instead (give it twice or more; the first is the baseline): "
                        "the same rows under each, --rounds times in turn, at the first --workers count; "
                        "throughput, speedup over the first, and the gait measures' differences")
    a = p.parse_args(sys.argv[1:] if argv is None else argv)
    if a.setting is not None:
        return _bench_settings(p, a)
    if a.backend is not None:
        backends = [b.strip() for b in a.backend.split(",") if b.strip()]
        from .engine import BACKENDS  # noqa: PLC0415
        from .engine.ray_backend import RayUnavailable  # noqa: PLC0415

        if not backends or set(backends) - set(BACKENDS):
            p.error(f"--backend: expected a comma-separated list of {', '.join(BACKENDS)}, got {a.backend!r}")
        try:
            w = int(a.workers.split(",")[0])
        except ValueError:
            p.error(f"--workers: expected an integer, got {a.workers!r}")
        if "warp" in backends:
            return _bench_warp(p, a, backends, w)
        if w < 1 or a.population < 1 or a.duration <= 0 or a.generations < 1 or a.rounds < 1:
            p.error("--workers, --population, --duration, --generations and --rounds must be positive")
        try:
            rows = backend_throughput(backends, w, a.population, a.duration, a.generations, a.rounds, a.seed,
                                      a.target, a.address)
        except RayUnavailable as err:  # the cluster extra is missing
            print(f"reflexctl bench: {err}", file=sys.stderr)
            return 2
        if a.json:
            print(json.dumps({"backends": rows}))
        else:
            print(f"{a.population} rollouts of {a.duration:g} s"
                  f"{' of ' + a.target if a.target else ''}, every row the full duration")
            print(format_backends(rows))
        return 0
    if a.accuracy:
        rows = accuracy_study(duration=a.accuracy_duration, params_file=a.params)
        print(json.dumps({"accuracy": rows}) if a.json else format_accuracy(rows))
        return 0
    try:
        workers = [int(w) for w in a.workers.split(",") if w.strip()]
    except ValueError:
        p.error(f"--workers: expected comma-separated integers, got {a.workers!r}")
    if not workers or min(workers) < 1 or a.population < 1 or a.duration <= 0:
        p.error("--workers, --population and --duration must be positive")
    rows = throughput(a.duration, a.population, workers, a.seed)
    if a.json:
        keys = ("dt", "control_dt", "workers", "limit_sim_s_per_s", "closed_loop_sim_s_per_s", "ratio",
                "limit_x_realtime", "closed_loop_x_realtime")
        # one entry per configuration: as a list of records, and as one list per key
        print(json.dumps({"results": [{k: r[k] for k in keys} for r in rows],
                          **{k: [r[k] for r in rows] for k in keys},
                          "duration": a.duration, "population": a.population, "seed": a.seed}))
    else:
        print(f"17D50M, {a.population} controllers, {a.duration:g} s simulated each, full duration "
              f"(no early stop); sim-s/s/core = simulated s per wall s per worker")
        print(format_table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
