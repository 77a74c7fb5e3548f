"""Constants of the campaign schema that other modules import (choices, default weights,
limits), and the other tools' names for our keys that an unknown-key message suggests."""

from __future__ import annotations

from types import MappingProxyType
from typing import Mapping

from ..costs import DEFAULT_WEIGHTS as _COST_DEFAULTS
from ..costs.antiphase import ANTIPHASE_SIGNALS  # measures.antiphase_signal, owned by its term

__all__ = [
    "ANTIPHASE_SIGNALS",
    "DEFAULT_VARIANTS",
    "DEFAULT_WEIGHTS",
    "HEIGHT_REFERENCES",
    "INIT_USE_MODES",
    "KEY_ALIASES",
    "LENGTH_OFFSET_MODES",
    "MAX_DELAY",
    "MAX_DT",
    "MAX_DURATION",
    "MAX_SEED",
    "SPEED_SOURCES",
]

DEFAULT_VARIANTS: tuple[str, ...] = ("17D50M", "19D50M")  # model.variant
LENGTH_OFFSET_MODES = ("none", "free", "rectified")  # controller.length_offset
INIT_USE_MODES = ("mean", "best")  # controller.init_use
HEIGHT_REFERENCES = ("initial", "stand")  # simulation.termination.height_reference
SPEED_SOURCES = ("com", "support")  # measures.speed_from
# measures.weights: every registered cost term (reflexctl.costs) and its default weight, in the
# registry's order (given keys replace these one by one).
DEFAULT_WEIGHTS: Mapping[str, float] = MappingProxyType(dict(_COST_DEFAULTS))
MAX_DT = 0.01  # s; coarser physics steps cannot resolve the reflex delays
MAX_DELAY = 0.2  # s; the longest one-way neural delay a muscle may be given
MAX_DURATION = 3600.0  # s; the longest rollout (and the latest start of a scoring window)
MAX_SEED = 2**32 - 1  # random seeds: what numpy and pycma accept everywhere

# Names other tools (pycma, SCONE, MyoAssist) or British spelling use for our keys.
KEY_ALIASES: Mapping[str, str] = MappingProxyType({
    "optimiser": "optimizer",
    "popsize": "population",
    "pop_size": "population",
    "population_size": "population",
    "lambda": "population",
    "sigma": "sigma0",
    "step_size": "sigma0",
    "maxiter": "max_generations",
    "max_iter": "max_generations",
    "max_iterations": "max_generations",
    "generations": "max_generations",
    "random_seed": "seed",
    "threads": "workers",
    "processes": "workers",
    "jobs": "workers",
    "n_workers": "workers",
    "timestep": "dt",
    "time_step": "dt",
    "control_timestep": "control_dt",
    "speed": "target_speed",
})
