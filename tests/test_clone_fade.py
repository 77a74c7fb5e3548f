"""tools/clone_fade.py: a fade of the (non-study) feedforward pattern in cloned-and-optimised steps."""

import os
import subprocess
import sys

import yaml

from reflexctl.cli import _campaign

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HYBRID = os.path.join(ROOT, "experiments", "results", "walk_stand10_fade_s065")  # 2 harmonics, scale 0.65
TOOL = [sys.executable, os.path.join(ROOT, "tools", "clone_fade.py")]


def _files(tmp_path, target):
    """A short source campaign (1 s) and a tiny stage template (0.4 s, 1 generation of 4)."""
    c = _campaign(os.path.join(HYBRID, "campaign.yaml")).to_dict()
    c["controller"]["init_file"] = None
    c["simulation"]["duration"] = 1.0
    c["measures"]["antiphase_start"] = 0.1
    src = tmp_path / "source.yaml"
    src.write_text(yaml.safe_dump(c))
    c["simulation"]["duration"] = 0.4
    c["optimizer"].update(population=4, max_generations=1, robust_starts=2, target_fitness=target)
    c["output"] = str(tmp_path / "out")
    c["name"] = "fade"
    tmpl = tmp_path / "template.yaml"
    tmpl.write_text(yaml.safe_dump(c))
    return str(src), str(tmpl)


def _fade(tmp_path, template, source, *extra):
    return subprocess.run(TOOL + [template, os.path.join(HYBRID, "best.yaml"), "--source-campaign", source,
                                  "--start", "0.2", "--dagger", "0", "--workers", "1", *extra],
                          capture_output=True, text=True, timeout=600, cwd=tmp_path)


def test_each_stage_starts_from_the_clone_of_the_previous_best(tmp_path):
    source, template = _files(tmp_path, 1.0e9)
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "out"
    name = "fade_feedforward_scale-{}_seed-1118"
    for scale in ("0.5", "0.3"):
        stage = yaml.safe_load((out / name.format(scale) / "campaign.yaml").read_text())
        assert stage["controller"]["feedforward_scale"] == float(scale)
        assert stage["controller"]["init_file"] == str((out / f"{name.format(scale)}.clone.yaml").resolve())
        assert stage["sweep"] is None and (out / name.format(scale) / "best.yaml").exists()
    first = yaml.safe_load((out / f"{name.format('0.5')}.clone.yaml").read_text())["clone"]
    second = yaml.safe_load((out / f"{name.format('0.3')}.clone.yaml").read_text())["clone"]
    assert first["source"] == os.path.realpath(os.path.join(HYBRID, "best.yaml"))
    assert second["source"] == str((out / name.format("0.5") / "best.yaml").resolve())
    # rerun: finished stages return at once, nothing is redone
    history = (out / name.format("0.3") / "history.csv").read_text()
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3")
    assert proc.returncode == 0, proc.stderr
    assert (out / name.format("0.3") / "history.csv").read_text() == history


def test_a_stage_that_misses_the_target_ends_the_fade(tmp_path):
    source, template = _files(tmp_path, -1.0e9)
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3")
    assert proc.returncode == 1 and "did not reach optimizer.target_fitness" in proc.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir() if p.is_dir()) == [
        "fade_feedforward_scale-0.5_seed-1118"]
    # a larger --generations continues the stage that missed, and the fade still stops there
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3", "--generations", "2")
    assert proc.returncode == 1, proc.stderr
    history = tmp_path / "out" / "fade_feedforward_scale-0.5_seed-1118" / "history.csv"
    assert len(history.read_text().splitlines()) == 1 + 2


def test_bad_input_is_refused_before_any_work(tmp_path):
    source, template = _files(tmp_path, 1.0e9)
    c = yaml.safe_load(open(template))
    c["optimizer"]["target_fitness"] = None
    no_target = tmp_path / "no_target.yaml"
    no_target.write_text(yaml.safe_dump(c))
    for tmpl, scales, said in ((str(no_target), ["0.5"], "optimizer.target_fitness"),
                               (template, ["0.3", "0.5"], "strictly decreasing"),
                               (template, ["-0.1"], "--scales")):
        proc = _fade(tmp_path, tmpl, source, "--scales", *scales)
        assert proc.returncode == 2 and said in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "out").exists()
