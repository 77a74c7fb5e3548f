"""Horse reference figures the gait checks and the reports compare a gait with
(shared/reference/horse_data.md): the warmblood's stride line, the study's tölt, the walk-run and
gallop Froude bands and the horse's gross cost of transport."""

from __future__ import annotations

import math

__all__ = ["G", "GALLOP_FROUDE", "HIP_HEIGHT", "HORSE_GROSS_COT", "STUDY_TOLT", "THOROUGHBRED_GALLOP",
           "WALK_RUN_FROUDE", "WARMBLOOD", "reference_stride_length", "speed_at_froude"]

HIP_HEIGHT = 1.11  # m
G = 9.81  # m/s^2

# Reference data: (speed m/s, stride length m).
WARMBLOOD = ((1.53, 1.84), (3.25, 2.52))
THOROUGHBRED_GALLOP = (8.75, 4.39)
STUDY_TOLT = (1.53, 1.61)
WALK_RUN_FROUDE = (0.4, 0.6)
GALLOP_FROUDE = (2.0, 3.0)
HORSE_GROSS_COT = (2.0, 2.5)  # J/(kg m)


def speed_at_froude(fr: float, hip_height: float = HIP_HEIGHT) -> float:
    """Speed (m/s) with Froude number fr = v^2 / (g h) for hip height h (m)."""
    return math.sqrt(fr * G * hip_height)


def reference_stride_length(speed: float) -> tuple[float, bool]:
    """Warmblood stride length at a speed by linear interpolation.

    Line through 1.84 m @ 1.53 m/s and 2.52 m @ 3.25 m/s, extended as the same line
    outside that range.

    Args:
        speed: forward speed, m/s.

    Returns:
        (stride length, m; True when extrapolated outside 1.53-3.25 m/s). NaN for a
        non-finite speed.
    """
    (v0, s0), (v1, s1) = WARMBLOOD
    if not math.isfinite(speed):
        return math.nan, False
    value = s0 + (s1 - s0) * (speed - v0) / (v1 - v0)
    return float(value), not (v0 <= speed <= v1)


