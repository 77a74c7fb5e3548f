"""Tests for reflexctl.report on a synthetic walk (figures, markdown, references)."""

import math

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


def test_write_report_without_recording_or_gait(run_dir):
    metrics = {"mean_speed": 4.0, "mcot": 3.1, "fell": True}  # others missing
    path = rp.write_report(run_dir, None, None, metrics)
    text = path.read_text()
    assert_png(run_dir / "report" / "convergence.png")
    assert_png(run_dir / "report" / "stride_vs_speed.png")
    for key in ("footfalls", "grf", "joint_angles"):
        assert not (run_dir / "report" / rp.FIGURES[key]).exists()
    assert text.count("_Skipped: no gait report._") == 2
    assert "_Skipped: no recording._" in text
    assert "n/a" in text and "| fell | yes |" in text
    assert "**above** the walk-run band" in text  # Fr = 16 / 10.89 = 1.47
    assert "extrapolated" in text


def test_write_report_zero_strides_removes_stale_figures(run_dir, walk, recording):
    rp.write_report(run_dir, recording, walk, METRICS)
    short = analyze(**synthetic_gait("walk", duty=0.65, stride_time=1.0, speed=1.6,
                                     duration=2.5, dt=0.002))
    assert sum(short.strides.values()) == 0
    text = rp.write_report(run_dir, recording, short, METRICS).read_text()
    assert text.count("_Skipped: the gait report has no strides._") == 3
    assert not (run_dir / "report" / "footfalls.png").exists()
    assert_png(run_dir / "report" / "convergence.png")


def test_write_report_missing_history_is_noted(tmp_path):
    text = rp.write_report(tmp_path, None, None, {}).read_text()
    assert "_Skipped: no history file at" in text
    assert_png(tmp_path / "report" / "stride_vs_speed.png")


def test_plot_convergence_empty_history():
    fig = rp.plot_convergence({"generation": np.array([]), "best": np.array([])})
    assert fig.axes[0].get_yscale() == "linear"


def test_plot_convergence_log_scale_when_positive(run_dir):
    fig = rp.plot_convergence(rp.read_history(run_dir / "history.csv"))
    assert fig.axes[0].get_yscale() == "log"
    assert fig.axes[1].get_yscale() == "linear"  # best_joint_limit reaches 0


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


def test_save_figure_leaves_no_temp_files(tmp_path, walk):
    out = rp.save_figure(rp.plot_footfalls(walk), tmp_path / "f.png")
    assert_png(out)
    assert [p.name for p in tmp_path.iterdir()] == ["f.png"]


def test_plot_contacts_draws_one_bar_per_stance(recording):
    """Contact timeline: per limb as many bars as stance runs in the vertical GRF, each
    starting at a touchdown; works without strides (it only needs the recording)."""
    from reflexctl.gait import stance_mask

    fig = rp.plot_contacts(recording)
    ax_bar = fig.axes[0]
    weight = recording.body_mass * 9.81
    mask = stance_mask(recording.grf[:, :, 2], weight, 0.002)
    for row, collection in enumerate(ax_bar.collections):
        runs = np.flatnonzero(np.diff(np.r_[0, mask[:, row].astype(int), 0]))[::2]
        starts = sorted(p.vertices[:, 0].min() for p in collection.get_paths())
        assert len(starts) == len(runs) > 5
        assert np.allclose(starts, recording.time[runs])
