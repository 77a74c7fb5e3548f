"""The feedforward option (NOT the study's controller): layout, pattern, scale and its cost term."""

import os

import numpy as np
import pytest

import horse_mjcf
from reflexctl.config import ConfigError, campaign_from_dict, load_campaign
from reflexctl.controllers import (ReflexLayout, excitation, feedforward_pattern, is_pure, layout_from_campaign,
                                   read_parameter_file)
from reflexctl.engine import BatchRollout

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "experiments", "results")
RESULT = os.path.join(RESULTS, "walk_track87")  # the pure gait: from a mid-walk state, init.* != 0


def _result_campaign(duration=None):
    """The pure gait's campaign, shortened to ``duration`` s."""
    c = load_campaign(os.path.join(RESULT, "campaign.yaml"))
    return c if duration is None else c.with_value("simulation.duration", duration)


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
    pat = feedforward_pattern(ff, x)
    period = 1 / 0.8
    left = [i for i, m in enumerate(ff.muscle_names) if m.startswith("l_")]
    right = [ff.muscle_names.index("r_" + ff.muscle_names[i][2:]) for i in left]
    for t in (0.0, 0.37, 1.1):
        np.testing.assert_allclose(pat.at(t + period), pat.at(t), atol=1e-12)
        np.testing.assert_allclose(pat.at(t + period / 2)[:, left], pat.at(t)[:, right], atol=1e-12)
    assert np.abs(pat.at(0.2)).max() > 0.05
    a = ff.mean()
    M = len(ff.muscle_names)
    F, L = rng.uniform(0, 1, (1, M)), rng.uniform(0.8, 1.2, (1, M))
    zero = feedforward_pattern(ff, a).at(0.5)
    assert np.all(zero == 0.0)
    xp, _, _ = pure.from_dict(ff.to_dict(a))
    np.testing.assert_array_equal(excitation(ff.gains(a), F, L, zero), excitation(pure.gains(xp), F, L))
    assert feedforward_pattern(pure, pure.mean()) is None


def test_feedforward_rollout_with_zero_pattern_is_the_pure_rollout():
    """A rollout with the option on and all coefficients 0 costs exactly what the pure one does;
    a nonzero pattern changes it."""
    c = _result_campaign(1.0)
    vals = read_parameter_file(os.path.join(RESULT, "best.yaml"))
    costs = []
    for k in (0, 1):
        ck = c.with_value("controller.feedforward_harmonics", k)
        lay = layout_from_campaign(ck)
        x, _, _ = lay.from_dict(vals)
        w = BatchRollout(ck, lay)
        costs.append(w.run(x[None])["cost"][0])
        if k:
            x[lay.index("glut_med.ff.a1")] = 0.3
            moved = w.run(x[None])["cost"][0]
    assert costs[0] == costs[1]
    assert moved != costs[1]


def test_feedforward_scale_fades_the_pattern_to_the_pure_controller():
    """controller.feedforward_scale multiplies the pattern; at 0 a rollout with nonzero
    coefficients costs exactly what the pure controller with the same gains does."""
    c = _result_campaign(1.0)
    vals = read_parameter_file(os.path.join(RESULT, "best.yaml"))
    pure_lay = layout_from_campaign(c)
    xp, _, _ = pure_lay.from_dict(vals)
    pure_cost = BatchRollout(c, pure_lay).run(xp[None])["cost"][0]
    costs, pats = [], []
    for scale in (1.0, 0.5, 0.0):
        ck = c.with_value("controller.feedforward_harmonics", 1).with_value("controller.feedforward_scale", scale)
        lay = layout_from_campaign(ck)
        x, _, _ = lay.from_dict(vals)
        x[lay.index("ff.frequency")] = 1.0
        x[[i for i, n in enumerate(lay.names) if n.endswith(".ff.a1")]] = 0.2
        pats.append(feedforward_pattern(lay, x))
        costs.append(BatchRollout(ck, lay).run(x[None])["cost"][0])
        assert is_pure(lay) == (scale == 0.0)
    np.testing.assert_allclose(pats[1].at(0.3), 0.5 * pats[0].at(0.3), atol=1e-15)
    assert pats[2] is None and costs[2] == pure_cost and costs[0] != pure_cost


def test_feedforward_term_is_the_mean_pattern_size():
    """The feedforward cost term is the mean |pattern| over muscles and the time alive: 0 for
    zero coefficients; one cosine of amplitude a on 2 of 50 muscles over whole periods gives
    a x 2/50 x 2/pi."""
    c = _result_campaign(2.0).with_value("controller.feedforward_harmonics", 1)
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(RESULT, "best.yaml")))
    w = BatchRollout(c, lay)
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


