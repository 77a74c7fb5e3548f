"""reflexctl.runfolder: a target (run folder or parameter file) loaded with its campaign."""

import os
import shutil
from pathlib import Path

import pytest
import yaml

from reflexctl.config import ConfigError
from reflexctl.runfolder import (InputError, campaign_for_output, evaluate_file, load_campaign_file, load_target,
                                 params_of)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAND = os.path.join(ROOT, "experiments", "results", "stand_upright")


def test_params_of_a_run_folder_a_file_and_bad_paths(tmp_path):
    assert params_of(STAND) == (Path(STAND) / "best.yaml", os.path.join(STAND, "campaign.yaml"))
    run = tmp_path / "run"
    run.mkdir()
    with pytest.raises(InputError, match="no best.yaml"):
        params_of(run)
    shutil.copyfile(os.path.join(STAND, "best.yaml"), run / "best.yaml")
    assert params_of(run) == (run / "best.yaml", None)  # no campaign: the default one
    for name in ("campaign.yaml", "best_campaign.yaml"):  # a fading run's best_campaign.yaml comes first
        (run / name).write_text("name: x\n")
        assert params_of(run) == (run / "best.yaml", str(run / name))
    assert params_of(run / "best.yaml") == (run / "best.yaml", None)
    with pytest.raises(InputError, match="no such run folder or parameter file"):
        params_of(tmp_path / "nope.yaml")


def test_load_target_applies_campaign_and_duration(tmp_path):
    params, c = load_target(STAND, duration=0.5)
    assert params.name == "best.yaml" and c.name == "stand_upright" and c.simulation.duration == 0.5
    other = tmp_path / "other.yaml"
    other.write_text("name: other\n")
    assert load_target(STAND, campaign=other)[1].name == "other"
    assert load_target(os.path.join(STAND, "best.yaml"))[1].name == "evaluate"  # the default campaign
    assert load_campaign_file(None).name == "evaluate"


def test_evaluate_file_takes_a_loaded_campaign_as_its_path():
    params, path = os.path.join(STAND, "best.yaml"), os.path.join(STAND, "campaign.yaml")
    by_path, rec, report = evaluate_file(params, path, 1.0, record=False)
    assert rec is None and report is None
    by_campaign, _, _ = evaluate_file(params, load_campaign_file(path), 1.0, record=False)
    assert by_path == by_campaign and by_path["time_simulated"] == 1.0 and not by_path["fell"]
    assert set(by_path) >= {"fell", "mean_speed", "mcot", "cost", "terms", "missing_parameters"}


def test_campaign_for_output_accepts_files_that_do_not_exist_yet(tmp_path):
    (tmp_path / "c.yaml").write_text(yaml.safe_dump({
        "name": "later", "controller": {"init_file": "seed.yaml"},
        "simulation": {"initial_state": {"state_file": "state.yaml"}}}))
    with pytest.raises(ConfigError):
        load_campaign_file(tmp_path / "c.yaml")  # the loader needs both files to exist
    c, state = campaign_for_output(tmp_path / "c.yaml", keep_state=False)
    assert c.name == "later" and c.controller.init_file is None and state == tmp_path / "state.yaml"


def test_evaluate_says_what_the_cost_is_made_of():
    """weighted_terms: weight x value for each non-zero weight of the campaign; they add up to the cost."""
    import os

    from reflexctl.runfolder import evaluate_file

    walk = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "experiments", "results",
                        "walk_track87")
    m, _, _ = evaluate_file(os.path.join(walk, "best.yaml"), os.path.join(walk, "campaign.yaml"), duration=0.6,
                            record=False)
    w = m["weighted_terms"]
    assert set(w) == {"gait", "mcot", "joint_limit", "stepping", "alternation", "antiphase"}  # effort weighs 0
    assert w["mcot"] == pytest.approx(0.1 * m["terms"]["mcot"])
    assert sum(w.values()) == pytest.approx(m["cost"])
