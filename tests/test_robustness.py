"""``reflexctl robustness`` and reflexctl.robustness: replays of a result from perturbed
parameters and perturbed starts, each reported as lived or fell."""

import json
import os

import pytest
import yaml

from reflexctl.cli import main
from reflexctl.robustness import perturbed_replays, summary_lines
from reflexctl.runfolder import load_campaign_file

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "experiments", "results")
STAND = os.path.join(RESULTS, "stand_upright")
WALK = os.path.join(RESULTS, "walk_track87")  # the pure reflex gait (init.* parameters, robust starts)
HYBRID = os.path.join(RESULTS, "walk_stand20_cfade17_s042")  # a feedforward pattern (an add-on) at scale 0.42


def _json(capsys, *argv):
    assert main(["robustness", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _hybrid_campaign(tmp_path):
    """The hybrid's campaign as a file of its own, without its init file (a replay does not need it)."""
    doc = yaml.safe_load(open(os.path.join(HYBRID, "campaign.yaml")))
    doc["controller"].pop("init_file", None)
    path = tmp_path / "hybrid.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def test_the_stand_lives_every_draw_and_the_report_says_so(capsys):
    assert main(["robustness", STAND, "--duration", "1", "--draws", "2", "--starts", "1"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(os.path.join(STAND, "best.yaml") + ": 1 s; parameters moved by N(0, 0.001)")
    rows = out[1:-1]
    assert [r.split()[:3] for r in rows] == [["nominal", "0", "lived"], ["parameters", "0", "lived"],
                                             ["parameters", "1", "lived"]]
    assert out[-1] == "lived the whole 1 s: 3 of 3 (2 of 2 perturbed)"


def test_large_parameter_noise_makes_the_walk_fall_and_each_fall_is_reported(capsys):
    """walk_track87 lives its nominal 3 s; moved by N(0, 0.05) in every parameter it falls in each
    draw, and the report counts them."""
    out = _json(capsys, WALK, "--duration", "3", "--draws", "2", "--eps", "0.05", "--starts", "1")
    assert out["duration"] == 3.0 and out["parameter_file"] == os.path.join(WALK, "best.yaml")
    assert out["nominal"]["fell"] == [False] and out["nominal"]["time_simulated"][0] == pytest.approx(3.0)
    assert out["parameters"]["fell"] == [True, True] and max(out["parameters"]["time_simulated"]) < 3.0
    assert out["starts"]["fell"] == []
    assert main(["robustness", WALK, "--duration", "3", "--draws", "2", "--eps", "0.05", "--starts", "1"]) == 0
    text = capsys.readouterr().out
    assert text.count(" fell ") == 2 and "lived the whole 3 s: 1 of 3 (0 of 2 perturbed)" in text


def test_draws_follow_the_seed():
    c = load_campaign_file(os.path.join(STAND, "campaign.yaml")).with_value("simulation.duration", 0.5)
    params = os.path.join(STAND, "best.yaml")
    a = perturbed_replays(c, params, draws=2, eps=1e-2, starts=1, seed=1)
    b = perturbed_replays(c, params, draws=2, eps=1e-2, starts=1, seed=1)
    other = perturbed_replays(c, params, draws=2, eps=1e-2, starts=1, seed=2)
    assert list(a["parameters"].cost) == list(b["parameters"].cost)
    assert list(a["parameters"].cost) != list(other["parameters"].cost)
    assert a["nominal"].cost[0] == other["nominal"].cost[0]
    lines = summary_lines(a, 0.5)
    assert len(lines) == 4 and lines[-1].startswith("lived the whole 0.5 s: ")


def test_spread_scale_zero_replays_the_nominal_start(capsys):
    """The perturbed starts are the campaign's optimizer.robust_* draws times --spread-scale: at 0
    each replays the nominal rollout exactly; at 1 it does not."""
    same = _json(capsys, WALK, "--duration", "1", "--draws", "0", "--starts", "3", "--spread-scale", "0")
    assert same["starts"]["cost"] == same["nominal"]["cost"] * 2
    moved = _json(capsys, WALK, "--duration", "1", "--draws", "0", "--starts", "3")
    assert moved["nominal"]["cost"] == same["nominal"]["cost"]
    assert len(set(moved["starts"]["cost"]) | set(moved["nominal"]["cost"])) == 3


def test_starts_carry_the_campaigns_parameter_noise():
    """With optimizer.robust_parameter_sd the starts also move the gains (scaled by spread_scale
    like the other spreads); one start switches the option off instead of refusing it."""
    c = load_campaign_file(os.path.join(WALK, "campaign.yaml")).with_value("simulation.duration", 1.0)
    for key in ("robust_speed_sd", "robust_angle_sd", "robust_velocity_sd"):
        c = c.with_value(f"optimizer.{key}", 0.0)
    params = os.path.join(WALK, "best.yaml")
    plain = perturbed_replays(c, params, draws=0, starts=2)
    assert plain["starts"].cost[0] == plain["nominal"].cost[0]  # nothing left to perturb
    c = c.with_value("optimizer.robust_parameter_sd", 0.02)
    moved = perturbed_replays(c, params, draws=0, starts=2)
    assert moved["starts"].cost[0] != moved["nominal"].cost[0]
    still = perturbed_replays(c, params, draws=0, starts=2, spread_scale=0.0)
    assert still["starts"].cost[0] == moved["nominal"].cost[0]
    one = perturbed_replays(c, params, draws=0, starts=1)
    assert one["nominal"].cost[0] == moved["nominal"].cost[0] and len(one["starts"]) == 0


def test_feedforward_scale_replays_a_hybrid_at_another_scale(tmp_path):
    """At the campaign's own scale it is the default replay; at a smaller one it is the replay of a
    campaign written at that scale, and differs."""
    c = load_campaign_file(_hybrid_campaign(tmp_path)).with_value("simulation.duration", 1.5)
    params = os.path.join(HYBRID, "best.yaml")
    own = c.controller.feedforward_scale
    default = perturbed_replays(c, params, draws=0, starts=1)["nominal"].cost[0]
    assert perturbed_replays(c, params, draws=0, starts=1, feedforward_scale=own)["nominal"].cost[0] == default
    less = perturbed_replays(c, params, draws=0, starts=1, feedforward_scale=own - 0.05)["nominal"].cost[0]
    written = c.with_value("controller.feedforward_scale", own - 0.05)
    assert less != default and less == perturbed_replays(written, params, draws=0, starts=1)["nominal"].cost[0]


@pytest.mark.parametrize("args, flag", [
    (["--eps", "-1"], "--eps"), (["--draws", "-1"], "--draws"), (["--starts", "0"], "--starts"),
    (["--spread-scale", "-1"], "--spread-scale"), (["--feedforward-scale", "-0.1"], "--feedforward-scale"),
    (["--duration", "0"], "--duration"), (["--workers", "0"], "--workers"),
    (["--draws", "two"], "--draws"),
    (["--feedforward-scale", "0.5", "--starts", "1"], "--feedforward-scale"),  # a pure controller has no pattern
])
def test_bad_flags_exit_2_with_one_line_naming_the_flag(args, flag, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["robustness", WALK, "--duration", "1", *args])
    assert exc.value.code == 2
    err = capsys.readouterr()
    assert flag in err.err and len(err.err.strip().splitlines()) == 1 and err.out == ""


def test_starts_refused_when_the_campaign_perturbs_nothing_at_its_starts(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["robustness", STAND, "--duration", "1", "--starts", "2"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "--starts" in err and "optimize_initial_state" in err


def test_bad_targets_and_campaigns_exit_2_naming_the_file(tmp_path, capsys):
    assert main(["robustness", str(tmp_path / "nope"), "--duration", "1"]) == 2
    assert str(tmp_path / "nope") in capsys.readouterr().err
    (tmp_path / "run").mkdir()
    assert main(["robustness", str(tmp_path / "run"), "--duration", "1"]) == 2
    assert "no best.yaml" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nsimulation: {dt: -1}\n")
    assert main(["robustness", os.path.join(STAND, "best.yaml"), "--campaign", str(bad), "--duration", "1"]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "simulation.dt" in err


def test_the_library_refuses_out_of_range_arguments():
    c = load_campaign_file(os.path.join(STAND, "campaign.yaml"))
    params = os.path.join(STAND, "best.yaml")
    for kw in ({"draws": -1}, {"eps": -1.0}, {"starts": 0}, {"spread_scale": -1.0}, {"feedforward_scale": 0.5}):
        with pytest.raises(ValueError):
            perturbed_replays(c, params, **kw)


def test_table_has_one_row_per_check_and_writes_its_files_into_the_run(tmp_path, capsys):
    """--table replays the published walk under each default check (short durations here); the
    speed and pitch rows differ from the nominal one, the noise row runs once per seed, and
    --write puts the same rows into robustness.md / robustness.json of the run folder."""
    import shutil

    for ref in ("walk_track86", "walk_track86_start"):  # the campaign's relative references
        shutil.copytree(os.path.join(RESULTS, ref), tmp_path / ref)
    run = tmp_path / "walk_track87"
    shutil.copytree(WALK, run)
    for f in ("robustness.md", "robustness.json"):
        (run / f).unlink(missing_ok=True)
    out = _json(capsys, str(run), "--table", "--duration", "0.6", "--long", "0.8", "--seeds", "2",
                "--workers", "2", "--write")
    names = [r["scenario"] for r in out["scenarios"]]
    assert names == ["nominal", "speed x0.95", "speed x1.05", "pitch +0.02", "pitch -0.02", "motor noise 1 %",
                     "dt 0.5 ms", "dt 2 ms, control 4 ms", "dt 2 ms, control 6 ms", "0.8 s"]
    rows = {r["scenario"]: r for r in out["scenarios"]}
    assert rows["motor noise 1 %"]["runs"] == 2 and rows["nominal"]["runs"] == 1
    assert rows["nominal"]["lived"] == 1 and rows["nominal"]["time_alive"] == [pytest.approx(0.6)]
    assert rows["0.8 s"]["time_alive"][0] == pytest.approx(0.8)
    nominal = rows["nominal"]["mean_speed"]
    assert rows["speed x0.95"]["mean_speed"] < nominal < rows["speed x1.05"]["mean_speed"]
    assert rows["pitch +0.02"]["mean_speed"] != nominal
    assert "control step 4 ms (from 5)" in rows["dt 2 ms, control 4 ms"]["note"]
    assert "control step 6 ms (from 5)" in rows["dt 2 ms, control 6 ms"]["note"]
    assert rows["nominal"]["true_walks"] == 0  # 0.6 s: too short for the strides a walk check needs
    assert out["mujoco"] and out["duration"] == 0.6
    written = json.loads((run / "robustness.json").read_text())
    assert [r["scenario"] for r in written["scenarios"]] == names
    md = (run / "robustness.md").read_text()
    assert md.startswith("# Robustness of walk_track87") and md.count("\n| ") == len(names) + 1
    assert "| true walks |" in md and "| 0/1 |" in md


@pytest.mark.parametrize("argv, message", [
    (["--seeds", "-1"], "--seeds: must be >= 0"),
    (["--long", "-2"], "--long: must be >= 0"),
    (["--write"], "--write: .* is not a run folder"),
])
def test_bad_table_flags_exit_2_before_any_rollout(argv, message, capsys):
    target = os.path.join(WALK, "best.yaml") if "--write" in argv else WALK
    extra = ["--campaign", os.path.join(WALK, "campaign.yaml")] if "--write" in argv else []
    with pytest.raises(SystemExit) as e:
        main(["robustness", target, *extra, "--table", *argv])
    assert e.value.code == 2
    import re
    assert re.search(message, capsys.readouterr().err)


def test_a_dt_row_keeps_the_control_step_when_it_is_a_whole_multiple():
    """A 4 ms control step is kept under dt 2 ms and 0.5 ms (one row each); a 5 ms one gives the two
    whole multiples of 2 ms either side of it, each row naming the step it used."""
    from reflexctl.robustness_table import default_scenarios

    c = load_campaign_file(os.path.join(WALK, "campaign.yaml"))
    c4 = c.model_copy(update={"simulation": c.simulation.model_copy(update={"control_dt": 0.004})})
    rows4 = {s.name: s for s in default_scenarios(c4, seeds=0, long_duration=0)}
    assert [n for n in rows4 if n.startswith("dt")] == ["dt 0.5 ms", "dt 2 ms"]
    assert rows4["dt 2 ms"].changes == ({"simulation.dt": 0.002, "simulation.control_dt": 0.004},)
    rows5 = {s.name: s for s in default_scenarios(c, seeds=0, long_duration=0)}
    assert [s.changes[0]["simulation.control_dt"] for n, s in rows5.items() if n.startswith("dt 2 ms")] == \
        pytest.approx([0.004, 0.006])
