"""Horse-gait checks: Hildebrand lags, the M-shaped hind GRF, toe drag, rigid stops, stride."""

import math

import mujoco
import numpy as np
import pytest

import horse_mjcf
from reflexctl.gait import analyze, synthetic_gait
from reflexctl.gait.checks import (DRAG_CLEARANCE_M, WALK_CHECKS, gait_checks, grf_dip, hard_stop_fractions,
                                   hoof_clearance, ipsilateral_lags, swing_drag_fractions)


def _report(pattern, duty=0.62, stride_time=1.2, speed=1.5):
    s = synthetic_gait(pattern, duty, stride_time, speed, duration=30.0, dt=0.005)
    return analyze(s["time"], s["grf"], s["hoof_x"], s["com_x"], s["body_weight"]), s


def test_lags_of_a_lateral_sequence_walk_are_a_quarter_stride_and_of_a_pace_zero():
    walk, _ = _report("walk")
    assert ipsilateral_lags(walk) == pytest.approx((0.25, 0.25), abs=0.01)
    pace, _ = _report("pace")
    left, right = ipsilateral_lags(pace)
    assert min(left, 1 - left) < 0.01 and min(right, 1 - right) < 0.01


def test_grf_dip_is_the_valley_between_two_peaks():
    s = np.linspace(0, 1, 101)
    single = np.sin(np.pi * s)
    hump = lambda c: 0.6 * np.exp(-(((s - c) / 0.15) ** 2))  # noqa: E731
    m_shape = hump(0.25) + hump(0.75)  # two peaks, the valley at mid-stance
    assert grf_dip(single) == 0.0
    assert grf_dip(m_shape) == pytest.approx(m_shape[:50].max() - m_shape[50], abs=1e-12)
    assert grf_dip(m_shape) > 0.4
    assert math.isnan(grf_dip(np.full(101, np.nan)))


def test_a_synthetic_walk_passes_lags_and_duty_and_the_walk_needs_every_check():
    report, s = _report("walk")
    clear = {limb: 0.0 for limb in ("LH", "LF", "RF", "RH")}
    checks = gait_checks(report, clear, {"l_knee": 0.0})
    assert checks["lag_left"]["pass"] and checks["lag_right"]["pass"] and checks["duty_min"]["pass"]
    assert checks["strides"]["pass"] and checks["swing_drag"]["pass"] and checks["hard_stop"]["pass"]
    # the synthetic GRF is one half-sine per stance: not M-shaped, so not a true walk
    assert not checks["hind_grf_dip"]["pass"] and not checks["walk"]
    assert set(WALK_CHECKS) <= set(checks)
    dragging = gait_checks(report, {**clear, "LH": 0.3}, {"l_knee": 0.0})
    assert not dragging["swing_drag"]["pass"]
    stopped = gait_checks(report, clear, {"l_knee": 0.0, "r_wrist": 0.2})
    assert not stopped["hard_stop"]["pass"] and stopped["hard_stop"]["joint"] == "r_wrist"


def test_a_pace_fails_the_walk_lags_and_a_stand_gives_no_values():
    pace, _ = _report("pace")
    checks = gait_checks(pace, {}, {})
    assert not checks["lag_left"]["pass"] and not checks["walk"]
    s = synthetic_gait("walk", 0.62, 1.2, 1.5, duration=1.0, dt=0.005)  # too short for steady strides
    short = analyze(s["time"], s["grf"], s["hoof_x"], s["com_x"], s["body_weight"])
    checks = gait_checks(short, {}, {})
    assert checks["lag_left"]["value"] is None and not checks["lag_left"]["pass"]
    assert not checks["strides"]["pass"] and not checks["walk"]


def test_hoof_clearance_follows_the_body_and_swing_drag_counts_low_mid_swing_samples():
    m = horse_mjcf.load("17D50M")
    q = np.repeat(m.key("stand").qpos[None], 3, axis=0)
    q[1, m.jnt_qposadr[m.joint("root_z").id]] += 0.1
    c = hoof_clearance(m, q)
    assert c.shape == (3, 4)
    assert np.allclose(c[1] - c[0], 0.1) and np.allclose(c[0], c[2])
    report, s = _report("walk")
    low = np.zeros((len(s["time"]), 4))  # every hoof on the floor in swing: all drag
    high = np.full((len(s["time"]), 4), 10 * DRAG_CLEARANCE_M)
    assert all(v == 1.0 for v in swing_drag_fractions(s["time"], low, report).values())
    assert all(v == 0.0 for v in swing_drag_fractions(s["time"], high, report).values())


def test_hard_stop_fraction_counts_samples_at_the_rigid_limit():
    m = horse_mjcf.load("17D50M")
    q = np.repeat(m.key("stand").qpos[None], 4, axis=0)
    j = m.joint("r_wrist").id
    q[:2, m.jnt_qposadr[j]] = m.jnt_range[j][1]
    f = hard_stop_fractions(m, q)
    assert f["r_wrist"] == 0.5 and f["l_wrist"] == 0.0
    assert all(m.jnt_type[m.joint(name).id] == mujoco.mjtJoint.mjJNT_HINGE for name in f)


def test_the_report_section_lists_every_check_and_the_verdict():
    from reflexctl.report import check_lines

    report, _ = _report("walk")
    checks = gait_checks(report, {limb: 0.0 for limb in ("LH", "LF", "RF", "RH")}, {"l_knee": 0.0})
    text = "\n".join(check_lines(checks))
    assert "not a true walk" in text and "| hind_grf_dip |" in text and "FAIL" in text
    assert all(f"| {name} |" in text for name in checks if name != "walk")
    assert check_lines(None) == []
