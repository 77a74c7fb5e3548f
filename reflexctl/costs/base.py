"""The cost-term interface and its registry.

A cost term is one file in ``reflexctl/costs/``: a ``CostTerm`` subclass with its ``name``
(the key of ``measures.weights``), whether it is one of the study's terms (``core``), its
documentation (the class docstring) and its meter. During a rollout the engine gives every
meter the same per-sample view of the batch (``Sample``) and, once per control step, the
controller's named outputs; at the end ``finish`` returns the term, one value per row.
The campaign's ``measures.weights`` say how much each term counts; a term at weight 0 is still
measured and reported.

Adding a term: write ``reflexctl/costs/<name>.py`` with a ``@register``-ed ``CostTerm`` and its
meter, and give it a test. The package imports every module in its folder, so the term is
registered, becomes a ``measures.weights`` key (at its ``default_weight``) and is measured in
every rollout. Its settings are read from the campaign's ``measures`` section
(``RolloutInfo.measures``).

Shapes: N = rows of the batch, J = limited joints, M = muscles; limbs in LIMB_ORDER
(LH, LF, RF, RH).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

TERMS: dict[str, "CostTerm"] = {}


def register(cls: type["CostTerm"]) -> type["CostTerm"]:
    """Class decorator: add a term to ``TERMS`` under its ``name``."""
    if cls.name in TERMS:
        raise ValueError(f"cost term {cls.name!r} registered twice")
    TERMS[cls.name] = cls()
    return cls


@dataclass(frozen=True)
class RolloutInfo:
    """Fixed facts of one batched rollout, for building meters.

    n rows; duration, s; sample_dt, s between measure samples; control_dt, s; body_mass, kg;
    weight, N; contact_threshold, N (vertical GRF above it is ground contact); measures: the
    campaign's measures section; reference: the tracking reference (None without tracking);
    start_ids: (N,) the start each row runs from (index into the rollout's starts); dt, s, the
    physics step and control_steps, physics steps per control step; shared: state that several
    meters of this rollout read (``costs.swings.rollout_swings``); model: the rollout's MjModel
    (joint ranges and addresses for the meters that read qpos).
    """

    n: int
    duration: float
    sample_dt: float
    control_dt: float
    body_mass: float
    weight: float
    contact_threshold: float
    measures: Any
    reference: Any = None
    start_ids: Any = None
    dt: float = 0.001
    control_steps: int = 1
    shared: dict = field(default_factory=dict, compare=False)  # per-rollout state terms share (swings)
    model: Any = field(default=None, compare=False)


@dataclass(frozen=True)
class Sample:
    """The batch at one measure sample, after that sample's fall test.

    t: time, s; dt: the interval this sample stands for, s; alive (N,) bool; qpos (N, nq),
    qvel (N, nv); com (N, 3) m; u (N, M) excitation; power (N,) W metabolic, 0 where dead;
    com_vx (N,) m/s, 0 where dead; limit_torque (N, J) N m, 0 where dead; grf_z (N, 4) N;
    hoof_x (N, 4) m world; hoof_rel_x (N, 4) m, hoof x minus COM x; hoof_clearance (N, 4) m
    above the floor; hoof_pos (N, 4, 3) m world.
    """

    t: float
    dt: float
    alive: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray
    com: np.ndarray
    u: np.ndarray
    power: np.ndarray
    com_vx: np.ndarray
    limit_torque: np.ndarray
    grf_z: np.ndarray
    hoof_x: np.ndarray
    hoof_rel_x: np.ndarray
    hoof_clearance: np.ndarray
    hoof_pos: np.ndarray


@dataclass(frozen=True)
class RolloutEnd:
    """The batch at the end: duration, s; time_alive (N,) s accumulated over the samples;
    time_simulated (N,) s (duration, or the time of the fall); com_x_start, com_x_end (N,) m
    (COM x at t = 0 and at the fall or the end); com_x_window, hoof_x_window (N,), (N, 4) m:
    where the speed window (measures.speed_start) opened; hoof_x_end (N, 4) m."""

    duration: float
    time_alive: np.ndarray
    time_simulated: np.ndarray
    com_x_start: np.ndarray
    com_x_end: np.ndarray
    com_x_window: np.ndarray
    hoof_x_window: np.ndarray
    hoof_x_end: np.ndarray

    @property
    def distance(self) -> np.ndarray:
        """(N,) forward COM displacement, m."""
        return self.com_x_end - self.com_x_start


class Meter:
    """Accumulates one term over a rollout; override what the term needs."""

    def control(self, alive: np.ndarray, dt: float, outputs: dict[str, np.ndarray]) -> None:
        """Once per control step, before the physics: alive (N,), dt (s) the control step,
        outputs the controller's named (N, M) signals."""

    def sample(self, s: Sample) -> None:
        """Once per measure sample."""

    def finish(self, end: RolloutEnd) -> np.ndarray:
        """(N,) the term."""
        raise NotImplementedError


class TimeMeanMeter(Meter):
    """A term that is the integral over the time alive of a per-sample rate (N,), divided by the
    duration (the time after a fall counts 0); subclasses give ``rate``."""

    def __init__(self, info: RolloutInfo) -> None:
        self.integral = np.zeros(info.n)

    def rate(self, s: Sample) -> np.ndarray:
        raise NotImplementedError

    def sample(self, s: Sample) -> None:
        self.integral += np.where(s.alive, self.rate(s) * s.dt, 0.0)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.integral / end.duration


class CostTerm:
    """A registered term: name, core (one of the study's terms), rank (where it stands in the
    weights and reports: the study's terms first), default_weight (its weight when a campaign
    gives none) and its meter."""

    name: ClassVar[str] = ""
    core: ClassVar[bool] = False
    rank: ClassVar[int] = 100
    default_weight: ClassVar[float] = 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        raise NotImplementedError

    def available(self, info: RolloutInfo) -> bool:
        """Whether this rollout can measure the term (tracking needs a reference)."""
        return True


def row_sum(a: np.ndarray) -> np.ndarray:
    """Sum over axis 1 of an (N, K) array in a fixed left-to-right order, (N,).

    numpy's ``sum(axis=1)`` may pick a different summation order for different N (pairwise
    for one row, column by column for several), so a row's measures would depend on the
    batch it ran in by the last bit; an accumulation (cumsum) is sequential by definition."""
    a = np.asarray(a, dtype=float)
    if a.shape[1] == 0:
        return np.zeros(a.shape[0])
    return np.cumsum(a, axis=1)[:, -1]
