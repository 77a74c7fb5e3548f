"""Where each muscle's delayed length and force sensors sit in MuJoCo's sensordata, and how
they are normalised into the reflex law's signals F (force / F0) and L (fibre length / L0).

The delays themselves are MuJoCo's: every muscle has a ``<muscle>_len_delayed`` and a
``<muscle>_frc_delayed`` sensor with a history buffer (``horse_mjcf.set_timestep``).
Shapes: N = batch rows, M = muscles.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from horse_mjcf.muscle_params import model_l0_f0


@dataclass(frozen=True)
class SensorMap:
    """Sensor addresses (M,) and scalings: lengthrange start lr0 (m), L0 (m), range0, F0 (N)."""

    len_adr: np.ndarray  # (M,)
    frc_adr: np.ndarray  # (M,)
    lr0: np.ndarray  # (M,) m
    l0: np.ndarray  # (M,) m
    range0: np.ndarray  # (M,)
    f0: np.ndarray  # (M,) N

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> "SensorMap":
        names = [model.actuator(i).name for i in range(model.nu)]
        len_adr = np.array([model.sensor_adr[model.sensor(f"{n}_len_delayed").id] for n in names])
        frc_adr = np.array([model.sensor_adr[model.sensor(f"{n}_frc_delayed").id] for n in names])
        l0, f0 = model_l0_f0(model)
        return cls(len_adr, frc_adr, model.actuator_lengthrange[:, 0].copy(), l0,
                   model.actuator_gainprm[:, 0].copy(), f0)

    def signals(self, sensordata: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, nsensordata) -> delayed normalised force F (N, M) and fibre length L (N, M)."""
        F = sensordata[:, self._frc] * self._neg_inv_f0
        L = (sensordata[:, self._len] - self.lr0) * self._inv_l0 + self.range0
        return F, L

    def __post_init__(self):
        # contiguous sensor blocks (as the generator writes them) read as slices, not gathers
        def block(adr):
            return slice(int(adr[0]), int(adr[0]) + len(adr)) if np.array_equal(adr, adr[0] + np.arange(len(adr))) else adr

        object.__setattr__(self, "_frc", block(self.frc_adr))
        object.__setattr__(self, "_len", block(self.len_adr))
        object.__setattr__(self, "_neg_inv_f0", -1.0 / self.f0)
        object.__setattr__(self, "_inv_l0", 1.0 / self.l0)

    def fibre_length(self, length: np.ndarray) -> np.ndarray:
        """Undelayed actuator_length (N, M) m -> normalised fibre length (N, M)."""
        return (length - self.lr0) * self._inv_l0 + self.range0
