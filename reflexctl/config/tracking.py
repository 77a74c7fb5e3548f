"""``tracking``: follow a reference gait from its own states (NOT the study's method).

With this section the rollouts start from the reference's states at ``start_times`` (one
rollout per start and candidate) and the ``tracking`` cost term (``measures.weights.tracking``)
compares each with the reference's own trajectory from the same start (``reflexctl.costs.tracking``).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator, Field, ValidationInfo

from .constants import MAX_DURATION
from .errors import describe
from .fields import Number, Range, Section, context_of, path_type, reason, resolve_path, unique_list

__all__ = ["TrackingConfig"]


def _reference(value: Any, info: ValidationInfo) -> Path:
    if not isinstance(value, (str, os.PathLike)) or not os.fspath(value):
        raise reason(f"must be a path to a run folder or a parameter file, got {describe(value)}")
    path = resolve_path(context_of(info).base_dir, value)
    if path.is_dir():
        if not (path / "best.yaml").is_file():
            raise reason(f"run folder without best.yaml: {path}")
    elif not path.is_file():
        raise reason(f"no such run folder or parameter file: {path}")
    return path


_StartTime = Annotated[Number, Range(0.0, MAX_DURATION, lo_open=True)]


class TrackingConfig(Section):
    """The reference and how it is tracked."""

    reference: Annotated[Path, BeforeValidator(_reference)] = Field(
        description="The reference controller: a run folder (its best.yaml, scored under its campaign.yaml) or a "
                    "parameter file (then give reference_campaign); relative to the campaign file's folder. It is "
                    "replayed once, for the last start time plus simulation.duration, and must not fall.",
        json_schema_extra={"sweep": False})
    reference_campaign: path_type(must_exist=True, nullable=True) = Field(
        None, description="The reference's campaign file (null: the run folder's campaign.yaml). Its dt and "
                          "control_dt must equal this campaign's.", json_schema_extra={"sweep": False})
    start_times: unique_list(_StartTime, what="times in (0, 3600] s", nullable=False) = Field(
        description="Times in the reference's own rollout, s, whose states (positions, velocities, activations) "
                    "are the starts; each a multiple of simulation.control_dt.", json_schema_extra={"sweep": False})
    alive_cap: Annotated[Number, Range(0.0, 1.0, lo_open=True)] = Field(
        1.0, description="Most a live sample scores (< 1: once the track is lost, staying up and going on still "
                         "pays).")
    speed_band: Annotated[Number, Range(0.0, 5.0, lo_open=True)] = Field(
        0.5, description="With alive_cap < 1: a live sample whose forward speed is more than this (m/s) off the "
                         "reference's scores 1, so that standing still does not pay.")
    hoof_scale: Annotated[Number, Range(0.0, 1.0)] = Field(
        0.0, description="> 0: also track each hoof's height and fore-aft place on the trunk, at this scale (m); "
                         "0: hooves not tracked.")
