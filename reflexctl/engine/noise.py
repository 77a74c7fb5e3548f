"""Proportional motor noise on the excitations: one seeded stream per start.

Each control step, each muscle's excitation u becomes clip(u (1 + sd e), 0, 1) with
e ~ N(0, 1) fresh per muscle and step (signal-dependent noise: large excitations are noisier,
as in motor units; SCONE's gait examples optimise with about 1 %). The stream of a row is
keyed by (seed, start index): rows from the same start meet the same draws, whatever the
batch they run in, the worker count or the backend, and a generation's candidates are ranked
under common noise. A stream advances every control step whether its rows live or not.
Shapes: N = rows, M = muscles.
"""

from __future__ import annotations

import numpy as np

__all__ = ["MotorNoise"]


class MotorNoise:
    """Noise streams of one rollout: ``apply(u)`` each control step, in order."""

    def __init__(self, sd: float, seed: int, start_ids: np.ndarray, muscles: int) -> None:
        """sd: relative noise (0 <= sd); seed: int >= 0; start_ids (N,) int; muscles: M."""
        if not sd >= 0:
            raise ValueError(f"motor noise sd must be >= 0, got {sd}")
        self.sd = float(sd)
        self.muscles = int(muscles)
        self.keys, self.row_key = np.unique(np.asarray(start_ids, dtype=int), return_inverse=True)
        self.streams = [np.random.default_rng(np.random.SeedSequence([int(seed), int(k)])) for k in self.keys]

    @property
    def active(self) -> bool:
        return self.sd > 0

    def draw(self) -> np.ndarray:
        """(N, M) standard normal draws of the next control step, one row per row's stream."""
        e = np.stack([g.standard_normal(self.muscles) for g in self.streams])
        return e[self.row_key]

    def apply(self, u: np.ndarray) -> np.ndarray:
        """(N, M) excitations -> the noisy ones (a new array), clipped to [0, 1]; u itself when sd is 0."""
        if not self.active:
            return u
        return np.clip(u * (1.0 + self.sd * self.draw()), 0.0, 1.0)
