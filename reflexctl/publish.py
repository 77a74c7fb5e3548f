"""Publish a run: copy its small result files into a results folder (to commit them).

``publish_run(RUN_DIR, NAME, INTO)`` makes INTO/NAME with the run's best.yaml, history.csv and
run.yaml, and its campaign as campaign.yaml with the paths in it (controller.init_file,
simulation.initial_state.state_file, tracking.reference, controller.clone_from.reference, output)
made relative to the new folder, so that
``reflexctl evaluate / replay / report INTO/NAME`` work from any checkout. An init or state file
that lies outside the folder holding INTO (``experiments/`` for ``experiments/results``: a
sweep stage that starts from the previous stage's run folder in ``runs/``, which is not
committed) is copied in as init.yaml / state.yaml.

A fading run (optimizer.fade_to) is published with its best_campaign.yaml (the campaign at
best.yaml's feedforward scale); ``reached`` publishes its ``fade_reached/`` candidate (the last
one that lowered the scale) with its campaign instead, and the run's history. The checkpoint and
recordings are not copied. ``reflexctl publish`` then scores the published folder and writes its
metrics.json and report/ (``reflexctl report``).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any

__all__ = ["RUN_FILES", "check_publishable", "publish_run"]

#: files every published run folder holds (besides init.yaml / state.yaml when copied in)
RUN_FILES = ("best.yaml", "campaign.yaml", "history.csv", "run.yaml")
#: files a publication (and the report made after it) writes; with force, these and report/ are replaced
REPLACED = (*RUN_FILES, "init.yaml", "state.yaml", "metrics.json")


def _relative(value: Any, src: Path, dst: Path) -> str | None:
    """A campaign path (relative to src, the run folder) made relative to dst."""
    if value is None:
        return None
    path = Path(value)
    path = path if path.is_absolute() else (src / path)
    return os.path.relpath(path.resolve(), dst.resolve())


def _outside(value: Any, src: Path, dst: Path) -> Path | None:
    """The file a campaign path names, when it lies outside dst's grandparent (the folder that holds
    the results folder) and so must be copied in; else None."""
    if value is None:
        return None
    path = Path(value)
    path = (path if path.is_absolute() else (src / path)).resolve()
    if path.is_file() and not path.is_relative_to(dst.resolve().parent.parent):
        return path
    return None


def check_publishable(run_dir: str | os.PathLike[str], name: str, into: str | os.PathLike[str],
                      reached: bool = False, force: bool = False) -> tuple[Path, Path, Path]:
    """(parameter file, campaign file, destination folder) of a publication, after every check:
    the run folder holds best.yaml, history.csv, run.yaml and campaign.yaml (with ``reached``,
    fade_reached/best.yaml and campaign.yaml); name is one plain folder name; the destination
    does not exist yet (unless ``force``: then the files a publication writes are replaced).
    Raises `reflexctl.runfolder.InputError` naming the file or argument and the reason; nothing
    is written."""
    from .runfolder import InputError

    src = Path(run_dir)
    if not src.is_dir():
        raise InputError(f"{src}: not a run folder")
    missing = [f for f in ("best.yaml", "history.csv", "run.yaml", "campaign.yaml") if not (src / f).is_file()]
    if missing:
        raise InputError(f"{src}: not a finished run folder: missing {', '.join(missing)}")
    if not name or name in (".", "..") or Path(name).name != name:
        raise InputError(f"NAME: expected one plain folder name, got {name!r}")
    params, campaign = src / "best.yaml", src / "campaign.yaml"
    if (src / "best_campaign.yaml").is_file():
        campaign = src / "best_campaign.yaml"
    if reached:
        params, campaign = src / "fade_reached" / "best.yaml", src / "fade_reached" / "campaign.yaml"
        if not params.is_file() or not campaign.is_file():
            raise InputError(f"{src}: --reached: no fade_reached/best.yaml and campaign.yaml (not a fading run, "
                             "or no generation has lowered the scale yet)")
    dst = Path(into) / name
    if dst.exists() and not force:
        raise InputError(f"{dst}: already exists (use --force to replace its files)")
    return params, campaign, dst


def publish_run(run_dir: str | os.PathLike[str], name: str, into: str | os.PathLike[str],
                reached: bool = False, force: bool = False) -> Path:
    """Copy a run folder's result files into INTO/NAME (see the module) and return that folder.

    The run's campaign is loaded first, so a campaign that would not load (ConfigError) or a check
    of ``check_publishable`` that fails (InputError) stops it before anything is written."""
    import yaml

    from .runfolder import InputError, load_campaign_file

    params, campaign, dst = check_publishable(run_dir, name, into, reached, force)
    src = Path(run_dir)
    load_campaign_file(campaign)  # refuse a campaign that would not load before writing anything
    doc = yaml.safe_load(campaign.read_text(encoding="utf-8"))
    if not isinstance(doc, dict):
        raise InputError(f"{campaign}: expected a campaign mapping")
    dst.mkdir(parents=True, exist_ok=True)
    for stale in (*REPLACED, "report"):  # with force: nothing of an earlier publication is left over
        if (dst / stale).is_dir():
            shutil.rmtree(dst / stale)
        elif (dst / stale).exists():
            (dst / stale).unlink()
    shutil.copyfile(params, dst / "best.yaml")
    for f in ("history.csv", "run.yaml"):
        shutil.copyfile(src / f, dst / f)
    ctrl = doc.get("controller") or {}
    init = (doc.get("simulation") or {}).get("initial_state") or {}
    for section, key, copy_as in ((ctrl, "init_file", "init.yaml"), (init, "state_file", "state.yaml")):
        if section.get(key) is None:
            continue
        outside = _outside(section[key], src, dst)
        if outside is not None:
            shutil.copyfile(outside, dst / copy_as)
            section[key] = copy_as
        else:
            section[key] = _relative(section[key], src, dst)
    # folders a campaign reads (a tracking reference, a cloned controller) stay where they are
    tracking = doc.get("tracking") or {}
    clone = ctrl.get("clone_from") or {}
    for section, key in ((tracking, "reference"), (tracking, "reference_campaign"), (clone, "reference")):
        if section.get(key) is not None:
            section[key] = _relative(section[key], src, dst)
    if "output" in doc:
        doc["output"] = _relative(doc.get("output"), src, dst)
    (dst / "campaign.yaml").write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return dst
