"""grf_dip (shaping term, NOT the study's): an M-shaped vertical GRF on the hind limbs.

A walking horse's hind vertical GRF has two peaks with a dip between them (the gait checks'
``hind_grf_dip``). Each hind stance of at least ``MIN_STANCE`` s is resampled onto ``BINS`` bins
of its duration (body weights) and averaged per hind limb over the run. The dip of a mean profile
is the smaller of its early and late peaks minus its middle (``profile_dip``): positive for an M,
about 0 for a profile that only falls after its first peak, negative for a single hump, so the
term has a slope on both sides of the check. Per hind
limb it scores min(1, max(0, (``gait.checks.M_DIP_BW`` - dip) / ``DIP_SCALE``)); the term is the
mean over the two hinds, 1 for a hind without a stance.
"""

from __future__ import annotations

import math

import numpy as np

from ..gait.checks import M_DIP_BW
from .base import CostTerm, Meter, RolloutEnd, RolloutInfo, Sample, register

HINDS = (0, 3)  # LH, RH in LIMB_ORDER
BINS = 20
MIN_STANCE = 0.1  # s: shorter contacts are scuffs or chatter
MAX_STANCE = 3.0  # s: longer stances (standing) are not gait and are left out
DIP_SCALE = 0.2  # BW: a hump this much above the check's dip scores 1
_CENTRES = (np.arange(BINS) + 0.5) / BINS  # bin centres, fraction of stance


def profile_dip(profile: np.ndarray) -> np.ndarray:
    """Dip (body weights) of (..., BINS) mean stance profiles: the smaller of the early peak (the
    highest bin in 10-40 % of stance) and the late peak (60-90 %) minus the mean of the middle
    (40-60 %). Positive for an M, about 0 for a profile that falls or plateaus after its first peak,
    negative for a single hump."""
    p = np.asarray(profile, dtype=float)
    early = p[..., (_CENTRES >= 0.1) & (_CENTRES <= 0.4)].max(axis=-1)
    late = p[..., (_CENTRES >= 0.6) & (_CENTRES <= 0.9)].max(axis=-1)
    middle = p[..., (_CENTRES > 0.4) & (_CENTRES < 0.6)].mean(axis=-1)
    return np.minimum(early, late) - middle


class HindProfileMeter(Meter):
    """Mean vertical GRF profile over stance (BINS bins, body weights) of each hind limb, (N, 2).
    Only live rows are updated; a stance still under way at the end is left out."""

    def __init__(self, n: int, threshold: float, weight: float, sample_dt: float) -> None:
        self.threshold, self.weight, self.dt = float(threshold), float(weight), float(sample_dt)
        self.capacity = int(math.ceil(MAX_STANCE / sample_dt)) + 1
        self.buffer = np.zeros((n, 2, self.capacity))
        self.length = np.zeros((n, 2), dtype=int)
        self.total = np.zeros((n, 2, BINS))
        self.count = np.zeros((n, 2), dtype=int)

    def update(self, alive, grf_z) -> None:
        """One sample: alive (N,), grf_z (N, 4) N."""
        alive = np.asarray(alive, dtype=bool)[:, None]
        fz = np.asarray(grf_z, dtype=float)[:, HINDS]
        contact = alive & (fz > self.threshold)
        rows, sides = np.nonzero(contact & (self.length < self.capacity))
        self.buffer[rows, sides, self.length[rows, sides]] = fz[rows, sides]
        self.length += contact
        ended = ~contact & (self.length > 0)
        if ended.any():
            for i, k in zip(*np.nonzero(ended)):
                n = self.length[i, k]
                if MIN_STANCE <= n * self.dt and n < self.capacity:
                    x = (np.arange(n) + 0.5) / n
                    self.total[i, k] += np.interp(_CENTRES, x, self.buffer[i, k, :n]) / self.weight
                    self.count[i, k] += 1
            self.length[ended] = 0

    def profiles(self) -> np.ndarray:
        """(N, 2, BINS) mean profiles, NaN for a hind without a stance."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.total / self.count[..., None]

    def term(self) -> np.ndarray:
        dip = profile_dip(self.profiles())
        score = np.clip((M_DIP_BW - dip) / DIP_SCALE, 0.0, 1.0)
        return np.where(np.isfinite(score), score, 1.0).mean(axis=1)


class _Meter(Meter):
    def __init__(self, info: RolloutInfo) -> None:
        self.meter = HindProfileMeter(info.n, info.contact_threshold, info.weight, info.sample_dt)

    def sample(self, s: Sample) -> None:
        self.meter.update(s.alive, s.grf_z)

    def finish(self, end: RolloutEnd) -> np.ndarray:
        return self.meter.term()


@register
class GrfDip(CostTerm):
    __doc__ = __doc__
    name, core = "grf_dip", False
    rank, default_weight = 14, 0.0

    def meter(self, info: RolloutInfo) -> Meter:
        return _Meter(info)
