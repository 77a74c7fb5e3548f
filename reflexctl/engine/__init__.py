"""Batched rollouts behind the ``Evaluator`` protocol.

``BatchRollout`` runs N simulations in one process; ``LocalEvaluator`` shards them over local
worker processes (the default backend); ``make_evaluator`` picks a backend by name.
"""

from __future__ import annotations

from .evaluator import EvaluationResult, Evaluator
from .local import LocalEvaluator
from .model import LIMBS, build_model, hoof_spheres, muscle_passive_force, set_down, stand_on_floor
from .rollout import BLOWUP_VELOCITY, CONTACT_THRESHOLD_BW, MEASURE_DT, BatchRollout, RolloutSpec
from .starts import StartState, campaign_start

__all__ = ["BLOWUP_VELOCITY", "BatchRollout", "CONTACT_THRESHOLD_BW", "EvaluationResult", "Evaluator", "LIMBS",
           "LocalEvaluator", "MEASURE_DT", "RolloutSpec", "StartState", "build_model", "campaign_start",
           "hoof_spheres", "make_evaluator", "muscle_passive_force", "set_down", "stand_on_floor"]

BACKENDS = ("local",)


def make_evaluator(spec, layout=None, workers: int | None = None, backend: str = "local") -> Evaluator:
    """An evaluator of the named backend ("local": worker processes on this machine)."""
    if backend == "local":
        return LocalEvaluator(spec, layout, workers)
    raise ValueError(f"unknown execution backend {backend!r}; known: {', '.join(BACKENDS)}")
