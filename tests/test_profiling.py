"""``reflexctl profile``: the stage timers add up, the loop split names where the time goes,
the timer callback is removed afterwards, and bad flags exit 2."""

import json

import mujoco
import pytest

from reflexctl.cli import main


@pytest.fixture(scope="module")
def prof():
    from reflexctl.profiling import profile

    return profile(None, duration=0.2, population=2, workers=(1,))


def test_stage_timers_nest_and_the_callback_is_removed(prof):
    ph = prof["physics"]
    st = {r["stage"]: r["us_per_step"] for r in ph["stages"]}
    assert ph["steps"] == 200 and ph["step_us_bare"] > 0
    assert st["step"] >= st["forward"] >= st["position"] > 0
    parts = sum(v for k, v in st.items() if k.startswith("  "))
    assert parts <= st["position"] * 1.001
    assert st["acceleration (rest of forward)"] == pytest.approx(
        st["forward"] - st["position"] - st["velocity"] - st["actuation"])
    assert mujoco.get_mjcb_time() is None
    fns = {r["function"]: r["us_per_call"] for r in prof["position_functions"]}
    assert set(fns) >= {"mj_kinematics", "mj_tendon", "mj_collision"} and min(fns.values()) > 0


def test_loop_split_covers_the_run_and_names_physics(prof):
    lp = prof["loop"]
    cats = {r["category"]: r["share"] for r in lp["categories"]}
    assert "physics (Batch.step)" in cats and "controller" in cats and "measures" in cats
    assert sum(cats.values()) == pytest.approx(1.0, abs=0.02)
    assert lp["ratio"] == pytest.approx(lp["closed_s"] / lp["bare_s"])
    assert [r["workers"] for r in prof["workers"]] == [1]
    assert any("LocalEvaluator, 1 worker" in r["what"] for r in prof["fixed_costs"])


def test_profile_cli_prints_json(capsys):
    assert main(["profile", "--duration", "0.1", "--population", "1", "--workers", "1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["population"] == 1 and out["physics"]["steps"] == 100


@pytest.mark.parametrize("argv, message", [(["--workers", "0"], "--workers"), (["--duration", "0"], "--duration"),
                                           (["--population", "0"], "--population"),
                                           (["no/such/run"], "does not exist")])
def test_bad_profile_flags_exit_2(argv, message, capsys):
    with pytest.raises(SystemExit) as e:
        main(["profile", *argv])
    assert e.value.code == 2 and message in capsys.readouterr().err


def test_wrap_engagement_finds_the_knee_extensors_always_wrapped_and_counts_every_cylinder():
    """Over the published walk, the vasti always wrap on their knee cylinder (the patella's
    path); every cylinder of the model is listed once; fractions are in [0, 1]."""
    import os

    from reflexctl.profiling import wraps_view

    walk = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "experiments", "results",
                        "walk_track87")
    w = wraps_view(walk, duration=0.6, samples=200)
    rows = {(r["tendon"], r["wrap"]): r for r in w["wraps"]}
    assert len(rows) == len(w["wraps"]) == 80
    assert rows[("l_vasti", "l_vasti_knee_wrap")]["replay"] == 1.0
    assert all(0.0 <= r["replay"] <= 1.0 and 0.0 <= r["ranges"] <= 1.0 for r in w["wraps"])
    assert 0 < w["never_in_ranges"] < len(rows)
