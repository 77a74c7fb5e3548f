"""tools/clone_fade.py: a fade of the (non-study) feedforward pattern in cloned-and-optimised steps."""

import os
import subprocess
import sys

import yaml

from reflexctl.cli import _campaign, evaluate_file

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
    # each new clone is replayed once from its stage's start, and the line says what evaluate finds
    for scale in ("0.5", "0.3"):
        stage = name.format(scale)
        lines = [ln for ln in proc.stderr.splitlines() if ln.startswith(f"{stage}: the clone lives ")]
        assert len(lines) == 1, proc.stderr
        m, _, _ = evaluate_file(str(out / f"{stage}.clone.yaml"), str(out / stage / "campaign.yaml"), None,
                                record=False)
        assert lines[0].split("lives ")[1].startswith(f"{m['time_simulated']:.2f} s of 0.4 s")
    # rerun: finished stages return at once, nothing is redone
    history = (out / name.format("0.3") / "history.csv").read_text()
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3")
    assert proc.returncode == 0, proc.stderr
    assert (out / name.format("0.3") / "history.csv").read_text() == history
    assert "the clone lives" not in proc.stderr  # clones already written are not replayed again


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


def _validated_template(tmp_path, gate):
    """The tiny template as a one-step fade: a candidate at ``gate`` is validated on 2 fresh starts."""
    source, template = _files(tmp_path, None)
    c = yaml.safe_load(open(template))
    c["measures"].update(target_speed=1.0, speed_tolerance=10.0)  # any live 0.4 s rollout walks
    c["optimizer"].update(fade_step=0.05, fade_below=gate, fade_validate=2, fade_validate_min=1, fade_to=0.0,
                          fade_needs_gait=True)
    path = tmp_path / f"validated_{gate:g}.yaml"
    path.write_text(yaml.safe_dump(c))
    return source, str(path)


def test_validated_stages_chain_through_the_validated_candidate(tmp_path):
    """--validated: each stage is one fade step (fade_to one fade_step below its scale) that ends
    once a candidate passes the validation, and that candidate (fade_reached/) is the next stage's
    source; a stage whose candidates never meet the gate ends the fade (exit 1). Without
    optimizer.fade_validate, or with a scale 0 stage, it exits 2 before any work."""
    source, template = _validated_template(tmp_path, 1.0e9)
    proc = _fade(tmp_path, template, source, "--scales", "0.5", "0.3", "--validated", "--generations", "3")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "out"
    name = "fade_feedforward_scale-{}_seed-1118"
    for scale, to in (("0.5", 0.45), ("0.3", 0.25)):
        stage = yaml.safe_load((out / f"{name.format(scale)}.campaign.yaml").read_text())
        assert stage["optimizer"]["fade_to"] == to
        assert (out / name.format(scale) / "fade_reached" / "best.yaml").exists()
    second = yaml.safe_load((out / f"{name.format('0.3')}.clone.yaml").read_text())["clone"]
    assert second["source"] == str((out / name.format("0.5") / "fade_reached" / "best.yaml").resolve())
    (tmp_path / "never").mkdir()
    source, never = _validated_template(tmp_path / "never", -1.0e9)
    proc = _fade(tmp_path, never, source, "--scales", "0.5", "0.3", "--validated", "--out", str(tmp_path / "n"))
    assert proc.returncode == 1 and "no candidate passed the validation" in proc.stderr, proc.stderr
    assert not (tmp_path / "n" / name.format("0.3")).exists()
    for tmpl, scales, said in ((os.path.join(tmp_path, "template.yaml"), ["0.5"], "optimizer.fade_validate"),
                               (template, ["0.5", "0"], "--scales")):
        proc = _fade(tmp_path, tmpl, source, "--scales", *scales, "--validated", "--out", str(tmp_path / "bad"))
        assert proc.returncode == 2 and said in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "bad").exists()
