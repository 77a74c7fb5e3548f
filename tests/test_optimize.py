"""Campaign runs (``reflexctl.optimize``): resume == uninterrupted, the checkpoint, run folder
contents, robust starts, the feedforward fade, CLI errors."""

import json
import pickle
from pathlib import Path

import numpy as np
import pytest
import yaml

from reflexctl import cli
from reflexctl.config import ConfigError, campaign_from_dict
from reflexctl.controllers import layout_from_campaign
from reflexctl.engine import LocalEvaluator
from reflexctl.optimize import Optimization, ResumeError, SearchState
from reflexctl.results import read_history
from reflexctl.runfolder import evaluate_file, params_of

EXPERIMENTS = Path(__file__).resolve().parents[1] / "experiments"


def _campaign(tmp_path, **opt):
    return campaign_from_dict({"name": "t", "simulation": {"duration": 0.25},
                               "optimizer": {"population": 5, "max_generations": 6, "seed": 7, **opt},
                               "workers": 1}, base_dir=tmp_path)


def _strip(rows):
    """History rows without their timings."""
    return [{k: v for k, v in r.items() if k not in ("wall_s", "evals_per_s", "sim_fraction", "straggle")} for r in rows]


def test_resume_equals_uninterrupted(tmp_path):
    """3 generations + resume + 3 equal 6 in one go, bit for bit, whatever numpy's global random
    state does in between (CMA-ES draws from the run's own Generator, kept in the checkpoint)."""
    c = _campaign(tmp_path)
    np.random.seed(0)
    one = Optimization(c, tmp_path / "one", progress=False).run()
    np.random.seed(123)
    Optimization(c, tmp_path / "two", progress=False).run(max_generations=3)
    np.random.seed(456)
    two = Optimization(c, tmp_path / "two", progress=False).run()
    assert two.generation == one.generation == 6
    h1, h2 = read_history(tmp_path / "one" / "history.csv"), read_history(tmp_path / "two" / "history.csv")
    assert _strip(h1) == _strip(h2)
    assert (tmp_path / "one" / "best.yaml").read_text().split("mean:")[0] == \
        (tmp_path / "two" / "best.yaml").read_text().split("mean:")[0]
    assert (one.best_x == two.best_x).all()


def test_checkpoint_is_the_search_state(tmp_path):
    """checkpoint.pkl is a pickled SearchState: generation, evaluations, history, the best so far
    (as in best.yaml and history.csv), the pycma strategy and its numpy Generator."""
    c = _campaign(tmp_path, max_generations=2)
    Optimization(c, tmp_path / "run", progress=False).run()
    st = pickle.loads((tmp_path / "run" / "checkpoint.pkl").read_bytes())
    assert isinstance(st, SearchState)
    assert st.generation == 2 and len(st.history) == 2 and st.stop == "max generations"
    assert st.evaluations == 2 * c.optimizer.population
    assert st.best_cost == min(h["best"] for h in st.history)
    assert [h["best"] for h in st.history] == [r["best"] for r in read_history(tmp_path / "run" / "history.csv")]
    lay = layout_from_campaign(c)
    assert st.best_x.shape == (lay.size,)
    best = yaml.safe_load((tmp_path / "run" / "best.yaml").read_text())
    assert best["cost"] == pytest.approx(st.best_cost, rel=1e-12)
    np.testing.assert_array_equal(lay.from_dict(best["parameters"])[0], st.best_x)
    assert isinstance(st.rng, np.random.Generator) and st.scale is None
    assert st.es.countiter == 2


def test_a_checkpoint_that_is_not_a_search_state_is_refused(tmp_path):
    c = _campaign(tmp_path, max_generations=1)
    run = tmp_path / "run"
    Optimization(c, run, progress=False).run()
    (run / "checkpoint.pkl").write_bytes(pickle.dumps({"generation": 1, "es": None}))  # an older format
    with pytest.raises(ResumeError, match="not a checkpoint"):
        Optimization(c, run, progress=False).run(max_generations=2)


def test_runs_do_not_depend_on_numpys_global_random_state(tmp_path):
    """The same campaign gives the same history after any np.random.seed; another
    optimizer.seed gives another."""
    c = _campaign(tmp_path, max_generations=2)
    hist = []
    for k, (seed, campaign) in enumerate(((1, c), (2, c), (1, c.with_value("optimizer.seed", 8)))):
        np.random.seed(seed)
        Optimization(campaign, tmp_path / str(k), progress=False).run()
        hist.append(_strip(read_history(tmp_path / str(k) / "history.csv")))
    assert hist[0] == hist[1] and hist[0] != hist[2]


def test_stopped_run_extends_with_an_explicit_limit(tmp_path):
    """A run that stopped at its campaign's max_generations returns at once on a plain resume,
    continues to an explicit larger limit, and equals a run made with that limit from the
    start for the generations they share."""
    c = _campaign(tmp_path, max_generations=3)
    done = Optimization(c, tmp_path / "run", progress=False).run()
    assert done.stop == "max generations" and done.generation == 3
    assert Optimization(c, tmp_path / "run", progress=False).run().generation == 3
    more = Optimization(c, tmp_path / "run", progress=False).run(max_generations=5)
    assert more.generation == 5 and more.stop == "max generations"
    ref = Optimization(_campaign(tmp_path, max_generations=5), tmp_path / "ref", progress=False).run()
    bests = lambda rows: [r["best"] for r in rows]  # noqa: E731
    assert bests(read_history(tmp_path / "run" / "history.csv")) == bests(read_history(tmp_path / "ref" / "history.csv"))


def test_run_folder_contents(tmp_path):
    c = _campaign(tmp_path, max_generations=2)
    Optimization(c, tmp_path / "run", progress=False).run()
    files = {p.name for p in (tmp_path / "run").iterdir()}
    assert {"campaign.yaml", "run.yaml", "history.csv", "best.yaml", "checkpoint.pkl"} <= files
    assert not [f for f in files if ".tmp" in f]
    meta = yaml.safe_load((tmp_path / "run" / "run.yaml").read_text())
    assert meta["variant"] == "17D50M" and len(meta["model_sha256"]) == 64 and meta["seed"] == 7
    best = yaml.safe_load((tmp_path / "run" / "best.yaml").read_text())
    assert "l_glut_med.C0" not in best["parameters"] and "glut_med.C0" in best["parameters"]
    hist = read_history(tmp_path / "run" / "history.csv")
    assert len(hist) == 2
    assert all(0 < h["sim_fraction"] <= 1 and h["straggle"] == 0 for h in hist)  # one worker: no straggler


def test_seed_option_runs_once_with_that_seed(tmp_path):
    """--seed N: one run named and seeded N; same N twice gives the same history."""
    for out in ("a", "b"):
        assert cli.main(["optimize", str(EXPERIMENTS / "smoke.yaml"), "--out", str(tmp_path / out), "--quiet",
                         "--generations", "1", "--seed", "5"]) == 0
    runs = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert runs == ["smoke_seed-5"]
    assert yaml.safe_load((tmp_path / "a" / "smoke_seed-5" / "run.yaml").read_text())["seed"] == 5
    hist = [read_history(tmp_path / o / "smoke_seed-5" / "history.csv")[0] for o in ("a", "b")]
    assert hist[0]["best"] == hist[1]["best"]
    # resuming that run needs no --seed (it keeps the run folder's own seed; the campaign's
    # seed 1 would be refused as another campaign); another explicit seed is refused
    run = str(tmp_path / "a" / "smoke_seed-5")
    assert cli.main(["optimize", str(EXPERIMENTS / "smoke.yaml"), "--resume", run, "--quiet", "--generations", "1"]) == 0
    assert cli.main(["optimize", str(EXPERIMENTS / "smoke.yaml"), "--resume", run, "--quiet", "--generations", "1",
                     "--seed", "6"]) == 2


def test_smoke_campaign_via_cli(tmp_path, capsys):
    rc = cli.main(["optimize", str(EXPERIMENTS / "smoke.yaml"), "--out", str(tmp_path), "--quiet", "--generations", "2"])
    assert rc == 0
    run = tmp_path / "smoke_seed-1"
    assert len(read_history(run / "history.csv")) == 2
    rc = cli.main(["evaluate", str(run / "best.yaml"), "--campaign", str(run / "campaign.yaml"), "--duration", "0.3", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    for key in ("fell", "time_simulated", "target_speed", "mean_speed", "mcot", "cost", "gait", "strides",
                "duty_factor", "stride_length"):
        assert key in out


@pytest.mark.parametrize("doc, key", [
    ({"name": "x", "simulation": {"duration": -1}}, "simulation.duration"),
    ({"name": "x", "optimizer": {"population": 1}}, "optimizer.population"),
    ({"name": "x", "controller": {"delay_overrides": {"l_nope": 0.01}}}, "controller.delay_overrides.l_nope"),
    ({"name": "x", "controller": {"init_file": "missing.yaml"}}, "controller.init_file"),
    ({"name": "x", "optimiser": {}}, "optimiser"),
    ({"name": "x", "sweep": {"field": "measures.target_speed", "values": [1.0], "stop_unless_target": True}},
     "sweep.stop_unless_target"),
])
def test_bad_campaign_exits_2_and_writes_nothing(tmp_path, capsys, doc, key):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({**doc, "output": str(tmp_path / "out")}))
    assert cli.main(["optimize", str(path)]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err and key in err
    assert not (tmp_path / "out").exists()


def test_bad_parameter_file_exits_2(tmp_path, capsys):
    p = tmp_path / "p.yaml"
    p.write_text("parameters: {glut_med.C0: abc}\n")
    assert cli.main(["evaluate", str(p)]) == 2
    assert "p.yaml" in capsys.readouterr().err


def test_sweep_continues_from_previous_best(tmp_path):
    from reflexctl.optimize import run_campaign

    c = campaign_from_dict({"name": "sw", "simulation": {"duration": 0.2},
                            "optimizer": {"population": 4, "max_generations": 1},
                            "sweep": {"field": "measures.target_speed", "values": [0.0, 0.5]},
                            "seeds": [3, 4], "workers": 1}, base_dir=tmp_path)
    dirs = run_campaign(c, out=tmp_path, progress=False)
    assert [d.name for d in dirs] == ["sw_target_speed-0.0_seed-3", "sw_target_speed-0.5_seed-3",
                                      "sw_target_speed-0.0_seed-4", "sw_target_speed-0.5_seed-4"]
    second = yaml.safe_load((dirs[1] / "campaign.yaml").read_text())
    assert second["controller"]["init_file"] == str(dirs[0] / "best.yaml")
    assert second["measures"]["target_speed"] == 0.5
    third = yaml.safe_load((dirs[2] / "campaign.yaml").read_text())
    assert third["controller"]["init_file"] is None  # each seed starts its own sequence


def test_a_sweep_written_under_a_relative_out_continues_from_its_own_best(tmp_path, monkeypatch):
    """A relative --out is the working directory's, although a campaign's own relative paths are
    its file's: the second stage reads the first stage's best where it was written."""
    from reflexctl.optimize import run_campaign

    (tmp_path / "campaigns").mkdir()
    c = campaign_from_dict({"name": "sw", "simulation": {"duration": 0.2},
                            "optimizer": {"population": 4, "max_generations": 1},
                            "sweep": {"field": "measures.target_speed", "values": [0.0, 0.5]},
                            "workers": 1}, base_dir=tmp_path / "campaigns")
    (tmp_path / "work").mkdir()
    monkeypatch.chdir(tmp_path / "work")
    dirs = run_campaign(c, out=Path("runs"), progress=False)
    assert dirs[0] == tmp_path / "work" / "runs" / dirs[0].name
    second = yaml.safe_load((dirs[1] / "campaign.yaml").read_text())
    assert second["controller"]["init_file"] == str(dirs[0] / "best.yaml")


@pytest.mark.parametrize("target, stages", [(-1.0e9, 1), (1.0e9, 3)])
def test_sweep_stops_after_a_stage_that_misses_the_target(tmp_path, target, stages):
    """With sweep.stop_unless_target a seed's sequence ends at the first stage whose best is above
    optimizer.target_fitness; the other seed still runs its own sequence."""
    from reflexctl.optimize import run_campaign

    c = campaign_from_dict({"name": "sw", "simulation": {"duration": 0.2},
                            "optimizer": {"population": 4, "max_generations": 1, "target_fitness": target},
                            "sweep": {"field": "measures.target_speed", "values": [0.0, 0.5, 1.0],
                                      "stop_unless_target": True},
                            "seeds": [3, 4], "workers": 1}, base_dir=tmp_path)
    dirs = run_campaign(c, out=tmp_path, progress=False)
    assert [d.name for d in dirs] == [f"sw_target_speed-{v}_seed-{s}" for s in (3, 4)
                                      for v in ("0.0", "0.5", "1.0")[:stages]]
    assert sorted(p.name for p in tmp_path.iterdir() if p.is_dir()) == sorted(d.name for d in dirs)
    if stages == 1:  # a larger --generations continues the stage that missed (and only it)
        again = run_campaign(c, out=tmp_path, generations=3, progress=False)
        assert [d.name for d in again] == [d.name for d in dirs]
        assert len((dirs[0] / "history.csv").read_text().splitlines()) == 1 + 3


def test_rerunning_an_interrupted_sweep_resumes_every_stage(tmp_path):
    """Running a sweep campaign again continues it: finished stages return at once, the stage
    that was interrupted goes on from its checkpoint, later stages start from its best, and the
    result equals an uninterrupted sweep."""
    from reflexctl.optimize import run_campaign

    doc = {"name": "sw", "simulation": {"duration": 0.2},
           "optimizer": {"population": 4, "max_generations": 3, "seed": 5},
           "sweep": {"field": "measures.target_speed", "values": [0.0, 0.5, 1.0]}, "workers": 1}
    c = campaign_from_dict(doc, base_dir=tmp_path)
    whole = run_campaign(c, out=tmp_path / "whole", progress=False)
    part = run_campaign(c, out=tmp_path / "part", progress=False)
    # interrupt: stage 2 stopped after 1 of 3 generations, stage 3 never started
    import shutil

    shutil.rmtree(part[1])
    shutil.rmtree(part[2])
    stage2 = c.expand_runs()[1][1].with_value("controller.init_file", str(part[0] / "best.yaml")) \
        .with_value("controller.init_use", "best")
    Optimization(stage2, part[1], progress=False).run(max_generations=1)
    done_before = (part[0] / "history.csv").read_text()
    again = run_campaign(c, out=tmp_path / "part", progress=False)
    assert [d.name for d in again] == [d.name for d in whole]
    assert (part[0] / "history.csv").read_text() == done_before  # finished: not rerun
    for a, b in zip(whole, again):
        assert _strip(read_history(a / "history.csv")) == _strip(read_history(b / "history.csv"))
        assert (a / "best.yaml").read_text().split("mean:")[0] == (b / "best.yaml").read_text().split("mean:")[0]


def test_parameter_outside_bounds_exits_2(tmp_path, capsys):
    p = tmp_path / "p.yaml"
    p.write_text("parameters: {glut_med.KL: -1.0}\n")  # monosynaptic length gains are excitatory
    assert cli.main(["evaluate", str(p)]) == 2
    err = capsys.readouterr().err
    assert "p.yaml" in err and "glut_med.KL" in err and "bounds" in err


def test_resume_refuses_another_campaign_or_model(tmp_path, capsys):
    c = _campaign(tmp_path)
    run = tmp_path / "run"
    Optimization(c, run, progress=False).run(max_generations=1)
    # more generations is a continuation, not another campaign
    more = c.with_value("optimizer.max_generations", 2)
    assert Optimization(more, run, progress=False).run().generation == 2
    other = c.with_value("simulation.duration", 0.3)
    with pytest.raises(ResumeError, match="different campaign"):
        Optimization(other, run, progress=False).run()
    meta = yaml.safe_load((run / "run.yaml").read_text())
    meta["model_sha256"] = "0" * 64
    (run / "run.yaml").write_text(yaml.safe_dump(meta))
    with pytest.raises(ResumeError, match="model_sha256"):
        Optimization(c, run, progress=False).run()
    before = (run / "history.csv").read_text()
    (tmp_path / "c.yaml").write_text(other.to_yaml())
    assert cli.main(["optimize", str(tmp_path / "c.yaml"), "--resume", str(run), "--quiet"]) == 2
    assert "different campaign" in capsys.readouterr().err
    assert (run / "history.csv").read_text() == before  # nothing written


def test_diagonal_cma_runs_resumes_and_reports_its_spread(tmp_path):
    c = _campaign(tmp_path, diagonal=True, max_generations=4)
    one = Optimization(c, tmp_path / "one", progress=False).run()
    Optimization(c, tmp_path / "two", progress=False).run(max_generations=2)
    two = Optimization(c, tmp_path / "two", progress=False).run()
    assert (one.best_x == two.best_x).all() and one.generation == 4
    assert np.shape(one.es.C) == ()  # no full covariance matrix kept
    std = yaml.safe_load((tmp_path / "one" / "best.yaml").read_text())["std"]
    spread = [v for v in std.values()]
    assert all(v > 0 for v in spread) and len(set(spread)) > 1  # per-parameter, adapted


def test_gait_state_campaign_starts_swing_from_the_stance_values(tmp_path):
    """Continuing a pure parameter file as a gait-state controller: every .swing. parameter
    starts at (and with the spread of) its stance counterpart."""
    from reflexctl.optimize import start_point

    init = tmp_path / "pure.yaml"
    init.write_text(yaml.safe_dump({"parameters": {"vasti.C0": 0.4, "vasti.KF": 0.7},
                                    "std": {"vasti.C0": 0.02, "vasti.KF": 0.03}}))
    c = campaign_from_dict({"name": "gs", "controller": {"gait_state": True, "init_file": str(init)}})
    layout = layout_from_campaign(c)
    sp = start_point(c, layout)
    assert sp.x0[layout.index("vasti.swing.C0")] == 0.4 and sp.x0[layout.index("vasti.swing.KF")] == 0.7
    assert sp.s0[layout.index("vasti.swing.KF")] == 0.03
    assert any("swing-phase" in n for n in sp.notes)


@pytest.mark.parametrize("state, field, reason", [
    ({"qpos": {"root_x": 0.0}, "qvel": {}}, "qpos", "missing joints"),
    ("not: [a mapping", "<yaml>", ""),
    (None, "<file>", "expected a mapping"),
    ("act_range", "act.l_glut_med", "in [0, 1]"),
    ("act_unknown", "act.wing", "not a muscle"),
])
def test_bad_state_file_exits_2_and_writes_nothing(tmp_path, capsys, state, field, reason):
    sf = tmp_path / "state.yaml"
    if state in ("act_range", "act_unknown"):  # a good posture, a bad activation table
        import horse_mjcf
        m = horse_mjcf.load("17D50M")
        joints = {m.joint(j).name: 0.0 for j in range(m.njnt)}
        act = {m.actuator(i).name: 0.1 for i in range(m.nu)}
        if state == "act_range":
            act["l_glut_med"] = 1.5
        else:
            act["wing"] = 0.1
        state = {"qpos": joints, "qvel": joints, "act": act}
    sf.write_text(state if isinstance(state, str) else yaml.safe_dump(state))
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"name": "x", "simulation": {"initial_state": {"state_file": "state.yaml"}},
                                    "output": str(tmp_path / "out")}))
    assert cli.main(["optimize", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "state.yaml" in err and field in err and reason in err
    assert not (tmp_path / "out").exists()


def test_resume_accepts_a_checkpoint_from_before_a_new_schema_field(tmp_path):
    """A run folder whose campaign.yaml lacks a field added to the schema later (here
    measures.step_needs_support, and the stepping weight) resumes; one with a changed value
    of that field does not."""
    c = _campaign(tmp_path)
    run = tmp_path / "run"
    Optimization(c, run, progress=False).run(max_generations=1)
    saved = yaml.safe_load((run / "campaign.yaml").read_text())
    del saved["measures"]["step_needs_support"]
    del saved["measures"]["weights"]["stepping"]
    (run / "campaign.yaml").write_text(yaml.safe_dump(saved))
    assert Optimization(c, run, progress=False).run(max_generations=2).generation == 2
    saved["measures"]["step_needs_support"] = False
    (run / "campaign.yaml").write_text(yaml.safe_dump(saved))
    with pytest.raises(ResumeError, match="different campaign"):
        Optimization(c, run, progress=False).run(max_generations=3)


def test_robust_starts_score_the_mean_over_perturbed_starts(tmp_path):
    """optimizer.robust_starts K: each candidate's cost is the mean of K rollouts, from the
    campaign's start and K - 1 starts perturbed on the init.* parameters only (fixed by
    robust_seed); K = 1 is the plain run bit for bit."""
    from reflexctl.optimize import evaluate_robust, start_perturbations

    base = _campaign(tmp_path, max_generations=2)
    robust = base.with_value("optimizer.robust_starts", 3).with_value("optimizer.robust_speed_sd", 0.2)
    lay = layout_from_campaign(robust)
    d = start_perturbations(robust, lay)
    assert d.shape == (3, lay.size) and not d[0].any()
    init = np.array([n.startswith("init.") for n in lay.names])
    assert d[1:, init].any() and not d[:, ~init].any()
    assert np.array_equal(d, start_perturbations(robust, lay))  # fixed by the seed
    assert not np.array_equal(d, start_perturbations(robust.with_value("optimizer.robust_seed", 1), lay))
    run = Optimization(robust, tmp_path / "robust", progress=False).run()
    x = run.best_x[None]
    with LocalEvaluator(robust, lay, workers=1) as ev:
        each = ev.evaluate(lay.clip(x + d)).cost
        agg = evaluate_robust(ev, lay, x, d)
    assert agg.cost[0] == pytest.approx(each.mean()) == pytest.approx(run.best_cost)
    assert np.ptp(each) > 0  # the starts differ
    assert run.evaluations == 2 * 3 * robust.optimizer.population  # rollouts: K per candidate
    plain = Optimization(base, tmp_path / "plain", progress=False).run()
    again = Optimization(base.with_value("optimizer.robust_starts", 1), tmp_path / "one", progress=False).run()
    assert plain.best_cost == again.best_cost and (plain.best_x == again.best_x).all()


def test_robust_starts_need_initial_state_parameters():
    with pytest.raises(Exception) as info:
        campaign_from_dict({"name": "x", "controller": {"optimize_initial_state": False},
                            "optimizer": {"robust_starts": 2}})
    assert "optimizer.robust_starts" in str(info.value)
    campaign_from_dict({"name": "x", "optimizer": {"robust_starts": 2}})


def _fade_campaign(tmp_path, **opt):
    return campaign_from_dict({"name": "f", "simulation": {"duration": 0.25},
                               "controller": {"feedforward_harmonics": 1, "feedforward_scale": 0.02},
                               "optimizer": {"population": 5, "max_generations": 6, "seed": 7, "fade_to": 0.0,
                                             "fade_step": 0.005, **opt},
                               "workers": 1}, base_dir=tmp_path)


def test_fade_lowers_the_scale_after_each_generation_that_meets_fade_below(tmp_path):
    """Every generation meets a huge fade_below: the scale falls one step a generation to fade_to
    and stays; best.yaml, best_campaign.yaml and the evaluation of the run folder agree."""
    c = _fade_campaign(tmp_path, fade_below=1.0e9)
    st = Optimization(c, tmp_path / "run", progress=False).run()
    scales = [h["feedforward_scale"] for h in read_history(tmp_path / "run" / "history.csv")]
    assert scales == pytest.approx([0.02, 0.015, 0.01, 0.005, 0.0, 0.0])
    assert st.scale == 0.0
    best = yaml.safe_load((tmp_path / "run" / "best.yaml").read_text())
    assert best["feedforward_scale"] == 0.0 and best["generation"] >= 5  # the best at 0 is from generation 5 or 6
    assert yaml.safe_load((tmp_path / "run" / "best_campaign.yaml").read_text())["controller"]["feedforward_scale"] == 0.0
    assert yaml.safe_load((tmp_path / "run" / "campaign.yaml").read_text())["controller"]["feedforward_scale"] == 0.02
    reached = yaml.safe_load((tmp_path / "run" / "fade_reached" / "best.yaml").read_text())
    assert reached["feedforward_scale"] == pytest.approx(0.005) and reached["generation"] == 4
    metrics, _, _ = evaluate_file(*params_of(tmp_path / "run"), record=False)
    assert metrics["cost"] == pytest.approx(best["cost"], rel=1e-9)
    metrics, _, _ = evaluate_file(*params_of(tmp_path / "run" / "fade_reached"), record=False)
    assert metrics["cost"] == pytest.approx(reached["cost"], rel=1e-9)


def test_fade_holds_the_scale_while_fade_below_is_missed(tmp_path):
    c = _fade_campaign(tmp_path, fade_below=-1.0e9, max_generations=3)
    st = Optimization(c, tmp_path / "run", progress=False).run()
    assert [h["feedforward_scale"] for h in read_history(tmp_path / "run" / "history.csv")] == [0.02] * 3
    assert st.scale == 0.02 and not (tmp_path / "run" / "fade_reached").exists()


def test_fade_resume_equals_uninterrupted(tmp_path):
    c = _fade_campaign(tmp_path, fade_below=1.0e9)
    one = Optimization(c, tmp_path / "one", progress=False).run()
    Optimization(c, tmp_path / "two", progress=False).run(max_generations=2)
    two = Optimization(c, tmp_path / "two", progress=False).run()
    assert _strip(read_history(tmp_path / "one" / "history.csv")) == _strip(read_history(tmp_path / "two" / "history.csv"))
    assert (one.best_x == two.best_x).all() and one.scale == two.scale


def test_fade_target_fitness_counts_only_at_the_end_of_the_fade(tmp_path):
    st = Optimization(_fade_campaign(tmp_path, fade_below=1.0e9, target_fitness=1.0e9), tmp_path / "run",
                      progress=False).run()
    assert st.stop == "target fitness" and st.scale == 0.0 and st.generation == 5


@pytest.mark.parametrize("controller, opt, key, reason", [
    ({"feedforward_harmonics": 1, "feedforward_scale": 0.5}, {"fade_to": 0.0}, "optimizer.fade_below", "needs a number"),
    ({}, {"fade_to": 0.0, "fade_below": 30}, "optimizer.fade_to", "feedforward_harmonics"),
    ({"feedforward_harmonics": 1, "feedforward_scale": 0.5}, {"fade_to": 0.6, "fade_below": 30}, "optimizer.fade_to",
     "at most"),
    ({"feedforward_harmonics": 1}, {"fade_to": 0.0, "fade_below": 30, "fade_step": 0}, "optimizer.fade_step", ""),
])
def test_bad_fade_settings_exit_2_and_write_nothing(tmp_path, capsys, controller, opt, key, reason):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"name": "x", "controller": controller, "optimizer": opt,
                                    "output": str(tmp_path / "out")}))
    assert cli.main(["optimize", str(path)]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err and key in err and reason in err
    assert not (tmp_path / "out").exists()


def test_redrawn_starts_change_every_generation_and_resume_the_same(tmp_path):
    """optimizer.robust_redraw: the perturbed starts differ from generation to generation (row 0
    stays the campaign's own start), depend only on (robust_seed, generation), and a resumed
    run equals an uninterrupted one; it needs robust_starts >= 2."""
    from reflexctl.optimize import start_perturbations

    c = _campaign(tmp_path, robust_starts=3, robust_redraw=True, max_generations=4)
    lay = layout_from_campaign(c)
    d1, d2 = start_perturbations(c, lay, 1), start_perturbations(c, lay, 2)
    assert not d1[0].any() and not d2[0].any()
    assert d1[1:].any() and not np.array_equal(d1, d2)
    np.testing.assert_array_equal(d1, start_perturbations(c, lay, 1))
    fixed = start_perturbations(c, lay)
    assert not np.array_equal(fixed, d1)
    one = Optimization(c, tmp_path / "one", progress=False).run()
    Optimization(c, tmp_path / "two", progress=False).run(max_generations=2)
    two = Optimization(c, tmp_path / "two", progress=False).run()
    assert _strip(read_history(tmp_path / "one" / "history.csv")) == _strip(read_history(tmp_path / "two" / "history.csv"))
    assert (one.best_x == two.best_x).all()
    plain = Optimization(_campaign(tmp_path, robust_starts=3, max_generations=4), tmp_path / "plain", progress=False).run()
    assert [r["best"] for r in read_history(tmp_path / "plain" / "history.csv")] != \
        [r["best"] for r in read_history(tmp_path / "one" / "history.csv")]
    with pytest.raises(ConfigError) as info:
        _campaign(tmp_path, robust_redraw=True)
    assert "optimizer.robust_redraw" in dict(info.value.errors)


def test_robust_parameter_sd_gives_the_perturbed_starts_other_controllers(tmp_path):
    """optimizer.robust_parameter_sd: every parameter that is not init.* of each perturbed start
    moves by N(0, sd) in its own units; start 0 is the candidate
    itself; the init.* draws are the same as without it; the scores change; needs >= 2 starts."""
    from reflexctl.optimize import start_perturbations

    plain = _campaign(tmp_path, robust_starts=3, robust_redraw=True, max_generations=2)
    moved = _campaign(tmp_path, robust_starts=3, robust_redraw=True, max_generations=2, robust_parameter_sd=0.02)
    lay = layout_from_campaign(moved)
    init = np.array([n.startswith("init.") for n in lay.names])
    d, d0 = start_perturbations(moved, lay, 1), start_perturbations(plain, lay, 1)
    assert not d[0].any() and np.all(d[1:, ~init] != 0) and not d0[:, ~init].any()
    np.testing.assert_array_equal(d[:, init], d0[:, init])
    assert np.std(d[1:, ~init]) == pytest.approx(0.02, rel=0.2)
    assert not np.array_equal(d, start_perturbations(moved, lay, 2))
    a = read_history(Optimization(plain, tmp_path / "plain", progress=False).run() and tmp_path / "plain" / "history.csv")
    b = read_history(Optimization(moved, tmp_path / "moved", progress=False).run() and tmp_path / "moved" / "history.csv")
    assert [r["median"] for r in a] != [r["median"] for r in b]
    for bad in ({"robust_parameter_sd": 0.01}, {"robust_starts": 2, "robust_parameter_sd": -0.01}):
        with pytest.raises(ConfigError) as info:
            _campaign(tmp_path, **bad)
        assert "optimizer.robust_parameter_sd" in dict(info.value.errors)


def test_evaluate_mean_scores_the_cma_mean_as_one_candidate(tmp_path):
    """optimizer.evaluate_mean: one of generation g's candidates is the CMA-ES mean after generation
    g - 1: rolling that mean out (from the checkpoint) gives history's ``mean`` cost; the run
    resumes the same; without the option history.csv has no ``mean`` column."""
    c = _campaign(tmp_path, max_generations=3, diagonal=True, evaluate_mean=True)
    Optimization(c, tmp_path / "two", progress=False).run(max_generations=2)
    opt = Optimization(c, tmp_path / "two", progress=False)
    mean_after_2 = opt.mean_x(pickle.loads((tmp_path / "two" / "checkpoint.pkl").read_bytes()))
    three = opt.run()
    one = Optimization(c, tmp_path / "one", progress=False).run()
    h = read_history(tmp_path / "two" / "history.csv")
    assert [r["generation"] for r in h] == [1, 2, 3]
    with LocalEvaluator(c, layout_from_campaign(c), workers=1) as ev:
        cost = ev.evaluate(mean_after_2[None]).cost[0]
    assert h[2]["mean"] == pytest.approx(cost, rel=1e-12)
    assert all(r["mean"] >= r["best"] for r in h)
    assert (one.best_x == three.best_x).all()
    assert _strip(read_history(tmp_path / "one" / "history.csv")) == _strip(h)
    plain = Optimization(c.with_value("optimizer.evaluate_mean", False), tmp_path / "plain", progress=False).run()
    assert plain.generation == 3
    assert all("mean" not in r for r in read_history(tmp_path / "plain" / "history.csv"))  # no such column


def test_ctrl_c_to_the_process_group_stops_after_the_generation(tmp_path):
    """A terminal's ctrl-C signals the run and its worker processes alike: the run says once that
    it will stop, finishes the generation, checkpoints and exits 130 saying how to continue; a
    rerun resumes from there."""
    import os
    import signal
    import subprocess
    import sys
    import time

    camp = tmp_path / "c.yaml"
    camp.write_text(yaml.safe_dump({"name": "sig", "simulation": {"duration": 0.25}, "workers": 2,
                                    "optimizer": {"population": 6, "max_generations": 100000, "seed": 3},
                                    "output": str(tmp_path / "runs")}))
    cmd = [sys.executable, "-c", "import sys; from reflexctl.cli import main; sys.exit(main(sys.argv[1:]))",
           "optimize", str(camp)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    history = tmp_path / "runs" / "sig_seed-3" / "history.csv"
    deadline = time.monotonic() + 300
    while not (history.exists() and len(history.read_text().splitlines()) >= 3):
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        raise AssertionError("the run did not stop after ctrl-C to its process group")
    assert proc.returncode == 130, err  # interrupted (128 + SIGINT), with the way to continue
    assert err.count("stopping after this generation") == 1 and "continue with" in err, err
    done = len(read_history(history))
    assert 2 <= done < 100000
    more = subprocess.run(cmd[:-1] + ["--generations", str(done + 1), str(camp)],
                          capture_output=True, text=True, timeout=300)
    assert more.returncode == 0, more.stderr
    assert len(read_history(history)) == done + 1




def test_a_finished_run_goes_on_when_its_campaign_allows_more_generations(tmp_path):
    """A run that stopped at max_generations continues, on a plain rerun, to a larger
    optimizer.max_generations in its campaign (how a pipeline stage is extended), and equals the
    run made in one go."""
    Optimization(_campaign(tmp_path, max_generations=2), tmp_path / "run", progress=False).run()
    more = Optimization(_campaign(tmp_path, max_generations=4), tmp_path / "run", progress=False).run()
    assert more.generation == 4 and more.stop == "max generations"
    ref = Optimization(_campaign(tmp_path, max_generations=4), tmp_path / "ref", progress=False).run()
    assert (ref.best_x == more.best_x).all() and ref.best_cost == more.best_cost
