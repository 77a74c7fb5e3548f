"""Controllers: the study's reflex law and add-ons behind one batched interface.

``build_controller(layout)`` composes what a layout asks for: the study's ``ReflexController``
(constant gains and offsets), with the feedforward pattern as a drive when
``feedforward_harmonics`` > 0 and a non-zero scale, switched by ``GaitStateController`` when
``gait_state`` is on. Add-ons are NOT the study's controller.
"""

from __future__ import annotations

from .base import ControlInput, Controller, Drive
from .feedforward import FeedforwardDrive, FeedforwardPattern, feedforward_pattern
from .gait_state import GaitStateController
from .layout import (LENGTH_OFFSETS, InitialState, ParameterFileError, ParamSpec, ReflexLayout, antagonistic_pairs,
                     layout_from_campaign,
                     muscle_limbs, read_parameter_file, read_state_file, side_free, symmetric_parameter_name)
from .reflex import ReflexController, ReflexGains, SparseGains, excitation, reflex_sum, row_gains
from .sensors import SensorMap

__all__ = [
    "ControlInput", "Controller", "Drive", "FeedforwardDrive", "FeedforwardPattern", "GaitStateController",
    "InitialState", "LENGTH_OFFSETS", "ParamSpec", "ParameterFileError", "ReflexController", "ReflexGains",
    "ReflexLayout", "SensorMap", "SparseGains", "antagonistic_pairs", "build_controller", "excitation",
    "feedforward_pattern", "is_pure", "layout_from_campaign", "muscle_limbs", "read_parameter_file", "read_state_file", "reflex_sum",
    "row_gains", "side_free", "symmetric_parameter_name",
]


def build_controller(layout: ReflexLayout) -> Controller:
    """The controller a layout describes (see the module docstring)."""
    drives = [FeedforwardDrive(layout)] if layout.feedforward_harmonics and layout.feedforward_scale else []
    if layout.gait_state:
        return GaitStateController(layout, drives)
    return ReflexController(layout, drives)


def is_pure(layout: ReflexLayout) -> bool:
    """Whether the layout is the study's controller: no gait state, no (non-zero) feedforward pattern."""
    return not layout.gait_state and not (layout.feedforward_harmonics and layout.feedforward_scale)
