"""Cost terms for gait optimisation, each reported separately and weighted on request.

Follows the SCONE tutorial gait scenarios: a gait (speed) measure, metabolic cost of
transport, joint-limit torque and an optional excitation effort term.

Shapes: N = population / batch, M = muscles, J = limited joints.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

WEIGHT_KEYS = ("mcot", "gait", "joint_limit", "effort", "stepping", "alternation", "periodicity", "assist",
               "antiphase", "feedforward", "pitch", "split", "clearance")


def cost_of_transport(
    energy_j: ArrayLike,
    body_mass: ArrayLike,
    distance_m: ArrayLike,
    min_distance: float = 1.0,
) -> np.ndarray:
    """Metabolic cost of transport, J/(kg m).

    CoT = energy / (body_mass * max(min_distance, distance)); the floor keeps
    standing still or walking backwards (negative distance) from dividing by ~0.

    Args:
        energy_j: metabolic energy, J, shape (N,).
        body_mass: body mass, kg, scalar or (N,).
        distance_m: forward COM displacement, m, shape (N,); may be negative.
        min_distance: smallest distance used in the denominator, m.

    Returns:
        Cost of transport, J/(kg m), shape (N,).
    """
    energy = np.asarray(energy_j, dtype=float)
    distance = np.maximum(min_distance, np.asarray(distance_m, dtype=float))
    return energy / (np.asarray(body_mass, dtype=float) * distance)


def speed_score(v: ArrayLike, v_min: float, v_max: float) -> np.ndarray:
    """SCONE speed score of a forward speed, dimensionless in [-1, 1].

    score = clamp(1 - violation / max(min(|v_min|, |v_max|), 0.1), -1, 1), where
    violation is how far v lies outside [v_min, v_max] (0 inside): 1 in range, falling
    linearly to -1 at twice the normalising speed outside it.

    Args:
        v: forward speed, m/s, any shape.
        v_min, v_max: target speed range, m/s.

    Returns:
        Score, same shape as v.
    """
    if v_min > v_max:
        raise ValueError(f"v_min ({v_min}) must be <= v_max ({v_max})")
    v = np.asarray(v, dtype=float)
    violation = np.maximum(v_min - v, 0.0) + np.maximum(v - v_max, 0.0)
    scale = max(min(abs(v_min), abs(v_max)), 0.1)
    return np.clip(1.0 - violation / scale, -1.0, 1.0)


def gait_score(
    time_reached: ArrayLike,
    duration: float,
    mean_speed: ArrayLike,
    v_min: float,
    v_max: float,
) -> np.ndarray:
    """SCONE-style gait measure from the mean speed, dimensionless in [0, 2].

    result = 1 - (integral of speed score dt) / duration. This closed form scores the
    *mean* speed over the simulated interval [0, time_reached] (so the integral is
    speed_score(mean_speed) * time_reached); the unsimulated time after a fall scores
    0. 0 is best (in range throughout), 1 means the score integrates to zero (e.g. an
    immediate fall), 2 is worst. :class:`MeasureAccumulator` integrates the per-step
    score instead.

    Args:
        time_reached: simulated time before termination, s, shape (N,).
        duration: intended simulation duration, s.
        mean_speed: mean forward COM speed over the simulated time, m/s, shape (N,).
        v_min, v_max: target speed range, m/s.

    Returns:
        Gait measure, shape (N,).
    """
    if duration <= 0:
        raise ValueError("duration must be > 0")
    t = np.clip(np.asarray(time_reached, dtype=float), 0.0, duration)
    return 1.0 - speed_score(mean_speed, v_min, v_max) * t / duration


def joint_limit_torque(
    q: ArrayLike, lower: ArrayLike, upper: ArrayLike, stiffness: float = 500.0
) -> np.ndarray:
    """One-sided restoring torque applied beyond each joint's range.

    tau = -stiffness * (q - clip(q, lower, upper)): zero inside the range, negative
    beyond the upper limit, positive below the lower one.

    Args:
        q: joint angles, rad, shape (N, J).
        lower, upper: joint range, rad, shape (J,).
        stiffness: limit stiffness, N m / rad.

    Returns:
        Limit torque, N m, shape (N, J).
    """
    q = np.asarray(q, dtype=float)
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    if np.any(lower > upper):
        raise ValueError("lower must be <= upper for every joint")
    return -stiffness * (q - np.clip(q, lower, upper))


def row_sum(a: ArrayLike) -> np.ndarray:
    """Sum over axis 1 of an (N, K) array in a fixed left-to-right order, (N,).

    numpy's ``sum(axis=1)`` may pick a different summation order for different N (pairwise
    for one row, column by column for several), so a simulation's measures would depend on
    the batch it ran in by the last bit; an accumulation (cumsum) is sequential by
    definition, so this keeps them bit-identical."""
    a = np.asarray(a, dtype=float)
    if a.shape[1] == 0:
        return np.zeros(a.shape[0])
    return np.cumsum(a, axis=1)[:, -1]


def _check_weights(weights: dict[str, float]) -> None:
    unknown = set(weights) - set(WEIGHT_KEYS)
    if unknown:
        raise ValueError(
            f"unknown weight key(s) {sorted(unknown)}; expected among {WEIGHT_KEYS}"
        )


def stepping_term(steps: ArrayLike, target_steps: float) -> np.ndarray:
    """Shaping term for gait initiation, dimensionless in [0, 1]: 0 when every limb took at
    least ``target_steps`` steps, 1 when none did.

    stepping = 1 - mean over limbs of min(1, steps / target_steps).

    Args:
        steps: steps per limb, shape (N, 4) (see :class:`StepCounter`).
        target_steps: steps per limb that earn full credit, > 0.
    """
    if target_steps <= 0:
        raise ValueError("target_steps must be > 0")
    steps = np.asarray(steps, dtype=float)
    return 1.0 - np.minimum(1.0, steps / target_steps).mean(axis=1)


def clearance_term(shortfall: ArrayLike, swings: ArrayLike) -> np.ndarray:
    """Shaping term for hoof clearance in swing, dimensionless in [0, 1]: the mean over all
    graded swings (every limb) of each swing's shortfall (see :class:`StepCounter`), 0 when
    every swing lifted its hoof at least the target height above its lift-off, 1 when none
    lifted it at all or no swing was graded.

    Args:
        shortfall: summed shortfalls per limb, shape (N, L).
        swings: graded swings per limb, shape (N, L).
    """
    total = np.asarray(shortfall, dtype=float).sum(axis=1)
    count = np.asarray(swings, dtype=float).sum(axis=1)
    return np.divide(total, count, out=np.ones(len(total)), where=count > 0)


def alternation_term(alone: ArrayLike, duration: float, single_fraction: float) -> np.ndarray:
    """Shaping term for left-right alternation, dimensionless in [0, 1]: 0 when in each girdle
    both limbs carried it alone for at least ``single_fraction`` x ``duration``, 1 when no
    girdle ever had one limb alone on the ground or always the same one.

    alternation = 1 - mean over girdles of min(1, min(alone_L, alone_R) / (single_fraction x duration)).

    A walk (duty factor ~0.6) leaves each limb alone in its girdle ~40 % of the time, a trot or
    pace similar; a bound or pronk (left and right in phase) and a limb held up for the whole
    run score 1.

    Args:
        alone: time each limb was the only loaded limb of its girdle, s, shape (N, 4) in
            LIMB_ORDER (LH, LF, RF, RH; girdles LH-RH and LF-RF).
        duration: intended simulation duration, s (> 0).
        single_fraction: fraction of duration per limb for full credit, in (0, 1].
    """
    if duration <= 0 or not 0 < single_fraction <= 1:
        raise ValueError("duration must be > 0 and single_fraction in (0, 1]")
    a = np.asarray(alone, dtype=float)
    per_girdle = np.stack([np.minimum(a[:, 0], a[:, 3]), np.minimum(a[:, 1], a[:, 2])], axis=1)
    return 1.0 - np.minimum(1.0, per_girdle / (single_fraction * duration)).mean(axis=1)


class AlternationMeter:
    """Accumulates, per simulation and limb, the time that limb alone carried its girdle
    (its vertical GRF above ``threshold`` N, its contralateral partner's not); shape (N, 4),
    limbs in LIMB_ORDER. Only live simulations are updated."""

    PARTNER = (3, 2, 1, 0)  # LH-RH, LF-RF

    def __init__(self, n: int, threshold: float) -> None:
        if threshold < 0:
            raise ValueError("threshold must be >= 0")
        self.threshold = float(threshold)
        self.alone = np.zeros((n, 4))

    def update(self, alive: ArrayLike, dt: float, grf_z: ArrayLike) -> None:
        """One sample covering dt s: alive (N,) bool, grf_z (N, 4) N."""
        contact = np.asarray(grf_z, dtype=float) > self.threshold
        only = contact & ~contact[:, self.PARTNER] & np.asarray(alive, dtype=bool)[:, None]
        self.alone += np.where(only, float(dt), 0.0)


GIRDLES = ((0, 3), (1, 2))  # (left, right) limb indices in LIMB_ORDER (LH, LF, RF, RH): hind, fore


ANTIPHASE_SIGNALS = ("velocity", "position")


class FiniteDifference:
    """Velocity of a sampled signal by backward differences: ``update(t, x)`` returns
    (x - x_prev) / (t - t_prev), or None for the first sample and for a sample not later than the
    previous one. Shapes as given (here (N, 4) hoof positions, m -> m/s)."""

    def __init__(self) -> None:
        self._last: tuple[float, np.ndarray] | None = None  # (t, x) of the previous sample

    def update(self, t: float, x: ArrayLike) -> np.ndarray | None:
        x = np.asarray(x, dtype=float)
        last, self._last = self._last, (float(t), x.copy())
        if last is None or t <= last[0]:
            return None
        return (x - last[1]) / (t - last[0])


class GirdlePhaseMeter:
    """Accumulates, per simulation, the moments of each hoof's fore-aft signal relative to the
    body's centre of mass over a window starting at ``start`` s, for :func:`antiphase_term`.

    ``signal`` "velocity" (default) uses the hoof's fore-aft velocity relative to the COM
    (finite difference between samples, m/s): only the stride-scale motion counts. "position"
    uses the relative position itself, m; its correlation also follows slow drifts of where
    the hooves stand under the body (one hind hoof wandering back for seconds while the other
    moves forward scores as antiphase without a single alternating stride), which the session-7
    runs exploited. Only live simulations are updated; every sample has the same weight
    (equal spacing)."""

    def __init__(self, n: int, start: float, signal: str = "velocity") -> None:
        if start < 0:
            raise ValueError("start must be >= 0")
        if signal not in ANTIPHASE_SIGNALS:
            raise ValueError(f"signal must be one of {ANTIPHASE_SIGNALS}, got {signal!r}")
        self.start, self.signal = float(start), signal
        self.count = np.zeros(n)
        self.sum = np.zeros((n, 4))
        self.sum_sq = np.zeros((n, 4))
        self.sum_cross = np.zeros((n, len(GIRDLES)))
        self._velocity = FiniteDifference()

    def update(self, alive: ArrayLike, t: float, rel_x: ArrayLike) -> None:
        """One sample at time t (s): alive (N,) bool, rel_x (N, 4) hoof x minus COM x, m."""
        rel_x = np.asarray(rel_x, dtype=float)
        if self.signal == "velocity":
            value = self._velocity.update(t, rel_x)
            if value is None:
                return
        else:
            value = rel_x
        if t < self.start:
            return
        w = np.asarray(alive, dtype=bool)
        x = np.where(w[:, None], value, 0.0)  # a dead row's NaN never enters
        self.count += w
        self.sum += x
        self.sum_sq += x * x
        self.sum_cross += np.stack([x[:, a] * x[:, b] for a, b in GIRDLES], axis=1)


class GirdleSplitMeter:
    """Accumulates, per simulation and girdle, the mean log of how far the left and right hooves'
    fore-aft velocities (relative to the COM, finite difference between samples, m/s) differ, over
    a window starting at ``start`` s, for :func:`split_term`. |difference| is floored at ``floor``
    m/s before the log, so two hooves that move exactly as one give log(floor), not -inf. Only
    live simulations are updated; every sample has the same weight (equal spacing)."""

    def __init__(self, n: int, start: float, floor: float) -> None:
        if start < 0 or floor <= 0:
            raise ValueError("start must be >= 0 and floor > 0")
        self.start, self.floor = float(start), float(floor)
        self.count = np.zeros(n)
        self.log_sum = np.zeros((n, len(GIRDLES)))
        self._velocity = FiniteDifference()

    def update(self, alive: ArrayLike, t: float, rel_x: ArrayLike) -> None:
        """One sample at time t (s): alive (N,) bool, rel_x (N, 4) hoof x minus COM x, m."""
        v = self._velocity.update(t, rel_x)
        if v is None or t < self.start:
            return
        w = np.asarray(alive, dtype=bool)
        diff = np.stack([np.abs(v[:, a] - v[:, b]) for a, b in GIRDLES], axis=1)
        logs = np.log(np.maximum(np.where(w[:, None], diff, self.floor), self.floor))  # a dead row's NaN never enters
        self.count += w
        self.log_sum += np.where(w[:, None], logs, 0.0)


def split_term(meter: GirdleSplitMeter, time_alive: ArrayLike, duration: float, target: float) -> np.ndarray:
    """Shaping term for breaking a left-right lock, dimensionless in [0, 1], per simulation (N,):
    1 when the two hooves of each girdle move exactly as one (a bound, or a lock), 0 when their
    fore-aft velocities differ by at least ``target`` m/s on the log-average (a walk, trot or
    pace: a stride's hoof swing makes them differ by ~1 m/s).

    Per girdle, s_g = clip((log target - mean log max(|v_L - v_R|, floor)) / (log target - log
    floor), 0, 1); the term is f x mean_g s_g + (1 - f), f the share of the window lived. Unlike
    :func:`antiphase_term` (a correlation, flat at r = 1, so no nearby controller of a locked
    one scores better), it grades on a log scale how small the left-right difference has
    become: the difference of a lock decays like exp(lambda t), and the log-average follows
    lambda, so CMA-ES sees a slope towards a controller whose in-phase motion is unstable.

    Args:
        meter: the accumulated window sums.
        time_alive: simulated time before a fall (duration when none), s, (N,).
        duration: intended simulation duration, s (> meter.start).
        target: left-right velocity difference, m/s (> meter.floor), for full credit.
    """
    if duration <= meter.start or target <= meter.floor:
        raise ValueError("duration must be > the window start and target > the meter's floor")
    mean_log = meter.log_sum / np.maximum(meter.count, 1.0)[:, None]
    span = np.log(target) - np.log(meter.floor)
    per_girdle = np.clip((np.log(target) - mean_log) / span, 0.0, 1.0)
    f = np.clip((np.asarray(time_alive, dtype=float) - meter.start) / (duration - meter.start), 0.0, 1.0)
    f = np.where(meter.count >= 1, f, 0.0)
    return f * per_girdle.mean(axis=1) + (1.0 - f)


def pitch_term(square_integral: ArrayLike, time_alive: ArrayLike, duration: float, max_pitch: float) -> np.ndarray:
    """RMS deviation of the trunk's pitch from the stand's, rad, per simulation (N,).

    square_integral: integral of (pitch - stand pitch)^2 over the time alive, rad^2 s, (N,).
    The time after a fall counts at the termination limit max_pitch (rad), so falling never
    lowers the term: sqrt((integral + (duration - time_alive) max_pitch^2) / duration).
    Horses walk with the trunk within a few degrees of level; a rocking trunk moves both
    hooves of a girdle together.
    """
    if duration <= 0 or max_pitch <= 0:
        raise ValueError("duration and max_pitch must be > 0")
    sq = np.asarray(square_integral, dtype=float)
    missing = np.clip(duration - np.asarray(time_alive, dtype=float), 0.0, duration)
    return np.sqrt((sq + missing * max_pitch**2) / duration)


def antiphase_term(meter: GirdlePhaseMeter, time_alive: ArrayLike, duration: float,
                   amplitude_floor: float) -> np.ndarray:
    """Shaping term for left-right antiphase, dimensionless in [0, 1], per simulation (N,):
    0 when in both girdles the left and right hooves swing fore and aft in exact antiphase
    (walk, trot, pace, tölt), 1 when in phase (bound, pronk), 0.5 when they do not move.

    Per girdle, r = cov(x_L, x_R) / max(std x_L std x_R, amplitude_floor^2) over the window
    (x a hoof's velocity, or position, relative to the COM: the meter's signal), scored
    (1 + r) / 2; the term is the girdle mean, and the part of the window after a fall scores 1:
    antiphase = f x mean_g (1 + r_g) / 2 + (1 - f), f = window time alive / window length.
    Unlike :func:`alternation_term` it is smooth in the phase lag, so it grades how far a
    bound is from a walk rather than only rewarding single support once reached.

    Args:
        meter: the accumulated window moments.
        time_alive: simulated time before a fall (duration when none), s, (N,).
        duration: intended simulation duration, s (> meter.start).
        amplitude_floor: std of the signal (m/s for velocity, m for position; > 0) below which
            the swing counts as small: tiny antiphase jitter earns little.
    """
    if duration <= meter.start or amplitude_floor <= 0:
        raise ValueError("duration must be > the window start and amplitude_floor > 0")
    k = np.maximum(meter.count, 1.0)
    mean = meter.sum / k[:, None]
    var = np.maximum(meter.sum_sq / k[:, None] - mean**2, 0.0)
    phase = []
    for g, (a, b) in enumerate(GIRDLES):
        cov = meter.sum_cross[:, g] / k - mean[:, a] * mean[:, b]
        r = np.clip(cov / np.maximum(np.sqrt(var[:, a] * var[:, b]), amplitude_floor**2), -1.0, 1.0)
        phase.append((1.0 + r) / 2.0)
    f = np.clip((np.asarray(time_alive, dtype=float) - meter.start) / (duration - meter.start), 0.0, 1.0)
    f = np.where(meter.count >= 2, f, 0.0)  # fewer than two samples: no phase to measure
    return f * np.stack(phase, axis=1).mean(axis=1) + (1.0 - f)


def mirror_permutation(names: list[str] | tuple[str, ...]) -> np.ndarray:
    """Index of each name's contralateral twin (``l_x`` <-> ``r_x``), itself for unsided names.

    Raises ValueError when a sided name has no twin."""
    names = list(names)
    where = {n: i for i, n in enumerate(names)}
    perm = np.arange(len(names))
    for i, n in enumerate(names):
        if n[:2] in ("l_", "r_"):
            twin = ("r_" if n[:2] == "l_" else "l_") + n[2:]
            if twin not in where:
                raise ValueError(f"{n!r} has no contralateral twin {twin!r}")
            perm[i] = where[twin]
    return perm


def periodicity_term(samples: ArrayLike, sample_dt: float, time_alive: ArrayLike, duration: float,
                     min_lag: float, max_lag: float, start: float, scale: float,
                     mirror: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Shaping term for a limit cycle, dimensionless in [0, 1]: 0 when the state repeats itself
    after some lag throughout the window [start, duration], 1 when it never comes close.

    For each lag T (multiples of sample_dt in [min_lag, max_lag]) and each sample time t in the
    window, c(t, T) = min(1, mean_d (s_d(t) - s_P(d)(t - T))^2 / scale^2), P the ``mirror``
    permutation (identity when None). With the left-right mirror, T is half a stride: a
    symmetric gait (walk, trot, pace, tölt) returns to its mirror image after half a cycle.
    Samples after the simulation's fall count c = 1. term = min over T of the window
    mean of c.

    Args:
        samples: state samples, shape (N, S, D), sample k taken at t = k sample_dt.
        sample_dt: s between samples.
        time_alive: simulated time of each simulation, s, (N,).
        duration: intended duration, s; samples beyond it are ignored.
        min_lag, max_lag: lag range, s, 0 < min_lag <= max_lag <= start.
        start: window start, s (< duration).
        scale: rms state difference that counts as "not repeating" (same units as samples).
        mirror: (D,) permutation of state components, or None.

    Returns:
        (term (N,), best lag (N,) s).
    """
    x = np.asarray(samples, dtype=float)
    if x.ndim != 3:
        raise ValueError(f"samples must be (N, S, D), got shape {x.shape}")
    if not 0 < min_lag <= max_lag <= start < duration or scale <= 0 or sample_dt <= 0:
        raise ValueError("need 0 < min_lag <= max_lag <= start < duration, scale > 0 and sample_dt > 0")
    n, s, _ = x.shape
    t = np.arange(s) * sample_dt
    window = np.flatnonzero((t >= start - 1e-9) & (t <= duration + 1e-9))
    if window.size == 0:
        raise ValueError(f"no samples in the window [{start}, {duration}] s")
    live = t[window][None, :] <= np.asarray(time_alive, dtype=float)[:, None] + 1e-9  # (N, W)
    y = x if mirror is None else x[:, :, np.asarray(mirror, dtype=int)]
    lags = np.arange(int(round(min_lag / sample_dt)), int(round(max_lag / sample_dt)) + 1)
    per_lag = np.empty((n, lags.size))
    for j, k in enumerate(lags):
        d = x[:, window] - y[:, window - k]
        c = np.minimum(1.0, np.mean(d * d, axis=2) / scale**2)
        per_lag[:, j] = np.where(live, c, 1.0).mean(axis=1)
    best = np.argmin(per_lag, axis=1)
    return per_lag[np.arange(n), best], lags[best] * sample_dt


class PeriodicityMeter:
    """State samples for :func:`periodicity_term`, vectorised over N, shape (N, S, D): call
    :meth:`offer` at t = 0 and after every control step; the first call and every ``every``-th
    after it store the state (sample k at k x every control steps)."""

    def __init__(self, n: int, n_samples: int, dim: int, every: int) -> None:
        if every < 1 or n_samples < 0:
            raise ValueError("every must be >= 1 and n_samples >= 0")
        self.samples = np.zeros((n, n_samples, dim))
        self.every, self._calls, self._k = int(every), 0, 0

    def offer(self, state_fn) -> None:
        """Called once per control step; ``state_fn()`` returns the (N, D) state when needed."""
        if self._calls % self.every == 0 and self._k < self.samples.shape[1]:
            self.samples[:, self._k] = state_fn()
            self._k += 1
        self._calls += 1


class StepCounter:
    """Counts steps per limb during a rollout, vectorised over N simulations x L limbs.

    A step is a swing (vertical GRF at or below ``threshold`` N) that lasts at least
    ``min_swing`` s and ends in a touchdown with the hoof at least ``min_advance`` m ahead
    (forward x) of where it lifted off. So a hoof held up, shuffled in place, or dragged
    back does not count; a limb that starts in the air starts its swing at the first sample.
    With ``partner`` ((L,) index of each limb's contralateral limb of the same girdle), a
    swing counts only if the partner was in contact at its lift-off: left and right then
    have to alternate (walk, trot, pace, gallop), while hopping both limbs of a girdle
    together (pronk, bound) earns nothing. Only live simulations are updated.

    When :meth:`update` is given hoof heights, every swing of at least ``min_swing`` s that
    ends in a touchdown (advancing or not) is also graded for clearance, for
    :func:`clearance_term`: its rise is the hoof's highest point in the swing above its height
    at lift-off, m, and its shortfall min(1, max(0, 1 - rise / clearance_target)). ``swings``
    (N, L) counts them, ``shortfall`` (N, L) sums their shortfalls.
    """

    def __init__(self, n: int, limbs: int, threshold: float, min_swing: float = 0.15,
                 min_advance: float = 0.2, partner: ArrayLike | None = None,
                 clearance_target: float = 0.08) -> None:
        if threshold < 0 or min_swing < 0:
            raise ValueError("threshold and min_swing must be >= 0")
        if clearance_target <= 0:
            raise ValueError("clearance_target must be > 0")
        self.clearance_target = float(clearance_target)
        self.lift_z = np.zeros((n, limbs))
        self.peak_z = np.zeros((n, limbs))
        self.swings = np.zeros((n, limbs), dtype=int)
        self.shortfall = np.zeros((n, limbs))
        self.threshold, self.min_swing, self.min_advance = float(threshold), float(min_swing), float(min_advance)
        self.in_swing = np.zeros((n, limbs), dtype=bool)
        self.swing_start = np.zeros((n, limbs))
        self.lift_x = np.zeros((n, limbs))
        self.steps = np.zeros((n, limbs), dtype=int)
        self.partner = None if partner is None else np.asarray(partner, dtype=int)
        if self.partner is not None and self.partner.shape != (limbs,):
            raise ValueError(f"partner must have shape ({limbs},)")
        self.supported = np.ones((n, limbs), dtype=bool)

    def update(self, alive: ArrayLike, t: float, grf_z: ArrayLike, hoof_x: ArrayLike,
               hoof_z: ArrayLike | None = None) -> None:
        """One sample at time t (s): alive (N,) bool, grf_z (N, L) N, hoof_x (N, L) m and,
        for the clearance grades, hoof_z (N, L) m."""
        alive = np.asarray(alive, dtype=bool)[:, None]
        contact = np.asarray(grf_z, dtype=float) > self.threshold
        x = np.asarray(hoof_x, dtype=float)
        lift = alive & ~self.in_swing & ~contact
        land = alive & self.in_swing & contact
        long_enough = land & (t - self.swing_start >= self.min_swing)
        good = long_enough & self.supported & (x - self.lift_x >= self.min_advance)
        self.steps += good
        if hoof_z is not None:
            z = np.asarray(hoof_z, dtype=float)
            rise = np.maximum(self.peak_z, z) - self.lift_z
            self.swings += long_enough
            self.shortfall += np.where(long_enough, np.clip(1.0 - rise / self.clearance_target, 0.0, 1.0), 0.0)
            swinging = alive & self.in_swing & ~land
            self.peak_z = np.where(lift, z, np.where(swinging, np.maximum(self.peak_z, z), self.peak_z))
            self.lift_z = np.where(lift, z, self.lift_z)
        if self.partner is not None:
            self.supported = np.where(lift, contact[:, self.partner], self.supported)
        self.in_swing = (self.in_swing | lift) & ~land
        self.swing_start = np.where(lift, t, self.swing_start)
        self.lift_x = np.where(lift, x, self.lift_x)


class MeasureAccumulator:
    """Integrates per-step measures inside a rollout loop, vectorised over N.

    Each :meth:`update` adds integrand * dt for simulations still alive; dead ones are
    frozen (their inputs may be NaN and are ignored).

    Accumulated, each shape (N,):
        energy: metabolic energy, J.
        time_alive: simulated time, s.
        speed_score_integral: integral of :func:`speed_score` from ``speed_start`` on, s.
        joint_limit_integral: integral of sum_j max(0, |tau_j| - threshold), N m s.
        effort2_integral, effort3_integral: integrals of sum_m u^2 and sum_m u^3, s.
    """

    def __init__(
        self,
        n: int,
        dt: float,
        v_min: float,
        v_max: float,
        limit_torque_threshold: float = 0.0,
        speed_start: float = 0.0,
    ) -> None:
        """Args: n simulations, dt step, s; [v_min, v_max] target speed, m/s;
        limit_torque_threshold, N m, below which joint-limit torque is free; speed_start, s:
        the gait (speed) term scores only the steps from this time on, so that the coast of a
        pushed start earns nothing."""
        if n < 1:
            raise ValueError("n must be >= 1")
        if dt <= 0:
            raise ValueError("dt must be > 0")
        if v_min > v_max:
            raise ValueError(f"v_min ({v_min}) must be <= v_max ({v_max})")
        if limit_torque_threshold < 0:
            raise ValueError("limit_torque_threshold must be >= 0")
        if speed_start < 0:
            raise ValueError("speed_start must be >= 0")
        self.n = int(n)
        self.dt = float(dt)
        self.v_min = float(v_min)
        self.v_max = float(v_max)
        self.limit_torque_threshold = float(limit_torque_threshold)
        self.speed_start = float(speed_start)
        self.elapsed = 0.0  # s: end time of the last step integrated
        zeros = lambda: np.zeros(self.n)  # noqa: E731
        self.energy = zeros()
        self.time_alive = zeros()
        self.speed_score_integral = zeros()
        self.joint_limit_integral = zeros()
        self.effort2_integral = zeros()
        self.effort3_integral = zeros()

    def _batch(self, name: str, value: ArrayLike, ndim: int) -> np.ndarray:
        arr = np.asarray(value)
        if arr.ndim != ndim or arr.shape[0] != self.n:
            raise ValueError(
                f"{name} must be {ndim}-D with leading dimension {self.n}, "
                f"got shape {arr.shape}"
            )
        return arr

    def update(
        self,
        alive_mask: ArrayLike,
        metabolic_power: ArrayLike,
        com_velocity_x: ArrayLike,
        joint_limit_torque: ArrayLike,
        excitation: ArrayLike,
    ) -> None:
        """Integrate one step of length dt where alive.

        Args:
            alive_mask: bool, shape (N,); False freezes that simulation's totals.
            metabolic_power: whole-body metabolic power, W, shape (N,).
            com_velocity_x: forward COM velocity, m/s, shape (N,).
            joint_limit_torque: limit torque per joint, N m, shape (N, J).
            excitation: muscle excitations, shape (N, M), clipped to [0, 1].
        """
        alive = self._batch("alive_mask", alive_mask, 1).astype(bool)
        power = self._batch("metabolic_power", metabolic_power, 1).astype(float)
        vx = self._batch("com_velocity_x", com_velocity_x, 1).astype(float)
        tau = self._batch("joint_limit_torque", joint_limit_torque, 2).astype(float)
        u = np.clip(self._batch("excitation", excitation, 2).astype(float), 0.0, 1.0)

        excess = row_sum(np.maximum(0.0, np.abs(tau) - self.limit_torque_threshold))
        # The step covers (elapsed, elapsed + dt]; it is scored when it starts at speed_start or later.
        scored = self.elapsed >= self.speed_start - 1e-9 * self.dt
        self.elapsed += self.dt
        increments = (
            (self.energy, power),
            (self.time_alive, np.ones(self.n)),
            (self.speed_score_integral, speed_score(vx, self.v_min, self.v_max) * float(scored)),
            (self.joint_limit_integral, excess),
            (self.effort2_integral, row_sum(u**2)),
            (self.effort3_integral, row_sum(u**3)),
        )
        for total, rate in increments:
            # np.where rather than multiplying by the mask: NaN * 0 would poison totals.
            total += np.where(alive, rate * self.dt, 0.0)

    def result(
        self,
        com_x_start: ArrayLike,
        com_x_end: ArrayLike,
        duration: float,
        body_mass: ArrayLike,
        weights: dict[str, float],
        effort_exponent: int = 2,
        stepping: ArrayLike | None = None,
        alternation: ArrayLike | None = None,
        periodicity: ArrayLike | None = None,
        assist: ArrayLike | None = None,
        antiphase: ArrayLike | None = None,
        feedforward: ArrayLike | None = None,
        pitch: ArrayLike | None = None,
        split: ArrayLike | None = None,
        clearance: ArrayLike | None = None,
        support_distance: ArrayLike | None = None,
        com_x_speed_start: ArrayLike | None = None,
    ) -> dict[str, np.ndarray]:
        """Per-term measures and their weighted sum, each shape (N,).

        Args:
            com_x_start, com_x_end: forward COM position at start / termination, m, (N,).
            duration: intended simulation duration, s.
            body_mass: body mass, kg, scalar or (N,).
            weights: weight per term, keys among "mcot", "gait", "joint_limit", "effort",
                "stepping" (the last needs ``stepping``).
            effort_exponent: 2 or 3, selects the sum u^2 or u^3 effort integral.
            stepping: the :func:`stepping_term` per simulation, (N,), or None.
            alternation: the :func:`alternation_term` per simulation, (N,), or None.
            periodicity: the :func:`periodicity_term` per simulation, (N,), or None.
            assist: mean training-aid load per body weight over the duration, (N,), or None.
            antiphase: the :func:`antiphase_term` per simulation, (N,), or None.
            feedforward: mean |feedforward excitation| (over muscles and the time alive) of the
                non-study feedforward option, (N,), or None.
            pitch: the :func:`pitch_term` per simulation, rad, (N,), or None.
            split: the :func:`split_term` per simulation, (N,), or None.
            clearance: the :func:`clearance_term` per simulation, (N,), or None.
            support_distance: forward displacement of the hooves (mean over limbs), m, (N,), or
                None. When given, "gait" is the closed form :func:`gait_score` of the mean
                speed min(COM distance, support distance) / time alive: a trunk that leans or
                glides forward over planted hooves earns no speed credit. With speed_start > 0
                both distances (this one measured by the caller) and the time run from
                speed_start, and the gait term is normalised by duration - speed_start.
            com_x_speed_start: forward COM position at speed_start, m, (N,); needed with
                support_distance when speed_start > 0 (default com_x_start).

        Returns:
            dict with
                "mcot": metabolic cost of transport, J/(kg m) (distance at least 1 m);
                "gait": 1 - integral of per-step speed score / duration, in [0, 2]
                    (unsimulated time after a fall scores 0; from speed_start on, over
                    duration - speed_start);
                "joint_limit": joint-limit torque integral / duration, N m s per s;
                "effort": effort integral / duration (sum over muscles of u^p, mean
                    over the full duration, unsimulated time counting 0);
                "stepping", "alternation", "periodicity", "assist", "antiphase", "feedforward", "pitch", "split", "clearance": as given
                    (only when given);
                "distance": forward COM displacement, m;
                "mean_speed": distance / time alive, m/s (0 if no time simulated);
                "time_simulated": time alive, s;
                "cost": sum of weights[k] * term[k].
        """
        _check_weights(weights)
        if duration <= 0:
            raise ValueError("duration must be > 0")
        if effort_exponent not in (2, 3):
            raise ValueError(f"effort_exponent must be 2 or 3, got {effort_exponent}")
        start = self._batch("com_x_start", com_x_start, 1).astype(float)
        end = self._batch("com_x_end", com_x_end, 1).astype(float)
        distance = end - start
        effort_integral = (
            self.effort2_integral if effort_exponent == 2 else self.effort3_integral
        )
        if not 0 <= self.speed_start < duration:
            raise ValueError(f"speed_start ({self.speed_start:g} s) must be < duration ({duration:g} s)")
        window = duration - self.speed_start  # s: the part of the run whose speed is scored
        if support_distance is None:
            gait = 1.0 - self.speed_score_integral / window
        else:
            if com_x_speed_start is None:
                if self.speed_start > 0:
                    raise ValueError("support_distance with speed_start > 0 needs com_x_speed_start")
                com_window = distance
            else:
                com_window = end - self._batch("com_x_speed_start", com_x_speed_start, 1).astype(float)
            travelled = np.minimum(com_window, self._batch("support_distance", support_distance, 1).astype(float))
            t_window = np.maximum(self.time_alive - self.speed_start, 0.0)
            speed = np.divide(travelled, t_window, out=np.zeros(self.n), where=t_window > 0)
            gait = gait_score(t_window, window, speed, self.v_min, self.v_max)
        terms = {
            "mcot": cost_of_transport(self.energy, body_mass, distance),
            "gait": gait,
            "joint_limit": self.joint_limit_integral / duration,
            "effort": effort_integral / duration,
        }
        for name, given in (("stepping", stepping), ("alternation", alternation), ("periodicity", periodicity),
                            ("assist", assist), ("antiphase", antiphase), ("feedforward", feedforward),
                            ("pitch", pitch), ("split", split), ("clearance", clearance)):
            if given is not None:
                terms[name] = self._batch(name, given, 1).astype(float)
            elif float(weights.get(name, 0.0)) != 0.0:
                raise ValueError(f"the {name} weight needs the {name} term")
        out = {k: v.copy() for k, v in terms.items()}
        out["distance"] = distance
        out["mean_speed"] = np.divide(
            distance,
            self.time_alive,
            out=np.zeros(self.n),
            where=self.time_alive > 0,
        )
        out["time_simulated"] = self.time_alive.copy()
        out["cost"] = sum(
            (float(w) * terms[k] for k, w in weights.items() if k in terms), start=np.zeros(self.n)
        )
        return out
