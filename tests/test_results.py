"""Committed results still do what they were kept for."""

from pathlib import Path

import pytest
import yaml

from reflexctl.runfolder import evaluate_file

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


PURE_GAIT = "walk_track87"  # the published gait: the study's controller, no pattern, no gait state
PIPELINE_GAIT = "gait_pipeline_walk20"  # the same method run again by experiments/gait_pipeline.yaml


def _pure_gait_passes_replay_test(name: str) -> dict:
    """Replay results/<name>, a gait of the study's controller (constant gains and offsets, no
    feedforward pattern, no gait state), from its committed start for 20 s: no fall, mean speed
    within 10 % of its 1.25 m/s target, >= 12 strides per limb, and footfalls the classifier names
    (not "irregular"). Returns its metrics."""
    run = RESULTS / name
    campaign = yaml.safe_load((run / "campaign.yaml").read_text())
    assert campaign["controller"].get("feedforward_harmonics", 0) == 0
    assert not campaign["controller"].get("gait_state", False)
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=20.0)
    assert metrics["target_speed"] == pytest.approx(1.25)
    assert not metrics["fell"] and metrics["time_simulated"] == 20.0
    assert abs(metrics["mean_speed"] - 1.25) <= 0.125
    assert min(metrics["strides"].values()) >= 12
    assert metrics["gait"] not in ("irregular", None)
    assert metrics["terms"]["feedforward"] == 0.0
    return metrics


def test_committed_pure_reflex_gait_locomotes_20_s_at_target_speed():
    """The published gait passes the replay test (a lateral-couplet "pace" at ~1.14 m/s) ..."""
    metrics = _pure_gait_passes_replay_test(PURE_GAIT)
    # ... and the horse-gait checks name what it is not: a true walk (lateral couplets, fore
    # landing ~0.1 of a stride after its hind; a stride well short of a warmblood's)
    checks = metrics["checks"]
    assert checks["strides"]["pass"] and not checks["walk"]
    assert checks["lag_left"]["value"] < 0.15 and checks["lag_right"]["value"] < 0.15
    assert not checks["stride_length"]["pass"]


def test_the_gait_pipeline_reproduces_a_gait_that_passes_the_same_replay_test():
    """The walking stage of experiments/gait_pipeline.yaml (stages 3-6 run from the committed 1 s
    stage best, each stage from the one before; stage 6 from the 8 s tracker's best) passes the
    published gait's replay test, and is the same kind of gait: lateral couplets."""
    run = RESULTS / PIPELINE_GAIT
    chain = [run]
    while (init := yaml.safe_load((chain[-1] / "campaign.yaml").read_text())["controller"]["init_file"]):
        parent = (chain[-1] / init).resolve().parent
        if parent == chain[-1] or parent.parent != RESULTS or not (parent / "campaign.yaml").is_file():
            break
        chain.append(parent)
    assert [d.name for d in chain] == [PIPELINE_GAIT, "gait_pipeline_track_w8", "gait_pipeline_track_w4",
                                       "gait_pipeline_track_w2", "gait_pipeline_track_w1"]
    metrics = _pure_gait_passes_replay_test(PIPELINE_GAIT)
    assert metrics["gait"] == "pace"


def _hybrid_walks_20_s(name: str, scale: float, speed: tuple, strides: int) -> dict:
    """Replay committed hybrid results/<name> (pattern at ``scale``) for 20 s from its own start:
    no fall, speed within ``speed`` (m/s), a "walk" with >= ``strides`` strides per limb; its metrics."""
    run = RESULTS / name
    campaign = yaml.safe_load((run / "campaign.yaml").read_text())
    assert campaign["controller"]["feedforward_scale"] == pytest.approx(scale)
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=20.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 20.0
    assert speed[0] <= metrics["mean_speed"] <= speed[1]
    assert min(metrics["strides"].values()) >= strides and metrics["gait"] == "walk"
    return metrics




def test_hybrid_teacher_walks_20_s_with_its_pattern_at_042():
    """walk_stand20_cfade17_s042 (NOT the study's controller: reflexes plus the feedforward pattern
    at 0.42 of its size), the walk the pure controller was taught to track, walks 20 s from its own
    start: no fall, a "walk" at ~1.16 m/s with >= 12 strides per limb, the pattern present."""
    metrics = _hybrid_walks_20_s("walk_stand20_cfade17_s042", 0.42, (1.10, 1.22), 12)
    assert metrics["terms"]["feedforward"] > 0.1
