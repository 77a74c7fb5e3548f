"""Building blocks of the schema: the frozen `Section` base model, the validation context and
the annotated field types.

Each type's check raises `reason` (a pydantic custom error whose message is the final reason
text, e.g. ``must be a number, got string '10 s'``) or `problems` (several reasons at once,
each under a sub-key such as ``[2]``), so that turning pydantic's errors into
``key.path: reason`` pairs (validation.py) needs no guessing. Numbers refuse booleans,
strings and NaN/infinities; an integer is accepted (and stored as float) where a float is
expected, never the other way round.
"""

from __future__ import annotations

import math
import numbers
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Annotated, Any, Callable, Literal, Mapping, Optional, Sequence

from pydantic import BaseModel, BeforeValidator, ConfigDict, TypeAdapter, ValidationError, ValidationInfo
from pydantic_core import PydanticCustomError, core_schema

from .constants import DEFAULT_VARIANTS
from .errors import describe, hint

__all__ = [
    "CONTEXT_KEY",
    "PROBLEMS",
    "RULE",
    "Flag",
    "Integer",
    "NameMap",
    "Number",
    "OptInteger",
    "OptNumber",
    "Patterns",
    "Range",
    "RunName",
    "Scalar",
    "Section",
    "ValidationContext",
    "choice",
    "context_of",
    "first_reason",
    "name_map",
    "path_type",
    "problems",
    "reason",
    "resolve_path",
    "rule",
    "section",
    "unique_list",
]

CONTEXT_KEY = "reflexctl"  # key of the ValidationContext in pydantic's validation context
PROBLEMS = "config_problems"  # error type of `problems`
RULE = "config_rule"  # error type of `rule`
_NAME_RE = re.compile(r"[A-Za-z0-9_.-]+")


# --------------------------------------------------------------------------- errors and context


def reason(text: str) -> PydanticCustomError:
    """An error whose message is exactly `text` (filed under the value's key)."""
    return PydanticCustomError("config", "{reason}", {"reason": text})


def rule(text: str) -> PydanticCustomError:
    """An error of a rule relating the value to another key (never marked "the default")."""
    return PydanticCustomError(RULE, "{reason}", {"reason": text})


def problems(found: Sequence[tuple[str, str]]) -> PydanticCustomError:
    """Several problems in one error: (sub-key, reason) pairs, the sub-key relative to the value's
    key ('' for the key itself, '[i]' for a list item, 'a.b' for a member)."""
    return PydanticCustomError(PROBLEMS, "{count} problems", {"count": len(found), "problems": tuple(found)})


def first_reason(exc: ValidationError) -> str:
    """The reason of the first error of a ValidationError raised by one of these types."""
    error = exc.errors()[0]
    return (error.get("ctx") or {}).get("reason", error["msg"])


@dataclass(frozen=True)
class ValidationContext:
    """What a campaign was validated against; kept so derived campaigns validate alike.

    ``base_dir`` anchors relative paths; ``muscles`` / ``joints`` of None skip the name checks
    on ``delay_overrides`` / ``joint_offsets`` / ``joint_velocities``; ``variants`` are the
    model variants ``model.variant`` may name.
    """

    file: str = "<dict>"
    base_dir: Path = field(default_factory=Path.cwd)
    muscles: tuple[str, ...] | None = None
    joints: tuple[str, ...] | None = None
    variants: tuple[str, ...] = DEFAULT_VARIANTS


def context_of(info: ValidationInfo | None) -> ValidationContext:
    """The ValidationContext a validation runs under (a default one outside `campaign_from_dict`)."""
    context = getattr(info, "context", None)
    found = context.get(CONTEXT_KEY) if isinstance(context, Mapping) else None
    return found if isinstance(found, ValidationContext) else ValidationContext()


def resolve_path(base_dir: Path, value: str | os.PathLike) -> Path:
    """A campaign's path field resolved the way the loader does: ``~`` expanded, relative to
    ``base_dir`` (the campaign's folder)."""
    return (Path(base_dir) / Path(os.fspath(value)).expanduser()).resolve()


class Section(BaseModel):
    """Base of every campaign section: frozen, unknown keys refused, defaults validated like
    given values (so a default that the context rules out is reported)."""

    model_config = ConfigDict(frozen=True, extra="forbid", validate_default=True, allow_inf_nan=False)


def section(cls: type[Section]) -> Any:
    """A nested section: null (a key whose children are all commented out) is the empty one."""
    return Annotated[cls, BeforeValidator(lambda value: {} if value is None else value)]


# --------------------------------------------------------------------------- numbers and choices


def _format(x: float) -> str:
    """A bound as text: integers in full, +-pi by name, floats in short form (1e6, 1e-5)."""
    if isinstance(x, int) and not isinstance(x, bool):
        return str(x)
    if abs(x) == math.pi:
        return "-pi" if x < 0 else "pi"
    return f"{x:g}".replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


@dataclass(frozen=True)
class Range:
    """An interval constraint, ``[lo, hi]`` (``(`` / ``)`` when open), in ``unit``: its text is
    both the error message's and the reference's. null passes (nullable fields)."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False
    unit: str = ""

    def text(self) -> str:
        """The interval, e.g. ``(0, 3600] s``."""
        interval = f"{'(' if self.lo_open else '['}{_format(self.lo)}, {_format(self.hi)}{')' if self.hi_open else ']'}"
        return f"{interval} {self.unit}" if self.unit else interval

    def bounds(self) -> str:
        """The same as the error message words it, e.g. ``> 0 and <= 3600 s``."""
        text = f"{'>' if self.lo_open else '>='} {_format(self.lo)} and {'<' if self.hi_open else '<='} {_format(self.hi)}"
        return f"{text} {self.unit}" if self.unit else text

    def contains(self, x: float) -> bool:
        above = x > self.lo if self.lo_open else x >= self.lo
        below = x < self.hi if self.hi_open else x <= self.hi
        return above and below

    def check(self, x: Any) -> Any:
        if x is not None and not self.contains(x):
            raise reason(f"must be {self.bounds()}, got {x!r}")
        return x

    def __get_pydantic_core_schema__(self, source: Any, handler: Callable[[Any], Any]) -> Any:
        return core_schema.no_info_after_validator_function(self.check, handler(source))

    def __get_pydantic_json_schema__(self, schema: Any, handler: Callable[[Any], Any]) -> Any:
        js = handler(schema)
        js["exclusiveMinimum" if self.lo_open else "minimum"] = self.lo
        js["exclusiveMaximum" if self.hi_open else "maximum"] = self.hi
        if self.unit:
            js["unit"] = self.unit
        return js


def _or_null(nullable: bool) -> str:
    return " or null" if nullable else ""


def _as_float(value: Any, nullable: bool) -> float | None:
    if value is None and nullable:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise reason(f"must be a number{_or_null(nullable)}, got {describe(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise reason(f"must be a finite number, got {x!r}")
    return x


def _as_int(value: Any, nullable: bool) -> int | None:
    if value is None and nullable:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise reason(f"must be an integer{_or_null(nullable)}, got {describe(value)}")
    return int(value)


def _as_bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise reason(f"must be true or false, got {describe(value)}")
    return value


Number = Annotated[float, BeforeValidator(lambda v: _as_float(v, False))]
OptNumber = Annotated[Optional[float], BeforeValidator(lambda v: _as_float(v, True))]
Integer = Annotated[int, BeforeValidator(lambda v: _as_int(v, False))]
OptInteger = Annotated[Optional[int], BeforeValidator(lambda v: _as_int(v, True))]
Flag = Annotated[bool, BeforeValidator(_as_bool)]


def choice(options: tuple[Any, ...]) -> Any:
    """One of fixed options, of their exact type (True is not 1, nor 2.0 the integer 2)."""

    def check(value: Any) -> Any:
        if any(type(value) is type(o) and value == o for o in options):
            return value
        raise reason(f"must be one of {', '.join(str(o) for o in options)}, got {describe(value)}")

    return Annotated[Literal[options], BeforeValidator(check)]  # type: ignore[valid-type]


def _run_name(value: Any) -> str:
    if not isinstance(value, str) or not _NAME_RE.fullmatch(value) or value in (".", ".."):
        raise reason(f"must be a name of letters, digits, '_', '.' and '-', got {describe(value)}")
    return value


RunName = Annotated[str, BeforeValidator(_run_name)]


def _scalar(value: Any) -> Any:
    if isinstance(value, (Mapping, list, tuple)):
        raise reason(f"must be a single value, got {describe(value)}")
    return value


Scalar = Annotated[Any, BeforeValidator(_scalar)]


def _patterns(value: Any) -> tuple[str, ...]:
    if not isinstance(value, (list, tuple)):
        raise reason(f"must be a list of glob patterns such as ['*'], got {describe(value)}")
    found = [(f"[{i}]", f"must be a non-empty glob pattern, got {describe(p)}")
             for i, p in enumerate(value) if not isinstance(p, str) or not p]
    if found:
        raise problems(found)
    return tuple(value)


Patterns = Annotated[tuple[str, ...], BeforeValidator(_patterns)]


# --------------------------------------------------------------------------- paths, lists, maps


def path_type(*, must_exist: bool, nullable: bool) -> Any:
    """A path resolved against the campaign's folder (``~`` expanded); optionally an existing file."""

    def check(value: Any, info: ValidationInfo) -> Path | None:
        if value is None and nullable:
            return None
        if not isinstance(value, (str, os.PathLike)) or not os.fspath(value):
            raise reason(f"must be a path{_or_null(nullable)}, got {describe(value)}")
        path = resolve_path(context_of(info).base_dir, value)
        if must_exist and path.is_dir():
            raise reason(f"is a directory, not a file: {path}")
        if must_exist and not path.is_file():
            raise reason(f"file not found: {path}")
        return path

    return Annotated[Optional[Path] if nullable else Path, BeforeValidator(check)]


def unique_list(item: Any, *, what: str, nullable: bool, distinct: bool = True) -> Any:
    """A non-empty list (stored as a tuple), each item checked as `item` under key[i]; no
    repeats when `distinct`."""
    adapter = TypeAdapter(item)

    def check(value: Any) -> tuple[Any, ...] | None:
        if value is None and nullable:
            return None
        if not isinstance(value, (list, tuple)) or not value:
            raise reason(f"must be a non-empty list of {what}{_or_null(nullable)}, got {describe(value)}")
        items: list[Any] = []
        found: list[tuple[str, str]] = []
        for i, raw in enumerate(value):
            try:
                x = adapter.validate_python(raw)
            except ValidationError as exc:
                found.append((f"[{i}]", first_reason(exc)))
                continue
            if distinct and x in items:
                found.append((f"[{i}]", f"{raw!r} appears more than once"))
            items.append(x)
        if found:
            raise problems(found)
        return tuple(items)

    stored = tuple[item, ...]  # type: ignore[valid-type]
    return Annotated[Optional[stored] if nullable else stored, BeforeValidator(check)]


@dataclass(frozen=True)
class NameMap:
    """A mapping name -> value whose names come from a known list (muscles, joints, weights):
    null is the empty mapping, and given entries replace those of ``base`` one by one."""

    what: str
    known: Callable[[ValidationContext], Sequence[str] | None]
    base: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))

    def name_problem(self, name: Any, context: ValidationContext) -> str | None:
        """Why `name` is not a valid entry name, or None when it is."""
        if not isinstance(name, str):
            return f"{self.what} names must be strings, got {describe(name)}"
        known = self.known(context)
        if known is None or name in known:
            return None
        return f"unknown {self.what} {name!r}{hint(name, known)}"

    def check_name(self, name: Any, info: ValidationInfo) -> str:
        problem = self.name_problem(name, context_of(info))
        if problem:
            raise reason(problem)
        return name

    def merge(self, value: Any) -> dict[Any, Any]:
        value = {} if value is None else value
        if not isinstance(value, Mapping):
            raise reason(f"must be a mapping of {self.what} name to value, got {describe(value)}")
        return {**self.base, **value}

    def __get_pydantic_core_schema__(self, source: Any, handler: Callable[[Any], Any]) -> Any:
        return core_schema.no_info_before_validator_function(self.merge, handler(source))


def name_map(what: str, known: Callable[[ValidationContext], Sequence[str] | None], value: Any,
             base: Mapping[str, Any] | None = None) -> Any:
    """The annotated type of a `NameMap` field whose values are checked as `value`."""
    spec = NameMap(what, known, MappingProxyType(dict(base or {})))
    key = Annotated[str, BeforeValidator(spec.check_name)]
    return Annotated[dict[key, value], spec]  # type: ignore[valid-type]
