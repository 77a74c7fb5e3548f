"""The ray execution backend (``engine.ray_backend``) on a private Ray instance started here:
the same run folders as the local pool for 1, 2 and 3 actors (concurrent seeds included), an
actor killed mid-generation, a task that times out, a rollout that fails, the CLI, and the
message when Ray is missing. Skipped when ray is not installed, except the missing-Ray and
config tests."""

import sys
import threading
import time

import numpy as np
import pytest
import yaml

from reflexctl import cli
from reflexctl.config import ConfigError, ExecutionConfig, campaign_from_dict
from reflexctl.engine import LocalEvaluator, make_evaluator
from reflexctl.engine import ray_backend as rb
from reflexctl.optimize import run_campaign
from reflexctl.results import read_history


def _campaign(tmp_path, duration=0.25, **top):
    return campaign_from_dict({"name": "t", "simulation": {"duration": duration},
                               "optimizer": {"population": 5, "max_generations": 3, "seed": 7}, "workers": 1,
                               **top}, base_dir=tmp_path)


def _strip(rows):
    """History rows without their timings."""
    return [{k: v for k, v in r.items() if k not in ("wall_s", "evals_per_s", "sim_fraction", "straggle")} for r in rows]


def _params(layout, n, seed=0):
    return layout.clip(layout.mean() + layout.std() * np.random.default_rng(seed).standard_normal((n, layout.size)))


def _same(a, b):
    assert np.array_equal(a.cost, b.cost, equal_nan=True) and np.array_equal(a.fell, b.fell)
    assert np.array_equal(a.time_simulated, b.time_simulated)
    assert a.terms.keys() == b.terms.keys()
    for k in a.terms:
        assert np.array_equal(a.terms[k], b.terms[k], equal_nan=True), k


@pytest.fixture(scope="module")
def ray_cluster():
    pytest.importorskip("ray")
    rb.connect(None, 3)  # a private instance with 3 CPUs (more than this machine may have: actors idle a lot)
    yield
    rb.shutdown()


# ----------------------------------------------------------------------------- without ray
def test_missing_ray_is_one_line_and_exit_2(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray fails as if not installed
    c = _campaign(tmp_path)
    with pytest.raises(rb.RayUnavailable, match=r"pip install -e '\.\[cluster\]'"):
        make_evaluator(c, None, 1, "ray")
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"name": "t", "simulation": {"duration": 0.25}, "output": "runs"}))
    assert cli.main(["optimize", str(path), "--backend", "ray", "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"error: {rb.RAY_MISSING}"
    assert not (tmp_path / "runs").exists()  # nothing written


def test_execution_section_is_validated(tmp_path, capsys):
    assert campaign_from_dict({"name": "t"}).execution == ExecutionConfig()
    with pytest.raises(ConfigError) as err:
        campaign_from_dict({"name": "t", "execution": {"backend": "slurm", "address": "head", "actors": 0,
                                                       "task_timeout_s": -1, "retries": 1.5}})
    assert [k for k, _ in err.value.errors] == ["execution.backend", "execution.address", "execution.actors",
                                                "execution.task_timeout_s", "execution.retries"]
    ok = {"name": "t", "execution": {"backend": "ray", "address": "10.0.0.2:6379", "actors": 64}}
    assert campaign_from_dict(ok).execution.address == "10.0.0.2:6379"
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"name": "t"}))
    with pytest.raises(SystemExit) as ex:
        cli.main(["optimize", str(path), "--backend", "local", "--address", "auto"])
    assert ex.value.code == 2 and "--address" in capsys.readouterr().err


# ----------------------------------------------------------------------------- on ray
def test_same_run_folders_as_local_for_1_2_3_actors(tmp_path, ray_cluster):
    """Two seeds: history.csv (timings aside) and best.yaml bit for bit on the local pool (one
    process) and on 1, 2 and 3 actors, the seeds run concurrently on the shared actors."""
    c = _campaign(tmp_path, seeds=[1, 2])
    local = run_campaign(c, out=tmp_path / "local", progress=False)
    for k in (1, 2, 3):
        ray_c = c.with_value("execution.backend", "ray").with_value("execution.actors", k)
        dirs = run_campaign(ray_c, out=tmp_path / f"ray{k}", progress=False, concurrent=True)
        assert [d.name for d in dirs] == [d.name for d in local]
        for a, b in zip(local, dirs):
            assert _strip(read_history(a / "history.csv")) == _strip(read_history(b / "history.csv"))
            assert (a / "best.yaml").read_bytes() == (b / "best.yaml").read_bytes()
            meta = yaml.safe_load((b / "run.yaml").read_text())
            assert meta["backend"] == "ray" and meta["workers"] == k


def test_an_actor_killed_mid_generation_has_its_shard_rerun(tmp_path, ray_cluster, capsys):
    import ray

    c = _campaign(tmp_path, duration=1.0)
    with LocalEvaluator(c, workers=1) as lev:
        params = _params(lev.layout, 6)
        expected = lev.evaluate(params, step_dead=True)  # every row the full second
    with make_evaluator(c, None, 2, "ray") as ev:
        ev.evaluate(params[:2])  # the actors have built their rollout
        out = {}
        t = threading.Thread(target=lambda: out.update(res=ev.evaluate(params, step_dead=True)))
        t.start()
        pool = ev.pool
        deadline = time.monotonic() + 120  # generous: a loaded machine starts actors slowly
        while len(pool.busy_slots()) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.1)
        victim = pool.actors[0]
        ray.kill(victim, no_restart=True)
        t.join(600)  # a bound, not a timing: on a loaded machine the new actor takes a while to build
        assert not t.is_alive(), "the evaluation did not come back after its actor was lost"
        assert pool.actors[0] is not victim and pool.replaced >= 1
    _same(out["res"], expected)
    err = capsys.readouterr().err
    print(err)  # the log lines, for the record (pytest -s)
    assert "actor 0 was lost" in err and "a new actor took its place" in err and "running it again" in err


def test_a_rollout_that_keeps_failing_scores_as_fallen(tmp_path, ray_cluster, capsys):
    c = _campaign(tmp_path, execution={"retries": 1})
    with LocalEvaluator(c, workers=1) as lev:
        params = _params(lev.layout, 6)
        expected = lev.evaluate(params)
    ids = np.zeros(6, dtype=int)
    ids[2] = 5  # no start 5: that row's shard raises in the actor, every time
    with make_evaluator(c, None, 2, "ray") as ev:
        res = ev.evaluate(params, start_ids=ids)
        bad = np.isnan(res.cost)
        assert bad[2] and 0 < bad.sum() < 6 and res.fell[bad].all() and (res.time_simulated[bad] == 0).all()
        assert np.array_equal(res.cost[~bad], expected.cost[~bad])  # the other shard is untouched
        assert set(res.terms) == set(expected.terms)
    err = capsys.readouterr().err
    assert "raised (ValueError: start_ids" in err and "rerun 1 of 1" in err
    assert "no reruns left (execution.retries = 1)" in err and "score as fallen (cost 1e9)" in err


def test_a_task_past_its_timeout_has_its_actor_replaced(tmp_path, ray_cluster, capsys):
    c = _campaign(tmp_path, duration=1.0, execution={"task_timeout_s": 0.05, "retries": 0})
    with make_evaluator(c, None, 1, "ray") as ev:
        params = _params(ev.layout, 2)
        first = ev.pool.actors[0]
        res = ev.evaluate(params, step_dead=True)
        assert np.isnan(res.cost).all() and res.fell.all()
        assert ev.pool.actors[0] is not first
    assert "timed out after 0.05 s (execution.task_timeout_s); its actor was replaced" in capsys.readouterr().err


def test_cli_optimize_on_ray(tmp_path, ray_cluster):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"name": "cli", "simulation": {"duration": 0.25},
                                    "optimizer": {"population": 5, "max_generations": 2, "seed": 3}}))
    assert cli.main(["optimize", str(path), "--backend", "ray", "--workers", "2", "--out", str(tmp_path / "o"),
                     "--quiet"]) == 0
    run = tmp_path / "o" / "cli_seed-3"
    meta = yaml.safe_load((run / "run.yaml").read_text())
    assert (meta["backend"], meta["workers"], meta["address"]) == ("ray", 2, None)
    saved = yaml.safe_load((run / "campaign.yaml").read_text())
    assert saved["execution"]["backend"] == "ray"
    assert len(read_history(run / "history.csv")) == 2
    # the same run continues on the local backend: the backend is no part of the comparison
    assert cli.main(["optimize", str(path), "--generations", "3", "--out", str(tmp_path / "o"), "--quiet"]) == 0
    assert len(read_history(run / "history.csv")) == 3


def test_bench_compares_the_backends(ray_cluster, capsys):
    import json

    from reflexctl import bench

    assert bench.main(["--backend", "local,ray", "--workers", "2", "--population", "2", "--duration", "0.05",
                       "--generations", "1", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["backends"]
    assert [r["backend"] for r in rows] == ["local", "ray"]
    assert all(r["evals_per_s"] > 0 and r["sim_fraction"] > 0 for r in rows) and rows[1]["actor_busy_fraction"] > 0
