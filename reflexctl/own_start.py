"""A result's start folded into its own parameters, so that it no longer needs a recorded state.

A campaign may start from a state file: another controller's recorded state (``reflexctl
save-state``), with the result's init.* parameters as offsets from it. ``own_start`` rewrites such
a result to start from the model's 'stand' keyframe instead, with that state held in its own
initial-state parameters: init.forward_speed, init.pitch, init.<joint> and init.<joint>.vel become
the state's values plus the result's offsets, init.height, init.vertical_speed and init.pitch_rate
hold the trunk's (``controller.optimize_initial_trunk_state``), and init.<muscle>.act the state's
muscle activations (``controller.optimize_initial_activations``). The start is then the recorded
one, and the replay the same. The activations have to come along: a pure reflex controller's
activations in mid-gait follow its delayed sensor history, and the excitation it computes from a
posture alone is far from them (on the published walk: 0.16 mean absolute difference, up to 0.85;
it falls within 0.8 s from such a start). A state file without activations is folded without them:
the start's activations are then the controller's own initial excitation, as before.
``reflexctl optimize`` on the written campaign continues from the written parameters.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import yaml

__all__ = ["NoStateFile", "folded_spreads", "own_start", "own_start_values"]


class NoStateFile(ValueError):
    """The result cannot be folded: it starts from 'stand' already, or its controller is not the
    study's."""


def own_start_values(campaign, params: dict[str, float], model: mujoco.MjModel) -> dict[str, Any]:
    """The initial state of ``campaign``'s state file plus the offsets in ``params`` (name -> value),
    relative to the 'stand' keyframe: forward_speed (m/s), pitch (rad), joint_offsets and
    joint_velocities (joint -> rad, rad/s), height (m), vertical_speed (m/s), pitch_rate (rad/s) and
    activations (muscle -> [0, 1]; empty when the state file has none)."""
    from .controllers import layout_from_campaign, read_state_file

    init = campaign.simulation.initial_state
    qpos, qvel, act = read_state_file(init.state_file, model)
    key = model.key("stand").id
    key_qpos = model.key_qpos[key]
    layout = layout_from_campaign(campaign, model)
    row, _, _ = layout.from_dict(params)
    off = layout.initial_state(row[None])
    joint = lambda j: model.joint(j).id  # noqa: E731
    q = lambda j: float(qpos[model.jnt_qposadr[joint(j)]] - key_qpos[model.jnt_qposadr[joint(j)]])  # noqa: E731
    v = lambda j: float(qvel[model.jnt_dofadr[joint(j)]])  # noqa: E731
    offsets = dict(zip(off.joint_names, off.joint_offsets[0]))
    fixed_offsets = dict(init.joint_offsets)
    velocities = dict(zip(off.joint_names, off.joint_velocities[0])) if layout.init_velocities else dict(init.joint_velocities)
    limb_joints = [model.joint(j).name for j in range(model.njnt) if not model.joint(j).name.startswith("root_")]
    return {
        "forward_speed": v("root_x") + float(off.forward_speed[0]),
        "pitch": q("root_pitch") + float(off.pitch[0]),
        "joint_offsets": {j: q(j) + float(offsets.get(j, fixed_offsets.get(j, 0.0))) for j in limb_joints},
        "joint_velocities": {j: v(j) + float(velocities.get(j, 0.0)) for j in limb_joints},
        "height": q("root_z") + float(off.height[0]),
        "vertical_speed": v("root_z") + float(off.vertical_speed[0]),
        "pitch_rate": v("root_pitch") + float(off.pitch_rate[0]),
        "activations": {} if act is None else {model.actuator(i).name: float(act[i]) for i in range(model.nu)},
    }


def own_start(params_path: str | os.PathLike[str], campaign, out_dir: str | os.PathLike[str]) -> Path:
    """Write ``out_dir``/campaign.yaml and ``out_dir``/best.yaml: the result (parameter file
    ``params_path`` under ``campaign``, which starts from a state file) started from 'stand' with
    the state folded into its init.* parameters (module docstring). The campaign's
    controller.init_file is the written best.yaml (with the source's spreads, ``std``, when it has
    them: ``folded_spreads``), so that optimising the written campaign continues from it.

    Returns ``out_dir``. Raises NoStateFile when the campaign starts from no state file, sets the
    start's height or hooves by rule (ground_contact, stance_at_rest) or runs an add-on controller,
    and ParameterFileError when a folded value leaves its bounds; nothing is written then."""
    from .controllers import layout_from_campaign, read_parameter_file
    from .engine import build_model
    from .results import atomic_write

    if campaign.simulation.initial_state.state_file is None:
        raise NoStateFile("the campaign starts from 'stand' already (no simulation.initial_state.state_file)")
    if campaign.controller.feedforward_harmonics or campaign.controller.gait_state:
        raise NoStateFile("own-start folds the start of the study's controller only (no feedforward, no gait_state)")
    if campaign.simulation.initial_state.ground_contact or campaign.simulation.initial_state.stance_at_rest:
        raise NoStateFile("own-start folds a state file's start as it is (ground_contact and stance_at_rest off)")
    model = build_model(campaign)
    values = read_parameter_file(params_path)
    start = own_start_values(campaign, values, model)
    out = Path(out_dir)
    data = campaign.to_dict()
    data["simulation"]["initial_state"].update(state_file=None, **start)
    data["controller"].update(optimize_initial_state=True, optimize_initial_velocities=True,
                              optimize_initial_trunk_state=True, optimize_initial_activations=bool(start["activations"]),
                              init_file="best.yaml", init_use="best")
    layout = layout_from_campaign(_validated(data, out), model)
    folded = {"init.forward_speed": start["forward_speed"], "init.pitch": start["pitch"], "init.height": start["height"],
              "init.vertical_speed": start["vertical_speed"], "init.pitch_rate": start["pitch_rate"],
              **{f"init.{j}": a for j, a in start["joint_offsets"].items()},
              **{f"init.{j}.vel": w for j, w in start["joint_velocities"].items()},
              **{f"init.{m}.act": a for m, a in start["activations"].items()}}
    row, _, _ = layout.from_dict({**values, **folded})
    layout.check_bounds(layout.to_dict(row), out / "best.yaml")
    doc = yaml.safe_load(Path(params_path).read_text(encoding="utf-8"))
    rel = lambda p: os.path.relpath(Path(p).resolve(), out.resolve())  # noqa: E731
    best = {"parameters": layout.to_dict(row),
            "own_start": {"parameters": rel(params_path), "state_file": rel(campaign.simulation.initial_state.state_file)}}
    if isinstance(doc, dict) and isinstance(doc.get("std"), dict):  # a run's spreads mean the same about the folded values
        best["std"] = folded_spreads(layout, {k: float(v) for k, v in doc["std"].items()})
    for k in ("generation", "cost", "measures"):
        if isinstance(doc, dict) and k in doc:
            best[f"source_{k}"] = doc[k]
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "best.yaml", yaml.safe_dump(best, sort_keys=False))
    atomic_write(out / "campaign.yaml", yaml.safe_dump(data, sort_keys=False))
    return out


def folded_spreads(layout, source: dict[str, float]) -> dict[str, float]:
    """Spreads of every parameter of ``layout``: the source run's where it has them; for the
    parameters it lacks (the folded trunk state and activations), the layout's default spread times
    the median ratio of the source's spreads to the layout's defaults, so that a converged run's
    new parameters start as narrow as its others."""
    default = dict(zip(layout.names, layout.std()))
    ratios = [source[n] / default[n] for n in layout.names if n in source and default[n] > 0]
    ratio = float(np.median(ratios)) if ratios else 1.0
    return {n: float(source[n]) if n in source else ratio * float(default[n]) for n in layout.names}


def _validated(data: dict, out: Path):
    """The campaign of ``data`` as it will read from ``out``/campaign.yaml, validated without its
    init_file (written next)."""
    from .config import campaign_from_dict
    from .runfolder import model_names

    muscles, joints = model_names()
    ctrl = {k: v for k, v in data["controller"].items() if k != "init_file"}
    return campaign_from_dict({**data, "controller": ctrl}, file=str(out / "campaign.yaml"), base_dir=out,
                              muscles=muscles, joints=joints)
