"""``simulation``: rollout timing, the initial state and the fall test."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import Field, ValidationInfo, field_validator

from .constants import HEIGHT_REFERENCES, MAX_DT, MAX_DURATION
from .fields import Flag, Integer, Number, Range, Section, choice, name_map, path_type, rule, section

__all__ = ["InitialState", "SimulationConfig", "Termination"]

_MULTIPLE_RTOL = 1e-9
_JointAngle = Annotated[Number, Range(-math.pi, math.pi, unit="rad")]
_JointVelocity = Annotated[Number, Range(-50.0, 50.0, unit="rad/s")]
_JointOffsets = name_map("joint", lambda c: c.joints, _JointAngle)
_JointVelocities = name_map("joint", lambda c: c.joints, _JointVelocity)
_Activations = name_map("muscle", lambda c: c.muscles, Annotated[Number, Range(0.0, 1.0)])
_StateFile = path_type(must_exist=True, nullable=True)
_HeightReference = choice(HEIGHT_REFERENCES)


class InitialState(Section):
    """Start of every rollout, relative to the model's 'stand' keyframe (or to ``state_file``)."""

    forward_speed: Annotated[Number, Range(-20.0, 20.0, unit="m/s")] = Field(
        0.0, description="Forward speed of the whole horse at the start (a horse's top speed is about 20 m/s).")
    pitch: Annotated[Number, Range(-1.5, 1.5, unit="rad")] = Field(
        0.0, description="Trunk pitch added at the start (about +-86 degrees at most).")
    height: Annotated[Number, Range(-0.5, 0.5, unit="m")] = Field(
        0.0, description="Trunk height added at the start (m, up positive; before ground_contact, which then "
                         "moves it); the mean of init.height when the controller optimises the trunk's state.")
    vertical_speed: Annotated[Number, Range(-5.0, 5.0, unit="m/s")] = Field(
        0.0, description="Trunk vertical speed added at the start (up positive), before stance_at_rest; the mean "
                         "of init.vertical_speed when the controller optimises the trunk's state.")
    pitch_rate: Annotated[Number, Range(-20.0, 20.0, unit="rad/s")] = Field(
        0.0, description="Trunk pitch rate added at the start, before stance_at_rest; the mean of init.pitch_rate "
                         "when the controller optimises the trunk's state.")
    perturb_speed_scale: Annotated[Number, Range(0.0, 10.0)] = Field(
        1.0, description="A perturbation of the start, applied after everything else sets it (state file, "
                         "forward_speed, the init.* parameters): the trunk's forward speed times this, before "
                         "stance_at_rest. 'reflexctl robustness --table' checks results at x0.95 and x1.05.")
    perturb_pitch: Annotated[Number, Range(-0.5, 0.5, unit="rad")] = Field(
        0.0, description="A perturbation of the start, applied after everything else sets it: trunk pitch added "
                         "(unlike pitch, which an optimised init.pitch replaces). 'reflexctl robustness --table' "
                         "checks results at +-0.02 rad.")
    joint_offsets: _JointOffsets = Field(
        default_factory=dict,
        description="Joint name -> angle added to the keyframe's (rad, within +-pi). Names are checked "
                    "against the model's limb joints.")
    ground_contact: Flag = Field(
        False,
        description="After the offsets, move the trunk vertically so that the lowest hoof sphere just touches "
                    "the floor (no start in the air or deep in the ground, whatever the offsets; SCONE's "
                    "initial-height adjustment). Off: the keyframe's own height.")
    stance_at_rest: Flag = Field(
        False,
        description="Every hoof that starts planted (lowest sphere within 1 cm of the floor, after "
                    "ground_contact) starts at rest: its limb's joint velocities are set to cancel the trunk's "
                    "forward speed at the contact point, as in mid-stance, instead of the whole horse sliding at "
                    "forward_speed.")
    state_file: _StateFile = Field(
        None,
        description="A state YAML (qpos and qvel by joint name, optionally act by muscle name) to start from "
                    "instead of 'stand' at rest; forward_speed, pitch and joint_offsets are added to it (set them "
                    "to 0 to start exactly there), and its activations, when it has them, replace the "
                    "controller's initial excitation. Relative to the campaign file's folder.")
    activations: _Activations = Field(
        default_factory=dict,
        description="Muscle name -> activation at the start ([0, 1]), replacing the controller's initial "
                    "excitation (or a state file's act) for the muscles named; the means of the init.<muscle>.act "
                    "parameters when the controller optimises the activations.")
    joint_velocities: _JointVelocities = Field(
        default_factory=dict,
        description="Joint name -> angular velocity added at the start (rad/s, within +-50), after "
                    "stance_at_rest, and to the mean of the init.<joint>.vel parameters when the controller "
                    "optimises them.")


class Termination(Section):
    """When a rollout counts as a fall and stops."""

    min_com_height: Annotated[Number, Range(0.0, 1.0, lo_open=True, hi_open=True)] = Field(
        0.75, description="Fall when the centre of mass sinks below this fraction of the reference COM height.")
    max_pitch: Annotated[Number, Range(0.0, math.pi, lo_open=True, unit="rad")] = Field(
        0.7, description="Fall when the trunk pitch leaves +-this.")
    height_reference: _HeightReference = Field(
        "initial",
        description="Reference COM height: 'initial' (the rollout's own start, as SCONE does) or 'stand' (the "
                    "'stand' keyframe, hooves on the floor). With 'initial' an optimised initial state can start "
                    "crouched and so lower its own fall threshold.")


_InitialStateSection = section(InitialState)
_TerminationSection = section(Termination)


class SimulationConfig(Section):
    """Rollout timing: physics step ``dt``, reflex update every ``control_dt``, for ``duration``."""

    duration: Annotated[Number, Range(0.0, MAX_DURATION, lo_open=True, unit="s")] = Field(
        10.0, description="Simulated time of one rollout (at most an hour).")
    dt: Annotated[Number, Range(0.0, MAX_DT, lo_open=True, unit="s")] = Field(
        0.001, description="Physics time step. At most 0.01 s: coarser steps cannot resolve the reflex delays.")
    control_dt: Annotated[Number, Range(0.0, 0.1, lo_open=True, unit="s")] = Field(
        0.005,
        description="Controller update interval: a whole multiple of dt (at least dt), at most 0.1 s (half the "
                    "longest allowed reflex delay).")
    motor_noise: Annotated[Number, Range(0.0, 1.0)] = Field(
        0.0, description="Proportional motor noise: every control step each muscle's excitation u becomes "
                         "clip(u (1 + motor_noise e), 0, 1), e ~ N(0, 1), fresh per muscle and step (as SCONE's "
                         "gait examples optimise with about 1 %). The draws are seeded by motor_noise_seed and the "
                         "row's start, so a rollout is reproducible and every candidate of a generation meets the "
                         "same noise at the same start. 0: none.")
    motor_noise_seed: Annotated[Integer, Range(0, 2**31 - 1)] = Field(
        0, description="Seed of the motor noise draws (with the start index).")
    initial_state: _InitialStateSection = Field(None, description="Start of every rollout.")
    termination: _TerminationSection = Field(None, description="When a rollout counts as a fall and stops.")

    @field_validator("control_dt")
    @classmethod
    def _whole_steps(cls, control_dt: float, info: ValidationInfo) -> float:
        dt = info.data.get("dt")
        if dt is None:
            return control_dt
        ratio = control_dt / dt
        if ratio < 1 - _MULTIPLE_RTOL:
            raise rule(f"must be >= simulation.dt ({dt:g}), got {control_dt:g}")
        if abs(ratio - round(ratio)) > _MULTIPLE_RTOL * ratio:
            raise rule(f"must be an integer multiple of simulation.dt ({dt:g}); "
                         f"{control_dt:g} / {dt:g} = {ratio:.6g}")
        return control_dt

    @property
    def control_steps(self) -> int:
        """Physics steps per controller step."""
        return round(self.control_dt / self.dt)

