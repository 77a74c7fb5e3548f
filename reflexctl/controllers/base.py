"""The one interface every controller has, batched over N rows.

The engine builds a controller for a layout (``controllers.build_controller``), calls
``reset(params)`` with the (N, P) parameter rows before a rollout and ``step(inputs)`` once
per control step; the excitation it returns (N, M) is held for ``control_dt / dt`` physics
steps. A controller owns whatever changes during a rollout (clocks, phase switches); the
engine knows this interface only, never an add-on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class ControlInput:
    """What a controller may read at one control step.

    t: time, s. F, L: (N, M) delayed normalised muscle force and fibre length (MuJoCo's
    delayed sensors). stance: (N, 4) bool, limbs in LIMB_ORDER (LH, LF, RF, RH): the hoof's
    vertical ground reaction force above the contact threshold (undelayed).
    """

    t: float
    F: np.ndarray
    L: np.ndarray
    stance: np.ndarray


class Controller(Protocol):
    """A batched controller: parameters in, excitations out."""

    def reset(self, params: np.ndarray) -> None:
        """Take the (N, P) parameter rows of the next rollout; clear any state."""

    def step(self, inputs: ControlInput) -> np.ndarray:
        """(N, M) excitation in [0, 1] for this control step."""

    def initial_excitation(self, params: np.ndarray, F: np.ndarray, L: np.ndarray) -> np.ndarray:
        """(1, M) excitation of one (P,) row at t = 0 from its (1, M) signals: the activation a
        rollout starts from, as if the controller had been running before t = 0."""

    def outputs(self) -> dict[str, np.ndarray]:
        """Named (N, M) signals of the last step that cost terms may price (e.g. "feedforward")."""


class Drive(Protocol):
    """An add-on term added to the reflex sum before the clip to [0, 1] (a feedforward pattern)."""

    name: str

    def reset(self, params: np.ndarray) -> None:
        """Take the (N, P) parameter rows."""

    def value(self, t: float) -> np.ndarray:
        """(N, M) excitation added at time t, s."""

    def value_of_row(self, params: np.ndarray, t: float) -> np.ndarray:
        """(1, M) the same for one (P,) row."""
