"""``optimizer``: CMA-ES settings, robust starts and the feedforward fade curriculum."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import Field, ValidationInfo, field_validator

from .constants import MAX_SEED
from .fields import Flag, Integer, Number, OptInteger, OptNumber, Range, Section, rule

__all__ = ["OptimizerConfig"]

_Seed = Annotated[Integer, Range(0, MAX_SEED)]
_Cost = Range(-1e9, 1e9)  # costs of this project's campaigns lie between 0 and a few thousand


class OptimizerConfig(Section):
    """CMA-ES settings (pycma), the robust-starts add-on and the feedforward fade curriculum add-on."""

    population: Annotated[OptInteger, Range(2, 10000)] = Field(
        None, description="CMA-ES population (lambda); null: 4 + floor(3 ln P) for P free parameters.")
    diagonal: Flag = Field(
        False,
        description="sep-CMA-ES (Ros & Hansen 2008; pycma CMA_diagonal): a diagonal covariance that adapts in "
                    "O(P) rather than O(P^2) generations, for a few hundred free parameters and short budgets; "
                    "false is full CMA-ES as in SCONE.")
    sigma0: Annotated[Number, Range(0.0, 100.0, lo_open=True)] = Field(
        1.0,
        description="Initial CMA-ES step in normalised parameter space, where one unit is each parameter's "
                    "default spread (its std in the controller layout, or the init file's std times "
                    "controller.init_std_scale): 1 starts with exactly those spreads.")
    max_generations: Annotated[Integer, Range(1, 1_000_000)] = Field(
        100, description="Stop after this many generations.")
    min_progress: Annotated[Number, Range(0.0, 1.0)] = Field(
        1.0e-5,
        description="Stop when the slope of a least-squares line through the generation-best costs of the last "
                    "progress_window generations, times the window and relative to the line's current value, is "
                    "below this (0: never).")
    progress_window: Annotated[Integer, Range(2, 1_000_000)] = Field(
        50, description="Generations over which min_progress is measured (at most a million).")
    target_fitness: Annotated[OptNumber, _Cost] = Field(
        None, description="Stop when the best cost is at most this (null: never).")
    flat_fitness_tol: Annotated[Number, Range(0.0, 1000.0)] = Field(
        1.0e-9, description="Stop when the spread (max - min) of a generation's costs is at most this.")
    seed: _Seed = Field(
        123, description="CMA-ES random seed. Cannot be swept: list seeds under the top-level 'seeds' instead.",
        json_schema_extra={"sweep": False})
    robust_starts: Annotated[Integer, Range(1, 64)] = Field(
        1,
        description="Add-on: K > 1 rolls every candidate out from K initial states, the campaign's own and K - 1 "
                    "perturbed ones (init.forward_speed + N(0, robust_speed_sd), init.pitch and init.<joint> + "
                    "N(0, robust_angle_sd), init.<joint>.vel + N(0, robust_velocity_sd); drawn from robust_seed), "
                    "and scores it by the mean over the K of every term and the cost, so a gait has to absorb "
                    "small perturbations. Needs controller.optimize_initial_state. 'reflexctl evaluate' replays "
                    "the campaign's own start.")
    robust_speed_sd: Annotated[Number, Range(0.0, 5.0, unit="m/s")] = Field(
        0.05, description="Spread of the perturbed starts' forward speed.")
    robust_angle_sd: Annotated[Number, Range(0.0, 1.0, unit="rad")] = Field(
        0.02, description="Spread of the perturbed starts' pitch and joint angles.")
    robust_velocity_sd: Annotated[Number, Range(0.0, 10.0, unit="rad/s")] = Field(
        0.1, description="Spread of the perturbed starts' joint velocities.")
    robust_seed: _Seed = Field(0, description="Seed of the perturbed starts' draws.")
    robust_redraw: Flag = Field(
        False,
        description="Draw the K - 1 perturbed starts anew every generation (from robust_seed and the generation "
                    "number, so a resumed run draws the same ones), so that no candidate can be tuned to a fixed "
                    "set of starts; false: drawn once. The best so far is then the luckiest of noisy scores: "
                    "replay it from other starts before use. Needs robust_starts >= 2.")
    robust_parameter_sd: Annotated[Number, Range(0.0, 1.0)] = Field(
        0.0,
        description="> 0 also moves every parameter that is not an init.* one (gains, offsets, pattern "
                    "coefficients, in their own units) of each perturbed start by N(0, robust_parameter_sd), "
                    "drawn with the starts, so that a gait must survive a slightly different controller too. "
                    "Needs robust_starts >= 2.")
    fade_to: Annotated[OptNumber, Range(0.0, 10.0)] = Field(
        None,
        description="Add-on: a continuous fade of the feedforward pattern within one run (null: off). The run "
                    "starts at controller.feedforward_scale; every generation whose best cost is at most "
                    "fade_below moves the scale fade_step lower, down to fade_to, keeping the CMA-ES state. The "
                    "best so far is kept per scale; target_fitness counts only at fade_to, and the min-progress "
                    "test only over generations since the last step. Needs controller.feedforward_harmonics > 0 "
                    "and fade_to <= controller.feedforward_scale.")
    fade_step: Annotated[Number, Range(0.0, 1.0, lo_open=True)] = Field(
        0.005, description="How much one fade step lowers the feedforward scale.")
    fade_below: Annotated[OptNumber, _Cost] = Field(
        None, description="A generation whose best cost is at most this lowers the scale one fade_step; needs a "
                          "number when fade_to is set.")
    evaluate_mean: Flag = Field(
        False,
        description="Put the CMA-ES mean itself in every generation as one of its candidates (pycma's inject, in "
                    "place of one sampled candidate): it is scored, ranked and can be the best or meet fade_below "
                    "like any other, and history.csv's 'mean' column is its cost. On a narrow walking region the "
                    "mean can walk while most samples around it fall.")

    @field_validator("robust_redraw", "robust_parameter_sd")
    @classmethod
    def _needs_perturbed_starts(cls, value: bool | float, info: ValidationInfo) -> bool | float:
        starts = info.data.get("robust_starts")
        if value and starts is not None and starts < 2:
            what = "redrawn" if info.field_name == "robust_redraw" else "given other parameters"
            raise rule(f"needs optimizer.robust_starts >= 2 (only the perturbed starts are {what})")
        return value

    @field_validator("fade_below")
    @classmethod
    def _fade_needs_a_trigger(cls, value: float | None, info: ValidationInfo) -> float | None:
        if value is None and info.data.get("fade_to") is not None:
            raise rule("needs a number when optimizer.fade_to is set (a generation whose best cost is at most "
                         "this lowers the scale one fade_step)")
        return value

    def population_size(self, n_params: int) -> int:
        """CMA-ES lambda: the configured population, else 4 + floor(3 ln n_params)."""
        if self.population is not None:
            return self.population
        return 4 + math.floor(3 * math.log(max(n_params, 1)))
