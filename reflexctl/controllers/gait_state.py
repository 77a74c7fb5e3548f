"""Gait-state add-on (NOT the study's controller): stance and swing reflex parameters.

Enabled by ``controller.gait_state``. Every muscle has a second set of monosynaptic parameters,
``<muscle>.swing.C0`` / ``.swing.KL`` / ``.swing.KF``, used while its limb is unloaded (vertical
GRF at or below the contact threshold, undelayed); the plain names act in stance; antagonistic
pathways are the same in both phases. This is the stance/swing switching of SCONE's
GaitStateController, simplified to two states, offered to reach a gait and bootstrap the pure
form from it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np

from .base import ControlInput, Drive
from .reflex import ReflexController

if TYPE_CHECKING:
    from .layout import ReflexLayout


class GaitStateController:
    """Two reflex laws over N rows, picked per muscle by its limb's ground contact."""

    def __init__(self, layout: "ReflexLayout", drives: Sequence[Drive] = ()) -> None:
        self.layout = layout
        self.stance = ReflexController(layout, drives, "stance")
        self.swing = ReflexController(layout, (), "swing")
        self._limb = np.array(layout.muscle_limb, dtype=int)

    def reset(self, params: np.ndarray) -> None:
        self.stance.reset(params)
        self.swing.reset(params)

    def step(self, inputs: ControlInput) -> np.ndarray:
        bias = self.stance.bias(inputs.t)
        u = self.stance.excite(inputs.F, inputs.L, bias)
        return np.where(inputs.stance[:, self._limb], u, self.swing.excite(inputs.F, inputs.L, bias))

    def initial_excitation(self, params: np.ndarray, F: np.ndarray, L: np.ndarray) -> np.ndarray:
        return self.stance.initial_excitation(params, F, L)

    def outputs(self) -> dict[str, np.ndarray]:
        return self.stance.outputs()
