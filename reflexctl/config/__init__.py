"""Campaign files: schema, validation, defaults and the resolved form, on pydantic v2.

A campaign YAML file describes one CMA-ES optimisation of reflex-controller gains (or a series
of them: a sweep over one field, repeated for several seeds). This package turns it into
frozen, picklable pydantic models with every default filled in, or stops with a `ConfigError`
that names the file, the dotted key and the reason for *every* problem found, before any work
starts. Loading never writes anything.

Why pydantic: the schema is a set of typed models whose fields carry their constraint
(a `Range` with its unit, a choice, a name list) and their description next to their default,
so one definition validates the input, reports every problem of a file at once (pydantic
collects errors across the whole tree instead of stopping at the first) and generates the
configuration reference (`reflexctl.config.reference`, docs/configuration.md). msgspec was the
alternative: faster, but its validation stops at the first problem and it has no per-field
descriptions or validators of the same reach (context-dependent checks such as muscle names,
cross-field rules), which this project needs more than speed: a campaign is validated once.

Layout: errors.py (ConfigError, format_errors), yaml_loader.py (YAML with duplicate keys
refused and 1e-5 read as a float), constants.py, fields.py (field types and the frozen
`Section` base), one module per section (model, simulation, controller, measures, optimizer,
tracking, execution), validation.py (error wording, cross-section rules), campaign.py (Campaign,
sweeps, seeds, loading), reference.py (the generated reference).

Conventions (documented because the schema leaves them open):

- Numbers: a boolean is never a number; an integer is accepted where a float is expected
  (and stored as float), not the other way round. NaN and infinities are rejected. Every
  numeric field has a practical range, given in its error message and in the reference.
  YAML ``1e-5`` (no dot) is read as a float, as in YAML 1.2. A key repeated in one mapping is
  an error.
- Unknown keys are errors, with the likeliest intended key (a close spelling, another tool's
  name such as ``popsize`` for ``population``, or the same name in another section).
- Paths (``controller.init_file``, ``simulation.initial_state.state_file``, ``output``) are
  resolved against the campaign file's folder (``base_dir`` for a dict), ``~`` expanded, and
  stored absolute; ``to_dict`` writes them as strings, so a resolved config reloads
  identically from anywhere.
- Defaults are checked like given values, so e.g. the default ``model.variant`` is reported
  (marked "the default") when the caller's variant list lacks it.
- Sweeps and seeds: see `reflexctl.config.campaign`.
- ``optimizer.population`` null means 4 + floor(3 ln P) for P free parameters
  (`OptimizerConfig.population_size`); ``workers`` null means ``os.cpu_count()``
  (`Campaign.worker_count`).
"""

from .campaign import Campaign, SweepConfig, campaign_from_dict, load_campaign
from .constants import (ANTIPHASE_SIGNALS, DEFAULT_VARIANTS, DEFAULT_WEIGHTS, HEIGHT_REFERENCES, INIT_USE_MODES,
                        LENGTH_OFFSET_MODES, MAX_DELAY, MAX_DT, MAX_DURATION, MAX_SEED, SPEED_SOURCES)
from .controller import ControllerConfig
from .errors import FILE_KEY, ROOT_KEY, YAML_KEY, ConfigError, format_errors
from .execution import ExecutionConfig
from .fields import Range, ValidationContext, resolve_path
from .measures import MeasuresConfig
from .model import ModelConfig
from .optimizer import OptimizerConfig
from .simulation import InitialState, SimulationConfig, Termination

__all__ = [
    "ANTIPHASE_SIGNALS",
    "DEFAULT_VARIANTS",
    "DEFAULT_WEIGHTS",
    "FILE_KEY",
    "HEIGHT_REFERENCES",
    "INIT_USE_MODES",
    "LENGTH_OFFSET_MODES",
    "MAX_DELAY",
    "MAX_DT",
    "MAX_DURATION",
    "MAX_SEED",
    "ROOT_KEY",
    "SPEED_SOURCES",
    "YAML_KEY",
    "Campaign",
    "ConfigError",
    "ControllerConfig",
    "ExecutionConfig",
    "InitialState",
    "MeasuresConfig",
    "ModelConfig",
    "OptimizerConfig",
    "Range",
    "SimulationConfig",
    "SweepConfig",
    "Termination",
    "ValidationContext",
    "campaign_from_dict",
    "format_errors",
    "load_campaign",
    "resolve_path",
]
