"""The campaign as a whole: `Campaign` (sections, sweep, seeds), its derived single runs, and the
entry points `load_campaign` / `campaign_from_dict`.

Sweeps: runs happen at the sweep values only (the field's own value in the file is replaced);
each value is validated in place of its field, cross-section rules included. Sweep values and
seeds must be unique, so run names are unique. ``optimizer.seed`` cannot be swept: list
``seeds`` instead. `Campaign.expand_runs` yields single-run campaigns (``sweep`` and ``seeds``
cleared, ``optimizer.seed`` set); continuing each sweep step from the previous best is the
runner's job (``campaign.with_value("controller.init_file", path)``).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Annotated, Any, Mapping, Optional, Sequence

import yaml
from pydantic import BaseModel, Field, PrivateAttr, ValidationError, ValidationInfo, field_validator, model_validator

from .constants import DEFAULT_VARIANTS, MAX_SEED
from .controller import ControllerConfig
from .errors import FILE_KEY, ROOT_KEY, ConfigError, describe, hint
from .execution import ExecutionConfig
from .fields import (CONTEXT_KEY, PROBLEMS, Flag, Integer, OptInteger, Range, RunName, Scalar, Section,
                     ValidationContext, context_of, path_type, problems, reason, section, unique_list)
from .introspect import name_map_of, section_class, static_paths, sweepable
from .measures import MeasuresConfig
from .model import ModelConfig
from .optimizer import OptimizerConfig
from .simulation import SimulationConfig
from .tracking import TrackingConfig
from .validation import cross_section_problems, translate
from .yaml_loader import parse_yaml

__all__ = ["Campaign", "SweepConfig", "campaign_from_dict", "load_campaign"]

_NOT_SWEPT = {"sweep": False}
_Values = unique_list(Scalar, what="values", nullable=False, distinct=False)


class SweepConfig(Section):
    """Runs in sequence at each value of one scalar field, each stage from the previous stage's best."""

    field: str = Field(
        description="Dotted path of the swept field, e.g. measures.target_speed or measures.weights.effort "
                    "(a single value; not optimizer.seed, which 'seeds' lists).")
    values: _Values = Field(
        description="The values, in run order; each is validated as that field would be, and repeats are "
                    "refused (1 and 1.0 are one float value).")
    stop_unless_target: Flag = Field(
        False,
        description="End a seed's sequence after the first stage whose best did not reach "
                    "optimizer.target_fitness (a continuation such as a fade would otherwise start every later "
                    "stage from a failed best). Rerunning with a larger --generations continues that stage.")

    @field_validator("field", mode="before")
    @classmethod
    def _sweepable_field(cls, value: Any, info: ValidationInfo) -> str:
        if not isinstance(value, str):
            raise reason(f"must be a dotted field name such as 'measures.target_speed', got {describe(value)}")
        problem = sweep_field_problem(value, context_of(info))
        if problem:
            raise reason(problem)
        return value


_Seeds = unique_list(Annotated[Integer, Range(0, MAX_SEED)], what=f"seeds (integers in [0, {MAX_SEED}])",
                     nullable=True)
_Model, _Simulation, _Controller = section(ModelConfig), section(SimulationConfig), section(ControllerConfig)
_Measures, _Optimizer = section(MeasuresConfig), section(OptimizerConfig)
_Execution = section(ExecutionConfig)
_Output = path_type(must_exist=False, nullable=False)


class Campaign(Section):
    """A validated campaign with every default filled in.

    Build it with `load_campaign`, `campaign_from_dict` or `Campaign.from_dict`; derive
    variants with `with_value`; split it into single runs with `expand_runs`. ``context`` is what
    it was validated against (not compared by ``==``).
    """

    name: RunName = Field(
        description="Campaign name: letters, digits, '_', '.' and '-'; run folders are named after it.",
        json_schema_extra=_NOT_SWEPT)
    model: _Model = Field(None, description="Which horse model to simulate.")
    simulation: _Simulation = Field(None, description="Rollout timing, initial state, fall test.")
    controller: _Controller = Field(None, description="Controller layout and start point.")
    measures: _Measures = Field(None, description="Cost terms and their weights.")
    optimizer: _Optimizer = Field(None, description="CMA-ES and its curricula.")
    workers: Annotated[OptInteger, Range(1, 1024)] = Field(
        None, description="Worker processes for the rollouts; null: the number of CPUs.")
    execution: _Execution = Field(
        None, description="Where the rollouts run: local worker processes or a Ray cluster (the same results bit for "
                          "bit), or a GPU through MuJoCo Warp (float32: docs/gpu.md).",
        json_schema_extra=_NOT_SWEPT)
    output: _Output = Field(
        "runs", description="Folder the runs are written to, relative to the campaign file's folder.")
    tracking: Optional[TrackingConfig] = Field(
        None, description="Track a reference gait from its own states (NOT the study's method; null: off).",
        json_schema_extra=_NOT_SWEPT)
    sweep: Optional[SweepConfig] = Field(
        None, description="Run in sequence at each value of one field (null: one run).",
        json_schema_extra=_NOT_SWEPT)
    seeds: _Seeds = Field(
        None, description="Repeat the campaign (and its sweep) for each of these CMA-ES seeds, which replace "
                          "optimizer.seed (null: once, with optimizer.seed).",
        json_schema_extra=_NOT_SWEPT)

    _context: ValidationContext = PrivateAttr(default_factory=ValidationContext)

    @model_validator(mode="after")
    def _whole_campaign(self, info: ValidationInfo) -> Campaign:
        context = context_of(info)
        self._context = context
        found = cross_section_problems({name: getattr(self, name) for name in _SECTIONS})
        sweep = self.sweep
        if sweep is not None:
            more, sweep = _sweep_value_problems(self.to_dict(), sweep, context, known=set())
            found += more
        if found:
            raise problems(found)
        return self if sweep is self.sweep else self.model_copy(update={"sweep": sweep})

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Campaign):
            return NotImplemented
        return self.__dict__ == other.__dict__

    __hash__ = None  # type: ignore[assignment]  # holds dicts

    @property
    def context(self) -> ValidationContext:
        """What this campaign was validated against (file, base folder, name lists)."""
        return self._context

    @classmethod
    def from_dict(cls, data: Any, **kwargs: Any) -> Campaign:
        """Same as `campaign_from_dict`."""
        return campaign_from_dict(data, **kwargs)

    def to_dict(self) -> dict[str, Any]:
        """The resolved config as plain YAML-ready data (paths as absolute strings, lists for tuples)."""
        return self.model_dump(mode="json")

    def to_yaml(self) -> str:
        """The resolved config as YAML text, keys in schema order."""
        return yaml.safe_dump(self.to_dict(), sort_keys=False)

    def get(self, dotted: str) -> Any:
        """The value at a dotted field path, e.g. ``get("measures.weights.gait")``."""
        value: Any = self
        for part in dotted.split("."):
            if isinstance(value, Mapping) and part in value:
                value = value[part]
            elif isinstance(value, BaseModel) and part in type(value).model_fields:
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
        return build_campaign(data, self.context)

    def with_values(self, changes: dict[str, Any]) -> Campaign:
        """A copy with several fields (dotted key -> value) replaced together, then validated once,
        so that changes that depend on each other (dt and control_dt) can be made at once."""
        data = self.to_dict()
        for dotted, value in changes.items():
            _set_path(data, dotted, value, self.context.file)
        return build_campaign(data, self.context)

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
                runs.append((self._run_name(dotted, value, seed), build_campaign(data, self.context)))
        return runs

    def _run_name(self, dotted: str | None, value: Any, seed: int) -> str:
        if dotted is None:
            return f"{self.name}_seed-{seed}"
        return f"{self.name}_{dotted.rsplit('.', 1)[-1]}-{_format_value(value)}_seed-{seed}"


_SECTIONS = ("model", "simulation", "controller", "measures", "optimizer", "tracking", "sweep")


# --------------------------------------------------------------------------- sweeps


def sweep_field_problem(dotted: str, context: ValidationContext) -> str | None:
    """Why `dotted` cannot be swept, or None when it names a single value."""
    parts = dotted.split(".")
    cls: type[BaseModel] = Campaign
    for i, part in enumerate(parts):
        info = cls.model_fields.get(part)
        here = ".".join(parts[: i + 1])
        if info is None:
            return f"no field {here!r}" + hint(here, _sweep_candidates(context), list_max=0)
        if not sweepable(info):
            advice = "; list the seeds under 'seeds'" if here == "optimizer.seed" else ""
            return f"{here!r} cannot be swept{advice}"
        rest = parts[i + 1:]
        sub, names = section_class(info), name_map_of(info)
        if sub is not None:
            if not rest:
                return f"{here!r} is a section, not a single field"
            cls = sub
        elif names is not None:
            if len(rest) != 1:
                return f"{here!r} is a mapping; name one entry, e.g. '{here}.<name>'"
            return names.name_problem(rest[0], context)
        else:
            return f"{here!r} has no field {rest[0]!r}" if rest else None
    return None


def _sweep_candidates(context: ValidationContext) -> list[str]:
    """Sweepable paths (map entries with known names included), for 'did you mean'."""
    candidates = []
    for path in static_paths(Campaign):
        *sections, last = path.split(".")
        cls: type[BaseModel] = Campaign
        for part in sections:
            cls = section_class(cls.model_fields[part])
        names = name_map_of(cls.model_fields[last])
        if names is not None:
            candidates += [f"{path}.{name}" for name in names.known(context) or ()]
        elif sweep_field_problem(path, context) is None:
            candidates.append(path)
    return candidates


def _sweep_value_problems(raw: Mapping[str, Any], sweep: SweepConfig, context: ValidationContext,
                          known: set[tuple[str, str]]) -> tuple[list[tuple[str, str]], SweepConfig]:
    """Each sweep value validated in place of its field: the problems it has and the campaign
    itself has not (``known``) are that value's, cross-section ones included; and the sweep with
    its values normalised (1 -> 1.0 for a float field)."""
    found: list[tuple[str, str]] = []
    normalised = []
    for i, value in enumerate(sweep.values):
        trial = _plain_copy(raw)
        trial.pop("sweep", None)
        trial.pop("seeds", None)
        _set_path(trial, sweep.field, value, context.file)
        campaign, errors = validate_campaign(trial, context)
        for key, text in errors:
            if (key, text) not in known:
                where = "" if key == sweep.field else f"{key}: "
                found.append((f"sweep.values[{i}]", f"{value!r} is invalid for {sweep.field}: {where}{text}"))
        if campaign is not None:
            normalised.append(campaign.get(sweep.field))
    if len(normalised) != len(sweep.values):
        return found, sweep
    for i, value in enumerate(normalised):
        if value in normalised[:i]:
            found.append((f"sweep.values[{i}]", f"{sweep.values[i]!r} repeats an earlier value"))
    return found, sweep.model_copy(update={"values": tuple(normalised)})


# --------------------------------------------------------------------------- validation and entry points


def validate_campaign(raw: Any, context: ValidationContext) -> tuple[Campaign | None, list[tuple[str, str]]]:
    """One full validation pass: the campaign (when valid) and every problem found.

    When some keys are wrong the cross-section rules and the sweep values are still checked,
    on the sections that are sound, so that every problem is reported at once.
    """
    if not isinstance(raw, Mapping):
        return None, [(ROOT_KEY, f"a campaign must be a mapping of keys (name, model, ...), got {describe(raw)}")]
    vctx = {CONTEXT_KEY: context}
    try:
        return Campaign.model_validate(raw, context=vctx), []
    except ValidationError as exc:
        errors = translate(exc, raw, Campaign)
        if any(e["type"] == PROBLEMS and not e["loc"] for e in exc.errors()):
            return None, errors  # every key was sound; these are the whole campaign's rules
    bad = {key.split(".")[0].split("[")[0] for key, _ in errors}
    sound: dict[str, Any] = {}
    for name in _SECTIONS:
        value = raw.get(name)
        if name in bad or (name in ("sweep", "tracking") and value is None):
            continue
        try:
            sound[name] = section_class(Campaign.model_fields[name]).model_validate(
                {} if value is None else value, context=vctx)
        except ValidationError:
            continue
    errors += cross_section_problems(sound)
    if "sweep" in sound:
        errors += _sweep_value_problems(raw, sound["sweep"], context, known=set(errors))[0]
    return None, errors


def build_campaign(data: Any, context: ValidationContext) -> Campaign:
    """The campaign of plain data under `context`; raises ConfigError listing every problem."""
    campaign, errors = validate_campaign(data, context)
    if campaign is None:
        (key, text), *more = errors
        raise ConfigError(context.file, key, text, *more)
    return campaign


def load_campaign(path: str | os.PathLike[str], *, muscles: Sequence[str] | None = None,
                  joints: Sequence[str] | None = None, variants: Sequence[str] = DEFAULT_VARIANTS) -> Campaign:
    """Read and validate a campaign YAML file; relative paths resolve against its folder.

    Raises ConfigError listing every problem. Writes nothing.
    """
    path = Path(path)
    file = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(file, FILE_KEY, f"cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    data = parse_yaml(text, file)
    return campaign_from_dict(data, file=file, base_dir=path.absolute().parent, muscles=muscles, joints=joints,
                              variants=variants)


def campaign_from_dict(data: Any, *, file: str = "<dict>", base_dir: str | os.PathLike[str] | None = None,
                       muscles: Sequence[str] | None = None, joints: Sequence[str] | None = None,
                       variants: Sequence[str] = DEFAULT_VARIANTS) -> Campaign:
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
    return build_campaign(data, context)


# --------------------------------------------------------------------------- plain data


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
        raise ConfigError(file, str(dotted), "not a dotted field path such as 'measures.target_speed'")
    node = data
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        elif not isinstance(child, dict):
            raise ConfigError(file, dotted, f"{'.'.join(parts[: i + 1])!r} is a single value, not a section")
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
