"""Behavioural cloning of a controller's excitations into the study's constant gains."""

from pathlib import Path

import numpy as np
import pytest

from conftest import falling_gait
from reflexctl.config import ConfigError, load_campaign
from reflexctl.controllers import layout_from_campaign, read_parameter_file
from reflexctl.engine import BatchRollout
from reflexctl.optimize import start_point
from reflexctl.optimize.clone import fit_gains

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"
GAIT = RESULTS / "walk_track87"


def test_cloning_a_pure_controller_reproduces_its_own_excitations():
    c = load_campaign(GAIT / "campaign.yaml").with_value("simulation.duration", 2.0)
    layout = layout_from_campaign(c)
    x, _, _ = layout.from_dict(read_parameter_file(GAIT / "best.yaml"))
    out = BatchRollout(c, layout).run(x[None], return_signals=True)
    F, L, u = out["F"][0, 100:], out["L"][0, 100:], out["ctrl"][0, 100:]
    gains = np.array([not n.startswith("init.") for n in layout.names])
    far = np.where(gains, layout.clip(x + 0.5 * layout.std()), x)  # a ridge target away from the truth
    fit = fit_gains(layout, F, L, u, far, ridge=1e-9)
    assert np.median(fit.r2) > 0.999
    again = BatchRollout(c, layout).run(fit.theta[None], return_signals=True)
    # the first 0.5 s of the clone's own rollout follows the original's excitations closely
    assert np.abs(again["ctrl"][0, :100] - out["ctrl"][0, :100]).mean() < 0.03  # a muscle silent all window is left free


def test_a_campaign_cloned_from_the_teacher_starts_from_the_fit_and_says_so():
    c = load_campaign(RESULTS.parent / "gait_pipeline" / "track_w05.yaml")
    c = c.with_value("controller.clone_from.end", 6.0)
    sp = start_point(c, layout_from_campaign(c))
    assert any("gains cloned from its excitations over 4.5-6 s" in n for n in sp.notes)
    teacher, _, _ = layout_from_campaign(c).from_dict(read_parameter_file(RESULTS / "walk_stand20_cfade17_s042" /
                                                                          "best.yaml"))
    assert not np.array_equal(sp.x0, teacher)  # the fit moved the teacher's own reflex gains


def test_a_reference_that_falls_before_the_window_ends_is_refused(tmp_path):
    falling = falling_gait(tmp_path)  # falls within about 1 s
    c = load_campaign(RESULTS.parent / "gait_pipeline" / "track_w05.yaml")
    c = c.with_value("controller.clone_from", {"reference": str(falling), "start": 0.2, "end": 5.0})
    with pytest.raises(ConfigError) as err:
        start_point(c, layout_from_campaign(c))
    assert err.value.errors[0][0] == "controller.clone_from.end" and "falls at" in str(err.value)
