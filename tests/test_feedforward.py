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
RESULT = os.path.join(ROOT, "experiments", "results", "walk_sup_st20")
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


def test_girdle_scales_fade_one_girdle_only(model):
    """feedforward_hind_scale / _fore_scale multiply only that girdle's muscles' pattern (on top of
    feedforward_scale); both at 0 give no pattern at all, as scale 0 does."""
    from horse_mjcf import LIMB_ORDER

    full = ReflexLayout.from_model(model, feedforward_harmonics=2)
    x = full.mean()
    rng = np.random.default_rng(5)
    coef = [i for i, n in enumerate(full.names) if ".ff." in n]
    x[coef] = rng.uniform(-0.3, 0.3, len(coef))
    fore = np.array([LIMB_ORDER[k].endswith("F") for k in full.muscle_limb])
    assert 0 < fore.sum() < len(fore)
    base = full.feedforward(x).at(0.37)
    no_hind = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_hind_scale=0.0).feedforward(x).at(0.37)
    np.testing.assert_array_equal(no_hind[:, fore], base[:, fore])
    assert not no_hind[:, ~fore].any() and base[:, ~fore].any()
    half_fore = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_scale=0.5,
                                        feedforward_fore_scale=0.5).feedforward(x).at(0.37)
    np.testing.assert_allclose(half_fore[:, fore], 0.25 * base[:, fore], atol=1e-15)
    np.testing.assert_allclose(half_fore[:, ~fore], 0.5 * base[:, ~fore], atol=1e-15)
    assert ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_fore_scale=0.0,
                                   feedforward_hind_scale=0.0).feedforward(x) is None


def test_feedforward_gain_is_one_parameter_that_scales_each_rows_pattern(model):
    """controller.feedforward_gain adds ff.gain (start 1, bounds [0, 2], the configured spread):
    a row's pattern is its gain x the pattern of the same coefficients without it (on top of
    feedforward_scale), gain 0 leaves no pattern in that row, and the layout's other names are
    those of the plain feedforward layout."""
    plain = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_scale=0.5)
    gained = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_scale=0.5, feedforward_gain_std=0.03)
    assert set(gained.names) - set(plain.names) == {"ff.gain"}
    spec = gained.params[gained.index("ff.gain")]
    assert (spec.mean, spec.std, spec.lower, spec.upper) == (1.0, 0.03, 0.0, 2.0)
    assert "ff.gain" not in ReflexLayout.from_model(model, feedforward_gain_std=0.03).names  # no pattern, no gain
    rng = np.random.default_rng(7)
    xp = plain.mean()
    coef = [i for i, n in enumerate(plain.names) if ".ff." in n]
    xp[coef] = rng.uniform(-0.3, 0.3, len(coef))
    xg, _, _ = gained.from_dict(plain.to_dict(xp))
    rows = np.tile(xg, (3, 1))
    rows[:, gained.index("ff.gain")] = [1.0, 0.25, 0.0]
    got = gained.feedforward(rows).at(0.61)
    ref = plain.feedforward(xp).at(0.61)[0]
    np.testing.assert_array_equal(got[0], ref)
    np.testing.assert_allclose(got[1], 0.25 * ref, atol=1e-15)
    assert not got[2].any() and ref.any()


def test_feedforward_gain_config_errors():
    """ff.gain needs a pattern and does not mix with a fade; its spread must be in (0, 1]."""
    cases = [({"controller": {"feedforward_gain": True}}, "controller.feedforward_gain", "feedforward_harmonics > 0"),
             ({"controller": {"feedforward_gain": True, "feedforward_harmonics": 1},
               "optimizer": {"fade_to": 0.0, "fade_below": 10.0}}, "controller.feedforward_gain", "fade_to"),
             ({"controller": {"feedforward_gain": True, "feedforward_harmonics": 1, "feedforward_gain_std": 0.0}},
              "controller.feedforward_gain_std", "> 0")]
    for doc, key, reason in cases:
        with pytest.raises(ConfigError) as info:
            campaign_from_dict({"name": "x", **doc})
        errors = dict(info.value.errors)
        assert key in errors and reason in errors[key], errors
    c = campaign_from_dict({"name": "x", "controller": {"feedforward_gain": True, "feedforward_harmonics": 1}})
    assert layout_from_campaign(c).params[layout_from_campaign(c).index("ff.gain")].std == 0.02


def test_feedforward_gain_keeps_its_own_spread_from_an_init_file(tmp_path):
    """Started from a file, ff.gain takes the file's value but always the configured spread, while
    the other parameters take the file's std x init_std_scale."""
    from reflexctl.optimize import start_point

    c = campaign_from_dict({"name": "x", "controller": {"feedforward_harmonics": 1, "feedforward_gain": True}})
    lay = layout_from_campaign(c)
    x = lay.mean()
    x[lay.index("ff.gain")] = 0.8
    std = lay.std() * 0.01
    path = tmp_path / "init.yaml"
    lay.write_file(path, x, extra={"std": lay.to_dict(std)})
    c2 = campaign_from_dict({"name": "x", "controller": {"feedforward_harmonics": 1, "feedforward_gain": True,
                                                         "feedforward_gain_std": 0.05, "init_file": str(path),
                                                         "init_use": "best", "init_std_scale": 3.0}})
    sp = start_point(c2, lay)
    g = lay.index("ff.gain")
    assert sp.x0[g] == 0.8 and sp.s0[g] == 0.05
    other = lay.index("glut_med.KF")
    assert sp.s0[other] == pytest.approx(3.0 * std[other])


def test_feedforward_gain_prices_the_pattern_through_the_feedforward_term():
    """With ff.gain the feedforward term (and so its weighted cost) follows the gain: half the
    gain, half the mean |pattern|; gain 0 costs what the pure controller with the same gains does."""
    import dataclasses

    c = (_campaign(os.path.join(RESULT, "campaign.yaml")).with_value("controller.feedforward_harmonics", 1)
         .with_value("controller.feedforward_gain", True))
    pure_c = _campaign(os.path.join(RESULT, "campaign.yaml"))
    vals = read_parameter_file(os.path.join(RESULT, "best.yaml"))
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(vals)
    x[lay.index("ff.frequency")] = 1.0
    x[lay.index("glut_med.ff.a1")] = 0.2
    rows = np.tile(x, (3, 1))
    rows[:, lay.index("ff.gain")] = [1.0, 0.5, 0.0]
    short = dataclasses.replace(settings_from_campaign(c), duration=1.0)
    out = _Worker(short, lay).run(rows)
    ff = out["terms"]["feedforward"]
    assert ff[0] > 0 and ff[1] == pytest.approx(0.5 * ff[0], rel=1e-9) and ff[2] == 0.0
    pure_lay = layout_from_campaign(pure_c)
    xp, _, _ = pure_lay.from_dict(vals)
    assert out["cost"][2] == _Worker(short, pure_lay).run(xp[None])["cost"][0]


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
                                                ("feedforward_scale", -0.1, ">= 0"),
                                                ("feedforward_hind_scale", -1.0, ">= 0"),
                                                ("feedforward_fore_scale", "half", "number"),
                                                ("feedforward_reset", 1.5, "<= 1"),
                                                ("feedforward_reset_after", -1.0, ">= 0")])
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
    c["measures"]["weights"].update(periodicity=0.0)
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


HYBRID = os.path.join(ROOT, "experiments", "results", "walk_stand10_fade_s065")  # 2 harmonics, scale 0.65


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
    target = _hybrid_target(tmp_path, "s04_target.yaml", feedforward_scale=0.4)
    out = tmp_path / "s04.yaml"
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


MID_WALK = os.path.join(ROOT, "experiments", "results", "walk_snap_fade53_start")  # rectified, 0.13, from a state


def _mid_walk_target(tmp_path, name, **controller):
    c = _campaign(os.path.join(ROOT, "experiments", "walk_snap_fade53.yaml")).to_dict()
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

    res = os.path.join(ROOT, "experiments", "results", "walk_snap_cfade62_s0075v")  # init.* != 0, from a state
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
    c["measures"]["weights"].update(periodicity=0.0)
    camp = tmp_path / "pure.yaml"
    camp.write_text(yaml.safe_dump(c))
    proc = _clone(tmp_path, RESULT, str(camp), str(tmp_path / "clone.yaml"), "--start", "1", "--end", "2",
                  "--state", str(tmp_path / "state.yaml"))
    assert proc.returncode == 0, proc.stderr
    doc = yaml.safe_load((tmp_path / "clone.yaml").read_text())["parameters"]
    assert doc["init.l_wrist"] == 0.0 and doc["init.forward_speed"] == 0.0
    metrics, _, _ = evaluate_file(str(tmp_path / "clone.yaml"), str(camp), 0.3, record=False)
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


def test_pitch_term_of_a_rollout_is_the_recorded_trunk_pitch_rms():
    """The rollout's pitch term equals the RMS of the recorded trunk pitch about the stand's
    (the committed walk_sup_st20 controller, 1 s, no fall), and a pitch weight prices it."""
    import dataclasses

    c = _campaign(os.path.join(RESULT, "campaign.yaml"))
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(RESULT, "best.yaml")))
    base = dataclasses.replace(settings_from_campaign(c), duration=1.0)
    w = _Worker(base, lay)
    out = w.run(x[None], record=True)
    assert not out["fell"][0]
    rec = out["recordings"][0]
    stand = horse_mjcf.load("17D50M")
    import mujoco

    d = mujoco.MjData(stand)
    mujoco.mj_resetDataKeyframe(stand, d, stand.key("stand").id)
    dev = rec.qpos[:, 2] - d.qpos[2]
    assert 0.0 < out["terms"]["pitch"][0] == pytest.approx(np.sqrt(np.mean(dev**2)), rel=0.02)
    priced = _Worker(dataclasses.replace(base, weights={**base.weights, "pitch": 100.0}), lay).run(x[None])
    assert priced["cost"][0] == pytest.approx(out["cost"][0] + 100.0 * out["terms"]["pitch"][0])


def test_split_term_of_a_rollout_follows_the_recorded_hooves_and_sees_the_forelimb_lock():
    """The rollout's split term equals the log-average left-right hoof velocity difference of
    its recording (the committed walk_sup_st20 controller, 3 s, window from 2 s), and it sees
    session 9's lock: the forelimbs' difference is orders of magnitude below the hind limbs'."""
    import dataclasses

    c = _campaign(os.path.join(RESULT, "campaign.yaml"))
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(RESULT, "best.yaml")))
    base = dataclasses.replace(settings_from_campaign(c), duration=3.0, split_start=2.0, split_floor=1e-7,
                               split_target=0.3)
    out = _Worker(base, lay).run(x[None], record=True)
    assert not out["fell"][0]
    rec = out["recordings"][0]
    rel = rec.hoof_pos[:, :, 0] - rec.com[:, :1]
    v = np.diff(rel, axis=0) / np.diff(rec.time)[:, None]
    inside = rec.time[1:] >= 2.0
    mean_log = {g: np.mean(np.log(np.maximum(np.abs(v[inside, a] - v[inside, b]), 1e-7)))
                for g, (a, b) in (("hind", (0, 3)), ("fore", (1, 2)))}
    span = np.log(0.3) - np.log(1e-7)
    expected = np.mean([np.clip((np.log(0.3) - m) / span, 0, 1) for m in mean_log.values()])
    assert out["terms"]["split"][0] == pytest.approx(expected, abs=1e-6)
    assert mean_log["fore"] < mean_log["hind"] - np.log(100.0)


def test_gain_search_finds_each_candidates_least_walking_gain(model):
    """optimizer.gain_search_*: with a known walking threshold per candidate (it walks at ff.gain
    >= its threshold), the search returns the lowest tested walking gain, within (1 - floor) / 2^n
    above the threshold, with that rollout's result; a candidate that does not walk at gain 1
    keeps its gain-1 result and is not bisected; a walk with its gait term above the tolerance
    counts as not walking."""
    from reflexctl.optimize import gain_search
    from reflexctl.rollout import EvaluationResult

    lay = ReflexLayout.from_model(model, feedforward_harmonics=1, feedforward_gain_std=0.02)
    g = lay.index("ff.gain")
    threshold = np.array([0.3, 0.77, 1.5, 0.0])  # the third never walks (needs 1.5 > 1)
    x = np.tile(lay.mean(), (4, 1))
    x[:, lay.index("glut_med.C0")] = np.arange(4)  # row id
    calls = []

    def evaluate(rows):
        ids = rows[:, lay.index("glut_med.C0")].astype(int)
        gain = rows[:, g]
        calls.append(len(rows))
        walks = gain >= threshold[ids]
        slow = ids == 3  # walks at any gain but too slowly (gait term 0.1)
        return EvaluationResult(cost=10.0 + 100.0 * ~walks + gain, terms={"gait": np.where(slow, 0.1, 0.0)},
                                fell=~walks, time_simulated=np.where(walks, 20.0, 3.0))

    res, rows, rolled = gain_search(evaluate, lay, x, steps=6, floor=0.0, gait_tol=0.005)
    assert calls[0] == 4 and all(c == 2 for c in calls[1:]) and rolled == 4 + 6 * 2
    for i in (0, 1):
        assert threshold[i] <= rows[i, g] <= threshold[i] + 1 / 64
        assert res.cost[i] == pytest.approx(10.0 + rows[i, g]) and not res.fell[i]
    assert rows[2, g] == 1.0 and res.fell[2] and res.cost[2] == pytest.approx(111.0)
    assert rows[3, g] == 1.0 and res.terms["gait"][3] == 0.1
    res2, rows2, _ = gain_search(evaluate, lay, x, steps=4, floor=0.6, gait_tol=0.005)
    assert rows2[0, g] == pytest.approx(0.6 + 0.4 / 16)  # the floor is never tested: the first row reaches its top
    assert 0.77 <= rows2[1, g] <= 0.77 + 0.4 / 16


def test_gain_search_run_stores_the_gain_it_scored(tmp_path):
    """A short optimisation with gain_search_steps: best.yaml holds the candidate at the gain it
    was scored at (replaying it gives the recorded cost), history.csv has best_ff_gain, and the
    evaluations count every bisection rollout; the option needs controller.feedforward_gain."""
    from reflexctl.cli import evaluate_file
    from reflexctl.optimize import Optimization
    from reflexctl.results import read_history

    doc = yaml.safe_load(open(os.path.join(RESULT, "campaign.yaml")))
    doc["controller"].update(feedforward_harmonics=1, feedforward_gain=True, init_file=os.path.join(RESULT, "best.yaml"),
                             free=["*.C0", "ff.frequency"])
    doc["simulation"]["duration"] = 2.5
    doc["measures"]["weights"]["feedforward"] = 100.0
    doc["optimizer"] = {"seed": 3, "population": 4, "max_generations": 2, "gain_search_steps": 3}
    doc["output"] = str(tmp_path)
    c = campaign_from_dict(doc, base_dir=RESULT)
    run = tmp_path / "run"
    st = Optimization(c, run, workers=1, progress=False).run()
    hist = read_history(run / "history.csv")
    assert len(hist) == 2 and all(h["best_ff_gain"] is not None for h in hist)
    assert st["evaluations"] > 2 * 4  # some candidates walked and were bisected
    saved = read_parameter_file(run / "best.yaml")
    gains = [h["best_ff_gain"] for h in hist]
    assert saved["ff.gain"] in gains
    (run / "c.yaml").write_text(c.to_yaml())
    metrics, _, _ = evaluate_file(str(run / "best.yaml"), str(run / "c.yaml"), None, record=False)
    assert metrics["cost"] == pytest.approx(st["best_cost"], rel=1e-12)
    doc["controller"]["feedforward_gain"] = False
    with pytest.raises(ConfigError) as info:
        campaign_from_dict(doc, base_dir=RESULT)
    assert "optimizer.gain_search_steps" in dict(info.value.errors)


# ------------------------------------------------------------------------------ touchdown reset
RESET_START = os.path.join(ROOT, "experiments", "results", "walk_stand10_reset34_start")


def test_reset_layout_adds_the_touchdown_angles_and_checks_its_strength(model):
    """feedforward_reset > 0 adds ff.td_fore and ff.td_hind (the same for left and right limbs in
    touchdown_angles); it needs a pattern and a strength in [0, 1]; the pattern at a clock angle
    is the pattern at the time of that angle."""
    ff = ReflexLayout.from_model(model, feedforward_harmonics=2)
    reset = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_reset=0.5)
    assert reset.size == ff.size + 2 and "ff.td_fore" not in ff.names
    x = reset.mean()
    x[reset.index("ff.td_fore")], x[reset.index("ff.td_hind")] = 2.0, 1.0
    assert reset.touchdown_angles(x[None]).tolist() == [[1.0, 2.0, 2.0, 1.0]]  # LH, LF, RF, RH
    with pytest.raises(ValueError, match="feedforward_reset"):
        ReflexLayout.from_model(model, feedforward_reset=0.5)
    with pytest.raises(ValueError, match="feedforward_reset"):
        ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_reset=1.5)
    rng = np.random.default_rng(1)
    coef = [i for i, n in enumerate(ff.names) if ".ff." in n and n != "ff.frequency"]
    y = ff.mean()
    y[coef] = rng.uniform(-0.3, 0.3, len(coef))
    pat = ff.feedforward(y[None])
    t = 0.37
    np.testing.assert_allclose(pat.at(t), pat.at_angle(2 * np.pi * pat.frequency[:, None] * t + pat.phase[None, :]))
    with pytest.raises(ConfigError) as info:
        campaign_from_dict({"name": "x", "controller": {"feedforward_reset": 0.5}})
    assert "controller.feedforward_reset" in dict(info.value.errors)


def test_reset_restarts_each_limbs_clock_at_its_touchdowns():
    """With no touchdown after feedforward_reset_after the reset controller is the clocked one
    bit for bit; from rfade31's 0.29 walk with the touchdown angles its clock has at its steady
    landings, restarting the clocks at every landing from 2 s keeps the walk within a centimetre
    of the clocked one for 4 s, and restarting them 1.5 rad away does not."""
    c = _campaign(os.path.join(RESET_START, "campaign.yaml")).with_value("simulation.duration", 4.0)
    clocked = c.with_value("controller.feedforward_reset", 0.0)
    values = read_parameter_file(os.path.join(RESET_START, "best.yaml"))

    def com_x(camp, shift=0.0):
        lay = layout_from_campaign(camp)
        v = dict(values)
        if shift:
            v["ff.td_fore"] += shift
            v["ff.td_hind"] += shift
        x, _, _ = lay.from_dict(v)
        r = _Worker(settings_from_campaign(camp), lay).run(x[None], record=True)
        return r["recordings"][0].com[:, 0], r["cost"][0]

    ref, ref_cost = com_x(clocked)
    late, late_cost = com_x(c.with_value("controller.feedforward_reset_after", 10.0))
    assert late_cost == ref_cost and np.array_equal(late, ref)
    same, _ = com_x(c)
    moved, _ = com_x(c, shift=1.5)
    n = min(len(ref), len(same), len(moved))
    assert np.abs(same[:n] - ref[:n]).max() < 0.01
    assert np.abs(moved[:n] - ref[:n]).max() > 0.01


@pytest.mark.parametrize("start, field", [
    (os.path.join(ROOT, "experiments", "results", "walk_stand10_reset34_start"), "controller.feedforward_reset"),
    (os.path.join(ROOT, "experiments", "results", "walk_stand10_pll38_start"), "controller.feedforward_pll")])
def test_tools_that_read_the_pattern_by_time_refuse_a_body_timed_pattern(start, field, tool_refuses):
    """tools/scale_switch.py and tools/clone_reflexes.py read the pattern by time, which a
    touchdown-reset or hoof-timed (PLL) pattern is not: they refuse it (exit 2 / ValueError)
    naming the field."""
    tool_refuses("scale_switch", [start, "--at", "1", "--scales", "0.2", "--duration", "2"], field)
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    try:
        import clone_reflexes
    finally:
        sys.path.pop(0)
    lay = layout_from_campaign(_campaign(os.path.join(start, "campaign.yaml")))
    with pytest.raises(ValueError, match=field):
        clone_reflexes.pattern_at(lay, lay.mean(), np.array([0.0, 0.1]))


# ------------------------------------------------------------------------------ hoof-phase loop (PLL)
PLL_START = os.path.join(ROOT, "experiments", "results", "walk_stand10_pll38_start")
CLOCKED_WALK = os.path.join(ROOT, "experiments", "results", "walk_stand10_rfade31_s0285")


def test_pll_layout_adds_the_hoof_phase_parameters_and_checks_its_options(model):
    """feedforward_pll > 0 adds ff.pll_x_fore / _hind (m) and ff.pll_phase_fore / _hind (rad), the
    same for left and right limbs; it needs a pattern, cannot be combined with the touchdown reset,
    and a bad gain is named by the campaign loader."""
    ff = ReflexLayout.from_model(model, feedforward_harmonics=2)
    pll = ReflexLayout.from_model(model, feedforward_harmonics=2, feedforward_pll=1.0)
    assert pll.size == ff.size + 4 and "ff.pll_x_fore" not in ff.names
    x = pll.mean()
    x[pll.index("ff.pll_x_fore")], x[pll.index("ff.pll_x_hind")] = 0.3, -0.4
    x[pll.index("ff.pll_phase_fore")], x[pll.index("ff.pll_phase_hind")] = 2.0, 1.0
    centre, shift = pll.pll_parameters(x[None])
    assert centre.tolist() == [[-0.4, 0.3, 0.3, -0.4]] and shift.tolist() == [[1.0, 2.0, 2.0, 1.0]]  # LH LF RF RH
    for kw, match in (({"feedforward_pll": 1.0}, "feedforward_pll needs"),
                      ({"feedforward_harmonics": 2, "feedforward_pll": 1.0, "feedforward_reset": 0.5}, "use one"),
                      ({"feedforward_harmonics": 2, "feedforward_pll": -1.0}, ">= 0")):
        with pytest.raises(ValueError, match=match):
            ReflexLayout.from_model(model, **kw)
    for ctrl, field in (({"feedforward_pll": 1.0}, "controller.feedforward_pll"),
                        ({"feedforward_harmonics": 2, "feedforward_pll": 1.0, "feedforward_reset": 1.0},
                         "controller.feedforward_pll"),
                        ({"feedforward_harmonics": 2, "feedforward_pll": -0.5}, "controller.feedforward_pll")):
        with pytest.raises(ConfigError) as info:
            campaign_from_dict({"name": "x", "controller": ctrl})
        assert field in dict(info.value.errors)


def test_pll_is_the_clocked_walk_until_it_starts_and_then_times_the_pattern_by_the_hooves():
    """Before feedforward_pll_after the loop leaves the clocks alone: bit for bit the clocked walk
    (and for the whole run when it starts after the end). Once on, a loop whose hoof-phase offsets
    are calibrated on the walk (tools/pll_calibrate.py) stays within a few cm of the clocked walk
    for 1.5 s, one with the offsets 1.5 rad off pulls the pattern away and leaves it."""
    c = _campaign(os.path.join(PLL_START, "campaign.yaml")).with_value("simulation.duration", 3.5)
    values = read_parameter_file(os.path.join(PLL_START, "best.yaml"))

    def run(camp, shift=0.0):
        lay = layout_from_campaign(camp)
        v = dict(values)
        v["ff.pll_phase_fore"] += shift
        v["ff.pll_phase_hind"] += shift
        x, _, _ = lay.from_dict(v)
        r = _Worker(settings_from_campaign(camp), lay).run(x[None], record=True)
        return r["recordings"][0]

    clocked = run(c.with_value("controller.feedforward_pll", 0.0))
    never = run(c.with_value("controller.feedforward_pll_after", 10.0))
    assert np.array_equal(never.qpos, clocked.qpos)
    fast = c.with_value("controller.feedforward_pll", 5.0)
    same, off = run(fast), run(fast, shift=1.5)
    t = clocked.time
    n = min(len(t), len(same.time), len(off.time))
    before = t[:n] < 2.0
    for r in (same, off):
        assert np.array_equal(r.qpos[:n][before], clocked.qpos[:n][before])
    window = (t[:n] >= 2.0) & (t[:n] <= 3.5)
    d_same = np.abs(same.com[:n, 0] - clocked.com[:n, 0])[window].max()
    d_off = np.abs(off.com[:n, 0] - clocked.com[:n, 0])[window].max()
    assert d_same < 0.05 and d_off > 3 * d_same, (d_same, d_off)


def test_pll_calibrate_finds_the_hoof_phase_of_the_clocked_walk(tmp_path, tool_refuses):
    """tools/pll_calibrate.py on rfade31's 0.29 walk: the forelimb hooves move about a centre ahead
    of the COM and the hind ones behind it, and with the calibrated offsets the hoof phase follows
    the clock angle to within ~0.5 rad rms (a skewed stride: slow stance, fast swing); OUT replays
    under the PLL campaign. A source without a clock, or a campaign without the loop, exits 2 and
    writes nothing."""
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    try:
        import pll_calibrate
    finally:
        sys.path.pop(0)
    src = _campaign(os.path.join(CLOCKED_WALK, "campaign.yaml"))
    pll_c = _campaign(os.path.join(PLL_START, "campaign.yaml")).with_value("simulation.duration", 4.0)
    lay, xp, std, s = pll_calibrate.calibrate(src, os.path.join(CLOCKED_WALK, "best.yaml"), pll_c)
    v = s["values"]
    assert v["ff.pll_x_fore"] > 0.1 and v["ff.pll_x_hind"] < -0.1
    assert all(0.05 < d < 0.7 for d in s["deviation"].values()), s["deviation"]
    assert set(std) >= set(v) and lay.feedforward_pll > 0
    out = tmp_path / "p.yaml"
    cases = [([os.path.join(ROOT, "experiments", "results", "walk_sup_st20"), str(out), "--pll-campaign",
               os.path.join(PLL_START, "campaign.yaml")], "controller.feedforward_harmonics"),
             ([CLOCKED_WALK, str(out), "--pll-campaign", os.path.join(CLOCKED_WALK, "campaign.yaml")],
              "controller.feedforward_pll")]
    for args, name in cases:
        tool_refuses("pll_calibrate", args, name, out)
