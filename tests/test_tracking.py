"""Tracking a reference gait: starts and reference from the tracking section, the tracking term,
its config errors, and pipelines of stages that continue from the previous best."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import falling_gait

from reflexctl.config import ConfigError, campaign_from_dict
from reflexctl.controllers import layout_from_campaign, read_parameter_file
from reflexctl.engine import LocalEvaluator
from reflexctl.optimize import load_pipeline, rollout_spec, run_pipeline
from reflexctl.runfolder import load_campaign_file

ROOT = Path(__file__).resolve().parents[1]
GAIT = ROOT / "experiments" / "results" / "walk_track87"
TRACK = ROOT / "experiments" / "gait_pipeline" / "track_w05.yaml"


def _tracking_campaign(duration=0.5, start_times=(1.0, 2.5), **tracking):
    d = load_campaign_file(TRACK).to_dict()
    d["tracking"].update(reference=str(GAIT), start_times=list(start_times))
    d["tracking"].update(tracking)
    d["simulation"]["duration"] = duration
    d["controller"]["init_file"] = str(GAIT / "best.yaml")
    d["controller"]["clone_from"] = None
    return campaign_from_dict(d)


def test_a_controller_tracking_its_own_gait_scores_near_0_and_a_perturbed_one_more():
    c = _tracking_campaign()
    spec = rollout_spec(c)
    assert len(spec.starts) == 2 and spec.reference.values.shape[:2] == (2, 100)  # 0.5 s of 5 ms samples
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(GAIT / "best.yaml"))
    moved = lay.clip(x + 0.05 * lay.std() * np.random.default_rng(0).standard_normal(lay.size))
    with LocalEvaluator(spec, lay, workers=1) as ev:
        r = ev.evaluate(np.stack([x, x, moved, moved]), start_ids=[0, 1, 0, 1])
    own, other = r.terms["tracking"][:2], r.terms["tracking"][2:]
    assert (own < 0.03).all()  # only the delayed sensors' prefilled history differs from the reference
    assert (other > 2 * own).all()
    assert not r.fell.any()
    # the cost is the weighted tracking term alone in this campaign (every other weight 0)
    np.testing.assert_array_equal(r.cost, r.terms["tracking"])


def test_a_start_time_must_fall_on_a_control_step_and_the_reference_must_exist():
    with pytest.raises(ConfigError) as err:
        _tracking_campaign(start_times=(1.0023,))
    assert "tracking.start_times" in str(err.value)
    d = load_campaign_file(TRACK).to_dict()
    d["tracking"]["reference"] = "no/such/run"
    d["optimizer"]["robust_starts"] = 3
    with pytest.raises(ConfigError) as err:
        campaign_from_dict(d)
    text = str(err.value)
    assert "tracking.reference" in text and "no such run folder" in text
    d["tracking"]["reference"] = str(GAIT)
    with pytest.raises(ConfigError) as err:
        campaign_from_dict(d)
    assert "optimizer.robust_starts" in str(err.value)
    d = load_campaign_file(TRACK).to_dict()
    d["tracking"] = None
    d["measures"]["weights"]["tracking"] = 1.0
    with pytest.raises(ConfigError) as err:
        campaign_from_dict(d)
    assert "measures.weights.tracking" in str(err.value)


def test_a_reference_that_falls_before_the_last_window_ends_is_refused(tmp_path):
    c = _tracking_campaign(duration=0.5, start_times=(0.1, 4.0), reference=str(falling_gait(tmp_path)))
    with pytest.raises(ConfigError, match="falls at") as err:
        rollout_spec(c)
    assert err.value.errors[0][0] == "tracking.reference"


def _stage(tmp_path: Path, name: str, window: float, seed: int) -> Path:
    d = yaml.safe_load(TRACK.read_text())
    d.update(name=name, output=str(tmp_path / "runs"))
    d["simulation"]["duration"] = window
    d["tracking"].update(reference=str(GAIT), start_times=[1.0, 2.0])
    d["controller"].update(init_file=str(GAIT / "best.yaml"), init_spread="file", free=["*.C0"], clone_from=None)
    d["optimizer"].update(population=4, max_generations=2, seed=seed)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(d))
    return path


def test_a_pipeline_runs_its_stages_in_order_each_from_the_previous_best(tmp_path):
    _stage(tmp_path, "short", 0.1, 1)
    _stage(tmp_path, "long", 0.2, 2)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "pipe", "stages": [{"campaign": "short.yaml"}, {"campaign": "long.yaml"}]}))
    name, stages = load_pipeline(pipe, load_campaign_file)
    dirs = run_pipeline(name, stages, out=tmp_path / "out", workers=1, progress=False)
    assert [d.name for d in dirs] == ["01_short", "02_long"]
    second = yaml.safe_load((dirs[1] / "campaign.yaml").read_text())
    assert second["controller"]["init_file"] == str(dirs[0] / "best.yaml")
    assert second["controller"]["init_use"] == "best"
    history = (dirs[1] / "history.csv").read_text()
    again = run_pipeline(name, stages, out=tmp_path / "out", workers=1, progress=False)  # finished: returns at once
    assert again == dirs and (dirs[1] / "history.csv").read_text() == history
    # a published stage keeps its tracking reference, as a path relative to the new folder
    from reflexctl.publish import publish_run

    dst = publish_run(dirs[1], "stage2", tmp_path / "results")
    published = yaml.safe_load((dst / "campaign.yaml").read_text())
    assert not Path(published["tracking"]["reference"]).is_absolute()
    assert load_campaign_file(dst / "campaign.yaml").tracking.reference == GAIT


def test_a_pipeline_under_a_relative_out_starts_each_stage_from_the_best_it_wrote(tmp_path, monkeypatch):
    """``reflexctl optimize PIPELINE --out runs/x``: the stage folders are under the working
    directory, and so is the path each stage is given to start from (a campaign's relative paths
    are read relative to its file, which is elsewhere)."""
    _stage(tmp_path, "short", 0.1, 1)
    _stage(tmp_path, "long", 0.2, 2)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "pipe", "stages": [{"campaign": "short.yaml"}, {"campaign": "long.yaml"}]}))
    name, stages = load_pipeline(pipe, load_campaign_file)
    (tmp_path / "work").mkdir()
    monkeypatch.chdir(tmp_path / "work")
    dirs = run_pipeline(name, stages, out=Path("runs"), workers=1, progress=False)
    assert dirs == [tmp_path / "work" / "runs" / "pipe" / d for d in ("01_short", "02_long")]
    second = yaml.safe_load((dirs[1] / "campaign.yaml").read_text())
    assert second["controller"]["init_file"] == str(dirs[0] / "best.yaml")


def test_a_bad_pipeline_names_the_file_and_every_bad_stage(tmp_path):
    _stage(tmp_path, "ok", 0.1, 1)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "p", "stages": [{"campaign": "ok.yaml"}, {"campaign": "missing.yaml"},
                                                             {"campain": "ok.yaml"}], "extra": 1}))
    with pytest.raises(ConfigError) as err:
        load_pipeline(pipe, load_campaign_file)
    text = str(err.value)
    assert str(pipe) in text and "stages[1].campaign" in text and "stages[2]" in text and "extra" in text


def test_a_pipeline_can_start_at_a_later_stage_from_a_committed_best(tmp_path, capsys):
    from reflexctl.cli import main

    _stage(tmp_path, "short", 0.1, 1)
    _stage(tmp_path, "long", 0.2, 2)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "pipe", "stages": [{"campaign": "short.yaml"}, {"campaign": "long.yaml"}]}))
    name, stages = load_pipeline(pipe, load_campaign_file)
    dirs = run_pipeline(name, stages, out=tmp_path / "out", workers=1, progress=False, first_stage=2,
                        init=GAIT / "best.yaml")
    assert [d.name for d in dirs] == ["02_long"] and not (tmp_path / "out" / "pipe" / "01_short").exists()
    second = yaml.safe_load((dirs[0] / "campaign.yaml").read_text())
    assert second["controller"]["init_file"] == str(GAIT / "best.yaml")
    with pytest.raises(SystemExit):
        main(["optimize", str(pipe), "--from-stage", "2"])  # needs --init
    with pytest.raises(SystemExit):
        main(["optimize", str(tmp_path / "short.yaml"), "--from-stage", "2", "--init", str(GAIT / "best.yaml")])
    assert "--from-stage and --init are for a pipeline" in capsys.readouterr().err


def test_evaluate_scores_a_tracking_campaign_from_every_start_as_optimize_does():
    """``evaluate_file`` under a tracking campaign rolls the controller out from each reference
    start: its cost is the mean of the starts' costs (the optimizer's score), and each start is listed."""
    from reflexctl.optimize.starts import evaluate_robust
    from reflexctl.runfolder import evaluate_file

    c = _tracking_campaign()
    metrics, rec, _ = evaluate_file(GAIT / "best.yaml", c, record=True, unknown_ok=True)
    assert len(metrics["starts"]) == 2 and rec is not None
    spec, lay = rollout_spec(c), layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(GAIT / "best.yaml"))
    with LocalEvaluator(spec, lay, workers=1) as ev:
        scored = evaluate_robust(ev, lay, x[None], np.zeros((2, lay.size)), np.arange(2))
    assert metrics["cost"] == float(scored.cost[0])
    assert metrics["cost"] == pytest.approx(np.mean([s["cost"] for s in metrics["starts"]]), rel=1e-12)
    assert metrics["terms"]["tracking"] < 0.03


def test_a_stage_with_several_seeds_goes_on_from_the_seed_whose_trial_of_the_next_stage_went_best(tmp_path):
    """Each seed runs into its own folder; the next stage is tried from each seed's best for a
    few generations, and the trial with the lowest best goes on as the next stage."""
    _stage(tmp_path, "short", 0.1, 1)
    _stage(tmp_path, "long", 0.2, 2)
    d = yaml.safe_load((tmp_path / "long.yaml").read_text())
    d["optimizer"]["max_generations"] = 3
    (tmp_path / "long.yaml").write_text(yaml.safe_dump(d))
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "pipe", "stages": [{"campaign": "short.yaml", "seeds": [3, 4], "trial": 1},
                                                                {"campaign": "long.yaml"}]}))
    name, stages = load_pipeline(pipe, load_campaign_file)
    assert [c.optimizer.seed for c in stages[0]] == [3, 4] and stages[0].trial == 1
    dirs = run_pipeline(name, stages, out=tmp_path / "out", workers=1, progress=False)
    first = tmp_path / "out" / "pipe" / "01_short"
    sel = yaml.safe_load((first / "selection.yaml").read_text())
    trials = {s: tmp_path / "out" / "pipe" / "02_long" / f"from-{s}" for s in ("seed-3", "seed-4")}
    assert set(sel["best_cost"]) == set(trials) and sel["scored_by"] == "long after 1 generations"
    assert sel["chosen"] == min(sel["best_cost"], key=sel["best_cost"].get)
    assert dirs == [first, trials[sel["chosen"]]]
    assert (first / "best.yaml").read_bytes() == (first / sel["chosen"] / "best.yaml").read_bytes()
    chosen_hist = (trials[sel["chosen"]] / "history.csv").read_text().strip().splitlines()
    other = next(t for s, t in trials.items() if s != sel["chosen"])
    assert len(chosen_hist) == 1 + 3 and len((other / "history.csv").read_text().strip().splitlines()) == 1 + 1
    again = run_pipeline(name, stages, out=tmp_path / "out", workers=1, progress=False)
    assert again == dirs and (trials[sel["chosen"]] / "history.csv").read_text().strip().splitlines() == chosen_hist


@pytest.mark.parametrize("seeds", [[5], [5, 5], [1, "2"], "12", [-1, 2]])
def test_bad_stage_seeds_are_named(tmp_path, seeds):
    _stage(tmp_path, "ok", 0.1, 1)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "p", "stages": [{"campaign": "ok.yaml", "seeds": seeds}]}))
    with pytest.raises(ConfigError) as err:
        load_pipeline(pipe, load_campaign_file)
    assert "stages[0].seeds" in str(err.value) and "two or more distinct integers" in str(err.value)


@pytest.mark.parametrize("stage", [{"campaign": "ok.yaml", "trial": 5}, {"campaign": "ok.yaml", "seeds": [1, 2], "trial": 0}])
def test_a_trial_needs_seeds_and_a_positive_count(tmp_path, stage):
    _stage(tmp_path, "ok", 0.1, 1)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "p", "stages": [stage]}))
    with pytest.raises(ConfigError, match=r"stages\[0\]\.trial"):
        load_pipeline(pipe, load_campaign_file)


def test_a_stage_with_seeds_cannot_follow_one(tmp_path):
    _stage(tmp_path, "ok", 0.1, 1)
    pipe = tmp_path / "pipe.yaml"
    pipe.write_text(yaml.safe_dump({"name": "p", "stages": [{"campaign": "ok.yaml", "seeds": [1, 2]},
                                                             {"campaign": "ok.yaml", "seeds": [3, 4]}]}))
    with pytest.raises(ConfigError, match=r"stages\[1\]\.seeds"):
        load_pipeline(pipe, load_campaign_file)
