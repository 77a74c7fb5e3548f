"""``measures``: the cost terms, their weights and the settings of each."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from .constants import ANTIPHASE_SIGNALS, DEFAULT_WEIGHTS, MAX_DURATION, SPEED_SOURCES
from .fields import Flag, Number, Range, Section, choice, name_map

__all__ = ["MeasuresConfig"]

_Weight = Annotated[Number, Range(0.0, 1e6)]
_Weights = name_map("weight", lambda c: tuple(DEFAULT_WEIGHTS), _Weight, DEFAULT_WEIGHTS)
_EffortExponent = choice((2, 3))
_AntiphaseSignal = choice(ANTIPHASE_SIGNALS)
_SpeedFrom = choice(SPEED_SOURCES)
_Start = Range(0.0, MAX_DURATION, unit="s")


class MeasuresConfig(Section):
    """Cost terms: the study's gait speed, MCOT, joint limit and effort, and shaping add-ons (stepping,
    alternation, antiphase, clearance, drag, grf_dip, hard_stop, lag,
    feedforward) that are NOT the study's, all weight 0 by default."""

    target_speed: Annotated[Number, Range(0.0, 20.0, unit="m/s")] = Field(
        1.5, description="Centre of the gait term's speed band (a horse's top speed is about 20 m/s).")
    speed_tolerance: Annotated[Number, Range(0.0, 5.0, unit="m/s")] = Field(
        0.1, description="Half width of the speed band: the gait term is 0 while the forward speed stays within "
                         "target_speed +- this.")
    weights: _Weights = Field(
        default_factory=lambda: dict(DEFAULT_WEIGHTS),
        description="Cost term -> weight (each in [0, 1e6]); the cost is the weighted sum of the terms. Always "
                    "holds every term; given keys replace the defaults one by one. gait, mcot, joint_limit and "
                    "effort are the study's; the others are shaping add-ons.")
    effort_exponent: _EffortExponent = Field(
        2, description="Effort term: the mean over the run of the sum over muscles of u^p (u the excitation), p "
                       "this exponent.")
    slow_twitch: Annotated[Number, Range(0.0, 1.0)] = Field(
        0.5, description="Fraction of slow-twitch fibres in the metabolic (MCOT) model.")
    basal_rate: Annotated[Number, Range(0.0, 10.0, unit="W/kg")] = Field(
        1.51, description="Basal metabolic rate (per kg of body mass) added to the muscles' metabolic power in "
                          "the MCOT (SCONE's value).")
    step_rate: Annotated[Number, Range(0.0, 10.0, lo_open=True, unit="1/s")] = Field(
        0.8,
        description="Stepping term: steps per limb per s for full credit. The term is 1 - mean over limbs of "
                    "min(1, steps / (step_rate x duration)).")
    min_swing: Annotated[Number, Range(0.0, 2.0, unit="s")] = Field(
        0.15, description="Stepping and clearance terms: the shortest swing that counts as a step.")
    min_advance: Annotated[Number, Range(-5.0, 5.0, unit="m")] = Field(
        0.2, description="Stepping term: a step must land at least this far ahead of its lift-off.")
    step_needs_support: Flag = Field(
        True,
        description="Stepping term: a step counts only if it starts while the other limb of its girdle is "
                    "loaded, so that left and right alternate; hopping both together earns nothing.")
    alternation_fraction: Annotated[Number, Range(0.0, 1.0, lo_open=True)] = Field(
        0.3,
        description="Alternation term: 1 - mean over girdles of min(1, min(time left alone, time right alone) / "
                    "(alternation_fraction x duration)), 'alone' meaning the only loaded limb of its girdle; in "
                    "phase (bound, pronk) scores 1, a walk or trot 0.")
    antiphase_start: Annotated[Number, _Start] = Field(
        1.0,
        description="Antiphase term: start of its window [antiphase_start, duration]; must be below "
                    "simulation.duration when the antiphase weight is > 0. Per girdle the correlation r of the "
                    "left and right hooves' fore-aft signals relative to the COM scores (1 + r) / 2: 0 in exact "
                    "antiphase (walk, trot, pace), 1 in phase (bound, pronk); after a fall the window scores 1.")
    antiphase_signal: _AntiphaseSignal = Field(
        "velocity", description="Antiphase term: correlate hoof 'velocity' or 'position' (which also follows slow "
                                "drifts of where the hooves stand).")
    antiphase_floor: Annotated[Number, Range(0.0, 10.0, lo_open=True)] = Field(
        0.05, description="Antiphase term: the product of the two stds is floored at this squared (m/s for "
                          "velocity, m for position), so hooves that do not move score 0.5.")
    clearance_target: Annotated[Number, Range(0.0, 1.0, lo_open=True, unit="m")] = Field(
        0.08,
        description="Clearance term: every swing of at least min_swing that ends in a touchdown scores min(1, "
                    "max(0, 1 - rise / clearance_target)), rise being how high the hoof got above its lift-off "
                    "height; the term is the mean over such swings (1 when there are none).")
    lag_target: Annotated[Number, Range(0.0, 1.0, hi_open=True, unit="cycles")] = Field(
        0.25,
        description="Lag term: the aimed phase of each fore touchdown in the stride of the hind limb on its side "
                    "(Hildebrand's lag; a horse's walk is about 0.25, a pace near 0, a trot near 0.5).")
    lag_tolerance: Annotated[Number, Range(0.0, 0.5, hi_open=True, unit="cycles")] = Field(
        0.05,
        description="Lag term: each fore touchdown scores min(1, max(0, d - lag_tolerance) / (0.5 - "
                    "lag_tolerance)), d its circular phase distance from lag_target; the term is the mean over the "
                    "scored touchdowns (1 when there are none).")
    speed_from: _SpeedFrom = Field(
        "com",
        description="Gait term's speed: 'com' (SCONE's: the integral of the per-step COM speed score) or "
                    "'support' (mean speed min(COM distance, mean hoof distance) / time alive, so that leaning or "
                    "gliding the trunk over planted hooves earns no speed credit).")
    speed_start: Annotated[Number, _Start] = Field(
        0.0,
        description="The gait term scores only the run from this time on (normalised by duration - "
                    "speed_start), so that coasting on a pushed start's speed earns nothing; must be below "
                    "simulation.duration. The reported mean speed and MCOT still cover the whole run.")

    @property
    def speed_range(self) -> tuple[float, float]:
        """(v_min, v_max) in m/s."""
        return (self.target_speed - self.speed_tolerance, self.target_speed + self.speed_tolerance)
