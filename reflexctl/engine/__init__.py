"""Batched rollouts behind the ``Evaluator`` protocol.

``BatchRollout`` runs N simulations in one process; ``LocalEvaluator`` shards them over local
worker processes (the default backend), ``ray_backend.RayEvaluator`` over the actors of a Ray
cluster (the optional ``cluster`` extra), ``warp_backend.WarpEvaluator`` as one batch of MuJoCo
Warp worlds on a GPU (the optional ``gpu`` extra); ``make_evaluator`` picks a backend by name.
"""

from __future__ import annotations

from .evaluator import EvaluationResult, Evaluator, ShardTiming
from .local import LocalEvaluator
from .model import LIMBS, build_model, hoof_spheres, muscle_passive_force, set_down, stand_on_floor
from .rollout import BLOWUP_VELOCITY, CONTACT_THRESHOLD_BW, MEASURE_DT, BatchRollout, RolloutSpec
from .starts import StartState, campaign_start

__all__ = ["BLOWUP_VELOCITY", "BatchRollout", "CONTACT_THRESHOLD_BW", "EvaluationResult", "Evaluator", "ShardTiming", "LIMBS",
           "LocalEvaluator", "MEASURE_DT", "RolloutSpec", "StartState", "build_model", "campaign_start",
           "hoof_spheres", "make_evaluator", "muscle_passive_force", "set_down", "stand_on_floor"]

BACKENDS = ("local", "ray", "warp")


def make_evaluator(spec, layout=None, workers: int | None = None, backend: str = "local") -> Evaluator:
    """An evaluator of the named backend: "local" (``workers`` processes on this machine) or
    "ray" (``workers`` actors of the Ray cluster of the campaign's ``execution`` section; None:
    ``execution.actors``, else one per cluster CPU) or "warp" (one batch of worlds on the campaign's
    ``execution.device``; ``workers`` unused). ray_backend.RayUnavailable without Ray;
    warp_backend.WarpUnavailable (a ConfigError naming the field) without MuJoCo Warp or the device."""
    if backend == "local":
        return LocalEvaluator(spec, layout, workers)
    if backend == "ray":
        from .ray_backend import RayEvaluator  # noqa: PLC0415  (imports ray only when used)

        return RayEvaluator(spec, layout, workers)
    if backend == "warp":
        from .warp_backend import WarpEvaluator  # noqa: PLC0415  (imports warp only when used)

        return WarpEvaluator(spec, layout)
    raise ValueError(f"unknown execution backend {backend!r}; known: {', '.join(BACKENDS)}")
