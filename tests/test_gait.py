"""Tests for reflexctl.gait on synthetic contact signals with known answers."""

import json
import math
import warnings

import numpy as np
import pytest

from reflexctl import gait
from reflexctl.gait import LIMBS, analyze, synthetic_from_stances, synthetic_gait

WALK = dict(pattern="walk", duty=0.65, stride_time=1.0, speed=1.6, duration=10.3)


@pytest.fixture(scope="module")
def walk_report() -> gait.GaitReport:
    return analyze(**synthetic_gait(**WALK))


def test_walk_classified_with_known_parameters(walk_report):
    r = walk_report
    assert r.gait == "walk"
    for limb in LIMBS:
        assert r.duty_factor[limb] == pytest.approx(0.65, abs=0.02)
        assert r.stride_length_per_limb[limb] == pytest.approx(1.6, rel=0.02)
    assert r.stride_length == pytest.approx(1.6 * 1.0, rel=0.02)
    assert r.stride_frequency == pytest.approx(1.0, rel=0.01)
    assert r.phase_lag_fore_hind == pytest.approx(0.25, abs=0.02)
    assert r.phase_lag_left_right == pytest.approx(0.5, abs=0.02)
    assert r.phase_lag_left_right_fore == pytest.approx(0.5, abs=0.02)


def test_walk_steady_stride_count(walk_report):
    # Touchdowns of limb L at (k + offset_L) s, record 10.3 s. Complete strides start
    # at 0..9 + offset while the next touchdown still falls inside the record; those
    # starting before 2 s are dropped, then the first remaining one.
    # LH (0): 2..9 -> 8 - 1; LF (0.25): 2.25..9.25 -> 8 - 1;
    # RH (0.5): 2.5..8.5 -> 7 - 1; RF (0.75): 2.75..8.75 -> 7 - 1.
    assert walk_report.strides == {"LH": 7, "LF": 7, "RF": 6, "RH": 6}
    t0, t1 = walk_report.steady_window
    assert t0 == pytest.approx(3.0, abs=0.02)
    assert t1 == pytest.approx(10.0, abs=0.02)


def test_walk_speed_and_froude(walk_report):
    assert walk_report.mean_speed == pytest.approx(1.6, rel=1e-3)
    assert walk_report.froude == pytest.approx(1.6**2 / (9.81 * 1.11), rel=2e-3)


@pytest.mark.parametrize(
    "pattern, duty, stride_time",
    [
        ("walk", 0.65, 1.0),
        ("tölt/amble", 0.45, 0.7),
        ("trot", 0.4, 0.75),
        ("pace", 0.4, 0.7),
        ("canter", 0.4, 0.6),
        ("transverse gallop", 0.3, 0.45),
        ("rotary gallop", 0.3, 0.45),
        ("half bound", 0.3, 0.45),
        ("bound", 0.3, 0.45),
    ],
)
def test_patterns_classified(pattern, duty, stride_time):
    signals = synthetic_gait(pattern, duty, stride_time, 3.0, 8.0, dt=0.002)
    assert analyze(**signals).gait == pattern


def test_trot_and_pace_lags():
    trot = analyze(**synthetic_gait("trot", 0.4, 0.75, 3.5, 8.0, dt=0.002))
    pace = analyze(**synthetic_gait("pace", 0.4, 0.7, 3.5, 8.0, dt=0.002))
    assert trot.phase_lag_fore_hind == pytest.approx(0.5, abs=0.02)
    assert gait.circ_dist(pace.phase_lag_fore_hind, 0.0) < 0.02
    assert pace.phase_lag_left_right == pytest.approx(0.5, abs=0.02)


def test_random_footfalls_irregular():
    rng = np.random.default_rng(1)
    stances = {}
    for limb in LIMBS:
        t, rows = rng.uniform(0.0, 0.5), []
        while t < 10.0:
            stride = rng.uniform(0.4, 1.4)
            rows.append((t, t + rng.uniform(0.3, 0.8) * stride))
            t += stride
        stances[limb] = rows
    r = analyze(**synthetic_from_stances(stances, speed=1.5, duration=10.0))
    assert r.gait == "irregular"


def test_too_few_strides_irregular():
    # A clean walk but only 1-2 steady strides per limb.
    r = analyze(**synthetic_gait("walk", 0.65, 1.0, 1.6, 5.3))
    assert min(r.strides.values()) < 3
    assert r.gait == "irregular"


def test_debounce_removes_blips():
    dt, bw = 0.001, 5000.0
    fz = np.zeros(1000)
    fz[100:400] = bw  # real stance, 300 ms
    fz[250:255] = 0.0  # 5 ms dropout inside stance
    fz[600:605] = bw  # 5 ms contact blip in swing
    fz[800:840] = bw  # 40 ms contact: longer than min_duration, kept
    mask = gait.stance_mask(fz, bw, dt)
    expected = np.zeros(1000, dtype=bool)
    expected[100:400] = True
    expected[800:840] = True
    np.testing.assert_array_equal(mask, expected)


def test_debounce_merges_chatter_and_drops_noise_spikes():
    dt, bw = 0.001, 5000.0
    fz = np.zeros(1000)
    fz[100:103] = fz[105:108] = fz[110:113] = bw  # touchdown chatter (3 on, 2 off)
    fz[113:400] = bw
    fz[500:900:15] = bw  # 1-sample noise spikes 14 samples apart in swing
    expected = np.zeros(1000, dtype=bool)
    expected[100:400] = True
    np.testing.assert_array_equal(gait.stance_mask(fz, bw, dt), expected)


def test_noisy_jittered_walk_still_walk():
    rng = np.random.default_rng(0)
    stances = {}
    for limb in LIMBS:
        on = np.arange(-1, 12) + gait.PATTERNS["walk"][limb] + rng.normal(0, 0.02, 13)
        stances[limb] = list(zip(on, on + 0.65 + rng.normal(0, 0.02, 13)))
    signals = synthetic_from_stances(stances, speed=1.6, duration=10.3)
    signals["grf"] += rng.normal(0, 0.01 * signals["body_weight"], signals["grf"].shape)
    r = analyze(**signals)
    assert r.gait == "walk"
    assert r.phase_lag_fore_hind == pytest.approx(0.25, abs=0.04)


def test_footfalls_ignore_edge_stances():
    time = np.arange(10) * 0.1
    mask = np.zeros((10, 4), dtype=bool)
    mask[:3, 0] = True  # LH: stance under way at the start
    mask[5:, 1] = True  # LF: stance still under way at the end
    td, lo = gait.footfalls(mask, time)
    assert td["LH"].size == 0 and lo["LH"].tolist() == pytest.approx([0.3])
    assert td["LF"].tolist() == pytest.approx([0.5]) and lo["LF"].size == 0


def test_grf_profile_half_sine_peak():
    r = analyze(**synthetic_gait("walk", 0.65, 1.0, 1.6, 10.3, peak_bw=0.6))
    for arr in (r.grf_z_mean, r.grf_z_std, r.grf_x_mean, r.grf_x_std):
        assert arr.shape == (4, gait.N_PROFILE)
    assert np.all(np.argmax(r.grf_z_mean, axis=1) == 50)
    np.testing.assert_allclose(r.grf_z_mean[:, 50], 0.6, rtol=1e-3)
    np.testing.assert_allclose(r.grf_x_mean[:, 50], 0.0, atol=2e-3)
    assert np.all(r.grf_z_std < 1e-2)


def test_zero_contact_does_not_crash():
    n = 3000
    time = np.arange(n) * 0.001
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = analyze(time, np.zeros((n, 4, 2)), np.zeros((n, 4)), time * 1.0, 5000.0)
        d = r.to_dict()
        bars = gait.footfall_bars(r)
    assert r.gait == "irregular"
    assert r.strides == {limb: 0 for limb in LIMBS}
    assert all(math.isnan(v) for v in r.duty_factor.values())
    assert d["stride_length"] is None and d["grf_z_mean"][0][0] is None
    json.dumps(d)
    assert bars == {limb: [] for limb in LIMBS}


def test_to_dict_json(walk_report):
    d = walk_report.to_dict()
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    assert back["gait"] == "walk"
    assert back["strides"]["LH"] == 7
    assert len(back["grf_z_mean"]) == 4 and len(back["grf_z_mean"][0]) == 101
    assert isinstance(back["steady_window"], list)


def test_footfall_bars_walk(walk_report):
    bars = gait.footfall_bars(walk_report, n_cycles=2)
    lh = bars["LH"]
    assert [round(a, 2) for a, _ in lh] == [0.0, 1.0]
    assert lh[0][1] == pytest.approx(0.637, abs=0.02)
    lf_starts = [a for a, _ in bars["LF"]]
    assert lf_starts == pytest.approx([0.25, 1.25], abs=0.01)
    # RF's stance from the previous cycle is clipped at 0 (touchdown at -0.25).
    assert bars["RF"][0][0] == 0.0
    avg = gait.footfall_bars(walk_report, n_cycles=1, average=True)
    assert [a for a, _ in avg["RH"]] == pytest.approx([0.0, 0.5], abs=0.01)
    for limb in LIMBS:
        assert all(0.0 <= a < b <= 2.0 for a, b in bars[limb])


def test_circular_mean_wraps():
    assert gait.circ_dist(gait.circular_mean([0.98, 0.02]), 0.0) < 1e-9
    assert gait.circular_sd([0.3, 0.3, 0.3]) == pytest.approx(0.0, abs=1e-6)
