"""Campaign files: schema, validation, defaults and the resolved form.

A campaign YAML file describes one CMA-ES optimisation of reflex-controller gains (or a
series of them: a sweep over one field, repeated for several seeds). This module turns
it into frozen dataclasses with every default filled in, or stops with a `ConfigError`
that names the file, the dotted key and the reason for *every* problem found, before any
work starts. Loading never writes anything.

Each YAML key maps to exactly one dataclass attribute of the same name, and each
attribute declares its check next to its default, so the schema below and the code
explain each other.

Conventions chosen here (documented because the schema leaves them open):

- Numbers: a boolean is never a number; an integer is accepted where a float is
  expected (and stored as float), not the other way round. NaN and infinities are
  rejected. YAML ``1e-5`` (no dot) is read as a float, as in YAML 1.2, rather than as
  the string PyYAML would make of it. A key repeated in one mapping is an error.
- Paths (``controller.init_file``, ``output``) are resolved against the campaign file's
  folder (``base_dir`` for a dict), ``~`` expanded, and stored absolute; ``to_dict``
  writes them as strings, so a resolved config reloads identically from anywhere.
- Defaults are checked like given values, so e.g. the default ``model.variant`` is
  reported (marked "the default") when the caller's variant list lacks it.
- Sweeps: runs happen at the sweep values only (the field's own value in the file is
  replaced). ``optimizer.seed`` cannot be swept: list ``seeds`` instead. Sweep values
  and seeds must be unique, so run names are unique.
- ``expand_runs`` yields single-run campaigns (``sweep`` and ``seeds`` cleared,
  ``optimizer.seed`` set). Continuing each sweep step from the previous best is the
  runner's job: it knows the previous run's parameter file and can pass it with
  ``campaign.with_value("controller.init_file", path)``.
- ``optimizer.population`` null means 4 + floor(3 ln P) for P free parameters
  (`OptimizerConfig.population_size`); ``workers`` null means ``os.cpu_count()``
  (`Campaign.worker_count`).
"""

from __future__ import annotations

import difflib
import functools
import math
import numbers
import operator
import os
import re
from dataclasses import Field, dataclass, field, fields, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any, Callable, Mapping, Sequence

import yaml

from .costs.antiphase import ANTIPHASE_SIGNALS

__all__ = [
    "DEFAULT_VARIANTS",
    "DEFAULT_WEIGHTS",
    "Campaign",
    "ConfigError",
    "ControllerConfig",
    "InitialState",
    "MeasuresConfig",
    "ModelConfig",
    "OptimizerConfig",
    "SimulationConfig",
    "SweepConfig",
    "Termination",
    "ValidationContext",
    "campaign_from_dict",
    "format_errors",
    "load_campaign",
]

DEFAULT_VARIANTS: tuple[str, ...] = ("17D50M", "19D50M")
LENGTH_OFFSET_MODES = ("none", "free", "rectified")
INIT_USE_MODES = ("mean", "best")
HEIGHT_REFERENCES = ("initial", "stand")  # termination.height_reference
SPEED_SOURCES = ("com", "support")  # measures.speed_from
DEFAULT_WEIGHTS: Mapping[str, float] = MappingProxyType(
    {"gait": 100.0, "mcot": 0.1, "joint_limit": 0.01, "effort": 0.0, "stepping": 0.0, "alternation": 0.0,
     "periodicity": 0.0, "assist": 0.0, "antiphase": 0.0, "feedforward": 0.0,
     "pitch": 0.0, "split": 0.0, "clearance": 0.0}
)
MAX_DT = 0.01  # s; coarser physics steps cannot resolve the reflex delays
MAX_DELAY = 0.2  # s
_MULTIPLE_RTOL = 1e-9
_NAME_RE = re.compile(r"[A-Za-z0-9_.-]+")
ROOT_KEY = "<root>"
YAML_KEY = "<yaml>"
FILE_KEY = "<file>"

# Names other tools (pycma, SCONE, MyoAssist) or British spelling use for our keys.
_ALIASES = {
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
}


# --------------------------------------------------------------------------- errors


class ConfigError(Exception):
    """Bad campaign input: where (file, dotted key) and why, for one or more problems.

    ``errors`` lists every (key, reason); ``key`` and ``reason`` are the first of them.
    ``str()`` gives one ``"{file}: {key}: {reason}"`` line per problem.
    """

    def __init__(self, file: str, key: str, reason: str, *more: tuple[str, str]) -> None:
        # All state lives in args, so the error pickles across worker processes.
        super().__init__(str(file), key, reason, *more)
        self.file = str(file)
        self.key = key
        self.reason = reason
        self.errors: list[tuple[str, str]] = [(key, reason), *more]

    def __str__(self) -> str:
        return "\n".join(f"{self.file}: {key}: {reason}" for key, reason in self.errors)


def format_errors(err: ConfigError) -> str:
    """Render a `ConfigError` for the command line: a header, then one problem a line."""
    if len(err.errors) == 1:
        return str(err)
    lines = [f"{err.file}: {len(err.errors)} problems:"]
    lines += [f"  {key}: {reason}" for key, reason in err.errors]
    return "\n".join(lines)


@dataclass(frozen=True)
class ValidationContext:
    """What a campaign was validated against; kept so derived campaigns validate alike.

    ``muscles`` / ``joints`` of None skip the name checks on ``delay_overrides`` /
    ``joint_offsets``.
    """

    file: str = "<dict>"
    base_dir: Path = field(default_factory=Path.cwd)
    muscles: tuple[str, ...] | None = None
    joints: tuple[str, ...] | None = None
    variants: tuple[str, ...] = DEFAULT_VARIANTS


class _Invalid(Exception):
    """A value is wrong as a whole; the caller files the reason under the value's key."""


class _Problems:
    """Collects (key, reason) pairs during one validation pass."""

    def __init__(self, context: ValidationContext) -> None:
        self.context = context
        self.errors: list[tuple[str, str]] = []

    def add(self, key: str, reason: str) -> None:
        self.errors.append((key, reason))


Check = Callable[[Any, str, _Problems], Any]
_BAD = object()  # a section that had errors and could not be built


def _describe(value: Any) -> str:
    """Short description of a value for 'got ...' in reasons."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, numbers.Integral):
        return f"integer {value}"
    if isinstance(value, numbers.Real):
        return f"number {float(value)!r}"
    if isinstance(value, str):
        return f"string {value!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, (list, tuple)):
        return "a list" if value else "an empty list"
    return f"a {type(value).__name__}"


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def _hint(name: str, candidates: Sequence[str], *, list_max: int = 16) -> str:
    """'; did you mean ...?' for a close candidate, else the list of choices when short."""
    lowered = {c.lower(): c for c in candidates}
    match = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.6)
    if match:
        return f"; did you mean {lowered[match[0]]!r}?"
    if 0 < len(candidates) <= list_max:
        return "; expected one of: " + ", ".join(candidates)
    return ""


# --------------------------------------------------------------------------- checks


_BOUNDS = {
    "gt": (">", operator.gt),
    "ge": (">=", operator.ge),
    "lt": ("<", operator.lt),
    "le": ("<=", operator.le),
}


def _check_bounds(x: float, bounds: Mapping[str, float]) -> None:
    if all(_BOUNDS[name][1](x, limit) for name, limit in bounds.items()):
        return
    text = " and ".join(f"{_BOUNDS[name][0]} {limit:g}" for name, limit in bounds.items())
    raise _Invalid(f"must be {text}, got {x!r}")


def _or_null(nullable: bool) -> str:
    return " or null" if nullable else ""


def _as_float(value: Any, *, nullable: bool) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _Invalid(f"must be a number{_or_null(nullable)}, got {_describe(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise _Invalid(f"must be a finite number, got {x!r}")
    return x


def _as_int(value: Any, *, nullable: bool) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise _Invalid(f"must be an integer{_or_null(nullable)}, got {_describe(value)}")
    return int(value)


def _bounded(convert: Callable[..., Any]) -> Callable[..., Check]:
    """Check factory: ``convert`` the value (or accept null), then apply gt/ge/lt/le bounds."""

    def factory(*, nullable: bool = False, **bounds: float) -> Check:
        def check(value: Any, key: str, problems: _Problems) -> Any:
            if value is None and nullable:
                return None
            x = convert(value, nullable=nullable)
            _check_bounds(x, bounds)
            return x

        return check

    return factory


_number = _bounded(_as_float)  # a float (ints accepted) within bounds
_integer = _bounded(_as_int)  # an int (bools and floats refused) within bounds


def _boolean(value: Any, key: str, problems: _Problems) -> bool:
    if not isinstance(value, bool):
        raise _Invalid(f"must be true or false, got {_describe(value)}")
    return value


def _choice(options: Sequence[Any] | Callable[[ValidationContext], Sequence[Any]]) -> Check:
    """One of fixed options, or of options taken from the validation context."""

    def check(value: Any, key: str, problems: _Problems) -> Any:
        allowed = options(problems.context) if callable(options) else options
        # `type(...) is` so that True does not pass for 1 nor 2.0 for 2.
        if any(type(value) is type(o) and value == o for o in allowed):
            return value
        listed = ", ".join(str(o) for o in allowed)
        raise _Invalid(f"must be one of {listed}, got {_describe(value)}")

    return check


def _run_name(value: Any, key: str, problems: _Problems) -> str:
    if not isinstance(value, str) or not _NAME_RE.fullmatch(value) or value in (".", ".."):
        raise _Invalid(
            f"must be a name of letters, digits, '_', '.' and '-', got {_describe(value)}"
        )
    return value


def resolve_path(base_dir: Path, value: str | os.PathLike) -> Path:
    """A campaign's path field resolved the way the loader does: ``~`` expanded, relative to
    ``base_dir`` (the campaign's folder)."""
    return (Path(base_dir) / Path(os.fspath(value)).expanduser()).resolve()


def _path(*, must_exist: bool, nullable: bool) -> Check:
    """A path resolved against the campaign's folder; optionally an existing file."""

    def check(value: Any, key: str, problems: _Problems) -> Path | None:
        if value is None and nullable:
            return None
        if not isinstance(value, (str, os.PathLike)) or not os.fspath(value):
            raise _Invalid(f"must be a path{_or_null(nullable)}, got {_describe(value)}")
        path = resolve_path(problems.context.base_dir, value)
        if must_exist and path.is_dir():
            raise _Invalid(f"is a directory, not a file: {path}")
        if must_exist and not path.is_file():
            raise _Invalid(f"file not found: {path}")
        return path

    return check


def _patterns(value: Any, key: str, problems: _Problems) -> tuple[str, ...]:
    if not isinstance(value, (list, tuple)):
        raise _Invalid(f"must be a list of glob patterns such as ['*'], got {_describe(value)}")
    for i, pattern in enumerate(value):
        if not isinstance(pattern, str) or not pattern:
            problems.add(
                f"{key}[{i}]", f"must be a non-empty glob pattern, got {_describe(pattern)}"
            )
    return tuple(value)


def _unique_list(item: Check, *, what: str, nullable: bool, distinct: bool = True) -> Check:
    """A non-empty list, each item checked by `item` under key[i]; no repeats if `distinct`."""

    def check(value: Any, key: str, problems: _Problems) -> tuple[Any, ...] | None:
        if value is None and nullable:
            return None
        if not isinstance(value, (list, tuple)) or not value:
            raise _Invalid(f"must be a non-empty list of {what}, got {_describe(value)}")
        items = []
        for i, raw in enumerate(value):
            try:
                items.append(item(raw, f"{key}[{i}]", problems))
            except _Invalid as exc:
                problems.add(f"{key}[{i}]", str(exc))
                continue
            if distinct and items[-1] in items[:-1]:
                problems.add(f"{key}[{i}]", f"{raw!r} appears more than once")
        return tuple(items)

    return check


def _scalar(value: Any, key: str, problems: _Problems) -> Any:
    if isinstance(value, (Mapping, list, tuple)):
        raise _Invalid(f"must be a single value, got {_describe(value)}")
    return value


@dataclass(frozen=True)
class _NameMap:
    """A mapping name -> value whose names come from a known list (muscles, joints, ...).

    Given entries replace those of ``base`` one by one.
    """

    what: str
    known: Callable[[ValidationContext], Sequence[str] | None]
    value: Check
    base: Mapping[str, Any] = field(default_factory=dict)

    def __call__(self, raw: Any, key: str, problems: _Problems) -> dict[str, Any]:
        raw = {} if raw is None else raw
        if not isinstance(raw, Mapping):
            raise _Invalid(f"must be a mapping of {self.what} name to value, got {_describe(raw)}")
        result = dict(self.base)
        for name, item in raw.items():
            sub = f"{key}.{name}"
            problem = self.name_problem(name, problems.context)
            if problem:
                problems.add(sub, problem)
                continue
            try:
                result[name] = self.value(item, sub, problems)
            except _Invalid as exc:
                problems.add(sub, str(exc))
        return result

    def name_problem(self, name: Any, context: ValidationContext) -> str | None:
        """Why `name` is not a valid entry name, or None when it is."""
        if not isinstance(name, str):
            return f"{self.what} names must be strings, got {_describe(name)}"
        known = self.known(context)
        if known is None or name in known:
            return None
        return f"unknown {self.what} {name!r}{_hint(name, known)}"


# --------------------------------------------------------------------------- schema


def _section(cls: type, *, optional: bool = False) -> Check:
    """Check a mapping against a section dataclass and build it (_BAD on errors).

    null is the empty section (a key whose children are all commented out), or no
    section at all when `optional`.
    """

    def check(value: Any, key: str, problems: _Problems) -> Any:
        if value is None:
            if optional:
                return None
            value = {}
        values, ok = _parse_fields(cls, value, key, problems)
        return cls(**values) if ok else _BAD

    return check


def _leaf(default: Any, check: Check, *, sweep: bool = True) -> Any:
    """A scalar (or immutable) field whose default is also its raw YAML default."""
    return field(default=default, metadata={"check": check, "raw": default, "sweep": sweep})


def _required(check: Check, *, sweep: bool = True) -> Any:
    return field(metadata={"check": check, "required": True, "sweep": sweep})


def _section_field(cls: type) -> Any:
    return field(default_factory=cls, metadata={"check": _section(cls), "raw": {}, "section": cls})


def _map_field(check: _NameMap) -> Any:
    return field(default_factory=lambda: dict(check.base), metadata={"check": check, "raw": {}})


@dataclass(frozen=True)
class ModelConfig:
    """Which horse model variant to simulate (``17D50M``: MTP locked; ``19D50M``: unlocked).

    reciprocal_apparatus: couple each hind stifle and hock by a passive tendon spring (the
    peroneus tertius / SDF link; joints.yaml reciprocal_*), not in the study's model.
    muscle_strength: every muscle's F0 (active and passive) times this factor
    (horse_mjcf.scale_muscle_strength); 1 is the study's sigma = 0.3 MPa, anything else is
    not the study's model.
    """

    variant: str = _leaf("17D50M", _choice(lambda context: context.variants))
    reciprocal_apparatus: bool = _leaf(False, _boolean)
    muscle_strength: float = _leaf(1.0, _number(gt=0.0, le=10.0))


@dataclass(frozen=True)
class InitialState:
    """Start of every rollout, relative to the model's 'stand' keyframe.

    forward_speed in m/s, pitch in rad, joint_offsets: joint name -> rad.
    ground_contact: after the offsets, move the trunk vertically so the lowest hoof
    sphere just touches the floor (no start in the air or deep in the ground, whatever
    the offsets; SCONE's initial-height adjustment). Off by default, as the keyframe
    height was used for the stage-1 results.
    stance_at_rest: every hoof that starts planted (lowest sphere within 1 cm of the floor,
    after ground_contact) starts at rest: its limb's joint velocities are set to cancel the
    trunk's forward speed at the contact point, as in mid-stance, instead of the whole horse
    sliding at forward_speed. joint_velocities: joint name -> rad/s, added after that (and
    the mean of the init.<joint>.vel parameters when the controller optimises them).
    state_file: a state YAML (qpos and qvel by joint name, optionally act by muscle name,
    tools/save_state.py) to start from instead of 'stand' at rest; forward_speed, pitch and
    joint_offsets are then added to it (so set them to 0 to start exactly there), and its
    activations, when it has them, replace the controller's initial excitation.
    """

    forward_speed: float = _leaf(0.0, _number())
    pitch: float = _leaf(0.0, _number())
    joint_offsets: dict[str, float] = _map_field(_NameMap("joint", lambda c: c.joints, _number()))
    ground_contact: bool = _leaf(False, _boolean)
    stance_at_rest: bool = _leaf(False, _boolean)
    state_file: Path | None = _leaf(None, _path(must_exist=True, nullable=True))
    joint_velocities: dict[str, float] = _map_field(_NameMap("joint", lambda c: c.joints, _number()))


@dataclass(frozen=True)
class Termination:
    """When a rollout counts as a fall and stops.

    min_com_height: fraction of the reference COM height; max_pitch: rad. height_reference:
    "initial" (the rollout's own start, as SCONE does) or "stand" (the 'stand' keyframe, hooves
    on the floor): with "initial" an optimised initial state can start crouched and so lower
    its own fall threshold.
    """

    min_com_height: float = _leaf(0.75, _number(gt=0.0, lt=1.0))
    max_pitch: float = _leaf(0.7, _number(gt=0.0))
    height_reference: str = _leaf("initial", _choice(HEIGHT_REFERENCES))


@dataclass(frozen=True)
class Assist:
    """Training aid (0 = off, the default): a force and a torque on the torso from springs and
    dampers toward the 'stand' keyframe's root height (hooves on the floor) and pitch, in N/m,
    N s/m, N m/rad and N m s/rad, recomputed every controller step. The force only pushes up and
    is capped at max_force body weights, so the limbs must carry the rest or the horse sinks to
    the fall line; the torque is capped at +-max_torque body weights x 1 m. A curriculum
    optimises with the aid, then with less, and last without it (assisted-training curricula,
    e.g. Yu, Turk & Liu 2018); only an unassisted replay shows a gait. The measures' "assist"
    term is the mean aid load (|force| + |torque| / 1 m) per body weight over the duration.
    """

    height_stiffness: float = _leaf(0.0, _number(ge=0.0))
    height_damping: float = _leaf(0.0, _number(ge=0.0))
    pitch_stiffness: float = _leaf(0.0, _number(ge=0.0))
    pitch_damping: float = _leaf(0.0, _number(ge=0.0))
    max_force: float = _leaf(1.0, _number(gt=0.0))  # body weights
    max_torque: float = _leaf(1.0, _number(gt=0.0))  # body weights x 1 m


@dataclass(frozen=True)
class SimulationConfig:
    """Rollout timing (all in s): physics step ``dt``, reflex update every ``control_dt``."""

    duration: float = _leaf(10.0, _number(gt=0.0))
    dt: float = _leaf(0.001, _number(gt=0.0, le=MAX_DT))
    control_dt: float = _leaf(0.005, _number(gt=0.0))
    initial_state: InitialState = _section_field(InitialState)
    termination: Termination = _section_field(Termination)
    assist: Assist = _section_field(Assist)

    @property
    def control_steps(self) -> int:
        """Physics steps per controller step."""
        return round(self.control_dt / self.dt)


@dataclass(frozen=True)
class ControllerConfig:
    """Reflex controller layout and where its parameters start.

    length_offset: none | free | rectified, the SCONE-style KL*(L - L0ref) option.
    delay_overrides: muscle name -> one-way delay in s. init_file: a parameter file
    (absolute once resolved); init_use picks its ``mean`` or ``best`` column as the
    initial mean. optimize_initial_velocities adds init.<joint>.vel (rad/s) per limb joint to
    the initial-state parameters (needs optimize_initial_state). gait_state: true switches
    each muscle between stance and swing monosynaptic parameters (``<muscle>.swing.*``) by its
    limb's ground contact; that is NOT the study's constant-gain controller (default false).
    feedforward_harmonics: K > 0 adds a periodic pattern of K harmonics per muscle (parameters
    ``<muscle>.ff.a<k>`` / ``.ff.b<k>`` and ``ff.frequency``, Hz; right side half a stride behind)
    to the reflex sum; NOT the study's controller either (default 0: off). feedforward_scale
    multiplies that pattern (default 1; 0 gives exactly the pure controller): a sweep over it,
    each step from the previous best, fades the pattern out. feedforward_fore_scale and
    feedforward_hind_scale (default 1) multiply it further on the forelimb / hindlimb muscles
    only, so one girdle's pattern can be faded before the other's. feedforward_gain: true adds one
    parameter ``ff.gain`` (start 1 or the init file's value; CMA-ES spread feedforward_gain_std,
    not scaled by init_std_scale; bounds [0, 2]) that multiplies
    the whole pattern on top of those scales, so that CMA-ES itself lowers the pattern where the
    walk survives it when ``measures.weights.feedforward`` prices the pattern (a continuation along
    the edge of the walks, where a fade's fixed scale steps the population over it; default false).
    feedforward_reset: r in (0, 1] times the pattern by the body as well as by its clock: each
    limb keeps its own clock angle, which runs at ff.frequency and, at every touchdown of that
    limb (its vertical GRF rising above 2 % of body weight, undelayed), moves the fraction r of the
    way (the short way round) to ``ff.td_fore`` / ``ff.td_hind`` (rad, the same on both sides);
    its muscles' pattern follows that angle. 1 restarts the clock at each touchdown; 0 (default)
    is one clock for all, the right side half a stride behind. feedforward_reset_after (s, default
    0): touchdowns before that time leave the clocks alone (the start-up's first landings are far
    from a walk's; from the 0.29 walk, pulls at its landings at 0.08-0.36 s make it fall even at
    r = 0.05, while its steady landings lie within ~0.05 rad of one angle). Session 17 found every clocked walk
    of the fade striding at exactly the clock's period. Still NOT the study's controller; at
    feedforward_scale 0 it is the pure controller exactly.
    feedforward_pll: k (1/s, default 0: off) times the pattern by the body continuously instead (a
    phase-locked loop): from feedforward_pll_after (s) on, each limb's clock angle is pulled at rate
    k x (the short way round) toward its hoof's own phase, atan2(-v / (2 pi f), x - ff.pll_x_<girdle>)
    + ff.pll_phase_<girdle>, with x and v the hoof's fore-aft position and velocity relative to the
    whole-body COM (m, m/s; undelayed, a scaffold's signal, not a sensor model) and f = ff.frequency.
    A walk that speeds up then also strides faster. Not with feedforward_reset; NOT the study's
    controller; at feedforward_scale 0 it is the pure controller exactly.
    free: glob patterns over parameter names to optimise (a pattern starting
    with "!" excludes, e.g. ["*", "!*-*"] frees all but the antagonistic pathways); the others are
    held at their initial value.
    """

    symmetric: bool = _leaf(True, _boolean)
    antagonistic: bool = _leaf(True, _boolean)
    length_offset: str = _leaf("none", _choice(LENGTH_OFFSET_MODES))
    delay_overrides: dict[str, float] = _map_field(
        _NameMap("muscle", lambda c: c.muscles, _number(ge=0.0, lt=MAX_DELAY))
    )
    delay_scale: float = _leaf(1.0, _number(gt=0.0))
    init_file: Path | None = _leaf(None, _path(must_exist=True, nullable=True))
    init_use: str = _leaf("mean", _choice(INIT_USE_MODES))
    init_std_scale: float = _leaf(1.0, _number(gt=0.0))
    free: tuple[str, ...] = _leaf(("*",), _patterns, sweep=False)
    optimize_initial_state: bool = _leaf(True, _boolean)
    optimize_initial_velocities: bool = _leaf(False, _boolean)
    gait_state: bool = _leaf(False, _boolean)
    feedforward_harmonics: int = _leaf(0, _integer(ge=0, le=4))
    feedforward_scale: float = _leaf(1.0, _number(ge=0.0))
    feedforward_fore_scale: float = _leaf(1.0, _number(ge=0.0))
    feedforward_hind_scale: float = _leaf(1.0, _number(ge=0.0))
    feedforward_gain: bool = _leaf(False, _boolean)
    feedforward_reset: float = _leaf(0.0, _number(ge=0.0, le=1.0))
    feedforward_reset_after: float = _leaf(0.0, _number(ge=0.0))  # s
    feedforward_pll: float = _leaf(0.0, _number(ge=0.0, le=100.0))  # 1/s
    feedforward_pll_after: float = _leaf(0.0, _number(ge=0.0))  # s
    feedforward_gain_std: float = _leaf(0.02, _number(gt=0.0, le=1.0))


@dataclass(frozen=True)
class MeasuresConfig:
    """Cost terms: speed target (m/s), weights, effort model settings.

    weights always holds all of gait, mcot, joint_limit, effort, stepping; given keys replace
    the defaults one by one. basal_rate in W/kg. stepping (weight 0 by default) is a shaping
    term for gait initiation: 1 - mean over limbs of min(1, steps / (step_rate x duration)),
    a step being a swing of at least min_swing s that lands at least min_advance m ahead
    and (step_needs_support) starts while the other limb of its girdle is loaded, so that
    left and right alternate; hopping both together earns nothing. alternation (weight 0 by
    default) is a denser shaping term for the same thing: 1 - mean over girdles of
    min(1, min(time LH alone, time RH alone) / (alternation_fraction x duration)) (fore
    likewise), "alone" meaning the only loaded limb of its girdle; in phase (bound, pronk) or
    one limb held up throughout scores 1, a walk or trot 0. periodicity (weight 0 by default)
    rewards a limit cycle: over the window [periodicity_start, duration] s, the state (joint
    angles, trunk height and pitch, velocities x 0.1 s) is compared with itself one lag earlier,
    mirrored left-right when periodicity_mirror (the lag is then half a stride); each sample
    scores min(1, mean squared difference / periodicity_scale^2), samples after a fall 1, and
    the term is the window mean for the best lag in [periodicity_min_lag, periodicity_max_lag]
    s: 0 for a gait that repeats exactly, 1 for one that never comes back. speed_from: "com"
    (default, SCONE's gait measure: the integral of the per-step COM speed score) or "support":
    the gait measure of the mean speed min(COM distance, mean hoof distance) / time alive, so
    that leaning or gliding the trunk over planted hooves earns no speed credit. speed_start
    (s, default 0, below simulation.duration): the gait term scores only the run from this time
    on (per-step scores, or the distances and time alive, from speed_start; normalised by
    duration - speed_start), so that coasting on a pushed start's speed earns nothing; the
    reported mean_speed and MCOT still cover the whole run. antiphase
    (weight 0 by default) grades left-right phase smoothly: over [antiphase_start, duration] s,
    per girdle the correlation r of the left and right hooves' fore-aft velocities
    (antiphase_signal: velocity) or positions (position; also follows slow drifts of where the
    hooves stand) relative to the COM (the product of their stds floored at antiphase_floor^2),
    scored (1 + r) / 2 and averaged over girdles, the window after a fall scoring 1: 0 in exact
    antiphase (walk, trot, pace, tölt), 1 in phase (bound, pronk), 0.5 for hooves that do not
    move. split (weight 0 by default) grades a left-right lock on a log scale, so that it has a
    slope where antiphase is flat (r = 1): over [split_start, duration] s, per girdle the mean of
    log max(|v_L - v_R|, split_floor) (hoof fore-aft velocities relative to the COM, m/s), mapped
    linearly from 1 at log split_floor to 0 at log split_target and averaged over girdles, the
    window after a fall scoring 1. clearance (weight 0 by default) grades how high the hooves
    lift in swing: every swing of at least min_swing s that ends in a touchdown scores
    min(1, max(0, 1 - rise / clearance_target)), rise being how high the hoof's lowest contact
    sphere got above its lift-off height (m), and the term is the mean over all such swings (1
    when there are none):
    a hoof that skims the floor trips when the gait is perturbed.
    """

    target_speed: float = _leaf(1.5, _number(ge=0.0))
    speed_tolerance: float = _leaf(0.1, _number(ge=0.0))
    weights: dict[str, float] = _map_field(
        _NameMap("weight", lambda c: tuple(DEFAULT_WEIGHTS), _number(ge=0.0), DEFAULT_WEIGHTS)
    )
    effort_exponent: int = _leaf(2, _choice((2, 3)))
    slow_twitch: float = _leaf(0.5, _number(ge=0.0, le=1.0))
    basal_rate: float = _leaf(1.51, _number(ge=0.0))
    step_rate: float = _leaf(0.8, _number(gt=0.0))  # steps per limb per s for full credit
    min_swing: float = _leaf(0.15, _number(ge=0.0))  # s
    min_advance: float = _leaf(0.2, _number())  # m
    step_needs_support: bool = _leaf(True, _boolean)  # the other limb of the girdle loaded at lift-off
    alternation_fraction: float = _leaf(0.3, _number(gt=0.0, le=1.0))  # per limb, of duration
    periodicity_min_lag: float = _leaf(0.25, _number(gt=0.0))  # s
    periodicity_max_lag: float = _leaf(1.0, _number(gt=0.0))  # s
    periodicity_start: float = _leaf(1.0, _number(gt=0.0))  # s, start of the window
    periodicity_scale: float = _leaf(0.2, _number(gt=0.0))  # rms state difference scoring 1
    periodicity_mirror: bool = _leaf(True, _boolean)
    antiphase_start: float = _leaf(1.0, _number(ge=0.0))  # s, start of the antiphase window
    antiphase_signal: str = _leaf("velocity", _choice(ANTIPHASE_SIGNALS))  # hoof velocity or position
    antiphase_floor: float = _leaf(0.05, _number(gt=0.0))  # m/s (velocity) or m (position): std for full weight
    split_start: float = _leaf(1.0, _number(ge=0.0))  # s, start of the split window
    split_floor: float = _leaf(1e-6, _number(gt=0.0))  # m/s: left-right difference floored here (scores 1)
    split_target: float = _leaf(0.3, _number(gt=0.0))  # m/s: log-average difference that scores 0
    clearance_target: float = _leaf(0.08, _number(gt=0.0))  # m: swing rise above lift-off that scores 0
    speed_from: str = _leaf("com", _choice(SPEED_SOURCES))
    speed_start: float = _leaf(0.0, _number(ge=0.0))  # s: the gait term scores the run from here on

    @property
    def speed_range(self) -> tuple[float, float]:
        """(v_min, v_max) in m/s."""
        return (
            self.target_speed - self.speed_tolerance,
            self.target_speed + self.speed_tolerance,
        )


@dataclass(frozen=True)
class OptimizerConfig:
    """CMA-ES settings.

    sigma0: initial CMA-ES step in normalised parameter space, where one unit is each
    parameter's default spread (its std in the controller layout, or the init file's
    std scaled by ``controller.init_std_scale``): 1.0 starts with exactly those spreads.
    diagonal: sep-CMA-ES (Ros & Hansen 2008; pycma ``CMA_diagonal``), a diagonal covariance
    that adapts in O(n) rather than O(n^2) generations, for a few hundred free parameters
    and short budgets; false (default) is full CMA-ES as in SCONE.
    robust_starts: K > 1 rolls every candidate out from K initial states, the campaign's own
    and K - 1 perturbed ones (init.forward_speed + N(0, robust_speed_sd) m/s, init.pitch and
    init.<joint> + N(0, robust_angle_sd) rad, init.<joint>.vel + N(0, robust_velocity_sd)
    rad/s; drawn once from robust_seed, the same for every candidate and generation), and
    scores it by the mean over the K of every term and the cost, so a gait has to absorb small
    perturbations rather than survive by luck from one start. Needs
    controller.optimize_initial_state. ``reflexctl evaluate`` replays the campaign's own start.
    robust_redraw: true draws the K - 1 perturbed starts anew every generation (from robust_seed
    and the generation number, so a resumed run draws the same ones), so that no candidate can be
    tuned to a fixed set of starts: a walk that lives only by fine tuning (a chaotic transient)
    falls somewhere, a stable one does not (default false: drawn once). The best so far is then
    the luckiest of noisy scores; replay it from other starts (tools/robustness.py) before use.
    robust_grade_sd: > 0 also puts each perturbed start on a slope of grade N(0, robust_grade_sd)
    (rise over run, + downhill; the campaign's own start stays level; drawn with the starts, so
    redrawn with them), so that a gait must regulate its speed: session 17's fade walks fell
    within 3-10 s on a 0.2 % grade either way (default 0: level ground; needs robust_starts >= 2).
    robust_parameter_sd: > 0 also moves every parameter that is not an init.* one (gains,
    offsets, pattern coefficients, in their own units) of each perturbed start by N(0,
    robust_parameter_sd), drawn with the starts (redrawn with them), and of every fade_validate
    start too, so that a gait must survive a slightly different controller and not only a
    slightly different start: session 28's best fade walk (cfade64's mean at generation 162) lived
    20 s from 5 of 6 perturbed starts but 3.8-13.5 s with its parameters moved by N(0, 0.001),
    and every fade step's clone is such a move (default 0; needs robust_starts >= 2). Session 29:
    trained 61 generations at 3e-4 (experiments/walk_snap_prob69.yaml) it lived 20 s in 19 of 20
    draws of 3e-4 (before: 8 of 20), yet its clones one fade step on lived no longer (10.5 s
    against 8.2 s): a clone's error is not a random parameter draw.
    robust_frequency_sd: > 0 also runs each perturbed start's feedforward clock at ff.frequency x
    (1 + N(0, robust_frequency_sd)) (drawn with the starts, on a stream of its own), so that a hybrid
    walk must live on a clock a little off its own: session 17 found every fade walk strides at its
    clock's period and dies within ~1 % of it, and a pure gait has no clock (default 0; needs
    robust_starts >= 2 and controller.feedforward_harmonics > 0).
    fade_to: a continuous fade of the feedforward pattern within one run (null: off). The run
    starts at controller.feedforward_scale; every generation whose best cost is at most
    fade_below moves the scale fade_step lower, down to fade_to, keeping the CMA-ES state
    (a sweep over feedforward_scale restarts CMA-ES at every step). The best so far is kept per
    scale (it starts over at each step); target_fitness counts only at fade_to, and the
    min-progress test only over generations since the last step. fade_margin: with K robust
    starts, start k (k = 0..K-1) is scored with the pattern at max(fade_to, scale -
    fade_margin x k / (K-1)), so a candidate must also walk a little below the current scale
    (0: every start at the current scale). fade_count n: a step needs n candidates of the
    generation at or below fade_below, not only its best (default 1), so that a loose fade_below
    does not step on one lucky survivor while the rest of the population falls.
    fade_needs_gait: true also needs each of those fade_count candidates to have a gait term of 0:
    alive the whole duration from every robust start, at a mean speed inside the band. fade_below
    can then be a loose ceiling on the shaping terms while the gait decides: each fade step has made
    stepping a little less regular (the cost of walks alive from every start rose from 34.8 at 0.22
    to ~38 at 0.205), so a tight fixed fade_below stalls a fade on walks it should accept, and a
    loose one alone lets a candidate with a start falling late through.
    evaluate_mean: true puts the CMA-ES mean itself in every generation, as one of its candidates
    (pycma's inject, in place of one sampled candidate): it is scored, ranked and can be the best
    or meet fade_below like any other, and history.csv's ``mean`` column is its cost. CMA-ES never
    rolls out its own mean otherwise, and on a narrow walking region the mean can walk while most
    samples around it fall (session 21: rect41's mean at 0.21 lived 20 s from 5 of 8 starts while
    medians were 120-200).
    fade_validate: n > 0 (needs fade_needs_gait) re-tests every candidate that met the gate on n
    fresh perturbed starts (all n perturbed, drawn like the redrawn starts from the same spreads,
    on a stream of their own: robust_seed, the generation, 3) before the scale steps; a candidate
    counts toward fade_count only if at least fade_validate_min (default: all n) of them also have
    a gait term of 0. Why: with fade_count 1 the gate picks the one candidate of ~22 that survived
    this generation's 3 draws, which is selection on luck (session 22: rect45's 0.19 step candidate
    lived 20 s from 0 of 2 fresh starts and 0 of 5 parameter draws of 0.001, where rect39's 0.225
    walk lived from 4 of 5); a validation set the gate never selected on removes that bias. The
    validation rollouts count as evaluations; history.csv's ``validated`` column is how many
    candidates passed (blank in a generation with none to test). Not with robust_grade_sd,
    robust_frequency_sd or fade_margin (the validation starts draw only the initial state).
    fade_validate_duration: s (default null: simulation.duration) of the validation rollouts, so a
    fade can train on a short horizon and still step only on walks that last a long one (session
    24: from a mid-walk state a 5 s horizon faded 14x faster than rect47's 20 s one, but its
    candidates below 0.155 lived ~5-6 s when run 20 s). Needs fade_validate > 0.
    fade_validate_ahead: true rolls the validation starts out at the scale the step leads to
    (one fade_step lower) instead of the current one, so the fade steps only onto a candidate that
    already walks there (session 25: fade54's 0.13 step candidate walked 20 s from 2 of 4 starts
    at 0.13 and fell at ~3 s from all 4 at 0.125; fade52 then needed 95 generations to walk
    again at the new scale). Needs fade_validate > 0.
    gain_search_steps: n > 0 (needs controller.feedforward_gain) scores every candidate at the
    least pattern it walks with: its row is rolled out at ff.gain 1, and if it walks there
    (lives the whole duration with the gait term at most gain_search_gait), n bisection steps
    between gain_search_floor and 1 find the lowest ff.gain at which it still walks (to (1 -
    floor) / 2^n); the candidate is scored by its rollout at that gain (the feedforward term,
    priced by measures.weights.feedforward, then rewards a small one) and stored with it. The
    CMA-ES value of ff.gain is overwritten, so leave it out of controller.free. Where a fixed
    scale only says walk or fall, this gives each candidate a graded score: how little pattern
    it needs (0: off; evaluations count every rollout). A bisection assumes that a candidate that
    walks at some gain walks at every larger one; session 14's fade candidates do not (they walk
    at scale 0.42 and 0.421 and fall at 0.4205), and then the score is close to noise.
    """

    population: int | None = _leaf(None, _integer(nullable=True, ge=2))
    diagonal: bool = _leaf(False, _boolean)
    sigma0: float = _leaf(1.0, _number(gt=0.0))
    max_generations: int = _leaf(100, _integer(ge=1))
    min_progress: float = _leaf(1.0e-5, _number(ge=0.0))
    progress_window: int = _leaf(50, _integer(ge=2))
    target_fitness: float | None = _leaf(None, _number(nullable=True))
    flat_fitness_tol: float = _leaf(1.0e-9, _number(ge=0.0))
    seed: int = _leaf(123, _integer(ge=0), sweep=False)
    robust_starts: int = _leaf(1, _integer(ge=1, le=64))
    robust_speed_sd: float = _leaf(0.05, _number(ge=0.0))  # m/s
    robust_angle_sd: float = _leaf(0.02, _number(ge=0.0))  # rad
    robust_velocity_sd: float = _leaf(0.1, _number(ge=0.0))  # rad/s
    robust_seed: int = _leaf(0, _integer(ge=0))
    robust_redraw: bool = _leaf(False, _boolean)
    robust_grade_sd: float = _leaf(0.0, _number(ge=0.0, le=0.2))  # rise over run
    robust_parameter_sd: float = _leaf(0.0, _number(ge=0.0, le=1.0))  # each parameter's own units
    robust_frequency_sd: float = _leaf(0.0, _number(ge=0.0, le=0.2))  # relative, of ff.frequency
    fade_to: float | None = _leaf(None, _number(nullable=True, ge=0.0))
    fade_step: float = _leaf(0.005, _number(gt=0.0))
    fade_below: float | None = _leaf(None, _number(nullable=True))
    fade_margin: float = _leaf(0.0, _number(ge=0.0))
    fade_count: int = _leaf(1, _integer(ge=1))
    fade_needs_gait: bool = _leaf(False, _boolean)
    evaluate_mean: bool = _leaf(False, _boolean)
    fade_validate: int = _leaf(0, _integer(ge=0, le=64))
    fade_validate_min: int | None = _leaf(None, _integer(nullable=True, ge=1))
    fade_validate_duration: float | None = _leaf(None, _number(nullable=True, gt=0.0, le=3600.0))  # s
    fade_validate_ahead: bool = _leaf(False, _boolean)  # validate at the scale the step leads to
    gain_search_steps: int = _leaf(0, _integer(ge=0, le=20))
    gain_search_floor: float = _leaf(0.0, _number(ge=0.0, lt=1.0))
    gain_search_gait: float = _leaf(0.005, _number(ge=0.0))

    def population_size(self, n_params: int) -> int:
        """CMA-ES lambda: the configured population, else 4 + floor(3 ln n_params)."""
        if self.population is not None:
            return self.population
        return 4 + math.floor(3 * math.log(max(n_params, 1)))


def _sweep_field(value: Any, key: str, problems: _Problems) -> str:
    if not isinstance(value, str):
        raise _Invalid(
            f"must be a dotted field name such as 'measures.target_speed', got {_describe(value)}"
        )
    problem = _sweep_field_problem(value, problems.context)
    if problem:
        raise _Invalid(problem)
    return value


@dataclass(frozen=True)
class SweepConfig:
    """Runs in sequence at each value of one scalar field (dotted path), each stage from the
    previous stage's best.

    stop_unless_target: end a seed's sequence after the first stage whose best did not reach
    optimizer.target_fitness (a continuation such as a fade would otherwise start every later
    stage from a failed best). Rerunning with a larger ``--generations`` continues that stage.
    """

    field: str = _required(_sweep_field)
    # Repeats are found after normalisation (1 and 1.0 are one float value).
    values: tuple[Any, ...] = _required(
        _unique_list(_scalar, what="values", nullable=False, distinct=False)
    )
    stop_unless_target: bool = _leaf(False, _boolean)


@dataclass(frozen=True)
class Campaign:
    """A validated campaign with every default filled in.

    Build it with `load_campaign` or `campaign_from_dict`; derive variants with
    `with_value`; split it into single runs with `expand_runs`.
    """

    name: str = _required(_run_name, sweep=False)
    model: ModelConfig = _section_field(ModelConfig)
    simulation: SimulationConfig = _section_field(SimulationConfig)
    controller: ControllerConfig = _section_field(ControllerConfig)
    measures: MeasuresConfig = _section_field(MeasuresConfig)
    optimizer: OptimizerConfig = _section_field(OptimizerConfig)
    workers: int | None = _leaf(None, _integer(nullable=True, ge=1))
    output: Path = _leaf(Path("runs"), _path(must_exist=False, nullable=False))
    sweep: SweepConfig | None = field(
        default=None,
        metadata={
            "check": _section(SweepConfig, optional=True),
            "raw": None,
            "section": SweepConfig,
            "sweep": False,
        },
    )
    seeds: tuple[int, ...] | None = _leaf(
        None,
        _unique_list(_integer(ge=0), what="seeds (integers >= 0)", nullable=True),
        sweep=False,
    )
    context: ValidationContext = field(
        default_factory=ValidationContext, compare=False, repr=False
    )

    @classmethod
    def from_dict(cls, data: Any, **kwargs: Any) -> Campaign:
        """Same as `campaign_from_dict`."""
        return campaign_from_dict(data, **kwargs)

    def to_dict(self) -> dict[str, Any]:
        """The resolved config as plain YAML-ready data (paths as absolute strings)."""
        return _plain(self)

    def to_yaml(self) -> str:
        """The resolved config as YAML text, keys in schema order."""
        return yaml.safe_dump(self.to_dict(), sort_keys=False)

    def get(self, dotted: str) -> Any:
        """The value at a dotted field path, e.g. ``get("measures.weights.gait")``."""
        value: Any = self
        for part in dotted.split("."):
            if isinstance(value, Mapping) and part in value:
                value = value[part]
            elif hasattr(value, "__dataclass_fields__") and part in _schema_fields(type(value)):
                value = getattr(value, part)
            else:
                raise KeyError(dotted)
        return value

    def with_value(self, dotted: str, value: Any) -> Campaign:
        """A copy with one field replaced, validated like the original (raises ConfigError).

        A relative path value resolves against this campaign's folder.
        """
        data = self.to_dict()
        _set_path(data, dotted, value, self.context.file)
        return _build(data, self.context)

    def worker_count(self) -> int:
        """Worker processes to use: ``workers``, else the number of CPUs."""
        return self.workers if self.workers is not None else (os.cpu_count() or 1)

    def expand_runs(self) -> list[tuple[str, Campaign]]:
        """(run_name, single-run campaign) for every seed x sweep value.

        Seeds are the outer loop, so each seed's sweep runs in order. Names look like
        ``{name}_{field}-{value}_seed-{seed}`` (field: the last part of the sweep path),
        or ``{name}_seed-{seed}`` without a sweep.
        """
        seeds = self.seeds if self.seeds is not None else (self.optimizer.seed,)
        points: list[tuple[str | None, Any]] = [(None, None)]
        if self.sweep is not None:
            points = [(self.sweep.field, v) for v in self.sweep.values]
        runs = []
        for seed in seeds:
            for dotted, value in points:
                data = self.to_dict()
                data["sweep"] = None
                data["seeds"] = None
                data["optimizer"]["seed"] = seed
                if dotted is not None:
                    _set_path(data, dotted, value, self.context.file)
                runs.append((self._run_name(dotted, value, seed), _build(data, self.context)))
        return runs

    def _run_name(self, dotted: str | None, value: Any, seed: int) -> str:
        if dotted is None:
            return f"{self.name}_seed-{seed}"
        return f"{self.name}_{dotted.rsplit('.', 1)[-1]}-{_format_value(value)}_seed-{seed}"


@functools.cache
def _schema_fields(cls: type) -> dict[str, Field]:
    """The schema fields of a section class, by name (excludes bookkeeping fields)."""
    return {f.name: f for f in fields(cls) if "check" in f.metadata}


@functools.cache
def _static_paths(cls: type = Campaign, prefix: str = "") -> tuple[str, ...]:
    """Dotted paths of every key in the schema, sections included."""
    paths: list[str] = []
    for name, f in _schema_fields(cls).items():
        path = _join(prefix, name)
        paths.append(path)
        if "section" in f.metadata:
            paths += _static_paths(f.metadata["section"], path)
    return tuple(paths)


def _field_at(path: str) -> Field:
    """The schema field at a dotted path known to exist (one of `_static_paths`)."""
    cls: type = Campaign
    *sections, last = path.split(".")
    for part in sections:
        cls = _schema_fields(cls)[part].metadata["section"]
    return _schema_fields(cls)[last]


# --------------------------------------------------------------------------- validation


def _unknown_key_reason(key: str, known: Sequence[str], prefix: str) -> str:
    """'unknown key' with the likeliest intended keys: here, or the same name elsewhere."""
    alias = _ALIASES.get(key.lower())
    if alias in known:
        return f"unknown key; did you mean {alias!r}?"
    wanted = {key, alias}
    guesses = [
        path
        for path in _static_paths()
        if path.rsplit(".", 1)[-1] in wanted and path.rpartition(".")[0] != prefix
    ]
    # A same-named key elsewhere is the likelier intent; then only a close local match is added.
    lowered = {k.lower(): k for k in known}
    cutoff = 0.8 if guesses else 0.6
    matches = difflib.get_close_matches(key.lower(), list(lowered), n=1, cutoff=cutoff)
    guesses += [lowered[m] for m in matches]
    if guesses:
        return "unknown key; did you mean " + " or ".join(repr(g) for g in guesses[:2]) + "?"
    return "unknown key; expected one of: " + ", ".join(known)


def _parse_fields(
    cls: type, raw: Any, key: str, problems: _Problems
) -> tuple[dict[str, Any], bool]:
    """Checked values for the fields of `cls` from mapping `raw`, and whether all were valid.

    Fields that failed are missing from the values (or _BAD for sections).
    """
    if not isinstance(raw, Mapping):
        raise _Invalid(f"must be a mapping, got {_describe(raw)}")
    spec = _schema_fields(cls)
    before = len(problems.errors)
    for name in raw:
        if name not in spec:
            problems.add(_join(key, str(name)), _unknown_key_reason(str(name), list(spec), key))
    values: dict[str, Any] = {}
    for name, f in spec.items():
        sub = _join(key, name)
        given = name in raw
        if not given and f.metadata.get("required"):
            problems.add(sub, "is required")
            continue
        value = raw[name] if given else f.metadata["raw"]
        try:
            values[name] = f.metadata["check"](value, sub, problems)
        except _Invalid as exc:
            problems.add(sub, str(exc) if given else f"{exc} (the default)")
    cross_check = _CROSS_CHECKS.get(cls)
    if cross_check is not None:
        cross_check(values, key, problems)
    return values, len(problems.errors) == before and _BAD not in values.values()


def _check_control_dt(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """control_dt must be a whole number of physics steps."""
    dt, control_dt = values.get("dt"), values.get("control_dt")
    if dt is None or control_dt is None:
        return
    ratio = control_dt / dt
    sub, dt_key = _join(key, "control_dt"), _join(key, "dt")
    if ratio < 1 - _MULTIPLE_RTOL:
        problems.add(sub, f"must be >= {dt_key} ({dt:g}), got {control_dt:g}")
    elif abs(ratio - round(ratio)) > _MULTIPLE_RTOL * ratio:
        problems.add(
            sub,
            f"must be an integer multiple of {dt_key} ({dt:g}); "
            f"{control_dt:g} / {dt:g} = {ratio:.6g}",
        )


def _check_periodicity_lags(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """periodicity_min_lag <= periodicity_max_lag <= periodicity_start; split_floor < split_target."""
    lo, hi, start = (values.get(f"periodicity_{k}") for k in ("min_lag", "max_lag", "start"))
    if lo is not None and hi is not None and lo > hi:
        problems.add(_join(key, "periodicity_min_lag"), f"must be <= periodicity_max_lag ({hi:g} s), got {lo:g}")
    if hi is not None and start is not None and hi > start:
        problems.add(_join(key, "periodicity_max_lag"),
                     f"must be <= periodicity_start ({start:g} s): the lagged sample must lie in the run, got {hi:g}")
    floor, target = values.get("split_floor"), values.get("split_target")
    if floor is not None and target is not None and target <= floor:
        problems.add(_join(key, "split_target"), f"must be > split_floor ({floor:g} m/s), got {target:g}")


def _check_term_windows(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """The gait term's speed window, and a weighted periodicity, antiphase or split term's window,
    must start before the end of the run."""
    sim, meas = values.get("simulation"), values.get("measures")
    if not isinstance(sim, SimulationConfig) or not isinstance(meas, MeasuresConfig):
        return
    if meas.speed_start >= sim.duration:
        problems.add(_join(key, "measures.speed_start"),
                     f"must be < simulation.duration ({sim.duration:g} s): the gait term scores the run from "
                     f"there on, got {meas.speed_start:g}")
    for term in ("periodicity", "antiphase", "split"):
        start = getattr(meas, f"{term}_start")
        if meas.weights.get(term, 0.0) > 0 and start >= sim.duration:
            problems.add(_join(key, f"measures.{term}_start"),
                         f"must be < simulation.duration ({sim.duration:g} s) when the {term} weight is > 0, "
                         f"got {start:g}")


def _check_feedforward_weight(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """A weighted feedforward term needs the feedforward option on."""
    ctrl, meas = values.get("controller"), values.get("measures")
    if not isinstance(ctrl, ControllerConfig) or not isinstance(meas, MeasuresConfig):
        return
    if meas.weights.get("feedforward", 0.0) > 0 and ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "measures.weights.feedforward"),
                     "must be 0 unless controller.feedforward_harmonics > 0 (there is no pattern to penalise)")


def _check_sweep_target(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """A sweep that stops unless its stages reach the target fitness needs one."""
    sweep, opt = values.get("sweep"), values.get("optimizer")
    if not isinstance(sweep, SweepConfig) or not isinstance(opt, OptimizerConfig):
        return
    if sweep.stop_unless_target and opt.target_fitness is None:
        problems.add(_join(key, "sweep.stop_unless_target"),
                     "needs optimizer.target_fitness (the cost a stage's best must reach for the sweep to go on)")


def _check_fade(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """A fade needs a pattern to fade, a scale above its end and a cost that triggers each step;
    ff.gain needs a pattern (and no fade), its search needs ff.gain, redrawn starts need starts."""
    ctrl, opt = values.get("controller"), values.get("optimizer")
    if not isinstance(ctrl, ControllerConfig) or not isinstance(opt, OptimizerConfig):
        return
    if ctrl.feedforward_gain and ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "controller.feedforward_gain"),
                     "needs controller.feedforward_harmonics > 0 (there is no pattern to scale)")
    if ctrl.feedforward_reset and ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "controller.feedforward_reset"),
                     "needs controller.feedforward_harmonics > 0 (there is no pattern to reset)")
    if ctrl.feedforward_pll and ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "controller.feedforward_pll"),
                     "needs controller.feedforward_harmonics > 0 (there is no pattern to time)")
    if ctrl.feedforward_pll and ctrl.feedforward_reset:
        problems.add(_join(key, "controller.feedforward_pll"),
                     "cannot be combined with controller.feedforward_reset (two ways of timing the pattern)")
    if ctrl.feedforward_gain and opt.fade_to is not None:
        problems.add(_join(key, "controller.feedforward_gain"),
                     "cannot be combined with optimizer.fade_to (the gain and the fade would both lower the pattern)")
    for name, given in (("fade_validate_duration", opt.fade_validate_duration is not None),
                        ("fade_validate_ahead", opt.fade_validate_ahead)):
        if given and not opt.fade_validate:
            problems.add(_join(key, f"optimizer.{name}"), "needs optimizer.fade_validate > 0")
    if opt.robust_redraw and opt.robust_starts < 2:
        problems.add(_join(key, "optimizer.robust_redraw"),
                     "needs optimizer.robust_starts >= 2 (only the perturbed starts are redrawn)")
    if opt.robust_grade_sd > 0 and opt.robust_starts < 2:
        problems.add(_join(key, "optimizer.robust_grade_sd"),
                     "needs optimizer.robust_starts >= 2 (only the perturbed starts are put on a slope)")
    if opt.robust_parameter_sd > 0 and opt.robust_starts < 2:
        problems.add(_join(key, "optimizer.robust_parameter_sd"),
                     "needs optimizer.robust_starts >= 2 (only the perturbed starts get other parameters)")
    if opt.robust_frequency_sd > 0 and opt.robust_starts < 2:
        problems.add(_join(key, "optimizer.robust_frequency_sd"),
                     "needs optimizer.robust_starts >= 2 (only the perturbed starts run on another clock)")
    if opt.robust_frequency_sd > 0 and ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "optimizer.robust_frequency_sd"),
                     "needs controller.feedforward_harmonics > 0 (there is no clock to change)")
    if opt.gain_search_steps > 0 and not ctrl.feedforward_gain:
        problems.add(_join(key, "optimizer.gain_search_steps"),
                     "needs controller.feedforward_gain (the search is over ff.gain)")
    if opt.fade_to is None:
        if opt.fade_margin > 0:
            problems.add(_join(key, "optimizer.fade_margin"), "must be 0 unless optimizer.fade_to is set")
        if opt.fade_count > 1:
            problems.add(_join(key, "optimizer.fade_count"), "must be 1 unless optimizer.fade_to is set")
        if opt.fade_needs_gait:
            problems.add(_join(key, "optimizer.fade_needs_gait"), "must be false unless optimizer.fade_to is set")
        if opt.fade_validate:
            problems.add(_join(key, "optimizer.fade_validate"), "must be 0 unless optimizer.fade_to is set")
        elif opt.fade_validate_min is not None:
            problems.add(_join(key, "optimizer.fade_validate_min"), "needs optimizer.fade_validate > 0")
        return
    if opt.fade_validate:
        if not opt.fade_needs_gait:
            problems.add(_join(key, "optimizer.fade_validate"),
                         "needs optimizer.fade_needs_gait (a validation start passes on a gait term of 0)")
        if not ctrl.optimize_initial_state:
            problems.add(_join(key, "optimizer.fade_validate"),
                         "needs controller.optimize_initial_state (the validation starts perturb the init.* parameters)")
        for name in ("robust_grade_sd", "robust_frequency_sd", "fade_margin"):
            if getattr(opt, name) > 0:
                problems.add(_join(key, "optimizer.fade_validate"),
                             f"not with optimizer.{name} > 0 (the validation starts draw only the initial state)")
        if opt.fade_validate_min is not None and opt.fade_validate_min > opt.fade_validate:
            problems.add(_join(key, "optimizer.fade_validate_min"),
                         f"must be at most optimizer.fade_validate ({opt.fade_validate})")
    elif opt.fade_validate_min is not None:
        problems.add(_join(key, "optimizer.fade_validate_min"), "needs optimizer.fade_validate > 0")
    if ctrl.feedforward_harmonics == 0:
        problems.add(_join(key, "optimizer.fade_to"),
                     "needs controller.feedforward_harmonics > 0 (there is no pattern to fade)")
    elif opt.fade_to > ctrl.feedforward_scale:
        problems.add(_join(key, "optimizer.fade_to"),
                     f"must be at most controller.feedforward_scale ({ctrl.feedforward_scale:g}): the fade only "
                     "lowers the scale")
    if opt.population is not None and opt.fade_count > opt.population:
        problems.add(_join(key, "optimizer.fade_count"),
                     f"must be at most optimizer.population ({opt.population}): a generation has no more candidates")
    if opt.fade_margin > 0 and opt.robust_starts < 2:
        problems.add(_join(key, "optimizer.fade_margin"),
                     "needs optimizer.robust_starts >= 2 (the margin is spread over the starts after the first)")
    if opt.fade_below is None:
        problems.add(_join(key, "optimizer.fade_below"),
                     "needs a number when optimizer.fade_to is set (a generation whose best cost is at most "
                     "this lowers the scale one fade_step)")


def _check_robust_starts(values: dict[str, Any], key: str, problems: _Problems) -> None:
    """Perturbed starts perturb the init.* parameters: they need optimize_initial_state."""
    ctrl, opt = values.get("controller"), values.get("optimizer")
    if not isinstance(ctrl, ControllerConfig) or not isinstance(opt, OptimizerConfig):
        return
    if opt.robust_starts > 1 and not ctrl.optimize_initial_state:
        problems.add(_join(key, "optimizer.robust_starts"),
                     "must be 1 unless controller.optimize_initial_state is true (the starts are perturbed "
                     "through the init.* parameters)")


_CROSS_CHECKS: dict[type, Callable[[dict[str, Any], str, _Problems], None]] = {
    SimulationConfig: _check_control_dt,
    MeasuresConfig: _check_periodicity_lags,
}


def _sweep_field_problem(dotted: str, context: ValidationContext) -> str | None:
    """Why `dotted` cannot be swept, or None when it names a scalar field."""
    parts = dotted.split(".")
    cls: type = Campaign
    for i, part in enumerate(parts):
        spec = _schema_fields(cls)
        f = spec.get(part)
        here = ".".join(parts[: i + 1])
        if f is None:
            return f"no field {here!r}" + _hint(here, _sweep_candidates(context), list_max=0)
        if not f.metadata.get("sweep", True):
            advice = "; list the seeds under 'seeds'" if here == "optimizer.seed" else ""
            return f"{here!r} cannot be swept{advice}"
        rest = parts[i + 1 :]
        if "section" in f.metadata:
            if not rest:
                return f"{here!r} is a section, not a single field"
            cls = f.metadata["section"]
        elif isinstance(f.metadata["check"], _NameMap):
            if len(rest) != 1:
                return f"{here!r} is a mapping; name one entry, e.g. '{here}.<name>'"
            return f.metadata["check"].name_problem(rest[0], context)
        else:
            return f"{here!r} has no field {rest[0]!r}" if rest else None
    return None


def _sweep_candidates(context: ValidationContext) -> list[str]:
    """Sweepable paths (map entries with known names included), for 'did you mean'."""
    candidates = []
    for path in _static_paths():
        check = _field_at(path).metadata["check"]
        if isinstance(check, _NameMap):
            candidates += [f"{path}.{name}" for name in check.known(context) or ()]
        elif _sweep_field_problem(path, context) is None:
            candidates.append(path)
    return candidates


def _check_sweep_values(
    raw: Mapping[str, Any], sweep: SweepConfig, problems: _Problems
) -> SweepConfig:
    """Validate each sweep value in place of its field; returns the values normalised.

    Each value is put in a copy of the raw campaign and the copy validated; the problems
    it has and the campaign itself has not are that value's (cross-field ones included).
    """
    known = set(problems.errors)
    normalised = []
    for i, value in enumerate(sweep.values):
        trial = _plain_copy(raw)
        trial.pop("sweep", None)
        trial.pop("seeds", None)
        _set_path(trial, sweep.field, value, problems.context.file)
        campaign, errors = _validate(trial, problems.context)
        for key, reason in errors:
            if (key, reason) not in known:
                where = "" if key == sweep.field else f"{key}: "
                reason = f"{value!r} is invalid for {sweep.field}: {where}{reason}"
                problems.add(f"sweep.values[{i}]", reason)
        if campaign is not None:
            normalised.append(campaign.get(sweep.field))
    if len(normalised) != len(sweep.values):
        return sweep
    for i, value in enumerate(normalised):
        if value in normalised[:i]:
            problems.add(f"sweep.values[{i}]", f"{sweep.values[i]!r} repeats an earlier value")
    return replace(sweep, values=tuple(normalised))


def _validate(
    raw: Any, context: ValidationContext
) -> tuple[Campaign | None, list[tuple[str, str]]]:
    """One full validation pass: the campaign (when valid) and every problem found."""
    problems = _Problems(context)
    if not isinstance(raw, Mapping):
        problems.add(
            ROOT_KEY,
            f"a campaign must be a mapping of keys (name, model, ...), got {_describe(raw)}",
        )
        return None, problems.errors
    values, _ = _parse_fields(Campaign, raw, "", problems)
    ctrl = values.get("controller")
    if (isinstance(ctrl, ControllerConfig) and ctrl.optimize_initial_velocities
            and not ctrl.optimize_initial_state):
        problems.add("controller.optimize_initial_velocities",
                     "needs controller.optimize_initial_state: true (velocities are initial-state parameters)")
    _check_term_windows(values, "", problems)
    _check_feedforward_weight(values, "", problems)
    _check_robust_starts(values, "", problems)
    _check_sweep_target(values, "", problems)
    _check_fade(values, "", problems)
    sweep = values.get("sweep")
    if isinstance(sweep, SweepConfig):  # a sound sweep section: now check its values
        sweep = _check_sweep_values(raw, sweep, problems)
    if problems.errors:
        return None, problems.errors
    values["sweep"] = sweep
    return Campaign(**values, context=context), []


def _build(data: Any, context: ValidationContext) -> Campaign:
    campaign, errors = _validate(data, context)
    if campaign is None:
        (key, reason), *more = errors
        raise ConfigError(context.file, key, reason, *more)
    return campaign


# --------------------------------------------------------------------------- plain data


def _plain(obj: Any) -> Any:
    """Dataclasses, tuples and paths -> dicts, lists and strings."""
    if hasattr(obj, "__dataclass_fields__"):
        return {name: _plain(getattr(obj, name)) for name in _schema_fields(type(obj))}
    if isinstance(obj, Mapping):
        return {k: _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, Path):
        return str(obj)
    return obj


def _plain_copy(obj: Any) -> Any:
    """A copy whose mappings and lists are new dicts and lists, so it can be edited."""
    if isinstance(obj, Mapping):
        return {k: _plain_copy(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_plain_copy(v) for v in obj]
    return obj


def _set_path(data: dict[str, Any], dotted: str, value: Any, file: str) -> None:
    """data[a][b][c] = value for dotted 'a.b.c', creating missing (or null) sections."""
    parts = dotted.split(".") if isinstance(dotted, str) else []
    if not parts or not all(parts):
        raise ConfigError(
            file, str(dotted), "not a dotted field path such as 'measures.target_speed'"
        )
    node = data
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        elif not isinstance(child, dict):
            where = ".".join(parts[: i + 1])
            raise ConfigError(file, dotted, f"{where!r} is a single value, not a section")
        node = child
    node[parts[-1]] = value


def _format_value(value: Any) -> str:
    """A sweep value as a file-name-safe run-name part."""
    if isinstance(value, bool):
        text = str(value).lower()
    elif isinstance(value, Path):
        text = value.stem
    else:
        text = repr(value) if isinstance(value, float) else str(value)
    return re.sub(r"[^A-Za-z0-9_.-]", "_", text)


# --------------------------------------------------------------------------- YAML and entry points


class _CampaignLoader(yaml.SafeLoader):
    """SafeLoader that reads 1e-5 as a float and refuses repeated keys."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        first_seen: dict[Any, yaml.Mark] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=deep)
            try:
                earlier = first_seen.setdefault(key, key_node.start_mark)
            except TypeError:  # unhashable key: SafeLoader reports it below
                continue
            if earlier is not key_node.start_mark:
                raise yaml.constructor.ConstructorError(
                    context=f"key {key!r} first given on line {earlier.line + 1}",
                    problem=f"duplicate key {key!r}",
                    problem_mark=key_node.start_mark,
                )
        return super().construct_mapping(node, deep=deep)


# PyYAML follows YAML 1.1, where an exponent without a dot ('1e-5') is a string.
_CampaignLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _yaml_reason(exc: yaml.YAMLError) -> str:
    if not isinstance(exc, yaml.MarkedYAMLError):
        return str(exc)
    mark = exc.problem_mark or exc.context_mark
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
    context = f" ({exc.context})" if exc.context else ""
    return f"{where}{exc.problem}{context}"


def _parse_yaml(text: str, file: str) -> Any:
    try:
        return yaml.load(text, Loader=_CampaignLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        raise ConfigError(file, YAML_KEY, _yaml_reason(exc)) from None


def load_campaign(
    path: str | os.PathLike[str],
    *,
    muscles: Sequence[str] | None = None,
    joints: Sequence[str] | None = None,
    variants: Sequence[str] = DEFAULT_VARIANTS,
) -> Campaign:
    """Read and validate a campaign YAML file; relative paths resolve against its folder.

    Raises ConfigError listing every problem. Writes nothing.
    """
    path = Path(path)
    file = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ConfigError(file, FILE_KEY, f"cannot read: {reason}") from None
    data = _parse_yaml(text, file)
    return campaign_from_dict(
        data,
        file=file,
        base_dir=path.absolute().parent,
        muscles=muscles,
        joints=joints,
        variants=variants,
    )


def campaign_from_dict(
    data: Any,
    *,
    file: str = "<dict>",
    base_dir: str | os.PathLike[str] | None = None,
    muscles: Sequence[str] | None = None,
    joints: Sequence[str] | None = None,
    variants: Sequence[str] = DEFAULT_VARIANTS,
) -> Campaign:
    """Validate plain data (as from YAML or `Campaign.to_dict`) into a Campaign.

    base_dir (default: the current directory at call time) anchors relative paths;
    muscles / joints of None skip those name checks. Raises ConfigError.
    """
    context = ValidationContext(
        file=str(file),
        base_dir=Path(base_dir).absolute() if base_dir is not None else Path.cwd(),
        muscles=tuple(muscles) if muscles is not None else None,
        joints=tuple(joints) if joints is not None else None,
        variants=tuple(variants),
    )
    return _build(data, context)
