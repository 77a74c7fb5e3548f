"""Fade a feedforward pattern out in steps, each step made as a fit and then optimised.

    python tools/clone_fade.py CAMPAIGN SOURCE --scales S1 S2 ... [--source-campaign C] [--validated]
                               [--start T0] [--dagger N] [--ridge R] [--workers W] [--out DIR]

CAMPAIGN is the stage template: a campaign with the feedforward option (NOT the study's controller
while the scale is above 0) and ``optimizer.target_fitness`` set; its ``controller.init_file``,
``controller.feedforward_scale`` and ``sweep`` are replaced at every stage. SOURCE is the
controller to start from (a run folder, or a parameter file with --source-campaign), at a larger
scale. For each scale S in turn:

1. ``tools/clone_reflexes.py`` refits the previous best's gains for the pattern at scale S
   (the part of the pattern that the step takes away is absorbed by the reflexes; --dagger N
   rounds of dataset aggregation; the clone keeps the source's CMA-ES std), written to
   ``DIR/<stage>.clone.yaml`` with the stage campaign ``DIR/<stage>.campaign.yaml``, and replayed
   once from the stage's own start: "<stage>: the clone lives T s of D s" says how far the fit
   alone carries the walk at the new scale (what the stage's optimisation starts from);
2. CMA-ES runs the stage campaign in ``DIR/<stage>/`` (``<stage>`` =
   ``<name>_feedforward_scale-<S>_seed-<seed>``) until its best reaches target_fitness or it runs
   out of generations;
3. a stage that ends above target_fitness ends the fade (later stages would start from a failed
   best); otherwise its best is the next stage's source.

With --validated the template needs ``optimizer.fade_validate`` (and its ``fade_step``) instead of
target_fitness: each stage (scale S > 0) runs as a fade of one step, ``fade_to`` = S - fade_step,
and ends once that step is made, i.e. once a candidate passed the fade's validation (20 s walks
from fresh starts, say, where target_fitness only sees one generation's draws); that candidate
(``<stage>/fade_reached/``) is the next stage's source. A stage that runs out of generations
without the step ends the fade. The pure stage (scale 0) is not part of such a fade.

Running the same command again continues: a stage with a checkpoint resumes from it (finished ones
return at once; ``--generations`` larger than the campaign's continues a stage that missed), and
a clone already written is used as it is. Scale 0 is the study's pure controller. DIR defaults to
the campaign's ``output``. Exit 2 with the file and field named on bad input, before any work.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import yaml  # noqa: E402

import clone_reflexes  # noqa: E402  (tools/ sibling)
from reflexctl.cli import _campaign, _params_of, evaluate_file  # noqa: E402
from reflexctl.config import Campaign, ConfigError, format_errors  # noqa: E402
from reflexctl.optimize import Optimization, run_to  # noqa: E402
from reflexctl.results import atomic_write  # noqa: E402


def stage_name(name: str, scale: float, seed: int) -> str:
    return f"{name}_feedforward_scale-{scale:g}_seed-{seed}"


def stage_campaign(template: dict, scale: float, clone: Path, generations: int | None,
                   validated: bool = False) -> dict:
    """The template's campaign (as a dict) for one stage: pattern at ``scale``, started from ``clone``
    (validated: a fade of one step, ``fade_to`` one ``fade_step`` below, stopped once it is made)."""
    doc = {**template, "controller": {**template["controller"], "feedforward_scale": float(scale),
                                      "init_file": str(clone.resolve()), "init_use": "best"}}
    doc.pop("sweep", None)
    doc.pop("seeds", None)
    doc["optimizer"] = dict(doc["optimizer"])
    if generations is not None:
        doc["optimizer"]["max_generations"] = int(generations)
    if validated:
        doc["optimizer"].update(fade_to=step_target(scale, doc["optimizer"]["fade_step"]), target_fitness=1.0e300)
    return doc


def clone_lifetime_line(name: str, stage: Campaign, clone: Path) -> str:
    """One line: how long the clone lives (s) from the stage campaign's own start, its mean speed
    (m/s) and cost, replayed once for the stage's duration."""
    m, _, _ = evaluate_file(str(clone), stage, None, record=False)
    return (f"{name}: the clone lives {m['time_simulated']:.2f} s of {stage.simulation.duration:g} s "
            f"from the stage's start ({m['mean_speed']:.2f} m/s, cost {m['cost']:.4g})")


def step_target(scale: float, step: float) -> float:
    """The scale one validated step leads to (not below 0), rounded as the fade rounds."""
    return max(0.0, round(scale - step, 10))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("campaign")
    p.add_argument("source")
    p.add_argument("--scales", type=float, nargs="+", required=True, help="feedforward scales, one stage each")
    p.add_argument("--source-campaign", help="the source's campaign (default: the run folder's campaign.yaml)")
    p.add_argument("--start", type=float, default=0.5, help="clone window start, s (default 0.5)")
    p.add_argument("--dagger", type=int, default=3, help="DAgger rounds of each clone (default 3)")
    p.add_argument("--ridge", type=float, default=1e-4, help="clone ridge toward the source's gains (default 1e-4)")
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--generations", type=int, default=None, help="max generations a stage (default: the campaign's)")
    p.add_argument("--out", help="folder for the stages (default: the campaign's output)")
    p.add_argument("--validated", action="store_true",
                   help="end each stage at its first validated fade step (template: optimizer.fade_validate)")
    a = p.parse_args(argv)
    try:
        c = _campaign(a.campaign)
        if not c.controller.feedforward_harmonics:
            raise ValueError(f"{a.campaign}: controller.feedforward_harmonics: must be > 0 (there is no pattern to fade)")
        if a.validated:
            if not c.optimizer.fade_validate:
                raise ValueError(f"{a.campaign}: optimizer.fade_validate: must be > 0 with --validated "
                                 "(the validation that ends a stage)")
            if any(s <= 0 for s in a.scales):
                raise ValueError(f"--scales {a.scales}: must be > 0 with --validated (a stage is one fade step)")
        elif c.optimizer.target_fitness is None:
            raise ValueError(f"{a.campaign}: optimizer.target_fitness: must be set (the cost that ends a stage)")
        bad = [s for s in a.scales if s < 0]
        if bad or any(b <= s for b, s in zip(a.scales, a.scales[1:])):
            raise ValueError(f"--scales {a.scales}: must be >= 0 and strictly decreasing")
        if a.generations is not None and a.generations < 1:
            raise ValueError(f"--generations {a.generations}: must be >= 1")
        params, src_camp = _params_of(a.source)
        src_camp = a.source_campaign or src_camp
        if src_camp is None:
            raise ValueError(f"{a.source}: a parameter file needs --source-campaign")
        _campaign(src_camp)
    except (ValueError, FileNotFoundError, ConfigError) as err:
        print(format_errors(err) if isinstance(err, ConfigError) else err, file=sys.stderr)
        return 2
    out = Path(a.out) if a.out else c.output
    out.mkdir(parents=True, exist_ok=True)
    template = c.to_dict()
    source, source_campaign = str(params), str(src_camp)
    for scale in a.scales:
        name = stage_name(c.name, scale, c.optimizer.seed)
        clone, camp_path, run_dir = out / f"{name}.clone.yaml", out / f"{name}.campaign.yaml", out / name
        atomic_write(camp_path, yaml.safe_dump(stage_campaign(template, scale, clone, a.generations, a.validated),
                                               sort_keys=False))
        fresh = not clone.exists()
        if fresh:
            rc = clone_reflexes.main([source, str(camp_path), str(clone), "--campaign", source_campaign,
                                      "--start", str(a.start), "--dagger", str(a.dagger), "--ridge", str(a.ridge)])
            if rc:
                print(f"{name}: the clone of {source} failed; the fade stops", file=sys.stderr)
                return rc
        stage = _campaign(str(camp_path))
        if fresh:
            print(clone_lifetime_line(name, stage, clone), file=sys.stderr)
        st = run_to(Optimization(stage, run_dir, workers=a.workers), a.generations)
        print(f"{name}: {st['stop'] or 'stopped'} after {st['generation']} generations, best {st['best_cost']:.4g}",
              file=sys.stderr)
        if not st["stop"]:  # interrupted
            return 1
        if a.validated:
            if st["scale"] > stage.optimizer.fade_to:
                print(f"{name}: no candidate passed the validation in {st['generation']} generations; the fade "
                      f"stops here (rerun with a larger --generations to continue this stage)", file=sys.stderr)
                return 1
            source = str(run_dir / "fade_reached" / "best.yaml")
            source_campaign = str(run_dir / "fade_reached" / "campaign.yaml")
            continue
        if not st["best_cost"] <= stage.optimizer.target_fitness:
            print(f"{name}: best {st['best_cost']:.4g} did not reach optimizer.target_fitness "
                  f"{stage.optimizer.target_fitness:g}; the fade stops here (rerun with a larger --generations "
                  f"to continue this stage)", file=sys.stderr)
            return 1
        source, source_campaign = str(run_dir / "best.yaml"), str(run_dir / "campaign.yaml")
    return 0


if __name__ == "__main__":
    sys.exit(main())
