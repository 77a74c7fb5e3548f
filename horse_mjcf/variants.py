"""Names shared by the generator and the loaders (kept import-light)."""

from pathlib import Path

VARIANTS = ("17D50M", "19D50M")
MODELS_DIR = Path(__file__).parent / "models"
LIMB_ORDER = ("LH", "LF", "RF", "RH")  # limb order of every per-limb array in reflexctl
HOOF_BODY = {"LH": "l_hind_hoof", "LF": "l_fore_hoof", "RF": "r_fore_hoof", "RH": "r_hind_hoof"}  # limb -> body


def check_variant(variant: str) -> str:
    """Return ``variant`` if known, else raise ValueError listing the variants."""
    if variant not in VARIANTS:
        raise ValueError(f"unknown horse variant {variant!r}; known variants: {', '.join(VARIANTS)}")
    return variant
