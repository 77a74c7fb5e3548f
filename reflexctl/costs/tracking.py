"""tracking (shaping term, NOT the study's): follow a reference gait from its own states.

A reference controller (any controller, typically a hybrid with a feedforward pattern) is
replayed once; its states at the campaign's ``tracking.start_times`` become the starts of the
rollouts, and each rollout is compared, sample by sample, with the reference's own trajectory
from the same start. A sample scores min(alive_cap, mean over channels of ((x - x_ref) /
scale)^2); the channels are every joint angle but root_x (0.1 rad; trunk height 0.03 m, trunk
pitch 0.05 rad), with ``hoof_scale`` > 0 each hoof's height and fore-aft place on the trunk
(hoof_scale m), and the forward speed last (0.2 m/s). With alive_cap < 1, a live sample whose
forward speed is more than speed_band m/s off the reference's scores 1 (so that staying up pays
once the track is lost, but standing still does not); a sample after a fall scores 1. The term
is the mean over the window's samples: 0 for a perfect copy, 1 for a fall at once. Short windows
from many phases keep each rollout short of the chaos that makes long horizons rugged (multiple
shooting); the tracking curriculum (``optimize.tracking``) grows the window stage by stage.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register

SCALE_ANGLE = 0.1  # rad (~6 deg), hinge joints
SCALE_HEIGHT = 0.03  # m, trunk (root_z)
SCALE_PITCH = 0.05  # rad, trunk pitch
SCALE_SPEED = 0.2  # m/s, forward speed (root_x velocity)


@dataclass(frozen=True)
class Channels:
    """What is tracked: qpos addresses qadr (C0,), root_x's qpos and qvel addresses, hoof_scale
    (m; 0: hooves not tracked) and scale (C,) of every channel, forward speed last."""

    qadr: np.ndarray
    x_adr: int
    vx_adr: int
    hoof_scale: float
    scale: np.ndarray

    @classmethod
    def of_model(cls, model: mujoco.MjModel, hoof_scale: float = 0.0) -> "Channels":
        q, scale = [], []
        for j in range(model.njnt):
            name = model.joint(j).name
            if name == "root_x":
                continue
            q.append(model.jnt_qposadr[j])
            scale.append(SCALE_HEIGHT if name == "root_z" else SCALE_PITCH if name == "root_pitch" else SCALE_ANGLE)
        return cls(np.array(q, dtype=int), int(model.jnt_qposadr[model.joint("root_x").id]),
                   int(model.jnt_dofadr[model.joint("root_x").id]), float(hoof_scale),
                   np.array(scale + [hoof_scale] * (8 if hoof_scale > 0 else 0) + [SCALE_SPEED]))

    def values(self, qpos: np.ndarray, qvel: np.ndarray, hoof_pos: np.ndarray) -> np.ndarray:
        """(..., C) tracked values of (..., nq) positions, (..., nv) velocities and (..., 4, 3)
        hoof positions (m, world)."""
        parts = [qpos[..., self.qadr]]
        if self.hoof_scale > 0:
            parts += [hoof_pos[..., :, 2], hoof_pos[..., :, 0] - qpos[..., self.x_adr, None]]
        return np.concatenate(parts + [qvel[..., self.vx_adr, None]], axis=-1)


@dataclass(frozen=True)
class TrackingReference:
    """The reference of every start: values (K, S, C) at the rollout's S sample times after each
    of the K starts, the channels, alive_cap in (0, 1] and speed_band, m/s."""

    values: np.ndarray
    channels: Channels
    alive_cap: float = 1.0
    speed_band: float = 0.5


def sample_scores(values: np.ndarray, ref: np.ndarray, scale: np.ndarray, alive: np.ndarray,
                  alive_cap: float = 1.0, speed_band: float = 0.5) -> np.ndarray:
    """(N,) scores of one sample: values and ref (N, C), scale (C,), alive (N,) bool."""
    err = np.mean(((values - ref) / scale) ** 2, axis=-1)
    score = np.minimum(alive_cap, err)
    if alive_cap < 1.0:
        score = np.where(np.abs(values[:, -1] - ref[:, -1]) > speed_band, 1.0, score)
    return np.where(alive & np.isfinite(score), score, 1.0)


class TrackingMeter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.ref: TrackingReference = info.reference
        self.ids = np.asarray(info.start_ids, dtype=int)
        self.total = np.zeros(info.n)
        self.j = 0

    def sample(self, s: Sample) -> None:
        r = self.ref
        if self.j >= r.values.shape[1]:
            return
        values = r.channels.values(s.qpos, s.qvel, s.hoof_pos)
        self.total += sample_scores(values, r.values[self.ids, self.j], r.channels.scale, s.alive,
                                    r.alive_cap, r.speed_band)
        self.j += 1

    def finish(self, end: RolloutEnd) -> np.ndarray:
        n_samples = self.ref.values.shape[1]
        return (self.total + (n_samples - self.j)) / n_samples  # unsimulated samples score 1


@register
class Tracking(CostTerm):
    __doc__ = __doc__
    name, core = "tracking", False
    rank, default_weight = 15, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return TrackingMeter(info)

    def available(self, info: RolloutInfo) -> bool:
        return info.reference is not None
