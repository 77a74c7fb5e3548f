"""Copy a run's small result files into experiments/results/<name>/ (to commit them).

    python tools/publish_result.py RUN_DIR NAME [--reached] [--report] [--duration S] [--into DIR]

Copies best.yaml, history.csv and run.yaml, and writes campaign.yaml with its paths
(controller.init_file, simulation.initial_state.state_file, output) made relative to the new
folder, so `reflexctl evaluate / replay / report experiments/results/<name>` work from any
checkout; an init or state file that lies outside the folder holding the results folder
(experiments/ by default: a sweep stage starts from the previous stage's run folder in runs/,
which is not committed) is copied in as init.yaml / state.yaml. A fading run
(optimizer.fade_to) is published with best_campaign.yaml, the campaign at best.yaml's scale;
--reached publishes its fade_reached/ candidate (the last one that lowered the scale) instead,
with the run's history. --report also runs `reflexctl report` there (metrics.json, report/). The checkpoint
and recordings are not copied.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"


def _relative(value, src: Path, dst: Path):
    if value is None:
        return None
    path = Path(value)
    path = path if path.is_absolute() else (src / path)
    return os.path.relpath(path.resolve(), dst.resolve())


def _kept(value, src: Path, dst: Path, name: str):
    """A path of the campaign made relative to dst; a file outside dst's grandparent (the folder
    holding the results folder) copied into dst as name."""
    if value is None:
        return None
    path = Path(value)
    path = (path if path.is_absolute() else (src / path)).resolve()
    if path.is_file() and not path.is_relative_to(dst.resolve().parent.parent):
        shutil.copyfile(path, dst / name)
        return name
    return _relative(value, src, dst)


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("run_dir")
    p.add_argument("name")
    p.add_argument("--reached", action="store_true",
                   help="publish a fading run's fade_reached/ candidate rather than its best.yaml")
    p.add_argument("--report", action="store_true")
    p.add_argument("--duration", type=float)
    p.add_argument("--into", default=str(RESULTS), help="results folder (default experiments/results)")
    a = p.parse_args()
    src = Path(a.run_dir)
    missing = [f for f in ("best.yaml", "history.csv", "run.yaml", "campaign.yaml") if not (src / f).is_file()]
    if missing:
        print(f"{src}: missing {', '.join(missing)}", file=sys.stderr)
        return 2
    params, campaign = src / "best.yaml", src / "campaign.yaml"
    if (src / "best_campaign.yaml").is_file():
        campaign = src / "best_campaign.yaml"
    if a.reached:
        params, campaign = src / "fade_reached" / "best.yaml", src / "fade_reached" / "campaign.yaml"
        if not params.is_file() or not campaign.is_file():
            print(f"{src}: --reached: no fade_reached/best.yaml and campaign.yaml (not a fading run, or no "
                  "generation has lowered the scale yet)", file=sys.stderr)
            return 2
    dst = Path(a.into) / a.name
    dst.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(params, dst / "best.yaml")
    for f in ("history.csv", "run.yaml"):
        shutil.copyfile(src / f, dst / f)
    doc = yaml.safe_load(campaign.read_text(encoding="utf-8"))
    ctrl = doc.get("controller", {})
    ctrl["init_file"] = _kept(ctrl.get("init_file"), src, dst, "init.yaml")
    init = doc.get("simulation", {}).get("initial_state", {})
    if "state_file" in init:
        init["state_file"] = _kept(init.get("state_file"), src, dst, "state.yaml")
    doc["output"] = _relative(doc.get("output"), src, dst)
    (dst / "campaign.yaml").write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    print(f"wrote {dst}")
    if a.report:
        cmd = [sys.executable, "-m", "reflexctl.cli", "report", str(dst)] + (["--duration", str(a.duration)] if a.duration else [])
        return subprocess.call(cmd)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
