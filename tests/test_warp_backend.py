"""The warp execution backend (``engine.warp_backend``) against the CPU engine, on Warp's CPU device.

Without MuJoCo Warp installed only the configuration and refusal tests run. The equivalence
tests are ``slow`` (REFLEXCTL_SLOW=1): Warp's CPU device runs the horse ~15x slower than the CPU
engine at small nworld, and a first run compiles MuJoCo Warp's kernels (~40 s on 2 cores; Warp
caches them in ~/.cache/warp). Tolerances, from the float32 arithmetic of MuJoCo Warp (the CPU
engine computes in float64), measured on the published gait:

- trajectory of one controller over 0.2 s: |qpos| within 1e-4 (m or rad) at every sample
  (measured 2e-6);
- delayed signals F, L (normalised units): within 3e-5 at every control step over 0.2 s
  (measured 6e-6), and within 2e-6 at the first four control steps (t < 17.5 ms, the shortest
  delay), which MuJoCo's delay buffers answer from the start's history alone (measured 5e-7); the excitation within 5e-5 (measured 1e-5);
- costs of 8 perturbed controllers over 1 s: Spearman rank correlation >= 0.95 with the CPU
  engine's (measured 1.0), the same fall times (to one 5 ms sample), and at least 6 of the 8
  costs within 1e-4 relative (measured: 7 within 2e-5; one row's trajectory parts from the CPU
  engine's and its discrete stepping term counts one step more, +14 % cost);
- the reflex kernels on the same sensor values as the CPU law (length offsets none, free and
  rectified): within 1e-5; 19D50M over 0.1 s: excitation within 5e-5 (measured 7e-7), costs
  within 1e-4 (measured 2e-8).
"""

import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from reflexctl.bench import spearman
from reflexctl.config import ConfigError, ExecutionConfig
from reflexctl.controllers import layout_from_campaign, read_parameter_file
from reflexctl.engine import BatchRollout, make_evaluator
from reflexctl.engine import warp_backend as wb
from reflexctl.optimize import rollout_spec
from reflexctl.runfolder import load_target

ROOT = Path(__file__).resolve().parents[1]
GAIT = ROOT / "experiments" / "results" / "walk_track87"


def _gait(duration: float):
    """(campaign, (P,) parameters) of the published gait, rolled out for duration s (its antiphase
    term opening at 0.5 s, or at half the duration when that is shorter)."""
    path, c = load_target(GAIT)
    c = c.with_values({"measures.antiphase_start": min(0.5, duration / 2), "simulation.duration": duration})
    x, _, _ = layout_from_campaign(c).from_dict(read_parameter_file(path))
    return c, x


def _population(c, x, n: int, spread: float, seed: int = 5) -> np.ndarray:
    """(n, P): x and n - 1 perturbations of it by spread x the layout's std."""
    layout = layout_from_campaign(c)
    noise = np.random.default_rng(seed).standard_normal((n, layout.size)) * layout.std() * spread
    noise[0] = 0.0
    return layout.clip(x + noise)


# ------------------------------------------------------------------------ without warp
def test_device_field_is_validated():
    assert ExecutionConfig().device == "cuda:0"
    for good in ("cpu", "cuda", "cuda:1"):
        assert ExecutionConfig(backend="warp", device=good).device == good
    for bad in ("gpu", "cuda:x", "CPU", 0):
        with pytest.raises(Exception, match=r"must be 'cpu', 'cuda' or 'cuda:N'"):
            ExecutionConfig(backend="warp", device=bad)


def test_campaign_file_with_bad_device_names_the_field(tmp_path):
    from reflexctl.config import load_campaign

    path = tmp_path / "c.yaml"
    path.write_text("name: t\nexecution: {backend: warp, device: gpu0}\n")
    with pytest.raises(ConfigError) as err:
        load_campaign(path)
    assert err.value.key == "execution.device" and "cuda:N" in err.value.reason


def test_missing_warp_is_a_config_error_before_any_work(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco_warp", None)  # import fails as if not installed
    c, _ = _gait(0.1)
    with pytest.raises(wb.WarpUnavailable) as err:
        make_evaluator(c.with_value("execution.backend", "warp"), None, 1, "warp")
    assert err.value.key == "execution.backend" and "pip install -e '.[gpu]'" in err.value.reason
    assert isinstance(err.value, ConfigError)


def test_gpu_walk_campaign_loads():
    from reflexctl.config import load_campaign

    c = load_campaign(ROOT / "experiments" / "gpu_walk.yaml")
    assert c.execution.backend == "warp" and c.execution.device == "cuda:0"
    assert c.optimizer.population * c.optimizer.robust_starts == 4096  # worlds per generation
    wb.check_supported(c, layout_from_campaign(c))  # the study's controller: runs on the device


def test_add_on_controller_and_motor_noise_are_refused():
    from conftest import make_campaign

    ff = make_campaign(controller={"feedforward_harmonics": 2})
    with pytest.raises(ConfigError, match="reflex law only"):
        wb.check_supported(ff, layout_from_campaign(ff))
    noisy = make_campaign(simulation={"motor_noise": 0.01})
    with pytest.raises(ConfigError, match="motor_noise"):
        wb.check_supported(noisy, layout_from_campaign(noisy))
    plain = make_campaign()
    wb.check_supported(plain, layout_from_campaign(plain))  # the study's controller: accepted


# ------------------------------------------------------------------------ on Warp's CPU device
@pytest.fixture(scope="module")
def warp_cpu():
    pytest.importorskip("mujoco_warp")
    return "cpu"


def test_cuda_device_without_gpu_names_the_device(warp_cpu):
    import warp as wp

    wp.init()
    if wp.get_cuda_device_count() > 0:
        pytest.skip("this machine has a CUDA GPU")
    with pytest.raises(wb.WarpUnavailable) as err:
        wb.require_warp("cuda:0", "t")
    assert err.value.key == "execution.device" and "no CUDA GPU" in err.value.reason


@pytest.mark.slow
def test_trajectory_and_delayed_signals_match_the_cpu_engine(warp_cpu):
    c, x = _gait(0.2)
    spec = rollout_spec(c)
    warp = wb.WarpRollout(spec, device=warp_cpu)
    params = x[None, :]
    out = warp.run(params, return_signals=True, return_qpos=True)
    ref = BatchRollout(spec).run(params, record=True, return_signals=True)
    rec = ref["recordings"][0]
    assert not out["fell"][0] and not ref["fell"][0]
    assert out["qpos"].shape[1] == len(rec.time) == 40  # 0.2 s of 5 ms samples
    np.testing.assert_allclose(out["t"], rec.time, atol=1e-9)
    assert np.abs(out["qpos"][0] - rec.qpos).max() < 1e-4
    # the delayed signals the controller read, every control step
    for key in ("F", "L"):
        diff = np.abs(out[key] - ref[key])
        assert diff.max() < 3e-5, (key, diff.max())
        assert diff[:, :4].max() < 2e-6, (key, diff[:, :4].max())  # t < 17.5 ms: from the start's history
    assert np.abs(out["ctrl"] - ref["ctrl"]).max() < 5e-5
    # the float32 backend is not the CPU engine: the trajectories are close, not equal
    assert np.abs(out["qpos"][0] - rec.qpos).max() > 0.0


@pytest.mark.slow
def test_population_costs_rank_as_on_the_cpu_engine(warp_cpu):
    c, x = _gait(1.0)
    params = _population(c, x, 8, spread=0.3)
    spec = rollout_spec(c)
    ref = BatchRollout(spec).run(params)
    with make_evaluator(spec.campaign.with_value("execution.device", warp_cpu), None, 1, "warp") as ev:
        res = ev.evaluate(params)
    assert np.ptp(ref["cost"]) > 0.01 * np.abs(ref["cost"]).max()  # a population worth ranking
    assert spearman(res.cost, ref["cost"]) >= 0.95
    np.testing.assert_allclose(res.time_simulated, ref["time_simulated"], atol=0.005 + 1e-9)  # one sample
    # most rows within 1e-4 of their cost; a chaotic row may part (a step counted or not: 14 % here)
    rel = np.abs(res.cost / ref["cost"] - 1.0)
    assert (rel < 1e-4).sum() >= 6, rel
    assert set(res.terms) == set(ref["terms"])


@pytest.mark.slow
def test_fallen_worlds_are_masked_and_the_run_stops(warp_cpu):
    c, x = _gait(1.0)
    bad = x.copy()
    layout = layout_from_campaign(c)
    c0 = [i for i, name in enumerate(layout.names) if name.endswith(".C0")]
    bad[c0] = 0.0  # no tonic drive: the horse collapses
    params = layout.clip(np.stack([bad, bad]))
    spec = rollout_spec(c)
    warp = wb.WarpRollout(spec, device=warp_cpu)
    out = warp.run(params)
    ref = BatchRollout(spec).run(params)
    assert out["fell"].all() and ref["fell"].all()
    assert out["steps"] < round(1.0 / c.simulation.dt)  # stopped when both had fallen
    np.testing.assert_allclose(out["time_simulated"], ref["time_simulated"], atol=2 * 0.005)


def test_bench_warp_without_warp_is_one_line_and_exit_2(monkeypatch, capsys):
    from reflexctl import bench

    monkeypatch.setitem(sys.modules, "mujoco_warp", None)
    assert bench.main(["--backend", "warp", "--device", "cpu", "--nworld", "4", "--duration", "0.05"]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("reflexctl bench: execution.backend: warp needs MuJoCo Warp")


def test_bench_warp_bad_device_and_sizes_are_usage_errors():
    from reflexctl import bench

    for argv in (["--device", "gpu"], ["--nworld", "0"], ["--nworld", "a,b"], ["--backend", "warp,ray"]):
        full = ["--backend", "warp", *argv] if argv[0] != "--backend" else argv
        with pytest.raises(SystemExit) as err:
            bench.main(full)
        assert err.value.code == 2


@pytest.mark.slow
def test_bench_warp_table_has_the_cpu_engine_baseline(warp_cpu):
    from reflexctl import bench

    rows = bench.warp_throughput((2, 4), duration=0.05, device=warp_cpu, workers=1, cpu_rows=2)
    assert [r["backend"] for r in rows] == ["local", "warp", "warp"]
    assert [r["nworld"] for r in rows[1:]] == [2, 4]
    for r in rows[1:]:
        assert r["x_realtime"] == pytest.approx(r["nworld"] * 0.05 / r["wall_s_per_generation"])
        assert r["speedup"] == pytest.approx(r["x_realtime"] / rows[0]["x_realtime"])
        assert 0 < r["start_s"] + r["device_s"] + r["host_s"] <= r["wall_s_per_generation"]


@pytest.mark.slow
def test_a_row_does_not_depend_on_its_batch_on_the_cpu_device(warp_cpu):
    c, x = _gait(0.3)
    params = _population(c, x, 4, spread=0.3)
    warp = wb.WarpRollout(rollout_spec(c), device=warp_cpu)
    a = warp.run(params)
    assert np.array_equal(warp.run(params)["cost"], a["cost"])  # repeatable
    assert np.array_equal(warp.run(params[::-1])["cost"][::-1], a["cost"])  # whatever the order
    assert warp.run(params[2:3])["cost"][0] == a["cost"][2]  # and alone


@pytest.mark.slow
def test_a_campaign_runs_on_the_warp_backend(warp_cpu, tmp_path):
    import yaml

    from reflexctl.optimize import run_campaign
    from reflexctl.results import read_history

    from conftest import make_campaign

    c = make_campaign(simulation={"duration": 0.2, "initial_state": {"ground_contact": True}},
                      optimizer={"population": 4, "max_generations": 2, "seed": 3, "robust_starts": 2}, workers=1,
                      base_dir=tmp_path)
    (local,) = run_campaign(c, out=tmp_path / "local", progress=False)
    warp_c = c.with_value("execution.backend", "warp").with_value("execution.device", warp_cpu)
    (warp,) = run_campaign(warp_c, out=tmp_path / "warp", progress=False)
    assert yaml.safe_load((warp / "run.yaml").read_text())["backend"] == "warp"
    a, b = read_history(local / "history.csv"), read_history(warp / "history.csv")
    assert [r["generation"] for r in b] == [1, 2]
    # the same CMA-ES draws scored in float32: costs close, not equal (a median 1.7e-4 apart when written)
    for ra, rb in zip(a, b):
        assert float(rb["best"]) == pytest.approx(float(ra["best"]), rel=1e-3)
        assert float(rb["median"]) == pytest.approx(float(ra["median"]), rel=1e-3)


@pytest.mark.slow
@pytest.mark.parametrize("offset", ["none", "free", "rectified"])
def test_the_reflex_kernels_give_the_cpu_law(warp_cpu, offset):
    from conftest import make_campaign

    from reflexctl.controllers import SensorMap, build_controller

    c = make_campaign(controller={"length_offset": offset}, simulation={"duration": 0.05})
    layout = layout_from_campaign(c)
    rng = np.random.default_rng(4)
    params = layout.clip(layout.mean() + layout.std() * rng.standard_normal((6, layout.size)))
    warp = wb.WarpRollout(c, device=warp_cpu)
    # sensor values of a real start (its delay history read by a forward pass), +-10 % per row and sensor
    base = warp.host.initial_state(params[0])
    d = mujoco.MjData(warp.model)
    d.qpos[:], d.qvel[:], d.act[:], d.history[:] = base["qpos"], base["qvel"], base["act"], base["history"]
    mujoco.mj_forward(warp.model, d)
    sensordata = d.sensordata[None, :] * (1.0 + 0.1 * rng.uniform(-1, 1, (6, warp.model.nsensordata)))
    alive = np.array([True, True, True, True, True, False])
    u = warp.excitation(params, sensordata, alive)
    ctrl = build_controller(layout)
    ctrl.reset(params)
    F, L = SensorMap.from_model(warp.model).signals(sensordata)
    ref = ctrl.excite(F, L, None)
    assert np.abs(u[:5] - ref[:5]).max() < 1e-5
    assert (u[5] == 0.0).all()
    assert 0.05 < ref[:5].mean() < 0.95  # a law that is neither off nor saturated everywhere


@pytest.mark.slow
def test_the_unlocked_variant_matches_the_cpu_engine(warp_cpu):
    from conftest import make_campaign

    # not set down: ground_contact puts the lowest hoof sphere exactly on the floor, a contact
    # float64 calls open (distance 1e-16) and float32 closed (-2e-7), and the rollouts part at once
    c = make_campaign(model={"variant": "19D50M"}, simulation={"duration": 0.1, "initial_state": {"ground_contact": False}})
    layout = layout_from_campaign(c)
    rng = np.random.default_rng(2)
    params = layout.clip(layout.mean() + layout.std() * rng.standard_normal((3, layout.size)))
    out = wb.WarpRollout(c, device=warp_cpu).run(params, return_signals=True)
    ref = BatchRollout(c).run(params, return_signals=True)
    assert np.abs(out["ctrl"] - ref["ctrl"]).max() < 5e-5
    np.testing.assert_allclose(out["cost"], ref["cost"], rtol=1e-4)
