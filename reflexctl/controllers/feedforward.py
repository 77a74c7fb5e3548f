"""Feedforward pattern add-on (NOT the study's controller): a periodic excitation per muscle.

Enabled by ``controller.feedforward_harmonics`` = K > 0. Every muscle's reflex sum gets, before
the clip, ``scale x sum_k a_k cos(2 pi k f t + phi) + b_k sin(2 pi k f t + phi)`` with the
layout's parameters ``<muscle>.ff.a<k>`` / ``.ff.b<k>`` (excitation units) and one stride
frequency ``ff.frequency`` (Hz); phi = pi for right-side muscles, so that a symmetric layout's
right limbs run half a stride behind the left ones (the left-right relation of the walk, trot,
pace and tölt). ``controller.feedforward_scale`` multiplies the pattern; at 0 the controller is
the study's exactly. Like SCONE's feedforward-plus-reflex controllers, it is offered to reach a
gait at speed that a pure controller can then be taught (fade and tracking curricula).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .layout import ReflexLayout


@dataclass(frozen=True)
class FeedforwardPattern:
    """frequency (N,) Hz, a and b (N, M, K) cosine and sine coefficients of harmonics 1..K,
    phase (M,) rad (pi on the right side)."""

    frequency: np.ndarray
    a: np.ndarray
    b: np.ndarray
    phase: np.ndarray

    def at(self, t: float) -> np.ndarray:
        """(N, M) excitation added at time t (s), before the clip to [0, 1]."""
        return self.at_angle(2 * np.pi * self.frequency[:, None] * t + self.phase[None, :])

    def at_angle(self, angle: np.ndarray) -> np.ndarray:
        """(N, M) excitation at each muscle's clock angle (N, M), rad (its side's phase included)."""
        k = np.arange(1, self.a.shape[2] + 1)
        ang = k[None, None, :] * np.asarray(angle, dtype=float)[:, :, None]
        return (self.a * np.cos(ang) + self.b * np.sin(ang)).sum(axis=2)


def feedforward_pattern(layout: "ReflexLayout", params: np.ndarray) -> FeedforwardPattern | None:
    """The (N, P) rows' patterns (x the layout's feedforward_scale), or None for a layout
    without the add-on or at scale 0 (the pure controller then, bit for bit)."""
    if not layout.feedforward_harmonics or not layout.feedforward_scale:
        return None
    x = np.atleast_2d(np.asarray(params, dtype=float))
    a, b = layout.pattern_coefficients(x)
    phase = np.array([np.pi if m.startswith("r_") else 0.0 for m in layout.muscle_names])
    scale = layout.feedforward_scale
    if scale != 1.0:
        factors = np.full(len(layout.muscle_names), scale)
        a, b = a * factors[None, :, None], b * factors[None, :, None]
    return FeedforwardPattern(x[:, layout.index("ff.frequency")].copy(), a, b, phase)


class FeedforwardDrive:
    """The pattern as a drive of ``ReflexController``: clocked by the rollout's time."""

    name = "feedforward"

    def __init__(self, layout: "ReflexLayout") -> None:
        self.layout = layout
        self._pattern: FeedforwardPattern | None = None

    def reset(self, params: np.ndarray) -> None:
        self._pattern = feedforward_pattern(self.layout, params)

    def value(self, t: float) -> np.ndarray:
        return self._pattern.at(t)

    def value_of_row(self, params: np.ndarray, t: float) -> np.ndarray:
        return feedforward_pattern(self.layout, params).at(t)
