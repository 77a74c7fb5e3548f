"""Gait analysis: footfalls, strides, duty factors, Hildebrand phase lags, gait class, GRF profiles
(``gait.analysis``), and synthetic gaits with known answers (``gait.synthetic``)."""

from __future__ import annotations

from .analysis import (CANTER_DIAGONAL, GAITS, IN_PHASE, LIMBS, MAX_PHASE_SD, MAX_STRIDE_CV, MIN_STRIDES, N_PROFILE,
                       PACE_BAND, SYMMETRY_TOL, TROT_BAND, WALK_DUTY, Bars, G, GaitReport, analyze, circ_dist,
                       circular_mean, circular_sd, classify_gait, duty_factors, footfall_bars, footfalls, froude,
                       is_regular, limb_strides, stance_mask, stance_profiles, steady_strides, stride_lengths,
                       stride_phases)
from .synthetic import PATTERNS, synthetic_from_stances, synthetic_gait

__all__ = ["CANTER_DIAGONAL", "GAITS", "IN_PHASE", "LIMBS", "MAX_PHASE_SD", "MAX_STRIDE_CV", "MIN_STRIDES", "N_PROFILE",
           "PACE_BAND", "PATTERNS", "SYMMETRY_TOL", "TROT_BAND", "WALK_DUTY", "Bars", "G", "GaitReport", "analyze",
           "circ_dist", "circular_mean", "circular_sd", "classify_gait", "duty_factors", "footfall_bars", "footfalls",
           "froude", "is_regular", "limb_strides", "stance_mask", "stance_profiles", "steady_strides",
           "stride_lengths", "stride_phases", "synthetic_from_stances", "synthetic_gait"]
