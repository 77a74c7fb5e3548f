"""``reflexctl compare``: results side by side, sorted by speed, against the warmblood line."""

import json
import os

import pytest

from reflexctl.cli import main

RESULTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "experiments", "results")


def test_rows_sorted_by_speed_with_reference_stride_and_files_written(tmp_path, capsys):
    targets = [os.path.join(RESULTS, n) for n in ("walk_track87", "stand_upright")]
    assert main(["compare", *targets, "--duration", "3", "--out", str(tmp_path / "sw"), "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [os.path.basename(r["target"]) for r in rows] == ["stand_upright", "walk_track87"]  # slower first
    walk = rows[1]
    assert walk["lived"] and walk["duration"] == 3.0 and walk["mean_speed"] > 1.0
    assert walk["true_walk"] is False  # lateral couplets, and 3 s gives too few strides anyway
    # the warmblood line through 1.84 m @ 1.53 m/s and 2.52 m @ 3.25 m/s, at the walk's own speed
    assert walk["warmblood_stride_length"] == pytest.approx(1.84 + (2.52 - 1.84) * (walk["mean_speed"] - 1.53) / 1.72)
    for f in ("sweep.md", "sweep.json", "sweep.png"):
        assert (tmp_path / "sw" / f).stat().st_size > 0
    assert (tmp_path / "sw" / "sweep.md").read_text().count("\n| ") == 3  # header + 2 rows


def test_a_missing_target_exits_2_before_any_replay(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["compare", os.path.join(RESULTS, "walk_track87"), str(tmp_path / "nope"), "--out", str(tmp_path / "o")])
    assert e.value.code == 2 and "does not exist" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
