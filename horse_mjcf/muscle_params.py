"""The single source of truth for muscle optimal fibre length L0 and peak force F0.

The study (van Bijlert et al. 2024) fitted L0 so that each muscle-tendon unit spans its
tuning range -- (0.75, 1.25) L0 for proximal, (0.5, 1.5) L0 for distal muscles -- when
its joints sweep their tuning ranges. With a rigid tendon and no pennation, the fibre
length is the MTU length minus a constant, so L0 = (lmax - lmin) / (range1 - range0);
this is exactly how MuJoCo derives L0 from ``actuator_lengthrange`` and ``range``.
Peak isometric force follows F0 = m sigma / (rho L0).
"""

from __future__ import annotations

import numpy as np

SIGMA = 0.3e6  # Pa, specific tension (vanbijlert2024)
RHO = 1060.0  # kg/m^3, muscle density
VMAX = 6.6  # L0/s, mixed fibre type
TIMECONST = (0.0194, 0.0775)  # s, activation / deactivation
LMIN, LMAX = 0.5, 1.6  # MuJoCo FL curve support (normalised), defaults kept
FPMAX = 0.35  # passive-force scale [E]: 0.12 F0 at 1.25 L0, 0.41 F0 at 1.5 L0, near the Thelen 2003 curve (0.08, 0.5 F0); MuJoCo default 1.3 buckled the carpus at stand
FVMAX = 1.2  # eccentric force plateau (MuJoCo default)


def optimal_fibre_length(length_range: np.ndarray, tuning_range: np.ndarray) -> np.ndarray:
    """L0 in m from MTU length ranges (..., 2) m and normalised tuning ranges (..., 2)."""
    lr = np.asarray(length_range, dtype=float)
    tr = np.asarray(tuning_range, dtype=float)
    return (lr[..., 1] - lr[..., 0]) / (tr[..., 1] - tr[..., 0])


def peak_force(mass: np.ndarray, l0: np.ndarray, sigma: float = SIGMA, rho: float = RHO) -> np.ndarray:
    """F0 in N = m sigma / (rho L0); mass kg, l0 m."""
    return np.asarray(mass, dtype=float) * sigma / (rho * np.asarray(l0, dtype=float))


def muscle_mass_from(f0: np.ndarray, l0: np.ndarray, sigma: float = SIGMA, rho: float = RHO) -> np.ndarray:
    """Inverse of :func:`peak_force`: kg."""
    return np.asarray(f0, dtype=float) * rho * np.asarray(l0, dtype=float) / sigma


def model_l0_f0(model) -> tuple[np.ndarray, np.ndarray]:
    """(L0 (M,), F0 (M,)) of every actuator of a compiled MjModel, read as MuJoCo uses them."""
    l0 = optimal_fibre_length(model.actuator_lengthrange, model.actuator_gainprm[:, 0:2])
    return l0, model.actuator_gainprm[:, 2].copy()
