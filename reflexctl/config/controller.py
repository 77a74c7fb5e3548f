"""``controller``: the reflex controller's layout and where its parameters start."""

from __future__ import annotations

from typing import Annotated, Optional

from pydantic import Field, ValidationInfo, field_validator

from .constants import INIT_USE_MODES, LENGTH_OFFSET_MODES, MAX_DELAY
from .fields import Flag, Integer, Number, Patterns, Range, Section, choice, name_map, path_type, rule

__all__ = ["ControllerConfig"]

_Delay = Annotated[Number, Range(0.0, MAX_DELAY, hi_open=True, unit="s")]
_DelayOverrides = name_map("muscle", lambda c: c.muscles, _Delay)
_LengthOffset = choice(LENGTH_OFFSET_MODES)
_InitUse = choice(INIT_USE_MODES)
_InitSpread = choice(("file", "layout"))
_InitFile = path_type(must_exist=True, nullable=True)


class CloneConfig(Section):
    """Start the gains from a fit to another controller's excitations (behavioural cloning; an
    add-on of the curriculum, NOT the study's method): the reference is replayed to ``end``, and
    the constant gains that best reproduce its excitations from the delayed forces and lengths
    it read over [start, end] (bounded least squares with a ridge towards the reference's own
    values of the same names; a sample at the clip costs nothing while the fit lies beyond it)
    become the initial mean."""

    reference: path_type(must_exist=False, nullable=False) = Field(
        description="Run folder of the controller to clone (its best.yaml under its campaign.yaml).",
        json_schema_extra={"sweep": False})
    start: Annotated[Number, Range(0.0, 3600.0)] = Field(
        0.0, description="Start of the fitted window in the reference's rollout, s (skip its start-up).")
    end: Annotated[Number, Range(0.0, 3600.0, lo_open=True)] = Field(
        description="End of the fitted window, s; the reference must not fall before it.")
    ridge: Annotated[Number, Range(0.0, 1.0)] = Field(
        1e-6, description="Weight of the pull towards the reference's own gains (0: none).")


# initial-state flag -> (the flag it needs, why), checked in ControllerConfig._needs_its_base
_INITIAL_STATE_NEEDS = {
    "optimize_initial_velocities": ("optimize_initial_state", " (velocities are initial-state parameters)"),
    "optimize_initial_trunk_state": ("optimize_initial_velocities", ""),
    "optimize_initial_activations": ("optimize_initial_state", " (activations are initial-state parameters)"),
}


class ControllerConfig(Section):
    """Reflex controller layout (the study's constant-gain law U = C0 + kF*F + kL*L and its options)
    and where its parameters start."""

    symmetric: Flag = Field(
        True, description="Left and right share one parameter each (names drop the l_/r_ prefix).")
    antagonistic: Flag = Field(
        True, description="Include the antagonistic pathways (feedback from a muscle to each same-side muscle "
                          "with the opposite moment arm on a joint both cross), as in the study.")
    length_offset: _LengthOffset = Field(
        "none",
        description="Length feedback offset, SCONE-style, with one optimised L0ref per length pathway: 'none' "
                    "(kL*L, the study's), 'free' (kL*(L - L0ref)) or 'rectified' (kL*max(0, L - L0ref): a "
                    "stretch reflex silent below its threshold).")
    delay_overrides: _DelayOverrides = Field(
        default_factory=dict,
        description="Muscle name -> one-way neural delay in s, in [0, 0.2), replacing the layout's default "
                    "for that muscle. Names are checked against the model's muscles.")
    delay_scale: Annotated[Number, Range(0.0, 10.0, lo_open=True)] = Field(
        1.0, description="Every muscle's delay times this factor (1: the model's delays).")
    init_file: _InitFile = Field(
        None,
        description="A parameter file (mean, std and best per parameter) the initial CMA-ES mean and spreads "
                    "come from; relative to the campaign file's folder, absolute once resolved. null: the "
                    "layout's defaults.")
    init_use: _InitUse = Field(
        "mean", description="Which column of init_file is the initial mean: 'mean' or 'best'.")
    init_spread: _InitSpread = Field(
        "file", description="Where the initial spreads come from: 'file' (init_file's std column, where it has "
                            "one) or 'layout' (the layout's default spreads, e.g. to search widely around a "
                            "converged result).")
    init_std_scale: Annotated[Number, Range(0.0, 100.0, lo_open=True)] = Field(
        1.0, description="The init file's spreads times this factor.")
    free: Patterns = Field(
        ("*",),
        description="Glob patterns over parameter names to optimise (a pattern starting with '!' excludes, e.g. "
                    "['*', '!*-*'] frees all but the antagonistic pathways); the others are held at their initial "
                    "value. Cannot be swept.",
        json_schema_extra={"sweep": False},
    )
    optimize_initial_state: Flag = Field(
        True, description="Optimise the initial state too (init.forward_speed, init.pitch, init.<joint> "
                          "parameters).")
    optimize_initial_velocities: Flag = Field(
        False, description="Add init.<joint>.vel (rad/s) per limb joint to the initial-state parameters (needs "
                           "optimize_initial_state).")
    optimize_initial_trunk_state: Flag = Field(
        False, description="Add the trunk's init.height (m), init.vertical_speed (m/s) and init.pitch_rate "
                           "(rad/s) to the initial-state parameters (needs optimize_initial_velocities), so that a "
                           "start from 'stand' can hold a whole mid-stride state as its own parameters "
                           "('reflexctl own-start').")
    optimize_initial_activations: Flag = Field(
        False, description="Add init.<muscle>.act (the activation at the start, in [0, 1], per muscle and side) to "
                           "the initial-state parameters (needs optimize_initial_state): a pure reflex controller's "
                           "activations in mid-gait follow its delayed sensor history, which no posture gives back, "
                           "so a mid-gait start of its own holds them ('reflexctl own-start').")
    gait_state: Flag = Field(
        False,
        description="Add-on, NOT the study's constant-gain controller: switch each muscle between stance and "
                    "swing monosynaptic parameters (<muscle>.swing.*) by its limb's ground contact.")
    feedforward_harmonics: Annotated[Integer, Range(0, 4)] = Field(
        0,
        description="Add-on, NOT the study's controller: K > 0 adds a periodic pattern of K harmonics per muscle "
                    "(parameters <muscle>.ff.a<k> / .ff.b<k> and ff.frequency in Hz; the right side half a stride "
                    "behind) to the reflex sum. 0: off.")
    clone_from: Optional[CloneConfig] = Field(
        None, description="Start the gains from a fit to another controller's excitations (null: off); "
                          "see its keys.", json_schema_extra={"sweep": False})
    feedforward_scale: Annotated[Number, Range(0.0, 10.0)] = Field(
        1.0,
        description="Multiplies the feedforward pattern (0 gives exactly the pure reflex controller): a sweep "
                    "over it, each step from the previous best, or optimizer.fade_to fades the pattern out.")

    @field_validator("optimize_initial_velocities", "optimize_initial_trunk_state", "optimize_initial_activations")
    @classmethod
    def _needs_its_base(cls, value: bool, info: ValidationInfo) -> bool:
        needed, why = _INITIAL_STATE_NEEDS[info.field_name]
        if value and info.data.get(needed) is False:
            raise rule(f"needs controller.{needed}: true{why}")
        return value
