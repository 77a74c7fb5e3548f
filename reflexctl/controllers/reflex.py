"""The study's controller: constant-gain delayed length/force reflexes (van Bijlert et al. 2024).

Excitation of muscle i:

    u_i = clip(C0_i + sum_j KF_ij F_j(t - d_j) + sum_j KL_ij L_j(t - d_j) [+ drives_i], 0, 1)

F = normalised muscle force (-actuator_force / F0, passive force included), L = normalised
fibre length, both read from MuJoCo's native delayed sensors (d_j = the sensed muscle's
delay; ``controllers.sensors``). The pathways and parameter names are the layout's
(``controllers.layout``). ``drives`` are add-ons (not the study's), e.g. a feedforward
pattern, added before the clip; without any the controller is exactly the study's.

Row-wise products and sums (not BLAS matmul), so every row's result is bit-identical
whatever the batch size or composition. Shapes: N = rows, P = parameters, M = muscles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .base import ControlInput, Drive

if TYPE_CHECKING:
    from .layout import ReflexLayout


@dataclass(frozen=True)
class ReflexGains:
    """Per-simulation controller arrays: c0 (N, M); kf, kl, l0ref (N, M, M) [target, source]."""

    c0: np.ndarray
    kf: np.ndarray
    kl: np.ndarray
    l0ref: np.ndarray | None = None
    rectified: bool = False


@dataclass(frozen=True)
class SparseGains:
    """ReflexGains restricted to a fixed pathway list, for the per-step hot loop.

    source (K,) and starts (M,) index pathways sorted by target; kf, kl, l0ref are (N, K).
    The pathway list comes from the layout (never from the gain values), so a row's result
    does not depend on what else is in the batch.
    """

    c0: np.ndarray
    kf: np.ndarray
    kl: np.ndarray
    l0ref: np.ndarray | None
    rectified: bool
    source: np.ndarray
    starts: np.ndarray

    @classmethod
    def from_dense(cls, gains: ReflexGains, mask: np.ndarray) -> "SparseGains":
        """mask (M, M) bool [target, source]: the pathways; every target needs one (its own)."""
        target, source = np.nonzero(mask)  # row-major: sorted by target
        starts = np.searchsorted(target, np.arange(mask.shape[0]))
        if len(np.unique(target)) != mask.shape[0]:
            raise ValueError("every muscle needs at least one pathway (its monosynaptic one)")
        pick = lambda a: None if a is None else np.ascontiguousarray(a[:, target, source])
        return cls(gains.c0, pick(gains.kf), pick(gains.kl), pick(gains.l0ref), gains.rectified, source, starts)

    def __post_init__(self):
        # fused form: per target, its force terms then its length terms, over [F | L] columns
        M, K = len(self.starts), len(self.source)
        ends = np.append(self.starts[1:], K)
        order, src2, starts2 = [], [], []
        for t in range(M):
            ks = np.arange(self.starts[t], ends[t])
            starts2.append(len(order))
            order.extend(ks)
            order.extend(ks + K)
            src2.extend(self.source[ks])
            src2.extend(self.source[ks] + M)
        both = np.concatenate([self.kf, self.kl], axis=1)
        object.__setattr__(self, "kfl", np.ascontiguousarray(both[:, order]))
        object.__setattr__(self, "source2", np.array(src2))
        object.__setattr__(self, "starts2", np.array(starts2))


def excitation(gains: ReflexGains | SparseGains, F: np.ndarray, L: np.ndarray,
               bias: np.ndarray | None = None) -> np.ndarray:
    """u (N, M) = clip(C0 + KF F + KL L [+ bias], 0, 1), with the optional length offset.

    bias (N, M): added before the clip (an add-on's drive); None adds nothing.

    Row-wise products and sums (not BLAS matmul) so that every simulation's result is
    bit-identical whatever the batch size or composition. SparseGains give the same law
    summed over the pathway list only (rounding may differ from the dense form).
    """
    if isinstance(gains, SparseGains):
        return _clip(reflex_sum(gains, F, L), bias)
    u = gains.c0 + (gains.kf * F[:, None, :]).sum(-1)
    if gains.l0ref is None:
        u = u + (gains.kl * L[:, None, :]).sum(-1)
    else:
        dl = L[:, None, :] - gains.l0ref
        if gains.rectified:
            dl = np.maximum(dl, 0.0)
        u = u + (gains.kl * dl).sum(-1)
    return _clip(u, bias)


def _clip(u: np.ndarray, bias: np.ndarray | None) -> np.ndarray:
    return np.clip(u if bias is None else u + bias, 0.0, 1.0)


def reflex_sum(gains: SparseGains, F: np.ndarray, L: np.ndarray) -> np.ndarray:
    """(N, M) C0 + KF F + KL L (with the length offset), before any drive and the clip."""
    if gains.l0ref is None:
        FL = np.concatenate([F, L], axis=1)[:, gains.source2]
        return gains.c0 + np.add.reduceat(gains.kfl * FL, gains.starts2, axis=1)
    Ls = L[:, gains.source] - gains.l0ref
    if gains.rectified:
        Ls = np.maximum(Ls, 0.0)
    contrib = gains.kf * F[:, gains.source] + gains.kl * Ls
    return gains.c0 + np.add.reduceat(contrib, gains.starts, axis=1)


def row_gains(gains: ReflexGains, i: int) -> ReflexGains:
    """Row i of a ReflexGains as a batch of one."""
    pick = lambda a: None if a is None else a[i: i + 1]  # noqa: E731
    return ReflexGains(pick(gains.c0), pick(gains.kf), pick(gains.kl), pick(gains.l0ref), gains.rectified)


class ReflexController:
    """The study's law over N rows, with optional drives (add-ons) summed before the clip.

    ``phase`` "swing" reads a gait-state layout's ``.swing.`` monosynaptic parameters (used
    by ``GaitStateController``); "stance" (default) the plain ones.
    """

    def __init__(self, layout: "ReflexLayout", drives: Sequence[Drive] = (), phase: str = "stance") -> None:
        self.layout, self.drives, self.phase = layout, tuple(drives), phase
        self._mask = layout.pathway_mask()
        self._gains: SparseGains | None = None
        self._last: dict[str, np.ndarray] = {}

    def reset(self, params: np.ndarray) -> None:
        self._gains = SparseGains.from_dense(self.layout.gains(params, self.phase), self._mask)
        for d in self.drives:
            d.reset(params)
        self._last = {}

    def bias(self, t: float) -> np.ndarray | None:
        """(N, M) sum of the drives at time t (None without drives); kept for ``outputs``."""
        bias = None
        for d in self.drives:
            v = d.value(t)
            self._last[d.name] = v
            bias = v if bias is None else bias + v
        return bias

    def excite(self, F: np.ndarray, L: np.ndarray, bias: np.ndarray | None) -> np.ndarray:
        """(N, M) clip(reflex sum + bias, 0, 1)."""
        return _clip(reflex_sum(self._gains, F, L), bias)

    def step(self, inputs: ControlInput) -> np.ndarray:
        return self.excite(inputs.F, inputs.L, self.bias(inputs.t))

    def initial_excitation(self, params: np.ndarray, F: np.ndarray, L: np.ndarray) -> np.ndarray:
        bias = None
        for d in self.drives:
            v = d.value_of_row(params, 0.0)
            bias = v if bias is None else bias + v
        return excitation(self.layout.gains(np.atleast_2d(params)), F, L, bias)

    def outputs(self) -> dict[str, np.ndarray]:
        return dict(self._last)
