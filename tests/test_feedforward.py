"""The feedforward option (NOT the study's controller) and cloning a controller into pure reflexes."""

import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

import horse_mjcf
from reflexctl.cli import _campaign
from reflexctl.config import ConfigError, campaign_from_dict
from reflexctl.optimize import layout_from_campaign, settings_from_campaign
from reflexctl.reflex import ReflexLayout, excitation, read_parameter_file
from reflexctl.rollout import _Worker

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "experiments", "results")
RESULT = os.path.join(RESULTS, "walk_track87")  # the pure gait: from a mid-walk state, init.* != 0
HYBRID = os.path.join(RESULTS, "walk_stand20_cfade17_s042")  # the teacher: 2 harmonics, scale 0.42
TOOL = [sys.executable, os.path.join(ROOT, "tools", "clone_reflexes.py")]


@pytest.fixture(scope="module")
def model():
    return horse_mjcf.load("17D50M")


def test_feedforward_layout_names_and_pattern(model):
    """K harmonics add 2 K coefficients per shared muscle name and one frequency; the pattern
    repeats at 1/f, the right side runs half a period behind the left, and zero coefficients
    leave the reflex excitation untouched."""
    pure = ReflexLayout.from_model(model)
    ff = ReflexLayout.from_model(model, feedforward_harmonics=2)
    assert ff.size == pure.size + 1 + 25 * 4
    assert "ff.frequency" in ff.names and "glut_med.ff.b2" in ff.names
    x = ff.mean()
    rng = np.random.default_rng(3)
    coef = [i for i, n in enumerate(ff.names) if ".ff." in n]
    x[coef] = rng.uniform(-0.3, 0.3, len(coef))
    x[ff.index("ff.frequency")] = 0.8
    pat = ff.feedforward(x)
    period = 1 / 0.8
    left = [i for i, m in enumerate(ff.muscle_names) if m.startswith("l_")]
    right = [ff.muscle_names.index("r_" + ff.muscle_names[i][2:]) for i in left]
    for t in (0.0, 0.37, 1.1):
        np.testing.assert_allclose(pat.at(t + period), pat.at(t), atol=1e-12)
        np.testing.assert_allclose(pat.at(t + period / 2)[:, left], pat.at(t)[:, right], atol=1e-12)
    assert np.abs(pat.at(0.2)).max() > 0.05
    a = ff.mean()
    F, L = rng.uniform(0, 1, (1, ff._M)), rng.uniform(0.8, 1.2, (1, ff._M))
    zero = ff.feedforward(a).at(0.5)
    assert np.all(zero == 0.0)
    xp, _, _ = pure.from_dict(ff.to_dict(a))
    np.testing.assert_array_equal(excitation(ff.gains(a), F, L, zero), excitation(pure.gains(xp), F, L))
    assert pure.feedforward(pure.mean()) is None


def test_feedforward_rollout_with_zero_pattern_is_the_pure_rollout():
    """A rollout with the option on and all coefficients 0 costs exactly what the pure one does;
    a nonzero pattern changes it."""
    c = _campaign(os.path.join(RESULT, "campaign.yaml"))
    vals = read_parameter_file(os.path.join(RESULT, "best.yaml"))
    costs = []
    for k in (0, 1):
        ck = c.with_value("controller.feedforward_harmonics", k)
        lay = layout_from_campaign(ck)
        x, _, _ = lay.from_dict(vals)
        s = settings_from_campaign(ck)
        import dataclasses

        w = _Worker(dataclasses.replace(s, duration=1.0), lay)
        costs.append(w.run(x[None])["cost"][0])
        if k:
            x[lay.index("glut_med.ff.a1")] = 0.3
            moved = w.run(x[None])["cost"][0]
    assert costs[0] == costs[1]
    assert moved != costs[1]


def test_feedforward_scale_fades_the_pattern_to_the_pure_controller():
    """controller.feedforward_scale multiplies the pattern; at 0 a rollout with nonzero
    coefficients costs exactly what the pure controller with the same gains does."""
    import dataclasses

    c = _campaign(os.path.join(RESULT, "campaign.yaml"))
    vals = read_parameter_file(os.path.join(RESULT, "best.yaml"))
    pure_lay = layout_from_campaign(c)
    xp, _, _ = pure_lay.from_dict(vals)
    short = dataclasses.replace(settings_from_campaign(c), duration=1.0)
    pure_cost = _Worker(short, pure_lay).run(xp[None])["cost"][0]
    costs, pats = [], []
    for scale in (1.0, 0.5, 0.0):
        ck = c.with_value("controller.feedforward_harmonics", 1).with_value("controller.feedforward_scale", scale)
        lay = layout_from_campaign(ck)
        x, _, _ = lay.from_dict(vals)
        x[lay.index("ff.frequency")] = 1.0
        x[[i for i, n in enumerate(lay.names) if n.endswith(".ff.a1")]] = 0.2
        pats.append(lay.feedforward(x))
        costs.append(_Worker(short, lay).run(x[None])["cost"][0])
    np.testing.assert_allclose(pats[1].at(0.3), 0.5 * pats[0].at(0.3), atol=1e-15)
    assert pats[2] is None and costs[2] == pure_cost and costs[0] != pure_cost


def test_feedforward_term_is_the_mean_pattern_size():
    """The feedforward cost term is the mean |pattern| over muscles and the time alive: 0 for
    zero coefficients; one cosine of amplitude a on 2 of 50 muscles over whole periods gives
    a x 2/50 x 2/pi."""
    import dataclasses

    c = _campaign(os.path.join(RESULT, "campaign.yaml")).with_value("controller.feedforward_harmonics", 1)
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(RESULT, "best.yaml")))
    w = _Worker(dataclasses.replace(settings_from_campaign(c), duration=2.0), lay)
    assert w.run(x[None])["terms"]["feedforward"][0] == 0.0
    x[lay.index("ff.frequency")] = 1.0
    x[lay.index("glut_med.ff.a1")] = 0.2
    out = w.run(x[None])
    assert not out["fell"][0]
    assert out["terms"]["feedforward"][0] == pytest.approx(0.2 * 2 / 50 * 2 / np.pi, rel=0.02)


def test_feedforward_weight_needs_the_option():
    with pytest.raises(ConfigError) as info:
        campaign_from_dict({"name": "x", "measures": {"weights": {"feedforward": 10.0}}})
    assert "measures.weights.feedforward" in dict(info.value.errors)
    campaign_from_dict({"name": "x", "controller": {"feedforward_harmonics": 1},
                        "measures": {"weights": {"feedforward": 10.0}}})


@pytest.mark.parametrize("key, value, reason", [("feedforward_harmonics", 5, "<= 4"),
                                                ("feedforward_harmonics", -1, ">= 0"),
                                                ("feedforward_harmonics", 1.5, "integer"),
                                                ("feedforward_scale", -0.1, ">= 0")])
def test_feedforward_bad_values_are_named(key, value, reason):
    with pytest.raises(ConfigError) as info:
        campaign_from_dict({"name": "x", "controller": {key: value}})
    errors = dict(info.value.errors)
    assert f"controller.{key}" in errors
    assert reason in errors[f"controller.{key}"]


def _clone(tmp_path, *args):
    return subprocess.run(TOOL + list(args), capture_output=True, text=True, timeout=300, cwd=tmp_path)


def test_clone_of_a_pure_controller_recovers_its_excitations(tmp_path):
    """Cloning a pure controller from its own rollout finds gains that reproduce its
    excitations (the law is linear in the gains; clipped samples cost nothing beyond the clip),
    writes a complete parameter file for the pure layout and the state at the window start."""
    out, state = tmp_path / "clone.yaml", tmp_path / "state.yaml"
    campaign = os.path.join(RESULT, "campaign.yaml")
    proc = _clone(tmp_path, RESULT, campaign, str(out), "--start", "1", "--end", "3", "--state", str(state))
    assert proc.returncode == 0, proc.stderr
    doc = yaml.safe_load(out.read_text())
    for limb, fit in doc["clone"]["fit"].items():
        assert fit["rms"] < 2e-3 and fit["r2"] > 0.999, (limb, fit)
    lay = layout_from_campaign(_campaign(campaign))
    _, missing, unused = lay.from_dict(doc["parameters"])
    assert not missing and not unused
    st = yaml.safe_load(state.read_text())
    assert 0.99 < st["source"]["time"] <= 1.0 + 1e-9 and st["qpos"]["root_x"] == 0.0


def test_clone_of_a_feedforward_controller_fits_the_pattern(tmp_path):
    """A reflex controller plus a feedforward pattern has excitations that a pure controller can
    only approximate: the fit is imperfect but the file is a valid pure parameter file; a target
    campaign with a pattern of another number of harmonics is refused and nothing is written."""
    c = _campaign(os.path.join(RESULT, "campaign.yaml")).to_dict()
    c["controller"].update(feedforward_harmonics=1, init_file=None)
    c["simulation"]["duration"] = 3.0
    src_c = tmp_path / "ff.yaml"
    src_c.write_text(yaml.safe_dump(c))
    lay = layout_from_campaign(_campaign(str(src_c)))
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(RESULT, "best.yaml")))
    x[lay.index("ff.frequency")] = 1.4
    x[lay.index("iliopsoas.ff.a1")] = 0.1
    src = tmp_path / "src.yaml"
    lay.write_file(src, x)
    out = tmp_path / "clone.yaml"
    proc = _clone(tmp_path, str(src), os.path.join(RESULT, "campaign.yaml"), str(out), "--campaign", str(src_c),
                  "--start", "0.5", "--end", "1.5")
    assert proc.returncode == 0, proc.stderr
    fit = yaml.safe_load(out.read_text())["clone"]["fit"]
    assert max(f["rms"] for f in fit.values()) > 1e-3
    # the DAgger labels: the source's law at its own signals and times gives back what it sent
    import dataclasses
    import importlib.util

    spec = importlib.util.spec_from_file_location("clone_reflexes", os.path.join(ROOT, "tools", "clone_reflexes.py"))
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    s = dataclasses.replace(settings_from_campaign(_campaign(str(src_c))), duration=0.5)
    run = _Worker(s, lay).run(x[None], return_signals=True)
    t = np.arange(run["ctrl"].shape[1]) * s.control_dt
    np.testing.assert_allclose(tool.source_excitation(lay, x, run["F"][0], run["L"][0], t), run["ctrl"][0], atol=1e-12)
    assert min(f["r2"] for f in fit.values()) > 0.3
    bad, bad_c = tmp_path / "bad.yaml", tmp_path / "ff2.yaml"
    c["controller"]["feedforward_harmonics"] = 2
    bad_c.write_text(yaml.safe_dump(c))
    proc = _clone(tmp_path, str(src), str(bad_c), str(bad), "--campaign", str(src_c), "--start", "0.5", "--end", "1.0")
    assert proc.returncode == 2 and "controller.feedforward_harmonics" in proc.stderr and not bad.exists()



def _hybrid_target(tmp_path, name="target.yaml", **controller):
    c = _campaign(os.path.join(HYBRID, "campaign.yaml")).to_dict()
    c["controller"].update(init_file=None, **controller)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(c))
    return str(path)


def test_clone_into_a_smaller_pattern_absorbs_the_part_it_loses(tmp_path):
    """A target campaign that keeps the source's pattern gets the source's pattern coefficients and
    gains fitted with its own (scaled) pattern before the clip: at the source's scale the source's
    gains come back exactly; at a smaller scale the fitted gains reproduce the source's excitations
    better than the source's gains do with the smaller pattern. A different number of harmonics or
    a start from a state file is refused, and nothing is written."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("clone_reflexes", os.path.join(ROOT, "tools", "clone_reflexes.py"))
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    same = tmp_path / "same.yaml"
    proc = _clone(tmp_path, HYBRID, _hybrid_target(tmp_path), str(same), "--start", "0.5", "--end", "1.5")
    assert proc.returncode == 0, proc.stderr
    for limb, fit in yaml.safe_load(same.read_text())["clone"]["fit"].items():
        assert fit["rms"] < 2e-3 and fit["r2"] > 0.999, (limb, fit)
    target = _hybrid_target(tmp_path, "s025_target.yaml", feedforward_scale=0.25)
    out = tmp_path / "s025.yaml"
    proc = _clone(tmp_path, HYBRID, target, str(out), "--start", "0.5", "--end", "1.5")
    assert proc.returncode == 0, proc.stderr
    src = read_parameter_file(os.path.join(HYBRID, "best.yaml"))
    got = yaml.safe_load(out.read_text())["parameters"]
    assert all(got[k] == src[k] for k in src if ".ff." in k or k == "ff.frequency")
    assert any(got[k] != src[k] for k in src if k.endswith(".C0"))
    src_std = yaml.safe_load(open(os.path.join(HYBRID, "best.yaml")))["std"]
    assert yaml.safe_load(out.read_text())["std"] == src_std  # explored at the source's scale
    c_src, c_new = _campaign(os.path.join(HYBRID, "campaign.yaml")), _campaign(target)
    lay_src, lay_new = layout_from_campaign(c_src), layout_from_campaign(c_new)
    x_src, _, _ = lay_src.from_dict(src)
    x_new, _, _ = lay_new.from_dict(got)
    import dataclasses

    s = dataclasses.replace(settings_from_campaign(c_src), duration=1.5)
    run = _Worker(s, lay_src).run(x_src[None], return_signals=True)
    n = run["ctrl"].shape[1]
    t = np.arange(n) * s.control_dt
    w = t >= 0.5 - 1e-9
    F, L, u = run["F"][0, :n][w], run["L"][0, :n][w], run["ctrl"][0, :n][w]
    np.testing.assert_allclose(tool.source_excitation(lay_src, x_src, F, L, t[w]), u, atol=1e-12)
    rms_kept = np.sqrt(((tool.source_excitation(lay_new, x_src, F, L, t[w]) - u) ** 2).mean())
    rms_fit = np.sqrt(((tool.source_excitation(lay_new, x_new, F, L, t[w]) - u) ** 2).mean())
    assert rms_fit < 0.7 * rms_kept, (rms_fit, rms_kept)
    other = _hybrid_target(tmp_path, "k1.yaml", feedforward_harmonics=1)
    proc = _clone(tmp_path, HYBRID, other, str(tmp_path / "bad.yaml"), "--start", "0.5", "--end", "1.5")
    assert proc.returncode == 2 and "controller.feedforward_harmonics" in proc.stderr
    assert not (tmp_path / "bad.yaml").exists()
    proc = _clone(tmp_path, HYBRID, target, str(tmp_path / "bad.yaml"), "--start", "0.5", "--end", "1.5",
                  "--state", str(tmp_path / "st.yaml"))
    assert proc.returncode == 2 and "state" in proc.stderr
    assert not (tmp_path / "bad.yaml").exists() and not (tmp_path / "st.yaml").exists()


MID_WALK = os.path.join(ROOT, "tests", "fixtures", "walk_snap_fade53_start")  # rectified, 0.13, from a state


def _mid_walk_target(tmp_path, name, **controller):
    c = _campaign(os.path.join(MID_WALK, "campaign.yaml")).to_dict()
    c["controller"].update(init_file=None, **controller)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(c))
    return str(path)


def test_clone_of_a_rectified_walk_keeps_its_thresholds(tmp_path):
    """A rectified layout is linear in C0, KL and KF once its thresholds are fixed: cloning the
    mid-walk hybrid (rectified, pattern 0.13, started from its state file) into its own layout from
    the same state gives back its excitations with every L0 unchanged; into a smaller pattern the
    thresholds stay and the gains move. A window that does not start at the shared state (--start
    > 0), or a free length offset, is refused and nothing is written."""
    src = os.path.join(MID_WALK, "params.yaml")
    src_c = _mid_walk_target(tmp_path, "src.yaml")
    same = tmp_path / "same.yaml"
    proc = _clone(tmp_path, src, src_c, str(same), "--campaign", src_c, "--start", "0", "--end", "1")
    assert proc.returncode == 0, proc.stderr
    for limb, fit in yaml.safe_load(same.read_text())["clone"]["fit"].items():
        assert fit["rms"] < 2e-3 and fit["r2"] > 0.999, (limb, fit)
    given = read_parameter_file(src)
    small = tmp_path / "s01.yaml"
    proc = _clone(tmp_path, src, _mid_walk_target(tmp_path, "s01_target.yaml", feedforward_scale=0.1), str(small),
                  "--campaign", src_c, "--start", "0", "--end", "1")
    assert proc.returncode == 0, proc.stderr
    for out in (same, small):
        got = yaml.safe_load(out.read_text())["parameters"]
        assert all(got[k] == given[k] for k in given if k.endswith(".L0"))
    got = yaml.safe_load(small.read_text())["parameters"]
    assert any(got[k] != given[k] for k in given if k.endswith(".C0") or k.endswith(".KF"))
    bad = tmp_path / "bad.yaml"
    for target, args, field in ((_mid_walk_target(tmp_path, "late.yaml", feedforward_scale=0.1), ["--start", "0.5"],
                                 "state_file"),
                                (_mid_walk_target(tmp_path, "free.yaml", length_offset="free"), ["--start", "0"],
                                 "length_offset")):
        proc = _clone(tmp_path, src, target, str(bad), "--campaign", src_c, "--end", "1", *args)
        assert proc.returncode == 2 and field in proc.stderr and not bad.exists(), proc.stderr


def test_clone_from_the_source_state_keeps_its_start(tmp_path):
    """A clone into a campaign that starts from the source's own state file, window from 0 s, starts
    where the source did: the source's init.* (deltas to that same state) are kept, and the clone
    into its own layout retraces the source (same joint angles after 1 s). Zeroing them, as before,
    started it 2-17 mrad / mrad/s off, which the fragile walks of a fade do not survive."""
    from reflexctl.cli import evaluate_file

    res = RESULT  # init.* != 0, from a state
    src, src_c = os.path.join(res, "best.yaml"), os.path.join(res, "campaign.yaml")
    c = _campaign(src_c).to_dict()
    c["controller"]["init_file"] = None
    c["simulation"]["duration"] = 1.0
    target = tmp_path / "own.yaml"
    target.write_text(yaml.safe_dump(c))
    out = tmp_path / "clone.yaml"
    proc = _clone(tmp_path, src, str(target), str(out), "--campaign", src_c, "--start", "0", "--end", "1")
    assert proc.returncode == 0, proc.stderr
    given, got = read_parameter_file(src), yaml.safe_load(out.read_text())["parameters"]
    init = [k for k in given if k.startswith("init.")]
    assert max(abs(given[k]) for k in init) > 1e-3
    assert all(got[k] == given[k] for k in init)
    _, rec_src, _ = evaluate_file(src, str(target), 1.0)
    _, rec_clone, _ = evaluate_file(str(out), str(target), 1.0)
    assert np.abs(rec_clone.qpos[-1] - rec_src.qpos[-1]).max() < 1e-4


def test_clone_refuses_a_source_that_falls_in_the_window(tmp_path):
    c = _campaign(os.path.join(RESULT, "campaign.yaml")).to_dict()
    c["controller"]["init_file"] = None
    c["simulation"]["initial_state"]["forward_speed"] = 0.0
    camp = tmp_path / "c.yaml"
    camp.write_text(yaml.safe_dump(c))
    lay = layout_from_campaign(_campaign(str(camp)))
    x = lay.mean()
    x[[i for i, n in enumerate(lay.names) if n.endswith(".C0")]] = 0.0  # limp: falls within a second
    src = tmp_path / "limp.yaml"
    lay.write_file(src, x)
    out = tmp_path / "clone.yaml"
    proc = _clone(tmp_path, str(src), str(camp), str(out), "--campaign", str(camp), "--start", "0", "--end", "3")
    assert proc.returncode == 2 and "falls" in proc.stderr and not out.exists()


def test_clone_into_a_campaign_that_names_the_files_it_writes(tmp_path):
    """The pure campaign may already name the clone as its init_file and the saved state as its
    state_file before either exists; afterwards it loads and replays from the state, its init.*
    parameters being the campaign's defaults (deltas to the state). A campaign error is printed
    with the file and field, not as a traceback."""
    from reflexctl.cli import evaluate_file

    c = _campaign(os.path.join(RESULT, "campaign.yaml")).to_dict()
    c["simulation"]["initial_state"].update(state_file="state.yaml", forward_speed=0.0, joint_offsets={},
                                            ground_contact=False, stance_at_rest=False)
    c["controller"].update(init_file="clone.yaml")
    c["simulation"]["duration"] = 1.0
    camp = tmp_path / "pure.yaml"
    camp.write_text(yaml.safe_dump(c))
    proc = _clone(tmp_path, RESULT, str(camp), str(tmp_path / "clone.yaml"), "--start", "1", "--end", "2",
                  "--state", str(tmp_path / "state.yaml"))
    assert proc.returncode == 0, proc.stderr
    doc = yaml.safe_load((tmp_path / "clone.yaml").read_text())["parameters"]
    assert doc["init.l_wrist"] == 0.0 and doc["init.forward_speed"] == 0.0
    metrics, _, _ = evaluate_file(str(tmp_path / "clone.yaml"), str(camp), 0.6, record=False)
    assert metrics["missing_parameters"] == 0 and not metrics["fell"]
    # dataset aggregation: the clone of a pure controller lives its window at once, so one round
    proc = _clone(tmp_path, RESULT, str(camp), str(tmp_path / "dag.yaml"), "--start", "1", "--end", "2",
                  "--state", str(tmp_path / "state.yaml"), "--dagger", "3")
    assert proc.returncode == 0, proc.stderr
    log = yaml.safe_load((tmp_path / "dag.yaml").read_text())["clone"]["dagger"]
    assert log == ["round 0: the clone lives 1.00 s of 1 s (200 samples fitted)"]
    c["controller"]["symmetric"] = "sometimes"
    camp.write_text(yaml.safe_dump(c))
    proc = _clone(tmp_path, RESULT, str(camp), str(tmp_path / "again.yaml"), "--start", "1", "--end", "2")
    assert proc.returncode == 2 and "controller.symmetric" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "again.yaml").exists()

