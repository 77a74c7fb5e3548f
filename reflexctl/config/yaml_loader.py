"""YAML parsing for campaign files: PyYAML's SafeLoader, with a repeated key refused and an
exponent without a dot (``1e-5``) read as a float, as YAML 1.2 does."""

from __future__ import annotations

import re
from typing import Any

import yaml

from .errors import YAML_KEY, ConfigError

__all__ = ["CampaignLoader", "parse_yaml"]


class CampaignLoader(yaml.SafeLoader):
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
CampaignLoader.add_implicit_resolver(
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


def parse_yaml(text: str, file: str) -> Any:
    """The plain data of a campaign file's text; raises ConfigError (key ``<yaml>``) with the
    line and column of a syntax error or a repeated key."""
    try:
        return yaml.load(text, Loader=CampaignLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        raise ConfigError(file, YAML_KEY, _yaml_reason(exc)) from None
