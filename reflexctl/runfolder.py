"""Run folders and parameter files, loaded with their campaign: what every replaying command reads.

A *target* is either a run folder (``best.yaml`` with ``best_campaign.yaml`` or ``campaign.yaml``
beside it, as ``reflexctl optimize`` writes and ``reflexctl publish`` copies) or a parameter file
(a YAML mapping of parameter name -> value, optionally under ``parameters:``). A target without
a campaign of its own is scored under the default campaign (``name: evaluate``, every default).
Campaigns are validated against the 19D50M model's muscle and joint names (``model_names``).

Input problems raise `InputError` (a ValueError whose message names the file or field and the
reason), `reflexctl.config.ConfigError` or `reflexctl.controllers.ParameterFileError`; ``reflexctl``
turns each into one line on stderr and exit status 2.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from . import results

if TYPE_CHECKING:
    from .config import Campaign
    from .gait import GaitReport
    from .recording import Recording

__all__ = ["InputError", "campaign_for_output", "evaluate_file", "load_campaign_file", "load_target",
           "model_names", "params_of"]

#: campaign files looked for beside a run folder's best.yaml, in order: a fading run scored best.yaml
#: under best_campaign.yaml (the campaign at best.yaml's feedforward scale)
RUN_CAMPAIGNS = ("best_campaign.yaml", "campaign.yaml")


class InputError(ValueError):
    """Bad input to a command that no schema check catches (a missing file in a run folder, a
    rollout that falls before the requested time, ...): the message names the file or option and
    the reason."""


def model_names() -> tuple[list[str], list[str]]:
    """(muscle names (M,), limb-joint names) a campaign is checked against: the 19D50M superset,
    the same muscles as 17D50M plus the MTP joints; the root joints are left out."""
    import horse_mjcf

    m = horse_mjcf.load("19D50M")
    muscles = [m.actuator(i).name for i in range(m.nu)]
    joints = [m.joint(j).name for j in range(m.njnt) if not m.joint(j).name.startswith("root_")]
    return muscles, joints


def load_campaign_file(path: str | os.PathLike[str] | None) -> Campaign:
    """The campaign of a YAML file validated against ``model_names``, or the default campaign
    (``name: evaluate``) when path is None. Raises ConfigError naming the file, key and reason."""
    from .config import campaign_from_dict, load_campaign

    muscles, joints = model_names()
    if path is None:
        return campaign_from_dict({"name": "evaluate"}, muscles=muscles, joints=joints)
    return load_campaign(path, muscles=muscles, joints=joints)


def params_of(target: str | os.PathLike[str]) -> tuple[Path, str | None]:
    """(parameter file, the campaign file that goes with it or None) of a target: a run folder
    gives its best.yaml and its best_campaign.yaml or else campaign.yaml (None when it has
    neither); a file gives itself and None. Raises InputError for a folder without best.yaml
    and for a path that does not exist."""
    p = Path(target)
    if p.is_dir():
        if not (p / "best.yaml").is_file():
            raise InputError(f"{p}: no best.yaml in this run folder")
        for name in RUN_CAMPAIGNS:
            if (p / name).is_file():
                return p / "best.yaml", str(p / name)
        return p / "best.yaml", None
    if not p.exists():
        raise InputError(f"{p}: no such run folder or parameter file")
    return p, None


def load_target(target: str | os.PathLike[str], campaign: str | os.PathLike[str] | None = None,
                duration: float | None = None) -> tuple[Path, Campaign]:
    """(parameter file, campaign) of a target: the campaign file ``campaign`` if given, else the
    run folder's own (``params_of``), else the default one; ``duration`` (s, not None) replaces
    its simulation.duration."""
    params, own = params_of(target)
    c = load_campaign_file(campaign if campaign is not None else own)
    if duration is not None:
        c = c.with_value("simulation.duration", float(duration))
    return params, c


def campaign_for_output(path: str | os.PathLike[str], keep_state: bool = True) -> tuple[Campaign, Path | None]:
    """(campaign, state file) of a campaign file that names files a command is about to write.

    The campaign is validated without its controller.init_file and, unless keep_state, without its
    simulation.initial_state.state_file, since it may name them before they exist. The state file
    is the one it names, resolved against the campaign's folder as the loader does, whether or not
    it exists yet; None when it names none. A file the loader would refuse for another reason
    raises its ConfigError."""
    import yaml

    from .config import campaign_from_dict, resolve_path

    with open(path, encoding="utf-8") as fh:
        raw = yaml.safe_load(fh)
    if not isinstance(raw, dict):
        return load_campaign_file(path), None  # let the loader name the problem
    ctrl = raw.get("controller") if isinstance(raw.get("controller"), dict) else {}
    init = (raw.get("simulation") or {}).get("initial_state") if isinstance(raw.get("simulation"), dict) else None
    named = init.get("state_file") if isinstance(init, dict) else None
    if named is not None and not isinstance(named, (str, os.PathLike)):
        return load_campaign_file(path), None  # let the loader name the problem
    base = Path(path).resolve().parent
    state = resolve_path(base, named) if named is not None else None
    raw = {**raw, "controller": {k: v for k, v in ctrl.items() if k != "init_file"}}
    if isinstance(init, dict) and not keep_state:
        raw["simulation"] = {**raw["simulation"], "initial_state": {k: v for k, v in init.items() if k != "state_file"}}
    muscles, joints = model_names()
    return campaign_from_dict(raw, file=str(path), base_dir=base, muscles=muscles, joints=joints), state


def model_note(run_yaml: Path, variant: str) -> str | None:
    """A note (also printed on stderr) when the run.yaml beside a result names another model
    variant or another build of it (model_sha256) than the one it is replayed on; else None."""
    if not run_yaml.is_file():
        return None
    import horse_mjcf  # noqa: PLC0415

    meta = results.read_yaml(run_yaml) or {}
    note = None
    if meta.get("variant") not in (None, variant):
        note = f"note: {run_yaml}: made on model {meta['variant']}, replayed on {variant}"
    elif meta.get("model_sha256") and meta["model_sha256"] != results.model_hash(horse_mjcf.model_path(variant)):
        note = (f"note: {run_yaml}: made on another build of {variant} (model_sha256 "
                f"{meta['model_sha256'][:12]}...); its measures may differ from those it was found with")
    if note:
        print(note, file=sys.stderr)
    return note


def evaluate_file(params_path: str | os.PathLike[str], campaign: str | os.PathLike[str] | Campaign | None,
                  duration: float | None = None, record: bool = True, unknown_ok: bool = False
                  ) -> tuple[dict[str, Any], Recording | None, GaitReport | None]:
    """Score one parameter file under a campaign (its file, an already loaded Campaign, or None for
    the default one), ``duration`` s (None: the campaign's) from the campaign's own start.

    Returns (metrics, recording, gait report): metrics has fell (bool), time_simulated (s),
    target_speed and mean_speed (m/s), mcot (J/(kg m)), cost, terms (cost term -> value, with
    distance in m), weighted_terms (term -> weight x value, for the campaign's non-zero weights: what
    the cost is made of), missing_parameters and unused_parameters (counts of layout names absent from
    the file and file names absent from the layout) and, with a recording of more than two
    samples, the gait analysis' gait, strides, duty_factor, stride_length (m),
    stride_frequency (Hz) and froude, and ``checks``: the horse-gait checks of ``gait.checks``
    (Hildebrand lags, duty factors, M-shaped hind GRF, toe drag, rigid joint stops, stride against the
    warmblood's; ``checks["walk"]`` whether it is a true walk). The recording and report are None
    without ``record``.
    Under a tracking campaign the controller is rolled out from each of the reference's starts and
    scored as ``reflexctl optimize`` scores it (cost, terms and time_simulated the means over the
    starts, fell if any start fell), with ``starts`` listing each start's cost, time_simulated and
    fell; the recording and gait analysis are those of the first start.
    A file found at another feedforward scale than the campaign's is noted on stderr.
    Raises ParameterFileError (bad file, a value outside its bounds) or ConfigError."""
    from . import gait
    from .config import Campaign
    from .controllers import layout_from_campaign, read_parameter_file
    import numpy as np

    from .engine import LocalEvaluator, build_model
    from .gait.checks import gait_checks, hard_stop_fractions, hoof_clearance, swing_drag_fractions
    from .optimize.starts import over_starts
    from .optimize.tracking import rollout_spec

    c = campaign if isinstance(campaign, Campaign) else load_campaign_file(campaign)
    if duration is not None:
        c = c.with_value("simulation.duration", float(duration))
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path, unknown_ok=unknown_ok)
    model_note(Path(params_path).parent / "run.yaml", c.model.variant)
    doc = results.read_yaml(params_path)
    has_meta = isinstance(doc, dict) and isinstance(doc.get("parameters"), dict)
    found_at = doc.get("feedforward_scale") if has_meta else None
    if isinstance(found_at, (int, float)) and abs(found_at - c.controller.feedforward_scale) > 1e-12:
        print(f"note: {params_path} was found at feedforward_scale {found_at:g}; evaluating at "
              f"{c.controller.feedforward_scale:g}", file=sys.stderr)
    x, missing, unused = layout.from_dict(values)
    spec = rollout_spec(c)
    starts = len(spec.starts) if spec.starts is not None else 1
    with LocalEvaluator(spec, layout, workers=1) as ev:
        if starts > 1:  # a tracking campaign: one rollout per reference start, scored as optimize does
            per = ev.evaluate(np.tile(x, (starts, 1)), record=record, start_ids=np.arange(starts))
            res = over_starts(per, 1, starts)
        else:
            res = ev.evaluate(x[None], record=record)
    row = res.row(0)
    metrics: dict[str, Any] = {
        "fell": row["fell"], "time_simulated": row["time_simulated"], "target_speed": c.measures.target_speed,
        "mean_speed": row["mean_speed"], "mcot": row["mcot"], "cost": row["cost"],
        "terms": {k: row[k] for k in (*results.TERM_NAMES, "distance") if k in row},
        "weighted_terms": {k: float(w) * row[k] for k, w in c.measures.weights.items() if float(w) != 0.0 and k in row},
        "missing_parameters": len(missing), "unused_parameters": len(unused)}
    if starts > 1:
        metrics["starts"] = [{"cost": float(per.cost[i]), "time_simulated": float(per.time_simulated[i]),
                              "fell": bool(per.fell[i])} for i in range(starts)]
    report = None
    rec = res.recordings[0] if record and res.recordings else None
    if rec is not None and len(rec.time) > 2:
        report = gait.analyze(rec.time, rec.grf[:, :, [0, 2]], rec.hoof_pos[:, :, 0], rec.com[:, 0],
                              body_weight=rec.body_mass * 9.81)
        g = report.to_dict()
        metrics.update(gait=g["gait"], strides=g["strides"], duty_factor=g["duty_factor"],
                       stride_length=g["stride_length"], stride_frequency=g["stride_frequency"], froude=g["froude"])
        model = build_model(c)
        metrics["checks"] = gait_checks(report, swing_drag_fractions(rec.time, hoof_clearance(model, rec.qpos), report),
                                        hard_stop_fractions(model, rec.qpos))
    return metrics, rec, report
