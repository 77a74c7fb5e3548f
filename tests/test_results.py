"""Committed results still do what they were committed for (issue 6 stages)."""

import json
from pathlib import Path

import pytest
import yaml

from reflexctl.cli import evaluate_file

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"

# A committed 20 s walk replayed on another CPU scores the same walk but not the same bits: its
# rounding differs (SIMD paths of MuJoCo and numpy) and a chaotic 20 s gait amplifies that. Measured:
# walk_stand10_robust_best's cost 23.87795 (committed) vs 23.87707 on an AMD EPYC without AVX-512
# (relative 3.7e-5). Bit-exact determinism on one machine is tested in test_rollout/test_optimize.
SAME_WALK_REL = 1e-3


def test_committed_standing_controller_stands_5_s_upright():
    run = RESULTS / "stand_upright"
    metrics, rec, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=5.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 5.0
    assert abs(metrics["mean_speed"]) < 0.1  # m/s: it stands, it does not creep away
    assert rec.com[-1, 2] > 0.9 * rec.com[0, 2]  # the campaign's fall line: it does not crouch
    assert metrics["terms"]["joint_limit"] < 10.0  # N m s/s: muscles hold it, not the limit springs
    assert metrics["terms"]["stepping"] == 1.0  # standing: no limb takes a step
    assert metrics["terms"]["alternation"] == 1.0  # all four hooves down: no limb alone in its girdle


def test_committed_20_s_locomotion_lives_20_s_and_keeps_stepping():
    """walk_sup_st20 (seed 474, pure reflex): the first controller that moves forward for the
    whole 20 s. Not yet the issue's gait (0.45 m/s, forelimbs in phase, classifier
    "irregular"), but it must keep doing what it was committed for: no fall in 20 s, a mean
    speed inside its campaign's band (0.4-1.4 m/s), and at least 12 strides on every limb."""
    run = RESULTS / "walk_sup_st20"
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=20.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 20.0
    assert 0.4 <= metrics["mean_speed"] <= 1.4
    assert min(metrics["strides"].values()) >= 12
    assert metrics["terms"]["gait"] < 0.01  # inside the speed band the whole time
    # forelimbs in phase: the antiphase term sees it (a walk scores ~0, hooves at rest 0.5)
    assert metrics["terms"]["antiphase"] > 0.6



def test_committed_asymmetric_20_s_locomotion_lives_20_s_and_is_faster():
    """walk_ap20_asym (seed 504, left and right gains of their own, position antiphase term):
    lives 20 s inside its band with >= 12 strides per limb like walk_sup_st20, faster than its
    0.45 m/s, and it scores the cost its run recorded. Not the issue's gait:
    the forelimbs still land together and the right hind steps every other cycle."""
    run = RESULTS / "walk_ap20_asym"
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=20.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 20.0
    assert 0.5 <= metrics["mean_speed"] <= 1.4
    assert min(metrics["strides"].values()) >= 12
    committed = json.loads((run / "metrics.json").read_text())
    assert metrics["cost"] == pytest.approx(committed["cost"], rel=SAME_WALK_REL)


def test_committed_hybrid_walk_walks_20_s_at_target_speed():
    """walk_stand10_robust (seed 1112; NOT the study's controller: reflexes plus a feedforward
    pattern, `controller.feedforward_harmonics`): the stand lineage's hybrid, scored over 4 starts
    on 10 s, walks 20 s when run longer: no fall, mean speed within 10 % of its 1.4 m/s target,
    >= 12 strides per limb, footfalls the classifier names a walk, and the cost it was committed
    with. What issue 6 asks of the pure controller, shown here for the scaffold it fades from."""
    run = RESULTS / "walk_stand10_robust_best"
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "campaign.yaml"), duration=20.0)
    assert not metrics["fell"] and metrics["time_simulated"] == 20.0
    assert abs(metrics["mean_speed"] - 1.4) <= 0.14
    assert min(metrics["strides"].values()) >= 12 and metrics["gait"] == "walk"
    assert metrics["terms"]["feedforward"] > 0.1  # the pattern is there: not the pure controller
    committed = json.loads((run / "metrics.json").read_text())
    assert metrics["cost"] == pytest.approx(committed["cost"], rel=SAME_WALK_REL)


PURE_GAIT = "walk_track87"  # issue 6's gait: the study's controller, no pattern, no gait state


def test_committed_pure_reflex_gait_locomotes_20_s_at_target_speed():
    """Issue 6's proof (session 32): the study's controller (constant gains and offsets, no
    feedforward pattern, no gait state) replayed from its committed start for 20 s: no fall, mean
    speed within 10 % of its 1.25 m/s target, >= 12 strides per limb, and footfalls the classifier
    names (a lateral-couplet "pace" at ~1.14 m/s, not "irregular")."""
    run = RESULTS / PURE_GAIT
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


def test_lowest_scale_hybrid_walks_20_s():
    """walk_stand20_rfade25's 0.305 step candidate (seed 2501; NOT the study's controller: the
    feedforward pattern at 0.31 of its size) walks 20 s from its own start: no fall, a "walk" with
    >= 12 strides per limb at its ~1.0 m/s (below the 1.125 m/s issue 6 needs at 1.25: the speed
    the fade lost), with the pattern still present. Guards the fade's furthest stable point."""
    metrics = _hybrid_walks_20_s("walk_stand20_rfade25_s031", 0.31, (0.95, 1.07), 12)
    assert metrics["terms"]["feedforward"] > 0.0


def test_cloned_fade_walk_at_pattern_scale_01_walks_20_s():
    """walk_snap_cfade61's validated 0.1 candidate (NOT the study's controller: the pattern at 0.1 of
    its size, a fade step made as a fit and trained on 20 s from the mid-walk state) walks 20 s from
    its own start: no fall, a "walk" at ~0.56 m/s with >= 9 strides per limb. Guards the furthest
    robust point of the cloned fade (the restart point of the next stage)."""
    _hybrid_walks_20_s("walk_snap_cfade61_s01", 0.1, (0.50, 0.62), 9)


def test_cloned_fade_walk_at_pattern_scale_00625_walks_20_s():
    """walk_snap_cfade64's 0.0625 best (NOT the study's controller: the pattern at 0.0625 of its size,
    chained with the clone that keeps the source's start) walks 20 s from its own start: no fall, a
    "walk" at ~0.55 m/s with >= 9 strides per limb. Guards the lowest scale the cloned fade has walked."""
    _hybrid_walks_20_s("walk_snap_cfade64_s00625", 0.0625, (0.49, 0.61), 9)


def test_fading_pattern_lowers_the_hooves_of_the_mid_walk_hybrid(tmp_path):
    """Session 25's finding behind the clearance term: from its own mid-walk state the 0.13
    hybrid (walk_snap_fade53_start) lifts its hooves less as the pattern fades; its clearance
    shortfall (8 cm target) rises from 0.15 to 0.125, where it trips within 4 s."""
    start = RESULTS / "walk_snap_fade53_start"
    camp = yaml.safe_load((RESULTS.parent / "walk_snap_fade53.yaml").read_text())
    camp["simulation"]["initial_state"]["state_file"] = str(start / "state.yaml")
    camp["controller"]["init_file"] = str(start / "params.yaml")
    camp["output"] = str(tmp_path)
    shortfall, fell = {}, {}
    for scale in (0.15, 0.13, 0.125):
        camp["controller"]["feedforward_scale"] = scale
        path = tmp_path / f"c{scale}.yaml"
        path.write_text(yaml.safe_dump(camp))
        metrics, _, _ = evaluate_file(str(start / "params.yaml"), str(path), duration=4.0)
        shortfall[scale], fell[scale] = metrics["terms"]["clearance"], metrics["fell"]
    assert shortfall[0.15] < shortfall[0.13] < shortfall[0.125]
    assert shortfall[0.15] < 0.3 and shortfall[0.13] > 0.4
    assert not fell[0.15] and not fell[0.13] and fell[0.125]
