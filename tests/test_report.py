"""Tests for reflexctl.report on a synthetic walk with known answers: history, best so far, weighted
terms, contact events, joint-angle convention, figures and report.md (the committed results are in
test_report_results.py)."""

import math
from dataclasses import replace

import numpy as np
import pytest

import horse_mjcf
from reflexctl import report as rp
from reflexctl.gait import analyze, synthetic_gait
from reflexctl.recording import Recording

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
STRIDE_TIME = 1.0  # s
SPEED = 1.6  # m/s
HIP_AMPLITUDE = 0.3  # rad
HISTORY = (
    "generation,evaluations,best,median,sigma,wall_s,evals_per_s,"
    "best_mcot,best_gait,best_joint_limit,best_effort\n"
    "0,16,12.0,20.0,0.5,1.0,16.0,3.0,0.8,0.5,0.2\n"
    "1,32,9.0,15.0,0.45,2.0,16.0,2.8,0.5,0.3,0.2\n"
    "2,48,7.5,11.0,0.4,3.0,16.0,2.6,0.3,0.0,0.15\n"
)
METRICS = {
    "mean_speed": 1.58,
    "target_speed": 1.6,
    "mcot": 2.3,
    "time_simulated": 10.3,
    "fell": False,
    "cost": 7.5,
}


@pytest.fixture(scope="module")
def signals() -> dict:
    return synthetic_gait("walk", duty=0.65, stride_time=STRIDE_TIME, speed=SPEED,
                          duration=10.3, dt=0.002)


@pytest.fixture(scope="module")
def walk(signals):
    return analyze(**signals)


@pytest.fixture(scope="module")
def recording(signals) -> Recording:
    """Recording of the synthetic walk, sinusoidal left-limb joints, 17D50M."""
    model = horse_mjcf.load("17D50M")
    t = signals["time"]
    n, m = t.size, model.nu
    qpos = np.zeros((n, model.nq))
    qpos[:, 0] = signals["com_x"]
    # LH touches down at integer multiples of STRIDE_TIME: phase 0 = LH touchdown.
    qpos[:, model.joint("l_hip").qposadr[0]] = HIP_AMPLITUDE * np.sin(2 * np.pi * t)
    qpos[:, model.joint("l_knee").qposadr[0]] = 0.2 * np.cos(2 * np.pi * t)
    qpos[:, model.joint("l_elbow").qposadr[0]] = 0.4 * np.sin(2 * np.pi * t + 1.0)
    grf = np.zeros((n, 4, 3))
    grf[:, :, 0], grf[:, :, 2] = signals["grf"][:, :, 0], signals["grf"][:, :, 1]
    hoof = np.zeros((n, 4, 3))
    hoof[:, :, 0] = signals["hoof_x"]
    com = np.zeros((n, 3))
    com[:, 0] = signals["com_x"]
    zeros_m = np.zeros((n, m))
    return Recording(
        variant="17D50M", muscle_names=[f"m{i}" for i in range(m)], time=t, qpos=qpos,
        qvel=np.zeros((n, model.nv)), excitation=zeros_m, activation=zeros_m,
        muscle_force=zeros_m, fibre_length=np.ones((n, m)), grf=grf, hoof_pos=hoof,
        com=com, metabolic_power=np.zeros(n),
    )


@pytest.fixture
def run_dir(tmp_path):
    (tmp_path / "history.csv").write_text(HISTORY)
    return tmp_path


def assert_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC, path
    assert len(data) > 5000, (path, len(data))


# ----------------------------------------------------------------------- history


def test_read_history_columns(run_dir):
    h = rp.read_history(run_dir / "history.csv")
    assert h["generation"].tolist() == [0, 1, 2]
    assert h["best_mcot"] == pytest.approx([3.0, 2.8, 2.6])
    assert set(k for k in h if k.startswith("best_")) == {
        "best_mcot", "best_gait", "best_joint_limit", "best_effort"}


def test_read_history_empty_and_header_only(tmp_path):
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    assert rp.read_history(empty) == {}
    header = tmp_path / "header.csv"
    header.write_text("generation,best,median\n")
    h = rp.read_history(header)
    assert set(h) == {"generation", "best", "median"}
    assert all(v.shape == (0,) for v in h.values())


def test_read_history_bad_cells_are_nan(tmp_path):
    p = tmp_path / "h.csv"
    p.write_text("generation,best\n0,1.5\n1,nan\n2,\n3\n")
    h = rp.read_history(p)
    assert h["generation"].tolist() == [0, 1, 2, 3]
    assert h["best"][0] == 1.5 and np.isnan(h["best"][1:]).all()


# -------------------------------------------------------------------- references


def test_reference_stride_length_interpolates_and_flags_extrapolation():
    assert rp.reference_stride_length(1.53) == (pytest.approx(1.84), False)
    assert rp.reference_stride_length(3.25) == (pytest.approx(2.52), False)
    mid, extra = rp.reference_stride_length(2.39)
    assert mid == pytest.approx(2.18) and not extra
    low, extra = rp.reference_stride_length(1.0)
    assert extra and low == pytest.approx(1.84 - 0.53 * 0.68 / 1.72)
    assert math.isnan(rp.reference_stride_length(math.nan)[0])


def test_walk_run_band_speeds_and_position():
    lo, hi = (rp.speed_at_froude(f) for f in rp.WALK_RUN_FROUDE)
    assert lo == pytest.approx(2.08, abs=0.01) and hi == pytest.approx(2.55, abs=0.01)
    assert rp.band_position(0.2, rp.WALK_RUN_FROUDE) == "below"
    assert rp.band_position(0.5, rp.WALK_RUN_FROUDE) == "inside"
    assert rp.band_position(0.7, rp.WALK_RUN_FROUDE) == "above"
    assert rp.band_position(math.nan, rp.WALK_RUN_FROUDE) == "n/a"


# ------------------------------------------------------------------ joint angles


def test_left_limb_joints_split_fore_hind():
    joints = rp.left_limb_joints(horse_mjcf.load("17D50M"))
    assert [n for n, _ in joints["fore"]] == ["l_sct", "l_shoulder", "l_elbow", "l_wrist"]
    assert [n for n, _ in joints["hind"]] == ["l_hip", "l_knee", "l_ankle"]
    joints19 = rp.left_limb_joints(horse_mjcf.load("19D50M"))
    assert [n for n, _ in joints19["hind"]] == ["l_hip", "l_knee", "l_ankle", "l_mtp"]


def test_stride_normalised_recovers_sinusoid(walk, recording):
    bounds = rp.steady_lh_bounds(walk)
    assert bounds.size - 1 == walk.strides["LH"]
    col = horse_mjcf.load("17D50M").joint("l_hip").qposadr[0]
    cycles = rp.stride_normalised(recording.time, recording.qpos[:, col], bounds)
    assert cycles.shape == (walk.strides["LH"], 101)
    expected = HIP_AMPLITUDE * np.sin(2 * np.pi * np.linspace(0, 1, 101))
    np.testing.assert_allclose(cycles.mean(axis=0), expected, atol=0.02)


def test_flexion_sign_follows_the_joint_table():
    """Flexion positive: the model's hip, elbow and hock flex with a negative angle, the
    shoulder, stifle and carpus with a positive one; the scapula is retraction positive."""
    assert rp.flexion_sign("l_hip") == (-1, "hip", "flexion")
    assert rp.flexion_sign("l_elbow") == (-1, "elbow", "flexion")
    assert rp.flexion_sign("l_ankle") == (-1, "hock", "flexion")
    assert rp.flexion_sign("l_knee") == (1, "stifle", "flexion")
    assert rp.flexion_sign("r_wrist") == (1, "carpus", "flexion")
    assert rp.flexion_sign("sct") == (1, "scapula", "retraction")


def test_joint_angle_cycles_flexion_positive_per_limb_stride(walk, recording):
    """Hind joints over the LH strides, fore joints over the LF strides, in degrees, flexion
    positive: l_hip = 0.3 sin(2 pi t) rad with LH touchdowns at whole seconds is a hip flexion of
    -17.2 sin(2 pi s) deg; l_elbow = 0.4 sin(2 pi t + 1) rad is an elbow flexion of
    -22.9 sin(2 pi t + 1) deg over each LF stride."""
    cycles = rp.joint_angle_cycles(recording, walk)
    s = np.linspace(0, 1, 101)
    assert cycles["hind"]["l_hip"].shape == (walk.strides["LH"], 101)
    np.testing.assert_allclose(cycles["hind"]["l_hip"].mean(axis=0),
                               -np.degrees(HIP_AMPLITUDE) * np.sin(2 * np.pi * s), atol=1.0)
    lf = rp.report_strides(walk)["LF"]
    assert cycles["fore"]["l_elbow"].shape[0] == walk.strides["LF"] == len(lf)
    t = lf[:, :1] + s[None, :] * (lf[:, 2:] - lf[:, :1])  # each LF stride, touchdown to touchdown
    np.testing.assert_allclose(cycles["fore"]["l_elbow"], -np.degrees(0.4) * np.sin(2 * np.pi * t + 1.0), atol=0.05)


def test_plot_joint_angles_names_its_convention(walk, recording):
    fig = rp.plot_joint_angles(recording, walk)
    fore, hind = fig.axes[:2]
    for ax, limb in ((fore, "LF"), (hind, "LH")):
        assert "flexion +" in ax.get_ylabel() and f"% of {limb} stride" in ax.get_xlabel()
        assert any(lb.startswith("lift-off") for lb in ax.get_legend_handles_labels()[1])
    assert {"hip", "stifle", "hock"} <= set(hind.get_legend_handles_labels()[1])
    assert "scapula (retraction +)" in fore.get_legend_handles_labels()[1]


# ------------------------------------------------------------------ convergence


def test_best_so_far_is_monotone_and_restarts_at_a_scale_step():
    best = np.array([5.0, 3.0, np.nan, 4.0, 2.0, 6.0, 7.0, 1.0])
    np.testing.assert_array_equal(rp.best_so_far(best), [5, 3, 3, 3, 2, 2, 2, 1])
    assert np.isnan(rp.best_so_far(np.array([np.nan, 2.0]))[0])
    scale = np.array([0.5, 0.5, 0.5, 0.5, 0.5, 0.4, 0.4, 0.4])
    np.testing.assert_array_equal(rp.best_so_far(best, scale), [5, 3, 3, 3, 2, 6, 6, 1])


def test_weighted_terms_only_non_zero_weights():
    history = {"best_gait": np.array([0.5, 0.2]), "best_mcot": np.array([20.0, 10.0]),
               "best_effort": np.array([3.0, 3.0])}
    terms, missing = rp.weighted_terms(history, {"gait": 100.0, "mcot": 0.1, "effort": 0.0, "stepping": 30.0})
    assert list(terms) == ["gait", "mcot"] and missing == ["stepping"]
    np.testing.assert_allclose(terms["gait"], [50.0, 20.0])
    np.testing.assert_allclose(terms["mcot"], [2.0, 1.0])


def test_plot_convergence_panels(run_dir):
    """Cost panel: best so far (monotone), generation best and median; terms panel: each term x its
    weight, zero weights left out, legend outside the axes; no measure columns, no third panel."""
    h = rp.read_history(run_dir / "history.csv")
    fig = rp.plot_convergence(h, {"gait": 10.0, "mcot": 1.0, "joint_limit": 0.0, "effort": 2.0})
    assert len(fig.axes) == 2
    ax_cost, ax_terms = fig.axes
    lines = {ln.get_label(): ln for ln in ax_cost.lines}
    assert {"generation best", "best so far", "generation median"} <= set(lines)
    so_far = lines["best so far"].get_ydata()
    assert np.all(np.diff(so_far) <= 0) and so_far[-1] == 7.5
    assert ax_cost.get_yscale() == "log"
    terms = {ln.get_label(): ln.get_ydata() for ln in ax_terms.lines}
    assert set(terms) == {"gait × 10", "mcot × 1", "effort × 2"}
    np.testing.assert_allclose(terms["gait × 10"], [8.0, 5.0, 3.0])
    assert len({ln.get_color() for ln in ax_terms.lines}) == 3
    fig.canvas.draw()
    for ax in (ax_cost, ax_terms):
        assert ax.get_legend().get_window_extent().x0 >= ax.get_window_extent().x1


def test_plot_convergence_measures_panel_and_unweighted_fallback(run_dir):
    h = dict(rp.read_history(run_dir / "history.csv"))
    h["best_mean_speed"] = np.array([1.0, 1.2, 1.3])
    h["best_time_simulated"] = np.array([5.0, 10.0, 20.0])
    fig = rp.plot_convergence(h, None, target_speed=1.25)
    assert len(fig.axes) == 4  # cost, terms, speed and its time-simulated twin
    assert "unweighted" in fig.axes[1].get_ylabel()
    assert {ln.get_label() for ln in fig.axes[1].lines} == {"mcot", "gait", "joint_limit", "effort"}
    assert "mean speed (m/s)" in {ln.get_label() for ln in fig.axes[2].lines}


def test_plot_convergence_empty_history():
    fig = rp.plot_convergence({"generation": np.array([]), "best": np.array([])})
    assert fig.axes[0].get_yscale() == "linear"


def test_plot_convergence_draws_a_fading_runs_scale(run_dir):
    """A feedforward_scale column that changes gets its own axis on the cost panel; a constant
    one (every run writes it) does not."""
    h = dict(rp.read_history(run_dir / "history.csv"))
    g = len(h["best"])
    constant = rp.plot_convergence({**h, "feedforward_scale": np.full(g, 1.0)})
    assert len(constant.axes) == 2
    fading = rp.plot_convergence({**h, "feedforward_scale": np.linspace(0.5, 0.4, g)})
    assert len(fading.axes) == 3 and "feedforward_scale" in fading.axes[2].get_ylabel()
    assert np.allclose(fading.axes[2].lines[0].get_ydata(), np.linspace(0.5, 0.4, g))


def test_campaign_weights_from_the_run_folder(tmp_path):
    assert rp.campaign_weights(tmp_path) is None
    (tmp_path / "campaign.yaml").write_text("measures:\n  weights: {gait: 100.0, mcot: 0.1}\n")
    assert rp.campaign_weights(tmp_path) == {"gait": 100.0, "mcot": 0.1}


# ------------------------------------------------------------------ contacts


def _with_grf(recording: Recording, grf: np.ndarray) -> Recording:
    return replace(recording, grf=grf)


def test_contact_events_of_a_clean_walk_are_none(walk, recording):
    events = rp.all_contact_events(recording, walk)
    for limb, ev in events.items():
        assert ev.n == walk.strides[limb] > 5
        assert ev.n_transients == ev.n_recontacts == 0 and not ev.gaps.any()


def test_contact_events_find_spikes_bounces_and_taps(walk, recording):
    """A 6 ms spike at each LF touchdown, a 3 ms loss of contact in mid-stance of RF, a 4 ms toe tap
    50 ms after each LH lift-off: each found once per stride, and only there."""
    weight = recording.body_mass * 9.81
    grf = recording.grf.copy()
    t = recording.time
    strides = rp.report_strides(walk)
    for td, lo, _ in strides["LF"]:
        i = np.searchsorted(t, td - 1e-9)
        grf[i:i + 3, 1, 2] += 0.3 * weight
    for td, lo, _ in strides["RF"]:
        i = np.searchsorted(t, 0.5 * (td + lo))
        grf[i:i + 2, 2, 2] = 0.0
    for _, lo, _ in strides["LH"]:
        i = np.searchsorted(t, lo + 0.05)
        grf[i:i + 2, 0, 2] = 0.05 * weight
    events = rp.all_contact_events(_with_grf(recording, grf), walk)
    assert events["LF"].n_transients == events["LF"].n
    assert np.all(events["LF"].transient[:, 0] < 0.01)
    assert events["RF"].gaps.tolist() == [1] * events["RF"].n
    assert events["LH"].n_recontacts == events["LH"].n_recontact_strides == events["LH"].n
    np.testing.assert_allclose(events["LH"].recontacts[0], [[0.05, 0.05]], atol=2e-3)
    assert events["RH"].n_transients == events["RH"].n_recontacts == 0 and not events["RH"].gaps.any()

    fig = rp.plot_grf(_with_grf(recording, grf), walk)
    vertical = dict(zip(("LH", "LF", "RF", "RH"), fig.axes[:4]))
    marks = {limb: {ln.get_label(): len(ln.get_xdata()) for ln in ax.lines} for limb, ax in vertical.items()}
    assert marks["LF"]["touchdown transient"] == events["LF"].n
    assert marks["LH"]["re-contact after lift-off"] == events["LH"].n
    assert "touchdown transient" not in marks["RH"]
    assert "1 re-contacts" not in vertical["LH"].get_title() and f"{events['LH'].n} re-contacts" in \
        vertical["LH"].get_title()


def test_plot_grf_mean_matches_the_gait_analysis(walk, recording):
    """Per limb a vertical and a fore-aft panel (left and right never share one); the mean over
    the stance equals the gait analysis' profile; each stride drawn."""
    fig = rp.plot_grf(recording, walk)
    assert len(fig.axes) == 8
    for j, limb in enumerate(("LH", "LF", "RF", "RH")):
        ax = fig.axes[j]
        assert ax.get_title().startswith(f"{limb}: n={walk.strides[limb]}")
        lines = [ln for ln in ax.lines if ln.get_label() == "mean ± 1 SD"]
        np.testing.assert_allclose(lines[0].get_ydata(), walk.grf_z_mean[j], atol=1e-9)
        strides = [ln for ln in ax.lines if ln.get_color() == "0.55"]
        assert len(strides) == walk.strides[limb]


def test_plot_contacts_a_few_strides_one_panel_per_limb(walk, recording):
    """A footfall diagram over 3 LH strides (not the whole rollout), then one panel per limb with its
    own vertical GRF only."""
    fig = rp.plot_contacts(recording, walk)
    bars, *panels = fig.axes
    t0, t1 = rp.contact_window(recording, walk)
    assert t1 - t0 == pytest.approx(3 * STRIDE_TIME, abs=0.01)
    assert bars.get_xlim()[1] == pytest.approx(t1) and bars.get_xlim()[0] < t0
    weight = recording.body_mass * 9.81
    for j, ax in enumerate(panels):
        (trace,) = [ln for ln in ax.lines if ln.get_linestyle() == "-"]
        x = trace.get_xdata()
        assert x[0] >= bars.get_xlim()[0] - 1e-9 and x[-1] <= t1 + 1e-9
        idx = np.searchsorted(recording.time, x[0] - 1e-9)
        np.testing.assert_allclose(trace.get_ydata(), recording.grf[idx:idx + len(x), j, 2] / weight)
    for row, collection in enumerate(bars.collections):  # one bar per stance run
        starts = sorted(p.vertices[:, 0].min() for p in collection.get_paths())
        assert len(starts) >= 4


def test_plot_contacts_without_strides_shows_the_first_seconds(recording):
    fig = rp.plot_contacts(recording, None, seconds=2.0)
    assert fig.axes[-1].get_xlim() == pytest.approx((recording.time[0], recording.time[0] + 2.0))
    assert "no steady strides" in fig.axes[0].get_title()


# ------------------------------------------------------------------------ report


def test_write_report_full(run_dir, walk, recording):
    path = rp.write_report(run_dir, recording, walk, METRICS)
    assert path == run_dir / "report" / "report.md"
    for name in rp.FIGURES.values():
        assert_png(run_dir / "report" / name)
    text = path.read_text()
    assert "walk" in text
    assert f"{walk.stride_length:.3f} m" in text  # ~1.600
    assert "1.580 m/s" in text and "2.300 J/(kg m)" in text
    # steady-window speed 1.6 m/s -> warmblood 1.84 + 0.07 * 0.68 / 1.72 = 1.868 m
    ref, extrapolated = rp.reference_stride_length(walk.mean_speed)
    assert not extrapolated and f"{ref:.2f}" in text
    assert f"{rp.percent_difference(walk.stride_length, ref):+.1f}" in text
    assert "1.61" in text and "tölt" in text
    assert "**below** the walk-run band" in text  # Fr = 1.6^2 / (9.81 * 1.11) = 0.235
    assert "Skipped" not in text and "failed" not in text
    for name in rp.FIGURES.values():
        assert f"]({name})" in text
    assert "## Ground contact" in text and f"| LH | {walk.strides['LH']} | 0 | 0 (0) | 0 (0) |" in text


def test_write_report_without_recording_or_gait(run_dir):
    metrics = {"mean_speed": 4.0, "mcot": 3.1, "fell": True}  # others missing
    path = rp.write_report(run_dir, None, None, metrics)
    text = path.read_text()
    assert_png(run_dir / "report" / "convergence.png")
    for key in ("contacts", "footfalls", "grf", "joint_angles", "stride_vs_speed"):
        assert not (run_dir / "report" / rp.FIGURES[key]).exists()
    assert text.count("_Skipped: no gait report._") == 1
    assert text.count("_Skipped: no recording._") == 4  # contacts, grf, joint angles, ground contact
    assert "n/a" in text and "| fell | yes |" in text
    assert "no stride length to compare" in text


def test_write_report_zero_strides_removes_stale_figures(run_dir, walk, recording):
    rp.write_report(run_dir, recording, walk, METRICS)
    short = analyze(**synthetic_gait("walk", duty=0.65, stride_time=1.0, speed=1.6,
                                     duration=2.5, dt=0.002))
    assert sum(short.strides.values()) == 0
    text = rp.write_report(run_dir, recording, short, METRICS).read_text()
    assert text.count(f"_Skipped: {rp.NO_STRIDES}") == 5  # 4 figures and the comparison
    for key in ("footfalls", "grf", "joint_angles", "stride_vs_speed"):
        assert not (run_dir / "report" / rp.FIGURES[key]).exists()
        assert f"### {rp.TITLES[key]}\n\n_Skipped: {rp.NO_STRIDES}" in text
    assert_png(run_dir / "report" / "convergence.png")
    assert_png(run_dir / "report" / "contacts.png")


def test_write_report_missing_history_is_noted(tmp_path, walk):
    text = rp.write_report(tmp_path, None, walk, {}).read_text()
    assert "_Skipped: no history file at" in text
    assert_png(tmp_path / "report" / "stride_vs_speed.png")


def test_plot_stride_vs_speed_needs_a_run_point():
    with pytest.raises(ValueError, match="no run point"):
        rp.plot_stride_vs_speed({"mean_speed": 0.0})


def test_save_figure_leaves_no_temp_files(tmp_path, walk):
    out = rp.save_figure(rp.plot_footfalls(walk), tmp_path / "f.png")
    assert out.read_bytes()[:8] == PNG_MAGIC
    assert [p.name for p in tmp_path.iterdir()] == ["f.png"]
