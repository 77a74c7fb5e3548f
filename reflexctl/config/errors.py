"""`ConfigError` (every problem of one input, each as file, dotted key and reason) and the
helpers that word a reason: `describe` for the offending value, `hint` for a misspelt name."""

from __future__ import annotations

import difflib
import numbers
from typing import Any, Mapping, Sequence

__all__ = ["FILE_KEY", "ROOT_KEY", "YAML_KEY", "ConfigError", "describe", "format_errors", "hint"]

ROOT_KEY = "<root>"  # the document as a whole (not a mapping)
YAML_KEY = "<yaml>"  # a YAML syntax error or a repeated key
FILE_KEY = "<file>"  # the file could not be read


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


def describe(value: Any) -> str:
    """Short description of a value for the 'got ...' part of a reason."""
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


def hint(name: str, candidates: Sequence[str], *, list_max: int = 16) -> str:
    """'; did you mean ...?' for a close candidate, else the list of choices when short."""
    lowered = {c.lower(): c for c in candidates}
    match = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.6)
    if match:
        return f"; did you mean {lowered[match[0]]!r}?"
    if 0 < len(candidates) <= list_max:
        return "; expected one of: " + ", ".join(candidates)
    return ""
