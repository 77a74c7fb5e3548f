"""Diagnostic tools under tools/ that write files (not the rendering ones: test_render.py)."""

import csv
import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from reflexctl.cli import _campaign
from reflexctl.optimize import layout_from_campaign, settings_from_campaign
from reflexctl.reflex import excitation, read_parameter_file
from reflexctl.rollout import _Worker, build_model

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXPERIMENTS = os.path.join(ROOT, "experiments")


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, os.path.join(ROOT, "tools", f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _committed_worker(result: str, duration: float):
    """(campaign with ``duration``, layout, rollout worker, parameter vector) of a committed result."""
    folder = os.path.join(EXPERIMENTS, "results", result)
    c = _campaign(os.path.join(folder, "campaign.yaml")).with_value("simulation.duration", duration)
    lay = layout_from_campaign(c)
    x, _, _ = lay.from_dict(read_parameter_file(os.path.join(folder, "best.yaml")))
    return c, lay, _Worker(settings_from_campaign(c), lay), x


SEED_BASE = os.path.join(EXPERIMENTS, "results", "stand_upright", "best.yaml")
SEED_CAMPAIGN = os.path.join(EXPERIMENTS, "stand_upright.yaml")


def _run_force_feedback_seed(out, *args):
    """Run tools/force_feedback_seed.py on the upright stand; (CompletedProcess, layout,
    worker, base vector, seed vector or None)."""
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "force_feedback_seed.py"), SEED_BASE,
                           "--campaign", SEED_CAMPAIGN, *args, "--out", str(out)],
                          capture_output=True, text=True, timeout=120)
    c = _campaign(SEED_CAMPAIGN)
    layout = layout_from_campaign(c)
    worker = _Worker(settings_from_campaign(c), layout)
    before, _, _ = layout.from_dict(read_parameter_file(SEED_BASE))
    after = layout.from_dict(read_parameter_file(out))[0] if proc.returncode == 0 else None
    return proc, layout, worker, before, after


def test_force_feedback_seed_keeps_the_standing_excitation(tmp_path):
    """KF is set as asked and C0 moves so that the base's standing excitation u* (a fixed point
    u* = C0 + KF F(u*) + KL L in 'stand') is a fixed point of the seed too."""
    out = tmp_path / "seed.yaml"
    # KF 0.4 keeps both C0 inside [0, 1] with the session-5 stand (0.8 would clip the triceps')
    proc, layout, worker, before, after = _run_force_feedback_seed(out, "--kf", "0.4", "--muscles", "vasti",
                                                                   "triceps_short")
    assert proc.returncode == 0, proc.stderr
    assert "clipped" not in proc.stdout, proc.stdout
    for m in ("vasti", "triceps_short"):
        assert after[layout.index(f"{m}.KF")] == 0.4
        assert after[layout.index(f"{m}.C0")] < before[layout.index(f"{m}.C0")]
    changed = np.flatnonzero(after != before)
    assert sorted(layout.names[i] for i in changed) == sorted(
        f"{m}.{k}" for m in ("vasti", "triceps_short") for k in ("C0", "KF"))
    u_star, F, L, change = _tool("force_feedback_seed").standing_fixed_point(worker, layout, before)
    assert change < 1e-9
    assert u_star.max() > 0.3  # a real standing excitation, not all zero
    vasti = [i for i in range(worker.model.nu) if worker.model.actuator(i).name.endswith("_vasti")]
    assert F[vasti].min() > 0.1
    u_seed = excitation(layout.gains(after[None]), F[None], L[None])[0]
    assert np.abs(u_seed - u_star).max() < 1e-9
    assert yaml.safe_load(out.read_text())["std"]["vasti.KF"] == 0.3


def test_saved_state_starts_a_campaign_where_the_rollout_was(tmp_path):
    """tools/save_state.py writes the state at t; a campaign with that state file (and zero
    init.* deltas) starts in exactly that posture and velocity, root_x moved to 0."""
    import mujoco

    from reflexctl.config import campaign_from_dict
    from reflexctl.cli import evaluate_file

    run = os.path.join(EXPERIMENTS, "results", "stand_upright")
    out = tmp_path / "state.yaml"
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "save_state.py"), run, "--time", "0.5",
                           "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    _, rec, _ = evaluate_file(os.path.join(run, "best.yaml"), os.path.join(run, "campaign.yaml"), 0.6)
    i = int(np.argmin(np.abs(rec.time - 0.5)))
    c = campaign_from_dict({"name": "from_state", "simulation": {"initial_state": {"state_file": str(out)}},
                            "controller": {"optimize_initial_state": False}})
    layout = layout_from_campaign(c)
    worker = _Worker(settings_from_campaign(c), layout)
    st = worker.initial_state(layout.mean())
    m = worker.model
    x_adr = m.jnt_qposadr[m.joint("root_x").id]
    expect = rec.qpos[i].copy()
    expect[x_adr] = 0.0
    assert np.allclose(st["qpos"], expect, atol=1e-12) and np.allclose(st["qvel"], rec.qvel[i], atol=1e-12)
    assert np.abs(rec.qvel[i]).max() > 1e-4  # a real (moving) state, not 'stand' at rest
    assert np.allclose(st["act"], rec.activation[i], atol=1e-12)  # and the muscles as they were
    # a fall before the requested time writes nothing
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "save_state.py"),
                           os.path.join(EXPERIMENTS, "results", "walk_wide"), "--time", "3.5",
                           "--out", str(tmp_path / "late.yaml")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "falls" in proc.stderr and not (tmp_path / "late.yaml").exists()


def test_a_state_saved_in_mid_walk_carries_its_activations_and_the_walk_goes_on(tmp_path):
    """The session-23 walk (pattern scale 0.175) saved at 4 clock periods (5.4 s): started from
    that state it walks on as the original did (alive, COM within 5 cm of the original's 2 s
    later); the same state without its activations starts the muscles from the controller's
    excitation, and the horse falls within 1.5 s."""
    from reflexctl.cli import evaluate_file

    folder = os.path.join(EXPERIMENTS, "results", "walk_stand20_rect46_g95")
    params, camp = os.path.join(folder, "mean_g95.yaml"), os.path.join(folder, "campaign.yaml")
    state = tmp_path / "state.yaml"
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "save_state.py"), params, "--campaign", camp,
                           "--time", "5.4", "--out", str(state)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "0.0004 of a period out of phase" in proc.stdout
    doc = yaml.safe_load(state.read_text())
    assert len(doc["act"]) == 50 and 0.0 <= min(doc["act"].values()) and max(doc["act"].values()) <= 1.0
    no_act = tmp_path / "no_act.yaml"
    no_act.write_text(yaml.safe_dump({k: v for k, v in doc.items() if k != "act"}))
    zeroed = tmp_path / "params.yaml"
    values = yaml.safe_load(open(params))
    values["parameters"] = {k: (0.0 if k.startswith("init.") else v) for k, v in values["parameters"].items()}
    zeroed.write_text(yaml.safe_dump(values))
    _, orig, _ = evaluate_file(params, camp, 7.4)
    base = _campaign(camp).with_value("simulation.duration", 2.0)
    out = {}
    for name, sf in (("with", state), ("without", no_act)):
        c = base.with_value("simulation.initial_state", {"state_file": str(sf), "forward_speed": 0.0})
        out[name] = evaluate_file(str(zeroed), c, 2.0)[1]
    w = out["with"]
    assert w.time[-1] >= 1.99
    x0 = orig.com[np.argmin(np.abs(orig.time - 5.4)), 0]
    x2 = orig.com[np.argmin(np.abs(orig.time - 7.4)), 0]
    assert abs((w.com[-1, 0] - w.com[0, 0]) - (x2 - x0)) < 0.05
    assert out["without"].time[-1] < 1.5


def test_swing_seed(tmp_path):
    """Swing = stance except the switched-off extensors (0) and the driven muscles (their C0);
    refuses a campaign without gait_state and writes nothing then."""
    base = os.path.join(EXPERIMENTS, "results", "stand_upright", "best.yaml")
    gs = tmp_path / "gs.yaml"
    gs.write_text("name: gs\ncontroller: {gait_state: true}\n")
    out = tmp_path / "seed.yaml"
    tool = [sys.executable, os.path.join(ROOT, "tools", "swing_seed.py"), base]
    proc = subprocess.run(tool + ["--campaign", str(gs), "--off", "vasti", "--drive", "iliopsoas=0.4", "--out", str(out)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    seed = read_parameter_file(out)
    stance = read_parameter_file(base)
    assert [seed[f"vasti.swing.{k}"] for k in ("C0", "KL", "KF")] == [0.0, 0.0, 0.0]
    assert seed["iliopsoas.swing.C0"] == 0.4 and seed["iliopsoas.swing.KF"] == stance["iliopsoas.KF"]
    for name, v in seed.items():
        if ".swing." not in name:
            assert v == stance[name]
        elif not name.startswith(("vasti.", "iliopsoas.swing.C0")):
            assert v == stance[name.replace(".swing.", ".")], name
    plain = tmp_path / "plain.yaml"
    plain.write_text("name: plain\n")
    proc = subprocess.run(tool + ["--campaign", str(plain), "--out", str(tmp_path / "no.yaml")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "gait_state" in proc.stderr and not (tmp_path / "no.yaml").exists()


def test_published_result_evaluates_from_its_own_folder(tmp_path):
    """publish_result copies best/history/run and rewrites the campaign's paths relative to
    the new folder: `reflexctl evaluate <folder>` then finds the campaign's init file."""
    from reflexctl import cli

    run_out = tmp_path / "runs"
    camp = yaml.safe_load(open(os.path.join(EXPERIMENTS, "smoke.yaml")))
    (tmp_path / "seeds").mkdir()
    (tmp_path / "seeds" / "init.yaml").write_text(
        open(os.path.join(EXPERIMENTS, "results", "stand_upright", "best.yaml")).read())
    camp["controller"] = {"init_file": "seeds/init.yaml", "init_use": "best"}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(camp))
    assert cli.main(["optimize", str(tmp_path / "c.yaml"), "--out", str(run_out), "--quiet",
                     "--generations", "1", "--workers", "1"]) == 0
    run = next(run_out.iterdir())
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "publish_result.py"), str(run), "pub",
                           "--into", str(tmp_path / "results")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    pub = tmp_path / "results" / "pub"
    assert sorted(p.name for p in pub.iterdir()) == ["best.yaml", "campaign.yaml", "history.csv", "run.yaml"]
    doc = yaml.safe_load((pub / "campaign.yaml").read_text())
    assert doc["controller"]["init_file"] == "../../seeds/init.yaml"
    assert not os.path.isabs(doc["output"])
    assert cli.main(["evaluate", str(pub), "--duration", "0.1"]) == 0
    # an init file outside the folder that holds the results (a sweep stage's previous run) is copied in
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "publish_result.py"), str(run), "pub",
                           "--into", str(tmp_path / "exp" / "results")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    pub = tmp_path / "exp" / "results" / "pub"
    assert yaml.safe_load((pub / "campaign.yaml").read_text())["controller"]["init_file"] == "init.yaml"
    assert (pub / "init.yaml").read_text() == (tmp_path / "seeds" / "init.yaml").read_text()
    assert cli.main(["evaluate", str(pub), "--duration", "0.1"]) == 0


def test_published_fading_run_evaluates_at_its_own_scale(tmp_path):
    """A fading run is published with the campaign at best.yaml's scale (--reached: the candidate
    that made the last step, at its scale); each published folder re-scores its cost; --reached on
    a run that never lowered the scale exits 2."""
    from reflexctl import cli

    camp = {"name": "f", "simulation": {"duration": 0.2}, "workers": 1, "output": str(tmp_path / "runs"),
            "controller": {"feedforward_harmonics": 1, "feedforward_scale": 0.01},
            "optimizer": {"population": 4, "max_generations": 3, "seed": 3, "fade_to": 0.0, "fade_step": 0.005,
                          "fade_below": 1.0e9}}
    (tmp_path / "f.yaml").write_text(yaml.safe_dump(camp))
    assert cli.main(["optimize", str(tmp_path / "f.yaml"), "--quiet"]) == 0
    run = tmp_path / "runs" / "f_seed-3"
    publish = [sys.executable, os.path.join(ROOT, "tools", "publish_result.py"), str(run)]
    for name, flags, scale in (("best", [], 0.0), ("reached", ["--reached"], 0.005)):
        proc = subprocess.run(publish + [name, "--into", str(tmp_path / "results"), *flags],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stderr
        pub = tmp_path / "results" / name
        assert yaml.safe_load((pub / "campaign.yaml").read_text())["controller"]["feedforward_scale"] == scale
        best = yaml.safe_load((pub / "best.yaml").read_text())
        assert best["feedforward_scale"] == scale
        metrics, _, _ = cli.evaluate_file(str(pub / "best.yaml"), str(pub / "campaign.yaml"), None, record=False)
        assert metrics["cost"] == pytest.approx(best["cost"], rel=1e-9)
    camp["optimizer"]["fade_below"] = -1.0e9
    camp["output"] = str(tmp_path / "held")
    (tmp_path / "f.yaml").write_text(yaml.safe_dump(camp))
    assert cli.main(["optimize", str(tmp_path / "f.yaml"), "--quiet", "--generations", "1"]) == 0
    proc = subprocess.run([*publish[:2], str(tmp_path / "held" / "f_seed-3"), "x", "--reached",
                           "--into", str(tmp_path / "results")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "fade_reached" in proc.stderr and not (tmp_path / "results" / "x").exists()


def test_force_feedback_seed_pathway_keeps_the_standing_excitation(tmp_path):
    """--pathway TARGET-SOURCE=KF sets the antagonistic force gain and raises TARGET's C0 by
    |KF| x SOURCE's standing force, so the standing excitation stays a fixed point; a bad
    spec or an unknown pathway exits 2 and writes nothing."""
    out = tmp_path / "seed.yaml"
    proc, layout, worker, before, after = _run_force_feedback_seed(out, "--pathway", "delt_teres-supraspin=-0.5")
    assert proc.returncode == 0, proc.stderr
    assert after[layout.index("delt_teres-supraspin.KF")] == -0.5
    u_star, F, L, _ = _tool("force_feedback_seed").standing_fixed_point(worker, layout, before)
    supraspin = worker.model.actuator("l_supraspin").id
    assert F[supraspin] > 0.1  # the source really carries force at stand
    kf_old = before[layout.index("delt_teres-supraspin.KF")]
    assert after[layout.index("delt_teres.C0")] == pytest.approx(
        before[layout.index("delt_teres.C0")] + (kf_old + 0.5) * F[supraspin])
    u_seed = excitation(layout.gains(after[None]), F[None], L[None])[0]
    assert np.abs(u_seed - u_star).max() < 1e-9
    for bad in ("delt_teres=-1", "delt_teres-vasti=-1"):
        out2 = tmp_path / "bad.yaml"
        proc = _run_force_feedback_seed(out2, "--pathway", bad)[0]
        assert proc.returncode == 2 and not out2.exists(), (bad, proc.stderr)


def test_split_sides_controller_drives_the_model_as_the_symmetric_one(tmp_path):
    """tools/split_sides.py copies every symmetric gain to its left and right parameters: the
    asymmetric controller replays the committed 20 s result bit for bit (its first 2.5 s here);
    the seed it writes covers the whole asymmetric layout; an already-split file is refused
    with the file and field named, and nothing is written."""
    from reflexctl.cli import evaluate_file

    run = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    out = tmp_path / "asym.yaml"
    tool = [sys.executable, os.path.join(ROOT, "tools", "split_sides.py")]
    proc = subprocess.run(tool + [os.path.join(run, "best.yaml"), os.path.join(run, "campaign.yaml"), str(out)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    doc = yaml.safe_load(out.read_text())
    assert set(doc) == {"parameters", "mean", "std"}
    asym = _campaign(os.path.join(run, "campaign.yaml")).to_dict()
    asym["controller"].update(symmetric=False, init_file=None)
    asym_path = tmp_path / "asym_campaign.yaml"
    asym_path.write_text(yaml.safe_dump(asym))
    sym_metrics, _, _ = evaluate_file(os.path.join(run, "best.yaml"), os.path.join(run, "campaign.yaml"), 2.5,
                                      record=False)
    asym_metrics, _, _ = evaluate_file(str(out), str(asym_path), 2.5, record=False)
    assert asym_metrics["missing_parameters"] == 0 and asym_metrics["unused_parameters"] == 0
    assert asym_metrics["cost"] == sym_metrics["cost"]
    assert doc["parameters"]["l_glut_med.KL"] == doc["parameters"]["r_glut_med.KL"] != 0.0
    again = tmp_path / "again.yaml"
    proc = subprocess.run(tool + [str(out), os.path.join(run, "campaign.yaml"), str(again)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0 and "asym.yaml: parameters.l_" in proc.stderr and not again.exists()


def test_girdle_sync_sees_the_forelimb_lock_and_mirror_symmetry():
    """tools/girdle_sync.py: the committed walk_sup_st20 controller (shared gains, asymmetric
    start) locks its forelimbs within ~2 s while its hind limbs stay apart and the trunk rocks;
    with the left-right mirror start the shared-gain rollout stays exactly symmetric."""
    sync = _tool("girdle_sync")
    _, lay, w, x = _committed_worker("walk_sup_st20", 4.0)
    rows = sync.girdle_sync(w.run(x[None], record=True)["recordings"][0], w.model)
    assert [r["start"] for r in rows] == [0.0, 1.0, 2.0, 3.0]
    assert rows[0]["fore_asymmetry"] > 3.0 and all(r["fore_asymmetry"] < 0.2 for r in rows[2:])
    assert all(r["hind_asymmetry"] > 2.0 for r in rows[2:])
    assert all(r["pitch_sd"] > 3.0 for r in rows)
    mirror = x.copy()  # right-side initial offsets and velocities copied from the left
    for i, n in enumerate(lay.names):
        if n.startswith("init.r_"):
            mirror[i] = x[lay.index("init.l_" + n[len("init.r_"):])]
    rows = sync.girdle_sync(w.run(mirror[None], record=True)["recordings"][0], w.model)
    assert all(r["fore_asymmetry"] < 1e-6 and r["hind_asymmetry"] < 1e-6 for r in rows)


def test_girdle_sync_refuses_a_bad_window(tmp_path):
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "girdle_sync.py"),
                           os.path.join(EXPERIMENTS, "results", "walk_sup_st20"), "--window", "0"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "--window" in proc.stderr


def test_robustness_tells_a_stable_stand_from_a_lucky_walk():
    """tools/robustness.py: the committed upright stand survives parameter noise; walk_sup_st20's 20 s walk lives its nominal 10 s but falls when every parameter
    moves by 1e-3 (session 9's finding)."""
    rob = _tool("robustness")
    stand = _campaign(os.path.join(EXPERIMENTS, "stand_upright.yaml")).with_value("simulation.duration", 2.0)
    out = rob.robustness_rows(stand, os.path.join(EXPERIMENTS, "results", "stand_upright", "best.yaml"), 3, 1e-3, 1, 0)
    assert [len(out[k]["fell"]) for k in ("nominal", "parameters", "starts")] == [1, 3, 0]
    assert not any(out[k]["fell"].any() for k in out)
    walk = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 10.0)
    out = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 2, 1e-3, 1, 0)
    assert not out["nominal"]["fell"][0] and out["parameters"]["fell"].all()
    assert len(out["starts"]["fell"]) == 0


def test_robustness_spread_scale_zero_replays_the_nominal_start():
    """tools/robustness.py --spread-scale: at 0 every perturbed start is the campaign's own, so it
    replays the nominal rollout exactly; at 1 (the campaign's spreads) it does not."""
    rob = _tool("robustness")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand20_rfade25_s031")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 1.5)
    same = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 0, 0.0, 2, 0, spread_scale=0.0)
    assert same["starts"]["cost"][0] == same["nominal"]["cost"][0]
    moved = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 0, 0.0, 2, 0, spread_scale=1.0)
    assert moved["starts"]["cost"][0] != moved["nominal"]["cost"][0]


def test_robustness_starts_carry_the_campaigns_parameter_noise():
    """A campaign with optimizer.robust_parameter_sd: its perturbed starts also move the gains
    (scaled by --spread-scale like the other spreads, so 0 replays the nominal rollout), and one
    start (--starts 1) replays without the option's need for perturbed starts getting in the way."""
    rob = _tool("robustness")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand20_rfade25_s031")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 1.5)
    for key in ("robust_speed_sd", "robust_angle_sd", "robust_velocity_sd"):
        c = c.with_value(f"optimizer.{key}", 0.0)
    c = c.with_value("optimizer.robust_parameter_sd", 0.02)
    moved = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 0, 0.0, 2, 0)
    assert moved["starts"]["cost"][0] != moved["nominal"]["cost"][0]
    same = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 0, 0.0, 2, 0, spread_scale=0.0)
    assert same["starts"]["cost"][0] == same["nominal"]["cost"][0]
    one = rob.robustness_rows(c, os.path.join(walk, "best.yaml"), 0, 0.0, 1, 0)
    assert one["nominal"]["cost"][0] == moved["nominal"]["cost"][0] and len(one["starts"]["cost"]) == 0
    clocked = c.with_value("optimizer.robust_frequency_sd", 0.01)  # needs perturbed starts too
    assert rob.robustness_rows(clocked, os.path.join(walk, "best.yaml"), 0, 0.0, 1, 0)["nominal"]["cost"][0] == \
        one["nominal"]["cost"][0]


def test_robustness_feedforward_scale_replays_the_hybrid_at_another_scale():
    """tools/robustness.py --feedforward-scale: at the campaign's own scale it replays the default
    rollout exactly; at a smaller one the pattern is smaller and the rollout differs; it is the same
    rollout as a campaign written at that scale; a pure controller (no pattern) exits 2."""
    rob = _tool("robustness")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand20_rfade25_s031")
    params = os.path.join(walk, "best.yaml")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 1.5)
    own = c.controller.feedforward_scale
    default = rob.robustness_rows(c, params, 0, 0.0, 1, 0)
    same = rob.robustness_rows(c, params, 0, 0.0, 1, 0, feedforward_scale=own)
    less = rob.robustness_rows(c, params, 0, 0.0, 1, 0, feedforward_scale=own - 0.05)
    written = rob.robustness_rows(c.with_value("controller.feedforward_scale", own - 0.05), params, 0, 0.0, 1, 0)
    assert same["nominal"]["cost"][0] == default["nominal"]["cost"][0]
    assert less["nominal"]["cost"][0] != default["nominal"]["cost"][0]
    assert less["nominal"]["cost"][0] == written["nominal"]["cost"][0]
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "robustness.py"),
                           os.path.join(EXPERIMENTS, "results", "walk_sup_st20"), "--feedforward-scale", "0.5",
                           "--duration", "3", "--draws", "0", "--starts", "1"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "controller.feedforward_harmonics" in proc.stderr
    assert "--feedforward-scale" in proc.stderr


def test_robustness_grade_puts_every_rollout_on_a_slope():
    """tools/robustness.py --grade: 0 is the level replay exactly; a downhill grade speeds the walk
    up and an uphill one slows it (the nominal rollouts); with optimizer.robust_grade_sd the starts
    get their own slopes on top, so they differ from level starts."""
    rob = _tool("robustness")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand20_rfade25_s031")
    params = os.path.join(walk, "best.yaml")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 2.0)
    level = rob.robustness_rows(c, params, 0, 0.0, 2, 0)
    assert rob.robustness_rows(c, params, 0, 0.0, 2, 0, grade=0.0)["nominal"]["cost"][0] == level["nominal"]["cost"][0]
    down = rob.robustness_rows(c, params, 0, 0.0, 1, 0, grade=0.05)["nominal"]["mean_speed"][0]
    up = rob.robustness_rows(c, params, 0, 0.0, 1, 0, grade=-0.05)["nominal"]["mean_speed"][0]
    assert up < level["nominal"]["mean_speed"][0] < down
    sloped = rob.robustness_rows(c.with_value("optimizer.robust_grade_sd", 0.05), params, 0, 0.0, 2, 0)
    assert sloped["nominal"]["cost"][0] == level["nominal"]["cost"][0]
    assert sloped["starts"]["cost"][0] != level["starts"]["cost"][0]
    one = rob.robustness_rows(c.with_value("optimizer.robust_grade_sd", 0.05), params, 0, 0.0, 1, 0, grade=0.05)
    assert one["nominal"]["mean_speed"][0] == down  # one start: nothing for the campaign's sd to tilt


@pytest.mark.parametrize("args, name", [(["--eps", "-1"], "--eps"), (["--starts", "0"], "--starts"),
                                        (["--spread-scale", "-1"], "--spread-scale"),
                                        (["--feedforward-scale", "-0.1"], "--feedforward-scale"),
                                        (["--grade", "0.3"], "--grade"),
                                        (["--duration", "0"], "--duration")])
def test_robustness_refuses_bad_arguments(args, name):
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "robustness.py"),
                           os.path.join(EXPERIMENTS, "results", "walk_sup_st20")] + args,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and name in proc.stderr


def test_lock_probe_pushes_a_locked_forelimb_pair_apart_and_it_comes_back(tmp_path):
    """tools/lock_probe.py: from walk_sup_st20's state at 3 s (forelimbs locked), a 2 deg
    left-right push of the forelimb joints halves within 0.5 s and never grows back (the lock
    attracts); a girdle name it does not know exits 2."""
    result = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    state = tmp_path / "state.yaml"
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "save_state.py"), result, "--time", "3.0",
                           "--out", str(state)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    probe = _tool("lock_probe")
    c = _campaign(os.path.join(result, "campaign.yaml")).with_value("simulation.duration", 4.0)
    out = probe.lock_probe(c, os.path.join(result, "best.yaml"), str(state), "fore", [0.0, 2.0], 0.5)
    still, pushed = (r["rows"] for r in out)
    assert all(r["time_simulated"] == 4.0 for r in out)
    assert pushed[0]["fore_asymmetry"] > 1.0 > 0.1 > still[0]["fore_asymmetry"]
    # the push halves within a window and never grows back (with the state's own activations it
    # settles at ~0.45 deg; session 10's starts from the controller's excitation let it die out)
    assert max(r["fore_asymmetry"] for r in pushed[1:]) < pushed[0]["fore_asymmetry"] / 2
    with pytest.raises(ValueError, match="girdle"):
        probe.lock_probe(c, os.path.join(result, "best.yaml"), str(state), "tail", [1.0], 0.5)
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "lock_probe.py"), result, "--state", str(state),
                           "--window", "0"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "--window" in proc.stderr


def test_dominant_frequency_of_a_known_signal():
    """tools/limb_loads.py's spectral peak and RMS on a sampled sine."""
    loads = _tool("limb_loads")
    t = np.arange(0.0, 8.0, 0.005)
    f, rms = loads.dominant_frequency(0.3 + 0.1 * np.sin(2 * np.pi * 1.375 * t), 0.005)
    assert f == pytest.approx(1.375, abs=0.13) and rms == pytest.approx(0.1 / np.sqrt(2), rel=1e-2)
    with pytest.raises(ValueError):
        loads.dominant_frequency(np.zeros(3), 0.005)


def test_limb_loads_of_the_committed_walk():
    """tools/limb_loads.py on walk_sup_st20's first 5 s: the triceps long head stays saturated
    most of the time, the trunk rocks at ~1.4 Hz, every limb carries its load in [0, capacity]
    most of the time, and the capacities double on a model with doubled muscle strength."""
    loads = _tool("limb_loads")
    c, lay, w, x = _committed_worker("walk_sup_st20", 5.0)
    out = loads.limb_loads(w.run(x[None], record=True)["recordings"][0], skip=1.0)
    assert out["muscles"]["l_triceps_long"]["saturated"] > 0.5
    assert 1.2 < out["pitch"][0] < 1.7 and out["pitch"][1] > 3.0
    cap = loads.support_capacities(w.model)
    for limb, row in out["limbs"].items():
        assert 0.3 < row["duty"] < 1.0 and 0 < row["p95"] < cap[limb] <= 1.0
    strong = build_model(settings_from_campaign(c.with_value("model.muscle_strength", 2.0)))
    for limb, bw in loads.support_capacities(strong).items():
        assert bw == pytest.approx(2 * cap[limb], rel=1e-6)
    with pytest.raises(ValueError, match="fewer than 4 samples"):
        loads.limb_loads(w.run(x[None], record=True)["recordings"][0], skip=60.0)


def test_limb_loads_refuses_bad_arguments():
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "limb_loads.py"),
                           os.path.join(EXPERIMENTS, "results", "walk_sup_st20"), "--skip", "-1"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "--skip" in proc.stderr


def test_evaluate_file_takes_a_loaded_campaign_as_its_path():
    """reflexctl.cli.evaluate_file (what the replay tools call) gives the same metrics for an
    already loaded Campaign as for the file it came from, duration override included."""
    from reflexctl.cli import evaluate_file

    folder = os.path.join(EXPERIMENTS, "results", "stand_upright")
    params, path = os.path.join(folder, "best.yaml"), os.path.join(folder, "campaign.yaml")
    by_path, _, _ = evaluate_file(params, path, 1.0, record=False)
    by_campaign, _, _ = evaluate_file(params, _campaign(path), 1.0, record=False)
    assert by_path == by_campaign and by_path["time_simulated"] == 1.0


def test_fade_progress_groups_generations_by_scale(tmp_path, capsys):
    """tools/fade_progress.py: one segment per scale held, in order, with the best there; the
    summary's drop per generation; a history without the scale column exits 2 naming the file."""
    fp = _tool("fade_progress")
    rows = [{"generation": g, "best": b, "feedforward_scale": sc, "best_mean_speed": v, "best_time_simulated": 10.0,
             "wall_s": 30.0 * g} for g, b, sc, v in
            [(1, 25.0, 0.45, 1.2), (2, 40.0, 0.445, 1.0), (3, 26.0, 0.445, 1.3), (4, 90.0, 0.44, 0.7)]]
    seg = fp.fade_segments(rows)
    assert [(s["scale"], s["first"], s["held"], s["best"], s["speed"]) for s in seg] == \
        [(0.45, 1, 1, 25.0, 1.2), (0.445, 2, 2, 26.0, 1.3), (0.44, 4, 1, 90.0, 0.7)]
    t = fp.summary(seg)
    assert t["generations"] == 4 and t["per_generation"] == pytest.approx(0.01 / 4)
    assert t["per_hour"] == pytest.approx(0.01 / 120 * 3600)
    run = tmp_path / "run"
    run.mkdir()
    (run / "history.csv").write_text("generation,best\n1,25.0\n")
    assert fp.main([str(run)]) == 2
    err = capsys.readouterr().err
    assert "history.csv" in err and "feedforward_scale" in err


def test_speed_profile_sees_a_walk_that_speeds_up():
    """tools/speed_profile.py: per-window speeds of a known COM path (1 m/s, then +0.1 m/s per s
    from 5 s, cut at 9.5 s by a fall), the drift after the settle time equals the acceleration,
    and the half window at the end is scored over the time it has."""
    sp = _tool("speed_profile")
    t = np.arange(0.0, 9.5 + 1e-9, 0.005)
    x = np.where(t < 5.0, t, 5.0 + (t - 5.0) + 0.05 * (t - 5.0) ** 2)
    com = np.stack([x, np.zeros_like(t), 1.1 - 0.01 * (t > 9.0)], axis=1)
    prof = sp.speed_profile(t, com, 1.0)
    assert list(prof["start"]) == pytest.approx(list(range(10)))
    assert prof["speed"][:5] == pytest.approx([1.0] * 5)
    assert prof["speed"][5:9] == pytest.approx([1.05, 1.15, 1.25, 1.35])
    assert prof["speed"][9] == pytest.approx(1.425)  # 9.0-9.5 s
    assert prof["min_height"][9] == pytest.approx(1.09) and prof["min_height"][0] == pytest.approx(1.1)
    slope, spread = sp.drift(prof, 5.0)
    assert slope == pytest.approx(0.1, rel=1e-6) and spread == pytest.approx(0.375)
    assert np.isnan(sp.drift(prof, 9.0)[0])  # one window left: no slope
    with pytest.raises(ValueError):
        sp.speed_profile(t, com, 0.0)


def test_speed_profile_of_the_committed_stand_and_its_errors(capsys):
    sp = _tool("speed_profile")
    stand = os.path.join(EXPERIMENTS, "results", "stand_upright")
    assert sp.main([stand, "--duration", "2", "--settle", "0"]) == 0
    out = capsys.readouterr().out
    assert "no fall" in out and "drift" in out
    speeds = [float(line.split()[1]) for line in out.splitlines() if line.strip()[:1].isdigit()]
    assert len(speeds) == 2 and max(abs(v) for v in speeds) < 0.1  # it stands
    assert sp.main([stand, "--window", "0"]) == 2
    assert "--window" in capsys.readouterr().err
    assert sp.main([os.path.join(EXPERIMENTS, "no_such_run")]) == 2


def test_scale_switch_at_the_campaigns_scale_is_the_plain_rollout_and_to_zero_the_pure_one(tmp_path):
    """tools/scale_switch.py: a switch to the campaign's own scale changes nothing; a switch to 0
    at t = 0 is the pure controller with the same gains (the same cost, bit for bit); a campaign
    without a pattern is refused, naming the field."""
    ss = _tool("scale_switch")
    folder = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    params = os.path.join(folder, "best.yaml")
    pure = _campaign(os.path.join(folder, "campaign.yaml")).with_value("simulation.duration", 2.5)
    hybrid = pure.with_value("controller.feedforward_harmonics", 1).with_value("controller.feedforward_scale", 0.5)
    lay = layout_from_campaign(hybrid)
    x, _, _ = lay.from_dict(read_parameter_file(params))
    x[lay.index("ff.frequency")] = 1.0
    x[[i for i, n in enumerate(lay.names) if n.endswith(".ff.a1")]] = 0.3
    path = str(tmp_path / "hybrid.yaml")
    lay.write_file(path, x)
    same, zero = ss.switched_rollouts(hybrid, path, 0.7, [0.5, 0.0])
    start_zero = ss.switched_rollouts(hybrid, path, 0.0, [0.0])[0]
    plain = _Worker(settings_from_campaign(hybrid), lay).run(x[None], record=True)["recordings"][0]
    np.testing.assert_array_equal(same["com"], plain.com)
    assert not np.array_equal(zero["com"], plain.com)  # the cut at 0.7 s changes the walk
    i = np.searchsorted(plain.time, 0.7)
    np.testing.assert_array_equal(zero["com"][:i], plain.com[:i])  # ... only from 0.7 s on
    pure_rec = _Worker(settings_from_campaign(pure), layout_from_campaign(pure)).run(
        layout_from_campaign(pure).from_dict(read_parameter_file(params))[0][None], record=True)["recordings"][0]
    np.testing.assert_array_equal(start_zero["com"], pure_rec.com)
    with pytest.raises(ValueError, match="controller.feedforward_harmonics"):
        ss.switched_rollouts(pure, params, 0.5, [0.0])
    assert ss.main([folder, "--at", "1", "--scales", "0"]) == 2
    assert ss.main([folder, "--at", "-1", "--scales", "0"]) == 2


def test_checkpoint_mean_writes_the_current_cma_mean(tmp_path):
    """tools/checkpoint_mean.py: after a short run, the file holds the CMA-ES mean of the last
    generation (equal to best.yaml's mean column when the best came from that generation's
    state, and readable as a parameter file) and its spread, which a campaign started from the
    file takes as its initial spread; the run folder is left as it was; a folder
    without a checkpoint exits 2."""
    from reflexctl.config import campaign_from_dict
    from reflexctl.optimize import Optimization
    from reflexctl.reflex import read_parameter_file

    c = campaign_from_dict({"name": "t", "simulation": {"duration": 0.2},
                            "optimizer": {"population": 4, "max_generations": 3, "seed": 5}, "workers": 1},
                           base_dir=tmp_path)
    run = tmp_path / "run"
    st = Optimization(c, run, progress=False).run()
    before = {p.name: p.read_bytes() for p in run.iterdir()}
    out = tmp_path / "mean.yaml"
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "checkpoint_mean.py"), str(run), str(out)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert {p.name: p.read_bytes() for p in run.iterdir()} == before
    mean = read_parameter_file(str(out))
    opt = Optimization(c, run, progress=False)
    expect = opt.layout.to_dict(opt._x(np.asarray(st["es"].result.xfavorite)[None])[0])  # pycma's phenotype of the mean
    assert mean.keys() == expect.keys()
    assert all(abs(mean[k] - expect[k]) < 1e-12 for k in expect)
    # a restart from the file starts at that mean with the run's current spread, not the defaults
    from reflexctl.optimize import start_point
    restart = campaign_from_dict({"name": "t2", "simulation": {"duration": 0.2},
                                  "controller": {"init_file": str(out)}, "workers": 1}, base_dir=tmp_path)
    sp = start_point(restart, opt.layout)
    np.testing.assert_allclose(sp.x0, opt.layout.from_dict(expect, base=opt.layout.mean())[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sp.s0, opt.std_x(st), rtol=1e-12)
    assert not np.allclose(sp.s0, opt.layout.std())
    proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "checkpoint_mean.py"), str(tmp_path), str(out)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "checkpoint" in proc.stderr


def test_entrainment_shows_the_fade_walk_strides_at_the_clock_period():
    """tools/entrainment.py: the fade's 0.29 walk strides at its pattern's period, and follows the
    clock when the frequency moves by 0.5 % (every limb within 0.5 % of the clock period); a pure
    controller has no clock (exit 2 naming controller.feedforward_harmonics); bad factors exit 2."""
    ent = _tool("entrainment")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand10_rfade31_s0285")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 6.0)
    rows = ent.entrainment_rows(c, os.path.join(walk, "best.yaml"), [0.995, 1.0])
    assert rows[0]["clock_period"] > rows[1]["clock_period"]
    for r in rows:
        assert not r["fell"]
        for limb, period in r["stride_period"].items():
            assert abs(period / r["clock_period"] - 1) < 0.005, (r["factor"], limb, period)
    for args, name in ((["--duration", "3"], "controller.feedforward_harmonics"), (["--factors", "0"], "--factors")):
        target = os.path.join(EXPERIMENTS, "results", "walk_sup_st20" if name.startswith("controller") else
                              "walk_stand10_rfade31_s0285")
        proc = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "entrainment.py"), target] + args,
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and name in proc.stderr, proc.stderr


def test_rectify_converts_the_fade_walk_exactly_and_a_raised_threshold_changes_it(tmp_path, tool_refuses):
    """tools/rectify.py: the fade's 0.29 walk converted to the rectified-length form gives the same
    excitations (to rounding) and the same trajectory, every threshold lies below the shortest length
    its source reached, and the std column carries over (thresholds get spreads of their own). The same
    conversion with thresholds 0.2 above those lengths is not the same controller. A campaign that
    already has offsets, or a negative margin, exits 2 and writes nothing."""
    rect = _tool("rectify")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand10_rfade31_s0285")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 1.5)
    rc, rlay, xr, s = rect.rectify(c, os.path.join(walk, "best.yaml"), margin=0.01)
    assert s["max_excitation_diff"] < 1e-12 and s["parted_at"] is None and s["fell"] == (False, False)
    assert rc.controller.length_offset == "rectified" and rlay.length_offset == "rectified"
    lay = layout_from_campaign(c)
    x = lay.from_dict(read_parameter_file(os.path.join(walk, "best.yaml")))[0]
    worker = _Worker(settings_from_campaign(c), lay)
    rec = worker.run(x[None], record=True)["recordings"][0]
    shortest = rec.fibre_length.min(axis=0)
    g = rlay.gains(xr[None])
    mask = rlay.pathway_mask()
    for t, src in zip(*np.nonzero(mask)):
        assert g.l0ref[0, t, src] <= shortest[src] - 0.01 + 1e-12
    assert set(s["std"]) == set(rlay.names) and all(0.002 <= s["std"][n] <= 0.05 for n in rlay.names if n.endswith(".L0"))
    raised = rect.rectified_vector(lay, rlay, x, shortest + 0.2, margin=0.0)
    F = np.zeros((1, len(shortest)))
    L = rec.fibre_length[len(rec.time) // 2][None]
    assert np.abs(excitation(rlay.gains(raised[None]), F, L) - excitation(g, F, L)).max() > 1e-3
    out = tmp_path / "r.yaml"
    cases = [([walk, str(out), "--margin", "-0.1"], "--margin"),
             ([os.path.join(EXPERIMENTS, "results", "walk_stand10_rect36_start"), str(out), "--duration", "1.5"],
              "controller.length_offset")]
    for args, name in cases:
        tool_refuses("rectify", args, name, out)


def test_pattern_knockout_finds_the_groups_the_fade_walk_needs(tool_refuses):
    """tools/pattern_knockout.py on rfade31's 0.29 walk (4 s): as it is it walks; without the
    triceps_long pattern it falls within a second, without rect_fem's it walks on; the amplitude
    reported is the pattern's own (the scale included); a pure controller exits 2 naming
    controller.feedforward_harmonics, and a fraction of 1 exits 2."""
    ko = _tool("pattern_knockout")
    walk = os.path.join(EXPERIMENTS, "results", "walk_stand10_rfade31_s0285")
    c = _campaign(os.path.join(walk, "campaign.yaml")).with_value("simulation.duration", 4.0)
    whole, rows = ko.knockout_rows(c, os.path.join(walk, "best.yaml"))
    assert not whole["fell"]
    by = {r["group"]: r for r in rows}
    assert len(by) == 25 and by["triceps_long"]["fell"] and by["triceps_long"]["time_simulated"] < 1.0
    assert not by["rect_fem"]["fell"]
    # the walk's speed (~0.8 m/s) is reported too, and a group it can spare leaves it about unchanged
    assert whole["mean_speed"] > 0.5 and abs(by["rect_fem"]["mean_speed"] - whole["mean_speed"]) < 0.1
    assert [r["time_simulated"] for r in rows] == sorted(r["time_simulated"] for r in rows)
    assert 0.1 < by["triceps_long"]["amplitude"] < 1.0
    for args, name in ((["--duration", "3"], "controller.feedforward_harmonics"), (["--fraction", "1"], "--fraction")):
        target = os.path.join(EXPERIMENTS, "results", "walk_sup_st20" if name.startswith("controller") else
                              "walk_stand10_rfade31_s0285")
        tool_refuses("pattern_knockout", [target] + args, name)


def test_bench_fallen_rows_runs_a_generation_both_ways_with_identical_results(capsys):
    """tools/bench_fallen_rows.py: a generation-like batch around a committed fade result (wide
    draws, so some rows fall) runs with every row stepped and with live rows only; the costs and
    terms agree and the summary says so; bad arguments exit 2."""
    bench = _tool("bench_fallen_rows")
    result = os.path.join(EXPERIMENTS, "results", "walk_stand20_rect42_g25")
    assert bench.main([result, "--duration", "1.5", "--candidates", "2", "--spread", "8", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert "8 rows (2 candidates x 4 starts)" in out and "identical costs and terms: True" in out
    alive = float(out.split("time alive ")[1].split(" of ")[0])
    assert 0 < alive < 12.0  # some of the 8 x 1.5 row-s fell
    assert bench.main([result, "--candidates", "0"]) == 2
    assert bench.main([os.path.join(EXPERIMENTS, "nowhere")]) == 2


def test_tracking_scores_closed_forms():
    """tools/track_shoot.py's per-sample score: 0 on the reference, min(1, mean squared error in
    scale units), 1 after a fall."""
    ts = _tool("track_shoot")
    time = np.array([0.1, 0.2, 0.3, 0.4])
    scale = np.array([0.1, 0.2])
    ref = np.zeros((4, 2))
    values = np.zeros((3, 4, 2))
    values[1, :, 0] = 0.05  # half a scale on one of two channels: 0.25 / 2 per sample
    values[2, :, 0] = 1.0  # far off (at the reference's speed, the last channel): capped at 1
    alive = np.array([0.4, 0.4, 0.4])
    assert np.allclose(ts.tracking_scores(time, values, alive, ref, scale), [0.0, 0.125, 1.0])
    # row 0 falls at 0.2 s: its last two samples score 1
    assert np.allclose(ts.tracking_scores(time, values, np.array([0.2, 0.4, 0.4]), ref, scale), [0.5, 0.125, 1.0])
    # with alive_cap 0.5 a live sample scores at most 0.5: row 2 (far off, alive) scores 0.5, but 1 once fallen
    assert np.allclose(ts.tracking_scores(time, values, np.array([0.4, 0.4, 0.2]), ref, scale, alive_cap=0.5),
                       [0.0, 0.125, 0.75])
    # ... but not while it stands still: the last channel is the forward speed, 0.6 m/s off scores 1
    slow = values.copy()
    slow[2, 2:, -1] = -0.6
    assert np.allclose(ts.tracking_scores(time, slow, np.array([0.4, 0.4, 0.4]), ref, scale, alive_cap=0.5),
                       [0.0, 0.125, 0.75])
    # a batch that all fell stops early: the samples it did not simulate score 1
    assert np.allclose(ts.tracking_scores(time, values[:, :3], np.array([0.3, 0.3, 0.3]), ref, scale),
                       [0.25, (3 * 0.125 + 1) / 4, 1.0])

    # the channels: 14 hinges, trunk height and pitch, then (with hoof_scale) each hoof's height and
    # its place ahead of the trunk, and the forward speed last
    model = build_model(settings_from_campaign(_campaign(os.path.join(EXPERIMENTS, "quickstart.yaml"))))
    plain, hooves = ts.Channels(model), ts.Channels(model, hoof_scale=0.04)
    rng = np.random.default_rng(0)
    qpos, qvel, hoof = rng.normal(size=(5, model.nq)), rng.normal(size=(5, model.nv)), rng.normal(size=(5, 4, 3))
    a, b = plain.of(qpos, qvel), hooves.of(qpos, qvel, hoof)
    x = qpos[:, model.jnt_qposadr[model.joint("root_x").id]]
    assert a.shape == (5, len(plain.scale)) and b.shape == (5, len(plain.scale) + 8) == (5, len(hooves.scale))
    assert np.array_equal(b[:, :-9], a[:, :-1]) and np.array_equal(b[:, -1], a[:, -1])
    assert np.array_equal(b[:, -9:-5], hoof[:, :, 2]) and np.allclose(b[:, -5:-1], hoof[:, :, 0] - x[:, None])
    assert np.all(hooves.scale[-9:-1] == 0.04) and hooves.scale[-1] == ts.TRACK_SCALE_SPEED


def test_track_shoot_copies_its_source_resumes_bit_for_bit_and_refuses_bad_input(tmp_path):
    """A pure source tracked by its own parameters scores near 0 from its saved states, far
    better than the CMA-ES samples around it; a resumed run writes what an uninterrupted one
    does; a different command on the same folder and bad arguments are refused (exit 2) before
    anything is written."""
    src = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    camp = yaml.safe_load(open(os.path.join(src, "campaign.yaml")))
    camp["controller"]["init_file"] = os.path.join(src, "best.yaml")
    camp["controller"]["init_std_scale"] = 1.0
    camp.pop("sweep", None)
    pure = tmp_path / "pure.yaml"
    pure.write_text(yaml.safe_dump(camp))
    tool = os.path.join(ROOT, "tools", "track_shoot.py")

    def run(out, *extra):
        return subprocess.run([sys.executable, tool, src, str(pure), str(out), "--starts", "2.0", "3.1", "--window",
                               "0.2", "--popsize", "4", "--sigma", "3", "--seed", "5", "--workers", "1", *extra],
                              capture_output=True, text=True, timeout=300)

    whole = run(tmp_path / "whole", "--generations", "3")
    assert whole.returncode == 0, whole.stderr
    with open(tmp_path / "whole" / "history.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 3
    first = rows[0]
    assert float(first["mean_cost"]) < 0.05  # generation 1's mean is the source itself
    assert float(first["median"]) > 2 * float(first["mean_cost"])
    assert (tmp_path / "whole" / "states" / "start_1.yaml").exists()
    # the written campaign replays the best from start 0 with reflexctl's own loader
    c = _campaign(str(tmp_path / "whole" / "campaign.yaml"))
    assert c.simulation.duration == 20.0 and c.simulation.initial_state.state_file.name == "start_0.yaml"

    assert run(tmp_path / "split", "--generations", "1").returncode == 0
    resumed = run(tmp_path / "split", "--generations", "3")
    assert resumed.returncode == 0, resumed.stderr
    for name in ("history.csv", "best.yaml", "mean.yaml"):
        assert (tmp_path / "split" / name).read_text() == (tmp_path / "whole" / name).read_text(), name

    other = run(tmp_path / "split", "--generations", "4", "--sigma", "2")
    assert other.returncode == 2 and "sigma" in other.stderr
    # an input file that changed since the checkpoint (here the campaign) is refused too
    pure.write_text(pure.read_text() + "\n# edited\n")
    edited = run(tmp_path / "split", "--generations", "4")
    assert edited.returncode == 2 and "contents" in edited.stderr
    bad = run(tmp_path / "bad", "--generations", "1", "--window", "0")
    assert bad.returncode == 2 and "--window" in bad.stderr and not (tmp_path / "bad").exists()
    missing = run(tmp_path / "bad", "--generations", "1", "--init", str(tmp_path / "nope.yaml"))
    assert missing.returncode == 2 and "--init" in missing.stderr and not (tmp_path / "bad").exists()
    bad_hoof = run(tmp_path / "bad", "--generations", "1", "--hoof-scale", "-0.05")
    assert bad_hoof.returncode == 2 and "--hoof-scale" in bad_hoof.stderr and not (tmp_path / "bad").exists()

    # with the hooves tracked too, the source still copies itself (the rollouts' hoof positions are
    # the source recording's), and the hooves add cost to the samples around it
    hoof = run(tmp_path / "hoof", "--generations", "1", "--hoof-scale", "0.05")
    assert hoof.returncode == 0, hoof.stderr
    with open(tmp_path / "hoof" / "history.csv") as fh:
        h = next(csv.DictReader(fh))
    assert float(h["mean_cost"]) < 0.05 and float(h["median"]) > 2 * float(h["mean_cost"])


def test_track_shoot_levenberg_marquardt_lowers_the_loss_and_resumes_exactly(tmp_path):
    """--method lm: each accepted iteration lowers the robust loss; 1 + resume + 1 == 2."""
    src = os.path.join(EXPERIMENTS, "results", "walk_sup_st20")
    camp = yaml.safe_load(open(os.path.join(src, "campaign.yaml")))
    camp["controller"]["init_file"] = os.path.join(src, "best.yaml")
    camp["controller"]["free"] = ["vasti.*", "gastroc.*", "glut_med.*"]  # a few parameters: a cheap Jacobian
    camp.pop("sweep", None)
    pure = tmp_path / "pure.yaml"
    pure.write_text(yaml.safe_dump(camp))
    tool = os.path.join(ROOT, "tools", "track_shoot.py")

    def run(out, gens):
        return subprocess.run([sys.executable, tool, src, str(pure), str(out), "--starts", "2.0", "--window", "0.3",
                               "--method", "lm", "--generations", str(gens), "--workers", "1", "--fd-step", "0.1"],
                              capture_output=True, text=True, timeout=300)

    assert run(tmp_path / "whole", 2).returncode == 0
    assert run(tmp_path / "split", 1).returncode == 0
    assert run(tmp_path / "split", 2).returncode == 0
    for name in ("history.csv", "best.yaml"):
        assert (tmp_path / "split" / name).read_text() == (tmp_path / "whole" / name).read_text(), name
    with open(tmp_path / "whole" / "history.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2
    losses = [float(r["loss"]) for r in rows]
    assert losses[1] <= losses[0] and any(r["accepted"] == "1" for r in rows)
