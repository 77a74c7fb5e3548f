"""Gait analysis of one rollout: footfalls, strides, Hildebrand phase lags, gait class.

Inputs come from one simulated rollout, sampled uniformly in time:

- ``time``   (T,) s
- ``grf``    (T, 4, 2) N, per limb [fore-aft x, vertical z]
- ``hoof_x`` (T, 4) m, forward hoof position
- ``com_x``  (T,) m, forward centre-of-mass position

T = time samples; the limb axis always follows ``LIMBS`` = (LH, LF, RF, RH).

Conventions (Hildebrand 1965, 1976, 1977):

- A stride of a limb runs from one touchdown of its hoof to the next touchdown of the
  same hoof. Duty factor = stance time / stride time.
- Phases are touchdown times of each limb within the LH stride, as a fraction of that
  stride in [0, 1): ``phases["LF"]`` is Hildebrand's lag of the ipsilateral forefoot
  behind the hindfoot ("diagonality"), ``phases["RH"]`` the left-right hind lag.
  Means over strides are circular.

Steady-state rule (``steady_strides``): per limb, drop every stride that starts before
``skip_time``, then also drop the first remaining stride (the first stride after the
start-up transient is often still settling).

The gait classification boundaries are tabulated in ``classify_gait``; a gait is
"irregular" when any limb has < 3 steady strides, the stride-time CV of a limb
exceeds 0.15 or the circular SD of a per-stride phase exceeds 0.1 (``is_regular``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

LIMBS = ("LH", "LF", "RF", "RH")
G = 9.81  # m/s^2
N_PROFILE = 101  # samples of a stance-phase GRF profile, 0..100 % stance
Bars = dict[str, list[tuple[float, float]]]  # limb -> stance (start, end), cycles

GAITS = (
    "walk",
    "tölt/amble",
    "pace",
    "trot",
    "canter",
    "transverse gallop",
    "rotary gallop",
    "half bound",
    "bound",
    "irregular",
)

# Classification boundaries; see the table in classify_gait.
SYMMETRY_TOL = 0.1  # left-right lag within 0.5 +/- this -> symmetric, cycles
PACE_BAND = 0.125  # fore-hind lag within this of 0 -> lateral couplets (pace), cycles
TROT_BAND = 0.125  # fore-hind lag within this of 0.5 -> trot (diagonal couplets)
WALK_DUTY = 0.55  # hind duty factor above this -> walk, otherwise tölt/amble
IN_PHASE = 0.05  # left-right lag within this of 0 -> pair lands together, cycles
CANTER_DIAGONAL = 0.1  # lead hind to trailing fore within this -> canter, cycles
MIN_STRIDES = 3  # fewer steady strides on any limb -> irregular
MAX_STRIDE_CV = 0.15  # stride-time coefficient of variation above this -> irregular
MAX_PHASE_SD = 0.1  # circular SD of a per-stride phase above this -> irregular, cycles

# --------------------------------------------------------------------------- helpers


def _mean(x: ArrayLike) -> float:
    """Mean of the finite values of x; NaN (without a warning) when there are none."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return float(x.mean()) if x.size else math.nan


def _std(x: ArrayLike) -> float:
    """Population SD of the finite values of x; NaN when there are none."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return float(x.std()) if x.size else math.nan


def circ_dist(a: float, b: float) -> float:
    """Distance between two phases on the unit cycle, in cycles, in [0, 0.5]."""
    d = (a - b) % 1.0
    return float(min(d, 1.0 - d))


def _mean_resultant(phases: ArrayLike) -> complex | None:
    """Mean of exp(2 pi i phase) over the finite phases (cycles); None when there are none."""
    p = np.asarray(phases, dtype=float)
    p = p[np.isfinite(p)]
    return complex(np.exp(2j * np.pi * p).mean()) if p.size else None


def circular_mean(phases: ArrayLike) -> float:
    """Circular mean of phases (cycles, shape (n,), NaNs ignored), in [0, 1); NaN if undefined."""
    z = _mean_resultant(phases)
    if z is None or abs(z) < 1e-12:  # empty, or uniformly spread: no mean direction
        return math.nan
    return float((np.angle(z) / (2 * np.pi)) % 1.0)


def circular_sd(phases: ArrayLike) -> float:
    """Circular standard deviation sqrt(-2 ln R) of phases (cycles, NaNs ignored); NaN if empty."""
    z = _mean_resultant(phases)
    if z is None:
        return math.nan
    r = min(abs(z), 1.0)  # rounding can push R above 1
    return float(np.sqrt(-2.0 * np.log(max(r, 1e-300))) / (2 * np.pi))


# ------------------------------------------------------------------ contact detection


def _runs(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Start and end (exclusive) indices of the constant runs of a 1-D bool array."""
    change = np.flatnonzero(np.diff(x.astype(np.int8))) + 1
    return np.r_[0, change], np.r_[change, x.size]


def _flip_runs(x: np.ndarray, value: bool, max_len: int) -> np.ndarray:
    """Flip interior runs equal to value that are at most max_len samples long.

    Runs touching either end of the record are kept: their true length is unknown.
    """
    starts, ends = _runs(x)
    lengths = ends - starts
    interior = (starts > 0) & (ends < x.size)
    flip = (x[starts] == value) & (lengths <= max_len) & interior
    return x ^ np.repeat(flip, lengths)


def _debounce(x: np.ndarray, min_samples: int) -> np.ndarray:
    """Remove stance and swing runs shorter than min_samples from a 1-D bool mask.

    Runs are removed from the shortest up (an alternating sequential filter), stance
    blips before swing gaps at each length: isolated noise spikes vanish before the
    gaps between them are considered, and a chattering touchdown merges into one
    stance instead of splitting it.
    """
    out = x.copy()
    for n in range(1, min_samples):
        out = _flip_runs(out, True, n)
        out = _flip_runs(out, False, n)
    return out


def stance_mask(
    grf_z: ArrayLike,
    body_weight: float,
    dt: float,
    threshold_bw: float = 0.02,
    min_duration: float = 0.03,
) -> np.ndarray:
    """Debounced stance (contact) mask from vertical GRF.

    A sample is stance when the vertical GRF exceeds threshold_bw * body_weight;
    interior stance and swing runs shorter than min_duration are then removed
    (shortest first, see ``_debounce``). Runs at the record edges are kept.

    Args:
        grf_z: vertical GRF, N, shape (T, 4) (or (T,) for one limb).
        body_weight: body weight, N.
        dt: sample interval, s.
        threshold_bw: contact threshold, fraction of body weight.
        min_duration: shortest stance or swing kept, s.

    Returns:
        Stance mask, bool, same shape as grf_z.
    """
    fz = np.asarray(grf_z, dtype=float)
    raw = fz > threshold_bw * body_weight
    min_samples = math.ceil(min_duration / dt - 1e-9)  # runs of fewer samples go
    cols = raw.reshape(raw.shape[0], -1)
    out = np.stack([_debounce(c, min_samples) for c in cols.T], axis=1)
    return out.reshape(raw.shape)


def footfalls(
    mask: ArrayLike, time: ArrayLike
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Touchdown and lift-off times per limb from a stance mask.

    A touchdown is the first stance sample after a swing sample; a lift-off is the
    first swing sample after a stance sample. A stance already under way at the first
    sample has no touchdown, and one still under way at the end has no lift-off.

    Args:
        mask: stance mask, bool, shape (T, 4).
        time: sample times, s, shape (T,).

    Returns:
        (touchdowns, liftoffs): dicts limb -> times, s, shape (n_limb,), ascending.
    """
    m = np.asarray(mask, dtype=bool)
    t = np.asarray(time, dtype=float)
    edges = np.diff(m.astype(np.int8), axis=0)
    touchdowns, liftoffs = {}, {}
    for j, limb in enumerate(LIMBS):
        touchdowns[limb] = t[np.flatnonzero(edges[:, j] == 1) + 1]
        liftoffs[limb] = t[np.flatnonzero(edges[:, j] == -1) + 1]
    return touchdowns, liftoffs


# --------------------------------------------------------------------------- strides


def limb_strides(touchdowns: ArrayLike, liftoffs: ArrayLike) -> np.ndarray:
    """Complete strides of one limb: touchdown, lift-off, next touchdown.

    Args:
        touchdowns: touchdown times, s, shape (n,), ascending.
        liftoffs: lift-off times, s, shape (m,), ascending.

    Returns:
        Strides, s, shape (k, 3) with columns [touchdown, lift-off, next touchdown].
    """
    td = np.asarray(touchdowns, dtype=float)
    lo = np.asarray(liftoffs, dtype=float)
    rows = []
    for a, b in zip(td[:-1], td[1:]):
        i = np.searchsorted(lo, a, side="right")
        if i < lo.size and lo[i] <= b:
            rows.append((a, lo[i], b))
    return np.asarray(rows, dtype=float).reshape(-1, 3)


def steady_strides(strides: np.ndarray, skip_time: float = 2.0) -> np.ndarray:
    """Steady-state strides: drop those starting before skip_time, then the first one.

    Args:
        strides: strides of one limb, s, shape (k, 3) as from limb_strides.
        skip_time: start-up time to skip, s.

    Returns:
        The steady strides, shape (k', 3), k' <= max(k - 1, 0).
    """
    kept = strides[strides[:, 0] >= skip_time]
    return kept[1:]


def duty_factors(strides: np.ndarray) -> np.ndarray:
    """Duty factor of each stride = stance time / stride time, shape (k,)."""
    return (strides[:, 1] - strides[:, 0]) / (strides[:, 2] - strides[:, 0])


def stride_lengths(
    strides: np.ndarray, time: ArrayLike, hoof_x: ArrayLike
) -> np.ndarray:
    """Stride length: forward hoof displacement between successive touchdowns, m.

    Args:
        strides: strides of one limb, s, shape (k, 3).
        time: sample times, s, shape (T,).
        hoof_x: forward position of that limb's hoof, m, shape (T,).

    Returns:
        Stride lengths, m, shape (k,).
    """
    x0 = np.interp(strides[:, 0], time, hoof_x)
    x1 = np.interp(strides[:, 2], time, hoof_x)
    return x1 - x0


def stride_phases(ref_strides: np.ndarray, touchdowns: ArrayLike) -> np.ndarray:
    """Touchdown phase of another limb within each reference stride, cycles.

    For each reference stride [a, b) the first touchdown t >= a of the other limb gives
    phase ((t - a) / (b - a)) mod 1; NaN when it comes later than 1.5 strides after a
    (the limb missed a step).

    Args:
        ref_strides: reference-limb strides, s, shape (k, 3).
        touchdowns: the other limb's touchdown times, s, shape (n,).

    Returns:
        Phases in [0, 1), shape (k,), NaN where undefined.
    """
    td = np.asarray(touchdowns, dtype=float)
    out = np.full(ref_strides.shape[0], math.nan)
    for k, (a, _, b) in enumerate(ref_strides):
        i = np.searchsorted(td, a - 1e-9)
        if i < td.size and td[i] - a < 1.5 * (b - a):
            out[k] = ((td[i] - a) / (b - a)) % 1.0
    return out


# ---------------------------------------------------------------------- GRF profiles


def stance_profiles(
    time: ArrayLike,
    force: ArrayLike,
    strides: np.ndarray,
    n_points: int = N_PROFILE,
) -> np.ndarray:
    """Force over each stance phase resampled to n_points (0..100 % stance).

    Args:
        time: sample times, s, shape (T,).
        force: one force component of one limb, any unit, shape (T,).
        strides: strides of that limb, s, shape (k, 3).
        n_points: samples per profile.

    Returns:
        Profiles, shape (k, n_points), linearly interpolated.
    """
    s = np.linspace(0.0, 1.0, n_points)
    grid = strides[:, :1] + s[None, :] * (strides[:, 1:2] - strides[:, :1])
    return np.interp(grid, time, force).reshape(-1, n_points)


def _profile_stats(profiles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean and SD over strides of profiles (k, n); NaN rows when k = 0."""
    if profiles.shape[0] == 0:
        nan = np.full(profiles.shape[1], math.nan)
        return nan, nan.copy()
    return profiles.mean(axis=0), profiles.std(axis=0)


# ------------------------------------------------------------------- classification


def froude(speed: float, hip_height: float = 1.11, g: float = G) -> float:
    """Froude number v^2 / (g h), dimensionless; speed m/s, hip_height m."""
    return float(speed**2 / (g * hip_height))


def _lead_side(lag: float) -> str:
    """Leading side of a girdle from its right-relative-to-left lag (cycles).

    The leading limb is the one that follows its partner by less than half a cycle.
    """
    return "R" if lag < 0.5 else "L"


def _classify_asymmetric(phases: Mapping[str, float]) -> str:
    """Hildebrand 1977 asymmetric gait from LH-referenced touchdown phases."""
    hind = phases["RH"] % 1.0
    fore = (phases["RF"] - phases["LF"]) % 1.0
    hind_together = circ_dist(hind, 0.0) < IN_PHASE
    fore_together = circ_dist(fore, 0.0) < IN_PHASE
    if hind_together and fore_together:
        return "bound"
    if hind_together or fore_together:
        return "half bound"
    hind_lead, fore_lead = _lead_side(hind), _lead_side(fore)
    if hind_lead != fore_lead:
        return "rotary gallop"
    trailing_fore = ("L" if fore_lead == "R" else "R") + "F"
    if circ_dist(phases[hind_lead + "H"], phases[trailing_fore]) < CANTER_DIAGONAL:
        return "canter"
    return "transverse gallop"


def classify_gait(duty_hind: float, phases: Mapping[str, float]) -> str:
    """Gait name from the hind duty factor and the footfall phases (Hildebrand).

    Phases are mean touchdown phases within the LH stride (cycles, [0, 1)), keys LIMBS:
    d = phases["LF"] (fore-hind ipsilateral lag, "diagonality"), h = phases["RH"]
    (left-right hind lag), f = phases["RF"] - phases["LF"] mod 1 (left-right fore lag),
    D = mean duty factor of LH and RH (Hildebrand plots the hindfoot duty factor).
    cd(a, b) = circ_dist, the distance on the cycle (cd(0.95, 0) = 0.05).

    | group      | condition (rows tried top to bottom)          | gait              |
    |------------|-----------------------------------------------|-------------------|
    | any        | an input is NaN                               | irregular         |
    | symmetric  | cd(h, 0.5) <= 0.1 and cd(f, 0.5) <= 0.1       |                   |
    |            | cd(d, 0) < 0.125 (d < 0.125 or d > 0.875)     | pace              |
    |            | cd(d, 0.5) <= 0.125 (0.375 <= d <= 0.625)     | trot              |
    |            | else (single-foot) and D > 0.55               | walk              |
    |            | else (single-foot) and D <= 0.55              | tölt/amble        |
    | asymmetric | otherwise                                     |                   |
    |            | cd(h, 0) < 0.05 and cd(f, 0) < 0.05           | bound             |
    |            | cd(h, 0) < 0.05 or cd(f, 0) < 0.05            | half bound        |
    |            | lead hind and lead fore on opposite sides     | rotary gallop     |
    |            | same side, cd(lead hind, trailing fore) < 0.1 | canter            |
    |            | same side otherwise                           | transverse gallop |

    The lead limb of a girdle is the one that lands less than half a cycle after its
    partner (right leads when the right-relative-to-left lag is < 0.5). Pace also
    covers the four-beat "stepping pace" (lateral couplets with D > 0.5); trot covers
    slow trots with D > 0.5. Single-foot gaits with d in (0.625, 0.875] are diagonal
    sequence: they get the same names (walk, tölt/amble); d tells the sequence.
    Pronking (all four together) falls under bound. Irregularity (too few strides or
    too much spread) is judged separately by ``is_regular``.

    Args:
        duty_hind: mean hindlimb duty factor, dimensionless.
        phases: mean touchdown phase per limb relative to LH, cycles.

    Returns:
        One of GAITS.
    """
    values = [duty_hind] + [phases.get(limb, math.nan) for limb in ("LF", "RF", "RH")]
    if not all(np.isfinite(values)):
        return "irregular"
    d = phases["LF"] % 1.0
    h = phases["RH"] % 1.0
    f = (phases["RF"] - phases["LF"]) % 1.0
    symmetric = abs(h - 0.5) <= SYMMETRY_TOL and abs(f - 0.5) <= SYMMETRY_TOL
    if not symmetric:
        return _classify_asymmetric(phases)
    if circ_dist(d, 0.0) < PACE_BAND:
        return "pace"
    if abs(d - 0.5) <= TROT_BAND:
        return "trot"
    return "walk" if duty_hind > WALK_DUTY else "tölt/amble"


def is_regular(n_strides: int, stride_cv: float, phase_sd: float) -> bool:
    """Whether a footfall pattern repeats well enough to be named.

    Regular when every limb has >= MIN_STRIDES (3) steady strides, the largest
    stride-time coefficient of variation is <= MAX_STRIDE_CV (0.15) and the largest
    circular SD of a per-stride phase is <= MAX_PHASE_SD (0.1 cycle).

    Args:
        n_strides: fewest steady strides over the limbs.
        stride_cv: largest stride-time CV over the limbs, dimensionless.
        phase_sd: largest circular SD of the LF, RF, RH phases, cycles.
    """
    if n_strides < MIN_STRIDES:
        return False
    if not (np.isfinite(stride_cv) and np.isfinite(phase_sd)):
        return False
    return stride_cv <= MAX_STRIDE_CV and phase_sd <= MAX_PHASE_SD


# --------------------------------------------------------------------------- report


def _jsonable(value: Any) -> Any:
    """Builtins-only copy of value for json: arrays to lists, NaN/inf to None."""
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (np.ndarray, list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


@dataclass
class GaitReport:
    """Gait analysis of one rollout (see ``analyze``).

    Scalars are means over the steady window; per-limb dicts are keyed by LIMBS.
    GRF profiles are in body weights, shape (4, 101) over 0..100 % stance, rows in
    LIMBS order, NaN rows for limbs without steady strides.
    """

    gait: str
    mean_speed: float  # m/s, COM displacement / time over the steady window
    froude: float  # v^2 / (g * hip_height)
    stride_length: float  # m, mean over all steady strides of all limbs
    stride_frequency: float  # Hz, 1 / mean stride time over all steady strides
    strides: dict[str, int]  # steady strides per limb
    duty_factor: dict[str, float]
    stride_length_per_limb: dict[str, float]  # m
    stride_time: dict[str, float]  # s
    phase_lag_fore_hind: float  # LF touchdown in the LH stride, cycles
    phase_lag_left_right: float  # RH touchdown in the LH stride, cycles
    phase_lag_left_right_fore: float  # RF touchdown in the LF stride, cycles
    phases: dict[str, float]  # touchdown phase per limb in the LH stride, cycles
    stride_time_cv: float  # largest stride-time CV over the limbs
    phase_sd: float  # largest circular SD of the per-stride phases, cycles
    touchdowns: dict[str, list[float]]  # s, all detected, not only steady
    liftoffs: dict[str, list[float]]  # s, all detected
    steady_window: tuple[float, float]  # s
    grf_z_mean: np.ndarray = field(repr=False)
    grf_z_std: np.ndarray = field(repr=False)
    grf_x_mean: np.ndarray = field(repr=False)
    grf_x_std: np.ndarray = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable dict: builtins, arrays as nested lists, NaN -> None."""
        return {f.name: _jsonable(getattr(self, f.name)) for f in fields(self)}


def _steady_window(
    steady: Mapping[str, np.ndarray], time: np.ndarray, skip_time: float
) -> tuple[float, float]:
    """Steady window (t0, t1), s.

    Spans the steady LH strides, so it holds whole gait cycles (mean speed is then
    free of within-cycle speed swings); falls back to the span of all limbs' steady
    strides, then to [max(skip_time, t_start), t_end].
    """
    if steady["LH"].shape[0]:
        return float(steady["LH"][0, 0]), float(steady["LH"][-1, 2])
    allrows = np.concatenate([steady[limb] for limb in LIMBS])
    if allrows.shape[0]:
        return float(allrows[:, 0].min()), float(allrows[:, 2].max())
    return float(max(skip_time, time[0])), float(time[-1])


def _mean_speed(
    time: np.ndarray, com_x: np.ndarray, window: tuple[float, float]
) -> float:
    """Mean forward speed over window, m/s; NaN for an empty window."""
    t0, t1 = window
    if t1 <= t0:
        return math.nan
    return float((np.interp(t1, time, com_x) - np.interp(t0, time, com_x)) / (t1 - t0))


def _check_inputs(
    time: np.ndarray, grf: np.ndarray, hoof_x: np.ndarray, com_x: np.ndarray
) -> None:
    """Raise ValueError on inconsistent shapes."""
    n = time.shape[0]
    if time.ndim != 1 or n < 2:
        raise ValueError(f"time must be 1-D with >= 2 samples, got shape {time.shape}")
    if grf.shape != (n, 4, 2):
        raise ValueError(f"grf must have shape ({n}, 4, 2), got {grf.shape}")
    if hoof_x.shape != (n, 4):
        raise ValueError(f"hoof_x must have shape ({n}, 4), got {hoof_x.shape}")
    if com_x.shape != (n,):
        raise ValueError(f"com_x must have shape ({n},), got {com_x.shape}")


def analyze(
    time: ArrayLike,
    grf: ArrayLike,
    hoof_x: ArrayLike,
    com_x: ArrayLike,
    body_weight: float,
    hip_height: float = 1.11,
    skip_time: float = 2.0,
    threshold_bw: float = 0.02,
    min_duration: float = 0.03,
) -> GaitReport:
    """Analyse the gait of one rollout.

    Args:
        time: sample times, s, shape (T,), uniformly sampled.
        grf: GRF per limb, N, shape (T, 4, 2), [fore-aft x, vertical z], LIMBS order.
        hoof_x: forward hoof positions, m, shape (T, 4).
        com_x: forward COM position, m, shape (T,).
        body_weight: body weight, N.
        hip_height: hip height for the Froude number, m.
        skip_time: start-up time to skip, s (see steady_strides for the rule).
        threshold_bw: contact threshold, fraction of body weight.
        min_duration: shortest stance or swing kept by the debouncer, s.

    Returns:
        GaitReport. With no steady strides it is "irregular" with zero counts and NaNs.
    """
    time = np.asarray(time, dtype=float)
    grf = np.asarray(grf, dtype=float)
    hoof_x = np.asarray(hoof_x, dtype=float)
    com_x = np.asarray(com_x, dtype=float)
    _check_inputs(time, grf, hoof_x, com_x)
    dt = float(np.median(np.diff(time)))

    mask = stance_mask(grf[:, :, 1], body_weight, dt, threshold_bw, min_duration)
    touchdowns, liftoffs = footfalls(mask, time)
    steady = {
        limb: steady_strides(limb_strides(touchdowns[limb], liftoffs[limb]), skip_time)
        for limb in LIMBS
    }

    duty = {limb: duty_factors(steady[limb]) for limb in LIMBS}
    length = {
        limb: stride_lengths(steady[limb], time, hoof_x[:, j])
        for j, limb in enumerate(LIMBS)
    }
    period = {limb: steady[limb][:, 2] - steady[limb][:, 0] for limb in LIMBS}
    per_stride_phase = {
        limb: stride_phases(steady["LH"], touchdowns[limb]) for limb in LIMBS
    }
    phases = {limb: circular_mean(per_stride_phase[limb]) for limb in LIMBS}
    fore_lr = circular_mean(stride_phases(steady["LF"], touchdowns["RF"]))

    counts = {limb: int(steady[limb].shape[0]) for limb in LIMBS}
    cvs = [_std(period[l]) / _mean(period[l]) for l in LIMBS if counts[l] >= 2]
    stride_cv = max(cvs) if len(cvs) == len(LIMBS) else math.nan
    phase_sd = max(circular_sd(per_stride_phase[l]) for l in ("LF", "RF", "RH"))

    duty_hind = _mean(np.r_[duty["LH"], duty["RH"]])
    gait = classify_gait(duty_hind, phases)
    if not is_regular(min(counts.values()), stride_cv, phase_sd):
        gait = "irregular"

    window = _steady_window(steady, time, skip_time)
    speed = _mean_speed(time, com_x, window)
    all_periods = np.concatenate([period[limb] for limb in LIMBS])
    mean_period = _mean(all_periods)

    profiles = {}
    for comp, c in (("z", 1), ("x", 0)):
        stats = [
            _profile_stats(
                stance_profiles(time, grf[:, j, c] / body_weight, steady[limb])
            )
            for j, limb in enumerate(LIMBS)
        ]
        profiles[comp] = (
            np.stack([s[0] for s in stats]),
            np.stack([s[1] for s in stats]),
        )

    return GaitReport(
        gait=gait,
        mean_speed=speed,
        froude=froude(speed, hip_height),
        stride_length=_mean(np.concatenate([length[limb] for limb in LIMBS])),
        stride_frequency=1.0 / mean_period if mean_period > 0 else math.nan,
        strides=counts,
        duty_factor={limb: _mean(duty[limb]) for limb in LIMBS},
        stride_length_per_limb={limb: _mean(length[limb]) for limb in LIMBS},
        stride_time={limb: _mean(period[limb]) for limb in LIMBS},
        phase_lag_fore_hind=phases["LF"],
        phase_lag_left_right=phases["RH"],
        phase_lag_left_right_fore=fore_lr,
        phases=phases,
        stride_time_cv=stride_cv,
        phase_sd=phase_sd,
        touchdowns={limb: touchdowns[limb].tolist() for limb in LIMBS},
        liftoffs={limb: liftoffs[limb].tolist() for limb in LIMBS},
        steady_window=window,
        grf_z_mean=profiles["z"][0],
        grf_z_std=profiles["z"][1],
        grf_x_mean=profiles["x"][0],
        grf_x_std=profiles["x"][1],
    )


# ------------------------------------------------------------------ footfall diagram


def _stance_intervals(
    touchdowns: Sequence[float], liftoffs: Sequence[float]
) -> list[tuple[float, float]]:
    """(touchdown, lift-off) pairs, s; a stance without lift-off ends at +inf."""
    lo = np.asarray(liftoffs, dtype=float)
    out = []
    for a in touchdowns:
        i = np.searchsorted(lo, a, side="right")
        out.append((float(a), float(lo[i]) if i < lo.size else math.inf))
    return out


def _bars_from_data(report: GaitReport, n_cycles: int) -> Bars:
    """Measured stances mapped onto the first n_cycles steady LH cycles."""
    t0, t1 = report.steady_window
    lh = np.asarray(report.touchdowns["LH"], dtype=float)
    bounds = lh[(lh >= t0 - 1e-9) & (lh <= t1 + 1e-9)]
    n = min(n_cycles, bounds.size - 1)
    bars: Bars = {limb: [] for limb in LIMBS}
    if n < 1:
        return bars
    bounds = bounds[: n + 1]
    cycle = np.arange(n + 1, dtype=float)
    for limb in LIMBS:
        for a, b in _stance_intervals(report.touchdowns[limb], report.liftoffs[limb]):
            a, b = max(a, bounds[0]), min(b, bounds[-1])
            if b > a:
                # piecewise-linear time -> cycle map, one LH stride per unit
                start = float(np.interp(a, bounds, cycle))
                bars[limb].append((start, float(np.interp(b, bounds, cycle))))
    return bars


def _bars_from_means(report: GaitReport, n_cycles: int) -> Bars:
    """Idealised stances from the mean phases and duty factors."""
    bars: Bars = {limb: [] for limb in LIMBS}
    for limb in LIMBS:
        phase, duty = report.phases[limb], report.duty_factor[limb]
        if not (np.isfinite(phase) and np.isfinite(duty)):
            continue
        for c in range(-1, n_cycles):
            a, b = max(c + phase, 0.0), min(c + phase + duty, float(n_cycles))
            if b > a:
                bars[limb].append((float(a), float(b)))
    return bars


def footfall_bars(
    report: GaitReport, n_cycles: int = 2, average: bool = False
) -> Bars:
    """Hildebrand footfall-diagram data: stance bars per limb in LH gait cycles.

    The x axis is time in LH strides from the first steady LH touchdown: 0..n_cycles,
    each LH stride mapped to one unit. Stances crossing the edges are clipped.

    Args:
        report: result of analyze.
        n_cycles: number of LH cycles to cover (fewer if fewer steady strides exist).
        average: False: the measured stances of the first n_cycles steady LH strides;
            True: idealised bars from the mean phases and duty factors.

    Returns:
        Dict limb -> list of (start, end) in cycles, ascending; empty lists when
        there are no steady LH strides.
    """
    if average:
        return _bars_from_means(report, n_cycles)
    return _bars_from_data(report, n_cycles)


# ---------------------------------------------------------------- synthetic signals
