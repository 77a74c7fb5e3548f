"""Bad input and faults stop with one line naming the file, field or flag and the reason, before
any work, and leave nothing half-written: out-of-range fields, a generation too big for memory,
bad flags, a mistyped --resume, disk and folder errors, parameter-file problems, a model rebuilt
since a result was made. (ctrl-C: tests/test_optimize.py.)"""

import errno
import os
from pathlib import Path

import pytest
import yaml

import reflexctl.results as results
from reflexctl.cli import main

ROOT = Path(__file__).resolve().parents[1]
SMOKE = ROOT / "experiments" / "smoke.yaml"
GAIT = ROOT / "experiments" / "results" / "walk_track87"


def _campaign(tmp_path: Path, **sections) -> Path:
    doc = yaml.safe_load(SMOKE.read_text())
    doc["output"] = str(tmp_path / "runs")
    for name, values in sections.items():
        doc.setdefault(name, {}).update(values) if isinstance(values, dict) else doc.__setitem__(name, values)
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.parametrize("section, values, key, words", [
    ("simulation", {"duration": 1e9}, "simulation.duration", "<= 3600"),
    ("optimizer", {"population": 600000000}, "optimizer.population", "<= 10000"),
    ("measures", {"target_speed": 1e9}, "measures.target_speed", "<= 20"),
    ("optimizer", {"population": 10000, "robust_starts": 64}, "optimizer.population", "GiB"),
])
def test_out_of_range_or_too_big_campaigns_exit_2_with_the_range_and_write_nothing(tmp_path, capsys, section,
                                                                                     values, key, words):
    if section == "optimizer" and "robust_starts" in values:
        values = {**values}
        extra = {"controller": {"optimize_initial_state": True}}
    else:
        extra = {}
    path = _campaign(tmp_path, **{section: values}, **extra)
    assert main(["optimize", str(path)]) == 2
    err = capsys.readouterr().err
    assert key in err and words in err
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize("flag", [["--workers", "0"], ["--workers", "-3"], ["--generations", "0"]])
def test_bad_flags_exit_2_naming_the_flag(tmp_path, capsys, flag):
    with pytest.raises(SystemExit) as stop:
        main(["optimize", str(_campaign(tmp_path)), *flag])
    assert stop.value.code == 2
    assert flag[0] in capsys.readouterr().err
    assert not (tmp_path / "runs").exists()


def test_resume_of_a_folder_without_a_checkpoint_is_an_error_and_a_rerun_says_it_resumes(tmp_path, capsys):
    path = _campaign(tmp_path)
    assert main(["optimize", str(path), "--resume", str(tmp_path / "does-not-exist")]) == 2
    assert "no checkpoint.pkl" in capsys.readouterr().err
    assert not (tmp_path / "does-not-exist").exists()
    assert main(["optimize", str(path), "--quiet", "--generations", "1"]) == 0
    capsys.readouterr()
    assert main(["optimize", str(path), "--quiet", "--generations", "2"]) == 0
    assert capsys.readouterr().err.splitlines()[0].startswith("smoke_seed-1: resuming from generation 1")


def test_a_full_disk_during_a_checkpoint_is_one_line_exit_1_no_temporary_file_and_the_last_checkpoint_kept(
        tmp_path, capsys, monkeypatch):
    path = _campaign(tmp_path)
    assert main(["optimize", str(path), "--quiet", "--generations", "1"]) == 0
    run = tmp_path / "runs" / "smoke_seed-1"
    before = (run / "checkpoint.pkl").read_bytes()
    capsys.readouterr()

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(results.os, "fsync", full)
    assert main(["optimize", str(path), "--quiet", "--generations", "2"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "No space left on device" in err[-1]  # the resume line, then the one error line
    assert str(run) in err[-1]  # names the file it was writing
    assert (run / "checkpoint.pkl").read_bytes() == before
    assert not [p for p in run.iterdir() if ".tmp" in p.name]


def test_an_output_folder_that_cannot_be_made_is_one_line_exit_1(tmp_path, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    path = _campaign(tmp_path)
    assert main(["optimize", str(path), "--quiet", "--out", str(blocker / "runs")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(blocker) in err[0]


def test_a_parameter_file_reports_every_problem_reads_numbers_as_campaigns_and_refuses_unknown_names(
        tmp_path, capsys):
    bad = tmp_path / "p.yaml"
    bad.write_text("parameters:\n  glut_med.C0: 2e0\n  glut_med.KL: 9.5\n  glut_medd.KF: 0.1\n")
    assert main(["evaluate", str(bad), "--duration", "0.1"]) == 2
    err = capsys.readouterr().err
    assert "glut_med.C0: 2.0 outside its bounds" in err  # 2e0 is the number 2, as in a campaign file
    assert "glut_med.KL: 9.5 outside its bounds" in err
    assert "glut_medd.KF: not a parameter" in err and "did you mean 'glut_med.KF'" in err
    assert "--ignore-unknown-parameters" in err
    good = tmp_path / "q.yaml"
    good.write_text("parameters:\n  glut_med.C0: 5e-2\n  glut_medd.KF: 0.1\n")
    assert main(["evaluate", str(good), "--duration", "0.1"]) == 2
    assert main(["evaluate", str(good), "--duration", "0.1", "--ignore-unknown-parameters", "--json"]) == 0


def test_a_result_replayed_on_another_build_of_its_model_says_so(tmp_path, capsys):
    run = tmp_path / "run"
    run.mkdir()
    for name in ("best.yaml", "campaign.yaml"):
        (run / name).write_text((GAIT / name).read_text())
    campaign = yaml.safe_load((run / "campaign.yaml").read_text())
    for key in ("state_file",):
        campaign["simulation"]["initial_state"][key] = str(GAIT.parent / "walk_track86_start" / "state.yaml")
    campaign["controller"]["init_file"] = None
    (run / "campaign.yaml").write_text(yaml.safe_dump(campaign))
    meta = yaml.safe_load((GAIT / "run.yaml").read_text())
    meta["model_sha256"] = "0" * 64
    (run / "run.yaml").write_text(yaml.safe_dump(meta))
    assert main(["evaluate", str(run), "--duration", "0.6", "--json"]) == 0
    assert "another build of 17D50M" in capsys.readouterr().err


def test_the_warp_backend_without_mujoco_warp_exits_2_before_writing(tmp_path, capsys):
    """Without the gpu extra, a warp campaign stops with the field and the install line; no run folder."""
    import importlib.util

    if importlib.util.find_spec("mujoco_warp") is not None:
        pytest.skip("mujoco_warp is installed here")
    for sections, flags in (({"execution": {"backend": "warp"}}, []), ({}, ["--backend", "warp"])):
        assert main(["optimize", str(_campaign(tmp_path, **sections)), *flags]) == 2
        err = capsys.readouterr().err
        assert "execution.backend" in err and "pip install -e '.[gpu]'" in err
        assert not (tmp_path / "runs").exists()
