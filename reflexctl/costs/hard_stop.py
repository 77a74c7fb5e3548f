"""hard_stop (shaping term, NOT the study's): time spent leaning on a rigid joint stop.

The model backs each joint's limit spring (the study's joint-limit torque) with MuJoCo's rigid range
10 degrees further out (docs/model.md). A gait that rests a joint on that stop (the carpus
hyperextended through stance, say) is carried by a constraint the study's model did not have, and
turns on its stiffness. The term is the fraction of the duration during which any limited limb
hinge joint lies within the gait checks' tolerance (``gait.checks.HARD_STOP_TOL``, 0.5 degree) of
its rigid range; 0 when none ever does.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..gait.checks import at_hard_stop
from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register


def limited_hinges(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(qpos addresses (J,), lower (J,), upper (J,) rad) of the model's limited limb hinge joints."""
    js = [j for j in range(model.njnt) if model.jnt_limited[j] and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
          and not model.joint(j).name.startswith("root_")]
    return (np.array([model.jnt_qposadr[j] for j in js], dtype=int),
            np.array([model.jnt_range[j, 0] for j in js]), np.array([model.jnt_range[j, 1] for j in js]))


class HardStopMeter(Meter):
    """Accumulates, per row, the time alive with any of the joints at qpos addresses ``adr`` within
    HARD_STOP_TOL of its rigid range [lo, hi] (rad)."""

    def __init__(self, n: int, adr: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
        self.adr, self.lo, self.hi = np.asarray(adr, dtype=int), np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        self.time = np.zeros(n)

    def sample(self, s: Sample) -> None:
        at = at_hard_stop(s.qpos[:, self.adr], self.lo, self.hi).any(axis=1)
        self.time += np.where(s.alive & at, s.dt, 0.0)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.time / end.duration


@register
class HardStop(CostTerm):
    __doc__ = __doc__
    name, core = "hard_stop", False
    rank, default_weight = 14, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return HardStopMeter(info.n, *limited_hinges(info.model))

    def available(self, info: RolloutInfo) -> bool:
        return info.model is not None
