"""Muscle energetics after Bhargava et al. (2004), as implemented in SCONE and OpenSim.

Per muscle of mass m, slow-twitch fraction r, excitation u, activation a, normalised
fibre length l, fibre velocity v (m/s, negative when shortening) and force F (N):

- activation heat  A = m [40 r sin(pi u/2) + 133 (1 - r)(1 - cos(pi u/2))]          (W)
- maintenance heat M = m g(l) [74 r sin(pi x/2) + 111 (1 - r)(1 - cos(pi x/2))]     (W)
  with x = a (SCONE, default) or x = u (OpenSim)
- shortening heat  S = 0.25 F max(0, -v)                                            (W)
- mechanical work  W = F_active max(0, -v)                                          (W)

Whole body: E_dot = basal_rate * body_mass + sum over muscles of max(A + M + S + W,
min_muscle_rate * m).

Shapes: N = population / batch, M = muscles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from .costs.base import row_sum

MaintenanceSource = Literal["activation", "excitation"]

# Bhargava 2004 heat-rate coefficients, W per kg of muscle.
_ACT_SLOW, _ACT_FAST = 40.0, 133.0
_MAINT_SLOW, _MAINT_FAST = 74.0, 111.0
_SHORTENING_COEF = 0.25

SCONE_BASAL_RATE = 1.51  # W/kg body mass
OPENSIM_BASAL_RATE = 1.2  # W/kg body mass
OPENSIM_MIN_MUSCLE_RATE = 1.0  # W/kg muscle mass, per muscle


def muscle_mass(
    f0: ArrayLike, l0: ArrayLike, sigma: float = 0.3e6, rho: float = 1060.0
) -> np.ndarray:
    """Muscle mass from strength and optimal fibre length.

    m = F0 * rho * L0 / sigma.

    Args:
        f0: maximum isometric force, N, shape (M,).
        l0: optimal fibre length, m, shape (M,).
        sigma: specific tension, Pa (0.3 MPa matches the model).
        rho: muscle density, kg/m^3.

    Returns:
        Muscle mass, kg, shape (M,).
    """
    f0 = np.asarray(f0, dtype=float)
    l0 = np.asarray(l0, dtype=float)
    if f0.shape != l0.shape:
        raise ValueError(f"f0 shape {f0.shape} != l0 shape {l0.shape}")
    if sigma <= 0 or rho <= 0:
        raise ValueError("sigma and rho must be positive")
    return f0 * rho * l0 / sigma


def length_factor(l: ArrayLike) -> np.ndarray:
    """Fibre-length factor g(l) that scales maintenance heat.

    g = 0.5 for l < 0.5, l for 0.5 <= l < 1, 3 - 2 l for 1 <= l < 1.5, 0 for l >= 1.5.

    Args:
        l: normalised fibre length (fibre length / optimal length), any shape.

    Returns:
        g(l), dimensionless, same shape as l.
    """
    l = np.asarray(l, dtype=float)
    return np.select(
        [l < 0.5, l < 1.0, l < 1.5],
        [0.5, l, 3.0 - 2.0 * l],
        default=0.0,
    )


def _vector_field(name: str, value: ArrayLike) -> np.ndarray:
    arr = np.array(value, dtype=float)  # copy: the frozen params own their arrays
    if arr.ndim != 1:
        raise ValueError(f"{name} must be 1-D (M,), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    arr.setflags(write=False)
    return arr


# eq=False: array fields make the generated __eq__/__hash__ ambiguous.
@dataclass(frozen=True, eq=False)
class EnergeticsParams:
    """Fixed per-model parameters of the energetics model.

    Attributes:
        mass: muscle masses, kg, shape (M,), all > 0.
        body_mass: whole-body mass, kg, > 0.
        slow_twitch: slow-twitch fibre fraction r in [0, 1], shape (M,);
            None means 0.5 for every muscle.
        basal_rate: basal metabolic rate, W per kg body mass. Default 1.51 (SCONE);
            OpenSim uses 1.2 (``OPENSIM_BASAL_RATE``).
        maintenance_from: "activation" (SCONE, default) or "excitation" (OpenSim):
            which signal drives the maintenance heat.
        min_muscle_rate: floor on each muscle's total rate, W per kg muscle mass.
            Default 0 (none); OpenSim uses 1.0 (``OPENSIM_MIN_MUSCLE_RATE``).
    """

    mass: np.ndarray
    body_mass: float
    slow_twitch: np.ndarray | None = None
    basal_rate: float = SCONE_BASAL_RATE
    maintenance_from: MaintenanceSource = "activation"
    min_muscle_rate: float = 0.0

    def __post_init__(self) -> None:
        mass = _vector_field("mass", self.mass)
        if np.any(mass <= 0):
            raise ValueError("mass must be > 0 for every muscle")
        if self.slow_twitch is None:
            r = np.full(mass.shape, 0.5)
            r.setflags(write=False)
        else:
            r = _vector_field("slow_twitch", self.slow_twitch)
            if r.shape != mass.shape:
                raise ValueError(
                    f"slow_twitch shape {r.shape} != mass shape {mass.shape}"
                )
            if np.any((r < 0) | (r > 1)):
                raise ValueError("slow_twitch must lie in [0, 1]")
        if not np.isfinite(self.body_mass) or self.body_mass <= 0:
            raise ValueError("body_mass must be a positive finite number")
        if not np.isfinite(self.basal_rate) or self.basal_rate < 0:
            raise ValueError("basal_rate must be >= 0")
        if self.maintenance_from not in ("activation", "excitation"):
            raise ValueError(
                "maintenance_from must be 'activation' or 'excitation', "
                f"got {self.maintenance_from!r}"
            )
        if not np.isfinite(self.min_muscle_rate) or self.min_muscle_rate < 0:
            raise ValueError("min_muscle_rate must be >= 0")
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "slow_twitch", r)
        object.__setattr__(self, "body_mass", float(self.body_mass))
        object.__setattr__(self, "basal_rate", float(self.basal_rate))
        object.__setattr__(self, "min_muscle_rate", float(self.min_muscle_rate))

    @property
    def n_muscles(self) -> int:
        """Number of muscles M."""
        return int(self.mass.shape[0])

    @classmethod
    def from_muscles(
        cls,
        f0: ArrayLike,
        l0: ArrayLike,
        body_mass: float,
        slow_twitch: ArrayLike | None = None,
        *,
        sigma: float = 0.3e6,
        rho: float = 1060.0,
        basal_rate: float = SCONE_BASAL_RATE,
        maintenance_from: MaintenanceSource = "activation",
        min_muscle_rate: float = 0.0,
    ) -> "EnergeticsParams":
        """Build parameters from max isometric force F0 (N, (M,)) and optimal fibre
        length L0 (m, (M,)); masses come from :func:`muscle_mass`."""
        return cls(
            mass=muscle_mass(f0, l0, sigma=sigma, rho=rho),
            body_mass=body_mass,
            slow_twitch=None if slow_twitch is None else np.asarray(slow_twitch),
            basal_rate=basal_rate,
            maintenance_from=maintenance_from,
            min_muscle_rate=min_muscle_rate,
        )


class PowerTerms(NamedTuple):
    """The four Bhargava terms, each in W with shape (N, M)."""

    activation: np.ndarray
    maintenance: np.ndarray
    shortening: np.ndarray
    work: np.ndarray

    def total(self) -> np.ndarray:
        """A + M + S + W per muscle, W, shape (N, M) (no floor applied)."""
        return self.activation + self.maintenance + self.shortening + self.work


def _state(name: str, value: ArrayLike, n_muscles: int) -> np.ndarray:
    """Coerce a muscle-state input to (N, M); a (M,) input is treated as N = 1."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != n_muscles:
        raise ValueError(
            f"{name} must have shape (N, {n_muscles}) or ({n_muscles},), "
            f"got {np.shape(value)}"
        )
    return arr


def muscle_power_terms(
    params: EnergeticsParams,
    excitation: ArrayLike,
    activation: ArrayLike,
    fibre_length_norm: ArrayLike,
    fibre_velocity: ArrayLike,
    force_total: ArrayLike,
    force_active: ArrayLike,
) -> PowerTerms:
    """Activation, maintenance, shortening heat and positive mechanical work.

    Args:
        params: model parameters (M muscles).
        excitation: neural excitation u, shape (N, M), clipped to [0, 1].
        activation: activation a, shape (N, M), clipped to [0, 1].
        fibre_length_norm: fibre length / optimal fibre length, shape (N, M).
        fibre_velocity: fibre velocity, m/s, shape (N, M); negative when shortening.
        force_total: total fibre force, N, shape (N, M). Its magnitude is used, so
            either sign convention (MuJoCo actuator forces are negative when pulling)
            works.
        force_active: active (contractile) fibre force, N, shape (N, M); magnitude used.

    Returns:
        PowerTerms of four (N, M) arrays in W. Inputs of shape (M,) give N = 1.
    """
    m_count = params.n_muscles
    u = np.clip(_state("excitation", excitation, m_count), 0.0, 1.0)
    a = np.clip(_state("activation", activation, m_count), 0.0, 1.0)
    l = _state("fibre_length_norm", fibre_length_norm, m_count)
    v = _state("fibre_velocity", fibre_velocity, m_count)
    f = np.abs(_state("force_total", force_total, m_count))
    f_act = np.abs(_state("force_active", force_active, m_count))

    mass, r = params.mass, params.slow_twitch
    half_pi_u = 0.5 * np.pi * u
    act = mass * (
        _ACT_SLOW * r * np.sin(half_pi_u)
        + _ACT_FAST * (1.0 - r) * (1.0 - np.cos(half_pi_u))
    )
    x = a if params.maintenance_from == "activation" else u
    half_pi_x = 0.5 * np.pi * x
    maint = (
        mass
        * length_factor(l)
        * (
            _MAINT_SLOW * r * np.sin(half_pi_x)
            + _MAINT_FAST * (1.0 - r) * (1.0 - np.cos(half_pi_x))
        )
    )
    shortening_speed = np.maximum(0.0, -v)
    short = _SHORTENING_COEF * f * shortening_speed
    work = f_act * shortening_speed
    shape = np.broadcast_shapes(u.shape, a.shape, l.shape, v.shape, f.shape, f_act.shape)
    return PowerTerms(
        *(np.broadcast_to(t, shape).copy() for t in (act, maint, short, work))
    )


def muscle_power(params: EnergeticsParams, *signals: ArrayLike) -> np.ndarray:
    """Per-muscle metabolic power A + M + S + W, floored at min_muscle_rate * mass.

    signals: excitation, activation, fibre_length_norm, fibre_velocity, force_total,
    force_active, as for :func:`muscle_power_terms`.

    Returns:
        Metabolic power per muscle, W, shape (N, M).
    """
    terms = muscle_power_terms(params, *signals)
    return np.maximum(terms.total(), params.min_muscle_rate * params.mass)


def metabolic_power(params: EnergeticsParams, *signals: ArrayLike) -> np.ndarray:
    """Whole-body metabolic power: basal_rate * body_mass + sum of muscle powers.

    signals: as for :func:`muscle_power_terms`.

    Returns:
        Metabolic power, W, shape (N,).
    """
    return params.basal_rate * params.body_mass + muscle_power(params, *signals).sum(axis=-1)


class BatchMetabolicPower:
    """Hot-loop form of :func:`metabolic_power` for (N, M) arrays of matching shapes.

    Same formulas, with the per-muscle constants folded once and no shape checks or
    broadcasting copies; ``tests/test_energetics.py`` checks it against the reference.
    """

    def __init__(self, params: EnergeticsParams):
        m, r = params.mass, params.slow_twitch
        self._act_s, self._act_f = m * _ACT_SLOW * r, m * _ACT_FAST * (1.0 - r)
        self._mnt_s, self._mnt_f = m * _MAINT_SLOW * r, m * _MAINT_FAST * (1.0 - r)
        self._floor = params.min_muscle_rate * m
        self._basal = params.basal_rate * params.body_mass
        self._from_activation = params.maintenance_from == "activation"

    def __call__(self, u, a, l, v, f, f_act) -> np.ndarray:
        """u, a, l (normalised), v (m/s), f, f_act (N, magnitudes): (N, M) each -> (N,) W."""
        hu = (0.5 * np.pi) * np.clip(u, 0.0, 1.0)
        hx = (0.5 * np.pi) * np.clip(a, 0.0, 1.0) if self._from_activation else hu
        g = np.where(l < 1.0, np.maximum(l, 0.5), np.maximum(3.0 - 2.0 * l, 0.0))
        short = np.maximum(-v, 0.0)
        total = (self._act_s * np.sin(hu) + self._act_f * (1.0 - np.cos(hu))
                 + g * (self._mnt_s * np.sin(hx) + self._mnt_f * (1.0 - np.cos(hx)))
                 + (_SHORTENING_COEF * np.abs(f) + np.abs(f_act)) * short)
        return self._basal + row_sum(np.maximum(total, self._floor))
