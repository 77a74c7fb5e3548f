"""Committed results still do what they were committed for (issue 6 stages)."""

from pathlib import Path

from reflexctl.cli import evaluate_file

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"


def test_committed_standing_controller_stands_5_s_upright():
    run = RESULTS / "stand_upright"
    metrics, rec, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=5.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 5.0
    assert abs(metrics["mean_speed"]) < 0.1  # m/s: it stands, it does not creep away
    assert rec.com[-1, 2] > 0.9 * rec.com[0, 2]  # the campaign's fall line: it does not crouch
    assert metrics["terms"]["joint_limit"] < 10.0  # N m s/s: muscles hold it, not the limit springs
    assert metrics["terms"]["stepping"] == 1.0  # standing: no limb takes a step
    assert metrics["terms"]["alternation"] == 1.0  # all four hooves down: no limb alone in its girdle
