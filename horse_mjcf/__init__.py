"""horse_mjcf: a 545 kg sagittal-plane musculoskeletal horse for MuJoCo.

Variants: ``17D50M`` (default; MTP locked) and ``19D50M`` (MTP unlocked), each with 50
muscle actuators on routed spatial tendons, hoof contact spheres and joint-limit springs.
"""

from __future__ import annotations

from pathlib import Path

import mujoco

from .variants import HOOF_BODY, LIMB_ORDER, MODELS_DIR, VARIANTS, check_variant

__all__ = ["VARIANTS", "LIMB_ORDER", "load", "spec", "model_path", "set_timestep", "add_reciprocal_apparatus",
           "scale_muscle_strength"]


def model_path(variant: str = "17D50M") -> Path:
    """Path of the committed MJCF file of a variant."""
    return MODELS_DIR / f"horse_{check_variant(variant)}.xml"


def spec(variant: str = "17D50M", drop_idle_wraps: bool = False) -> mujoco.MjSpec:
    """An editable MjSpec of a variant (parsed from the committed XML). With ``drop_idle_wraps``,
    the tendon paths leave out the wrapping cylinders listed in data/idle_wraps.yaml, which no
    path wraps on anywhere in the joint ranges (see horse_mjcf.wraps): same lengths and moment
    arms, fewer wrap tests per step."""
    path = model_path(variant)
    if not drop_idle_wraps:
        return mujoco.MjSpec.from_file(str(path))
    from .wraps import idle_wraps, xml_without_wraps

    s = mujoco.MjSpec.from_string(xml_without_wraps(path.read_text(encoding="utf-8"), idle_wraps(variant)))
    s.modelfiledir = str(path.parent)
    return s


def set_timestep(spec: mujoco.MjSpec, timestep: float, delay_scale: float = 1.0,
                 delays: dict | None = None) -> mujoco.MjSpec:
    """Change a horse spec's step in place, resizing delayed-sensor histories (see build)."""
    from .build import set_timestep as _set

    return _set(spec, timestep, delay_scale, delays)


def add_reciprocal_apparatus(spec: mujoco.MjSpec, ratio: float | None = None, stiffness: float | None = None,
                             slack_deg: float | None = None) -> mujoco.MjSpec:
    """Couple each hind stifle and hock by a passive tendon spring, in place (see build)."""
    from .build import add_reciprocal_apparatus as _add

    return _add(spec, ratio, stiffness, slack_deg)


def scale_muscle_strength(spec: mujoco.MjSpec, factor: float) -> mujoco.MjSpec:
    """Multiply every muscle's F0 by ``factor``, in place; NOT the study's model (see build)."""
    from .build import scale_muscle_strength as _scale

    return _scale(spec, factor)


def load(variant: str = "17D50M") -> mujoco.MjModel:
    """The compiled MjModel of a variant."""
    return mujoco.MjModel.from_xml_path(str(model_path(variant)))
