"""Walking the schema: which field is a nested section, a name map or not sweepable, and every
dotted key path. Used for did-you-mean hints, sweep-field checks and the reference."""

from __future__ import annotations

import functools
from typing import get_args

from pydantic import BaseModel
from pydantic.fields import FieldInfo

from .fields import NameMap

__all__ = ["model_at", "name_map_of", "section_class", "static_paths", "sweepable"]


def section_class(info: FieldInfo) -> type[BaseModel] | None:
    """The section model a field holds (also when nullable), or None for a value field."""
    for t in (info.annotation, *get_args(info.annotation)):
        if isinstance(t, type) and issubclass(t, BaseModel):
            return t
    return None


def name_map_of(info: FieldInfo) -> NameMap | None:
    """The NameMap spec of a name -> value mapping field, or None."""
    return next((m for m in info.metadata if isinstance(m, NameMap)), None)


def sweepable(info: FieldInfo) -> bool:
    """Whether a sweep may name the field (``json_schema_extra={"sweep": False}`` says not)."""
    extra = info.json_schema_extra
    return not (isinstance(extra, dict) and extra.get("sweep") is False)


@functools.cache
def static_paths(cls: type[BaseModel], prefix: str = "") -> tuple[str, ...]:
    """Dotted paths of every key of a model, sections and their keys included."""
    paths: list[str] = []
    for name, info in cls.model_fields.items():
        path = f"{prefix}.{name}" if prefix else name
        paths.append(path)
        sub = section_class(info)
        if sub is not None:
            paths += static_paths(sub, path)
    return tuple(paths)


def model_at(root: type[BaseModel], parts: tuple) -> type[BaseModel] | None:
    """The section model at a key path (a tuple of field names), or None when it is not one."""
    cls: type[BaseModel] | None = root
    for part in parts:
        info = cls.model_fields.get(part) if isinstance(part, str) else None
        cls = section_class(info) if info is not None else None
        if cls is None:
            return None
    return cls
