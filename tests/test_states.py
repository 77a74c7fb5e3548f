"""``reflexctl save-state`` and reflexctl.states: a replay's state at time T as a state file that
simulation.initial_state.state_file starts another rollout from."""

import os

import horse_mjcf
import numpy as np
import pytest
import yaml

from reflexctl.cli import main
from reflexctl.controllers import read_state_file
from reflexctl.runfolder import evaluate_file, load_campaign_file
from reflexctl.states import pattern_periods, state_at, write_state_file

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "experiments", "results")
STAND = os.path.join(RESULTS, "stand_upright")
WALK = os.path.join(RESULTS, "walk_track87")
HYBRID = os.path.join(RESULTS, "walk_stand20_cfade17_s042")


def _stand_recording(duration=0.6):
    c = load_campaign_file(os.path.join(STAND, "campaign.yaml"))
    return evaluate_file(os.path.join(STAND, "best.yaml"), c, duration)[1]


def _from_state(campaign, state_file, duration):
    """The campaign started from a state file (and nothing else of its initial_state section)."""
    return (campaign.with_value("simulation.initial_state", {"state_file": str(state_file)})
            .with_value("simulation.duration", duration))


def _without_init_deltas(params, tmp_path):
    """The parameter file with its init.* deltas 0: from a state file, the state is the whole start."""
    doc = yaml.safe_load(open(params))
    doc["parameters"] = {k: (0.0 if k.startswith("init.") else v) for k, v in doc["parameters"].items()}
    path = tmp_path / "no_init.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def test_state_at_takes_the_last_sample_at_or_before_t():
    rec = _stand_recording()
    model = horse_mjcf.load(rec.variant)
    i = int(np.searchsorted(rec.time, 0.3 + 1e-9) - 1)
    st = state_at(rec, model, 0.3 + 0.002)  # between two samples: the earlier one
    assert st["time"] == pytest.approx(rec.time[i]) and rec.time[i] <= 0.302 < rec.time[i + 1]
    x = model.joint("root_x")
    assert st["qpos"]["root_x"] == 0.0 and rec.qpos[i, x.qposadr[0]] != 0.0
    for j in range(model.njnt):
        name = model.joint(j).name
        if name != "root_x":
            assert st["qpos"][name] == rec.qpos[i, model.jnt_qposadr[j]]
        assert st["qvel"][name] == rec.qvel[i, model.jnt_dofadr[j]]
    assert list(st["act"]) == rec.muscle_names and list(st["act"].values()) == list(np.clip(rec.activation[i], 0, 1))
    with pytest.raises(ValueError, match="no recorded sample"):
        state_at(rec, model, rec.time[0] / 2)


def test_write_state_file_round_trips_through_the_state_reader(tmp_path):
    rec = _stand_recording(0.3)
    model = horse_mjcf.load(rec.variant)
    st = state_at(rec, model, 0.2)
    path = write_state_file(tmp_path / "s.yaml", st, {"parameters": "p.yaml"})
    qpos, qvel, act = read_state_file(path, model)
    i = int(np.searchsorted(rec.time, 0.2 + 1e-9) - 1)
    expect = rec.qpos[i].copy()
    expect[model.joint("root_x").qposadr[0]] = 0.0
    assert np.array_equal(qpos, expect) and np.array_equal(qvel, rec.qvel[i]) and np.array_equal(act, rec.activation[i])
    assert yaml.safe_load(path.read_text())["source"] == {"parameters": "p.yaml", "time": st["time"]}


def test_save_state_of_the_stand_starts_a_campaign_where_the_rollout_was(tmp_path, capsys):
    """The state at 0.5 s, started from: its first control step lands where the original's next one
    did (the delayed sensors' prefilled histories are the only difference)."""
    out = tmp_path / "state.yaml"
    assert main(["save-state", STAND, "--time", "0.5", "--out", str(out)]) == 0
    assert capsys.readouterr().out.startswith(f"wrote {out} (t = 0.500 s)")
    doc = yaml.safe_load(out.read_text())
    assert doc["source"]["parameters"] == os.path.join(STAND, "best.yaml")
    assert doc["source"]["campaign"] == os.path.join(STAND, "campaign.yaml")
    rec = _stand_recording()
    i = int(np.argmin(np.abs(rec.time - 0.5)))
    assert np.abs(rec.qvel[i]).max() > 1e-4  # a moving state, not 'stand' at rest
    c = _from_state(load_campaign_file(os.path.join(STAND, "campaign.yaml")), out, 0.1)
    after = evaluate_file(os.path.join(STAND, "best.yaml"), c)[1]
    x = horse_mjcf.load(rec.variant).joint("root_x").qposadr[0]
    moved = rec.qpos[i + 1] - rec.qpos[i]
    assert after.qpos[0, x] == pytest.approx(moved[x], abs=1e-6)
    keep = np.arange(rec.qpos.shape[1]) != x
    assert np.abs(after.qpos[0, keep] - rec.qpos[i + 1, keep]).max() < 1e-5
    assert np.abs(after.qvel[0] - rec.qvel[i + 1]).max() < 1e-3
    assert np.abs(after.activation[0] - rec.activation[i + 1]).max() < 1e-3


def test_a_state_saved_in_mid_walk_carries_its_activations_and_the_walk_goes_on(tmp_path):
    """walk_track87 saved at 2 s: from that state it walks on as the original did (alive 2 s, the
    COM within 5 cm of the original's travel); without its activations the horse falls within 1 s."""
    state = tmp_path / "state.yaml"
    assert main(["save-state", WALK, "--time", "2", "--out", str(state)]) == 0
    doc = yaml.safe_load(state.read_text())
    assert len(doc["act"]) == 50 and 0.0 <= min(doc["act"].values()) and max(doc["act"].values()) <= 1.0
    no_act = tmp_path / "no_act.yaml"
    no_act.write_text(yaml.safe_dump({k: v for k, v in doc.items() if k != "act"}))
    params = os.path.join(WALK, "best.yaml")
    c = load_campaign_file(os.path.join(WALK, "campaign.yaml"))
    orig = evaluate_file(params, c, 4.0)[1]
    travel = orig.com[-1, 0] - orig.com[np.argmin(np.abs(orig.time - 2.0)), 0]
    zeroed = _without_init_deltas(params, tmp_path)
    m, w, _ = evaluate_file(zeroed, _from_state(c, state, 2.0))
    assert not m["fell"] and abs((w.com[-1, 0] - w.com[0, 0]) - travel) < 0.05
    m, _, _ = evaluate_file(zeroed, _from_state(c, no_act, 2.0), record=False)
    assert m["fell"] and m["time_simulated"] < 1.0


def test_a_hybrids_state_reports_its_pattern_clock(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(HYBRID, "campaign.yaml")))
    doc["controller"].pop("init_file", None)  # a replay does not need the run's init file
    camp = tmp_path / "hybrid.yaml"
    camp.write_text(yaml.safe_dump(doc))
    params = os.path.join(HYBRID, "best.yaml")
    assert main(["save-state", params, "--campaign", str(camp), "--time", "1", "--out", str(tmp_path / "s.yaml")]) == 0
    periods = pattern_periods(params, 1.0)
    assert periods > 0 and f"pattern clock at {periods:.4f} periods" in capsys.readouterr().out
    assert pattern_periods(os.path.join(WALK, "best.yaml"), 1.0) is None


def _limp(tmp_path):
    """The stand's parameter file with every value 0: it falls within a fraction of a second."""
    doc = yaml.safe_load(open(os.path.join(STAND, "best.yaml")))
    doc["parameters"] = {k: 0.0 for k in doc["parameters"]}
    path = tmp_path / "limp.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def test_a_rollout_that_falls_before_t_writes_nothing(tmp_path, capsys):
    out = tmp_path / "late.yaml"
    code = main(["save-state", _limp(tmp_path), "--campaign", os.path.join(STAND, "campaign.yaml"), "--time", "1",
                 "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "falls at" in err and "before 1 s" in err and len(err.strip().splitlines()) == 1
    assert not out.exists() and os.listdir(tmp_path) == ["limp.yaml"]


@pytest.mark.parametrize("args, flag", [(["--time", "0"], "--time"), (["--time", "-1"], "--time"),
                                        (["--time", "x"], "--time"), ([], "--time"),
                                        (["--time", "1", "--out", "{tmp}/no/such/s.yaml"], "--out"),
                                        (["--time", "1", "--out", "{tmp}"], "--out")])
def test_bad_flags_exit_2_with_one_line_and_write_nothing(tmp_path, args, flag, capsys):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "--out" not in args:
        args += ["--out", str(tmp_path / "s.yaml")]
    with pytest.raises(SystemExit) as exc:
        main(["save-state", STAND, *args])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and flag in err and len(err.strip().splitlines()) == 1
    assert os.listdir(tmp_path) == []


def test_bad_targets_exit_2_naming_the_file(tmp_path, capsys):
    out = tmp_path / "s.yaml"
    assert main(["save-state", str(tmp_path / "nope.yaml"), "--time", "1", "--out", str(out)]) == 2
    assert "nope.yaml" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("parameters: {vasti.C0: high}\n")
    assert main(["save-state", str(bad), "--time", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "vasti.C0" in err and not out.exists()
