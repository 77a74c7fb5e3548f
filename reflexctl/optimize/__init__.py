"""CMA-ES optimisation of controller parameters: the search loop, its start, curricula, runners."""

from __future__ import annotations

from .curriculum import FeedforwardFade, FixedCampaign, curriculum_for
from .runner import is_pipeline, load_pipeline, run_campaign, run_pipeline, run_to
from .search import (GeneratorNormal, Optimization, ResumeError, SearchState, ctrl_c_stops_after_generation,
                     progress_stalled, stop_requested)
from .starts import StartPoint, evaluate_robust, start_perturbations, start_point, start_spreads
from .tracking import rollout_spec

__all__ = ["FeedforwardFade", "FixedCampaign", "GeneratorNormal", "Optimization", "ResumeError", "SearchState",
           "StartPoint", "ctrl_c_stops_after_generation", "curriculum_for", "evaluate_robust", "is_pipeline", "load_pipeline", "progress_stalled",
           "rollout_spec", "run_campaign", "run_pipeline", "run_to", "start_perturbations", "start_point",
           "start_spreads", "stop_requested"]
