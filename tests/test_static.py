"""Static optimisation of standing: the activations really balance the standing loads."""

import numpy as np

import horse_mjcf
from conftest import make_campaign
from reflexctl.controllers import ReflexLayout
from reflexctl.engine import LocalEvaluator
from reflexctl.static import standing_activations


def test_static_activations_balance_and_hold_longer_than_nothing():
    model = horse_mjcf.load("17D50M")
    act, residual = standing_activations(model)
    assert np.all((act >= 0) & (act <= 1))
    assert np.abs(residual).max() < 1.0  # N m, every limb joint in balance
    names = [model.actuator(i).name for i in range(model.nu)]
    np.testing.assert_allclose(act[: model.nu // 2], act[model.nu // 2:], atol=1e-6)  # left == right
    # the elbow must be held actively, by both triceps groups
    assert act[names.index("l_triceps_short")] > 0.1 and act[names.index("l_triceps_long")] > 0.1
    layout = ReflexLayout.from_model(model, optimize_initial_state=False)
    held = np.zeros(layout.size)
    for i, n in enumerate(layout.names):
        if n.endswith(".C0"):
            held[i] = act[names.index("l_" + n[:-3])]
    campaign = make_campaign(simulation={"duration": 1.5}, measures={"target_speed": 0.0, "speed_tolerance": 0.1})
    with LocalEvaluator(campaign, layout, workers=1) as ev:
        res = ev.evaluate(np.stack([np.zeros(layout.size), held]))
    assert res.time_simulated[1] > 3 * res.time_simulated[0]
