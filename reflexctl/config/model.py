"""``model``: which horse model to simulate."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, ValidationInfo, field_validator

from .constants import DEFAULT_VARIANTS
from .errors import describe
from .fields import Flag, Number, Range, Section, context_of, reason

__all__ = ["ModelConfig"]


class ModelConfig(Section):
    """Which horse model variant to simulate, and two departures from the study's model."""

    variant: str = Field(
        "17D50M",
        description="Model variant: 17D50M (metatarsophalangeal joints locked, the study's model) or 19D50M "
                    "(unlocked). The choices are the variants the loader is given (by default these two).",
        json_schema_extra={"choices": list(DEFAULT_VARIANTS)},
    )
    reciprocal_apparatus: Flag = Field(
        False,
        description="Couple each hind stifle and hock by a passive tendon spring (the peroneus tertius / "
                    "superficial digital flexor link; joints.yaml reciprocal_*). Not in the study's model.",
    )
    drop_idle_wraps: Flag = Field(
        True,
        description="Leave out of the tendon paths the wrapping cylinders that no path wraps on anywhere in the "
                    "joint ranges widened by 25 % (horse_mjcf/data/idle_wraps.yaml, from python -m "
                    "horse_mjcf.wraps). Tendon lengths and moment arms stay bit-equal, so this is the study's "
                    "model; it only saves MuJoCo the wrap tests. false keeps every cylinder.",
    )
    muscle_strength: Annotated[Number, Range(0.0, 10.0, lo_open=True)] = Field(
        1.0,
        description="Every muscle's maximum isometric force F0 (active and passive) times this factor "
                    "(horse_mjcf.scale_muscle_strength). 1 is the study's sigma = 0.3 MPa; anything else is not "
                    "the study's model.",
    )

    @field_validator("variant", mode="before")
    @classmethod
    def _known_variant(cls, value: Any, info: ValidationInfo) -> Any:
        variants = context_of(info).variants
        if any(type(value) is type(v) and value == v for v in variants):
            return value
        raise reason(f"must be one of {', '.join(variants)}, got {describe(value)}")
