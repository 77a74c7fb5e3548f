"""From pydantic's errors to ``key.path: reason`` pairs, and the checks that span sections.

`translate` turns a ValidationError into (dotted key, reason) pairs: the field types
(fields.py) already word their reasons, so only pydantic's structural errors (unknown key,
missing key, a section that is not a mapping) are worded here; an unknown key gets the
likeliest intended key (a close name, a known alias such as ``popsize``, or the same name in
another section). A reason about a value the input did not give ends in "(the default)".

`cross_section_problems` checks the rules that relate keys of different sections; it takes
whichever sections are sound, so that these problems are reported together with the others.
"""

from __future__ import annotations

import difflib
from typing import Any, Mapping, Sequence

from pydantic import BaseModel, ValidationError

from .constants import KEY_ALIASES
from .errors import describe
from .fields import PROBLEMS, RULE
from .introspect import model_at, static_paths

__all__ = ["cross_section_problems", "dotted", "join", "translate", "unknown_key_reason"]

_MAPPING_ERRORS = {"model_type", "model_attributes_type", "dict_type", "mapping_type"}


def join(key: str, sub: str) -> str:
    """key + sub-key: 'a' + 'b' -> 'a.b', 'a' + '[1]' -> 'a[1]', '' + 'b' -> 'b'."""
    if not key or not sub:
        return key or sub
    return f"{key}{sub}" if sub.startswith("[") else f"{key}.{sub}"


def dotted(loc: Sequence[Any]) -> str:
    """A pydantic error location as a dotted key: ('measures', 'weights', 'gait') -> 'measures.weights.gait'.

    Every part is a mapping key here (list items are checked by the field types, which name
    them '[i]' themselves), so an integer part is a key too."""
    return ".".join(str(part) for part in loc)


def unknown_key_reason(key: str, known: Sequence[str], prefix: str, root: type[BaseModel]) -> str:
    """'unknown key' with the likeliest intended keys: here, or the same name elsewhere."""
    alias = KEY_ALIASES.get(key.lower())
    if alias in known:
        return f"unknown key; did you mean {alias!r}?"
    wanted = {key, alias}
    guesses = [path for path in static_paths(root)
               if path.rsplit(".", 1)[-1] in wanted and path.rpartition(".")[0] != prefix]
    # A same-named key elsewhere is the likelier intent; then only a close local match is added.
    lowered = {k.lower(): k for k in known}
    matches = difflib.get_close_matches(key.lower(), list(lowered), n=1, cutoff=0.8 if guesses else 0.6)
    guesses += [lowered[m] for m in matches]
    if guesses:
        return "unknown key; did you mean " + " or ".join(repr(g) for g in guesses[:2]) + "?"
    return "unknown key; expected one of: " + ", ".join(known)


def _given(raw: Any, loc: Sequence[Any]) -> bool:
    """Whether the input holds a value at `loc` (else the error is about a default)."""
    node = raw
    for part in loc:
        if isinstance(node, Mapping) and part in node:
            node = node[part]
        elif isinstance(node, (list, tuple)) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
        else:
            return False
    return True


def translate(exc: ValidationError, raw: Any, root: type[BaseModel]) -> list[tuple[str, str]]:
    """Every error of `exc` (validating `raw` as `root`) as (dotted key, reason)."""
    found: list[tuple[str, str]] = []
    bad_names: set[str] = set()  # map entries whose name is wrong: their value is not judged
    for error in exc.errors():
        loc, kind, ctx = tuple(error["loc"]), error["type"], error.get("ctx") or {}
        is_name = bool(loc) and loc[-1] == "[key]"
        if is_name:
            loc = loc[:-1]
        key = dotted(loc)
        if kind == PROBLEMS:
            found += [(join(key, sub), text) for sub, text in ctx["problems"]]
            continue
        if kind in ("extra_forbidden", "invalid_key"):
            cls = model_at(root, loc[:-1])
            known = list(cls.model_fields) if cls is not None else []
            found.append((key, unknown_key_reason(str(loc[-1]), known, dotted(loc[:-1]), root)))
            continue
        if kind == "missing":
            found.append((key, "is required"))
            continue
        if kind in _MAPPING_ERRORS:
            text = f"must be a mapping, got {describe(error['input'])}"
        else:
            text = ctx.get("reason", error["msg"])
        if is_name:
            bad_names.add(key)
        elif key in bad_names:
            continue
        if kind != RULE and not _given(raw, loc):
            text = f"{text} (the default)"
        found.append((key, text))
    return found


def cross_section_problems(sections: Mapping[str, Any]) -> list[tuple[str, str]]:
    """Problems of the rules that relate sections, among the sound sections given by name
    (model, simulation, controller, measures, optimizer, sweep); a rule whose sections are not
    all given is skipped."""
    sim, meas, ctrl, opt, sweep, track = (sections.get(k) for k in
                                          ("simulation", "measures", "controller", "optimizer", "sweep", "tracking"))
    found: list[tuple[str, str]] = []
    if meas is not None and track is None and meas.weights.get("tracking", 0.0) > 0 and "tracking" in sections:
        found.append(("measures.weights.tracking", "must be 0 without a tracking section (there is no reference)"))
    if track is not None and opt is not None and opt.robust_starts > 1:
        found.append(("optimizer.robust_starts", "must be 1 with a tracking section (its start_times are the starts)"))
    if track is not None and sim is not None:
        steps = [t for t in track.start_times if abs(t / sim.control_dt - round(t / sim.control_dt)) > 1e-6]
        if steps:
            found.append(("tracking.start_times", f"must be multiples of simulation.control_dt ({sim.control_dt:g} "
                                                  f"s), got {', '.join(f'{t:g}' for t in steps)}"))
    if sim is not None and meas is not None:
        if meas.speed_start >= sim.duration:
            found.append(("measures.speed_start",
                          f"must be < simulation.duration ({sim.duration:g} s): the gait term scores the run "
                          f"from there on, got {meas.speed_start:g}"))
        if meas.weights.get("antiphase", 0.0) > 0 and meas.antiphase_start >= sim.duration:
            found.append(("measures.antiphase_start",
                          f"must be < simulation.duration ({sim.duration:g} s) when the antiphase weight is > 0, "
                          f"got {meas.antiphase_start:g}"))
    if meas is not None and ctrl is not None:
        if meas.weights.get("feedforward", 0.0) > 0 and ctrl.feedforward_harmonics == 0:
            found.append(("measures.weights.feedforward",
                          "must be 0 unless controller.feedforward_harmonics > 0 (there is no pattern to price)"))
    if ctrl is not None and opt is not None:
        if opt.robust_starts > 1 and not ctrl.optimize_initial_state:
            found.append(("optimizer.robust_starts",
                          "must be 1 unless controller.optimize_initial_state is true (the starts are perturbed "
                          "through the init.* parameters)"))
    if sweep is not None and opt is not None:
        if sweep.stop_unless_target and opt.target_fitness is None:
            found.append(("sweep.stop_unless_target",
                          "needs optimizer.target_fitness (the cost a stage's best must reach for the sweep to "
                          "go on)"))
    if ctrl is not None and opt is not None and opt.fade_to is not None:
        if ctrl.feedforward_harmonics == 0:
            found.append(("optimizer.fade_to",
                          "needs controller.feedforward_harmonics > 0 (there is no pattern to fade)"))
        elif opt.fade_to > ctrl.feedforward_scale:
            found.append(("optimizer.fade_to",
                          f"must be at most controller.feedforward_scale ({ctrl.feedforward_scale:g}): the fade "
                          "only lowers the scale"))
    return found
