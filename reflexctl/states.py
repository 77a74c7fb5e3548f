"""State files: the state of a rollout at a chosen time, as an initial state for another campaign.

A state file is a YAML mapping with

- ``qpos``: joint name -> position (rad, or m for the root slides), every joint of the model;
  ``root_x`` is set to 0, so a rollout from it starts at the origin;
- ``qvel``: joint name -> velocity (rad/s or m/s), every joint;
- ``act``: muscle (actuator) name -> activation in [0, 1], every muscle;
- ``source`` (informative only): the parameter file, campaign file and time (s) it came from.

``simulation.initial_state.state_file`` reads it (``reflexctl.controllers.read_state_file``): a
rollout from it starts in mid-gait with the muscles' own activations (the delayed sensors'
histories are prefilled with the state's values). A hybrid controller's pattern clock restarts
at 0 from a state, so a hybrid's state is best taken at a whole number of clock periods
(``pattern_periods``).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import mujoco

    from .config import Campaign
    from .recording import Recording

__all__ = ["pattern_periods", "save_state", "state_at", "write_state_file"]


def state_at(rec: Recording, model: mujoco.MjModel, t: float) -> dict[str, Any]:
    """The state of a recorded rollout at its last sample at or before ``t`` s.

    rec: a recording of ``model`` (qpos (T, nq), qvel (T, nv), activation (T, M)). Returns
    {'time': the sample's time (s), 'qpos': {joint: value}, 'qvel': {joint: value},
    'act': {muscle: activation clipped to [0, 1]}}, root_x set to 0 (the state file's keys).
    Raises ValueError when the recording has no sample at or before t."""
    i = int(np.searchsorted(rec.time, t + 1e-9) - 1)
    if i < 0:
        raise ValueError(f"no recorded sample at or before t = {t:g} s (the recording starts at {rec.time[0]:g} s)")
    qpos, qvel = {}, {}
    for j in range(model.njnt):
        name = model.joint(j).name
        qpos[name] = 0.0 if name == "root_x" else float(rec.qpos[i, model.jnt_qposadr[j]])
        qvel[name] = float(rec.qvel[i, model.jnt_dofadr[j]])
    act = {name: float(min(1.0, max(0.0, v))) for name, v in zip(rec.muscle_names, rec.activation[i])}
    return {"time": float(rec.time[i]), "qpos": qpos, "qvel": qvel, "act": act}


def write_state_file(path: str | os.PathLike[str], state: dict[str, Any],
                     source: dict[str, Any] | None = None) -> Path:
    """Write a ``state_at`` state as a state file (atomically: a reader never sees half a file),
    with ``source`` (e.g. parameter file, campaign, time) as its informative source entry, the
    state's time added to it. Returns the path."""
    import yaml

    from .results import atomic_write

    doc = {"source": {**(source or {}), "time": state["time"]},
           "qpos": state["qpos"], "qvel": state["qvel"], "act": state["act"]}
    atomic_write(path, yaml.safe_dump(doc, sort_keys=False))
    return Path(path)


def save_state(params_path: str | os.PathLike[str], campaign: Campaign, t: float,
               out: str | os.PathLike[str], campaign_path: str | os.PathLike[str] | None = None) -> dict[str, Any]:
    """Replay a parameter file under a campaign for ``t`` s (plus one control step) and write its
    state at t to ``out`` (``write_state_file``); returns the ``state_at`` state.

    campaign_path, if given, is recorded in the file's source. Raises ValueError for t <= 0 and
    `reflexctl.runfolder.InputError` when the rollout falls before t; nothing is written then."""
    from .engine import build_model
    from .runfolder import InputError, evaluate_file

    if not t > 0:
        raise ValueError(f"the time must be > 0 s, got {t}")
    _, rec, _ = evaluate_file(params_path, campaign, duration=t + 2 * campaign.simulation.control_dt)
    if rec is None or rec.time[-1] < t:
        end = rec.time[-1] if rec is not None else 0.0
        raise InputError(f"{params_path}: the rollout falls at {end:.3f} s, before {t:g} s; nothing written")
    state = state_at(rec, build_model(campaign), t)
    source = {"parameters": str(Path(params_path).resolve()),
              "campaign": str(Path(campaign_path).resolve()) if campaign_path is not None else None}
    write_state_file(out, state, source)
    return state


def pattern_periods(params_path: str | os.PathLike[str], t: float) -> float | None:
    """How many periods of a hybrid's pattern clock (its ff.frequency parameter, Hz) fit in
    ``t`` s; None for a controller without a pattern."""
    from .controllers import read_parameter_file

    f = read_parameter_file(params_path).get("ff.frequency")
    return None if f is None else float(t) * float(f)
