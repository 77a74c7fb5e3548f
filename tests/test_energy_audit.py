"""``reflexctl energy``: the audit's metabolic terms add up to the rollout's MCOT, work and
co-contraction are physically bounded, and bad flags exit 2."""

import json
import os

import pytest

from reflexctl.cli import main
from reflexctl.energy_audit import energy_audit
from reflexctl.runfolder import load_campaign_file

WALK = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "experiments", "results",
                    "walk_track87")


@pytest.fixture(scope="module")
def audit():
    c = load_campaign_file(os.path.join(WALK, "campaign.yaml"))
    return energy_audit(c, os.path.join(WALK, "best.yaml"), duration=1.0)


def test_terms_add_up_to_the_rollouts_mcot(audit):
    met = audit["metabolic"]
    assert met["total"] == pytest.approx(sum(v for k, v in met.items() if k != "total"))
    assert all(v >= 0 for v in met.values())
    # recomputed at the recorded (post-step) states: within 1 % of the engine's figure
    assert met["total"] == pytest.approx(audit["mcot_rollout"], rel=0.01)
    assert met["basal"] == pytest.approx(1.51 * audit["duration"] / audit["distance"], rel=1e-9)


def test_work_and_cocontraction_are_bounded(audit):
    mw = audit["muscle_work"]
    assert mw["positive"] > 0 > mw["negative"]
    # the metabolic work term counts active force only; total positive work includes the passive part
    assert audit["metabolic"]["work"] <= mw["positive"] * (1 + 1e-9)
    assert sum(r["positive_work"] for r in audit["muscles"]) == pytest.approx(mw["positive"])
    assert sum(r["metabolic"] for r in audit["limbs"]) == pytest.approx(
        audit["metabolic"]["total"] - audit["metabolic"]["basal"])
    names = {r["joint"] for r in audit["joints"]}
    assert {"shoulder", "elbow", "wrist", "hip", "knee", "ankle"} <= names
    for r in audit["joints"]:
        assert 0.0 <= r["cocontraction"] <= 1.0
        assert 0.0 <= r["at_rigid_stop_fraction"] <= r["beyond_range_fraction"] + 1e-12 <= 1.0 + 1e-12
        assert r["limit_positive_work"] >= 0 >= r["limit_negative_work"]
    assert all(0.0 <= r["mean_activation"] <= 1.0 for r in audit["muscles"])


def test_held_muscles_are_those_at_half_activation_or_more(audit):
    held = audit["held"]
    expect = [r["muscle"] for r in audit["muscles"] if r["mean_activation"] >= held["threshold"]]
    assert held["muscles"] == expect and expect  # the published walk holds some muscles
    cost = sum(r["metabolic"] for r in audit["muscles"] if r["muscle"] in expect)
    assert held["metabolic"] == pytest.approx(cost) and held["share"] == pytest.approx(cost / audit["metabolic"]["total"])


def test_energy_cli_json(capsys):
    assert main(["energy", WALK, "--duration", "0.6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["duration"] == pytest.approx(0.6) and len(out["muscles"]) == 25


@pytest.mark.parametrize("argv, message", [(["--duration", "-1"], "--duration"), (["--top", "0"], "--top")])
def test_bad_energy_flags_exit_2(argv, message, capsys):
    with pytest.raises(SystemExit) as e:
        main(["energy", WALK, *argv])
    assert e.value.code == 2 and message in capsys.readouterr().err
