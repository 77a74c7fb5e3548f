"""Write a run's current CMA-ES mean (from its checkpoint) as a parameter file.

    python tools/checkpoint_mean.py RUN_DIR OUT.yaml

best.yaml holds the best single score so far and the mean as it was when that best was found;
with redrawn starts (optimizer.robust_redraw) the best is the luckiest draw and may be many
generations old. This reads checkpoint.pkl (nothing in the run folder is written) and writes the
mean of the generation it holds, with ``generation``, for a fading run ``feedforward_scale``, and
``std``: the search's current spread per parameter (same units), which a campaign that starts from
OUT.yaml (controller.init_file) takes as its initial spread, so that a restart goes on searching as
narrowly as the run had come to (the layout's default spreads are tens of times wider). Replay with
`tools/robustness.py OUT.yaml --campaign RUN_DIR/campaign.yaml`.
"""
from __future__ import annotations

import argparse
import pickle
import sys
from pathlib import Path


sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from reflexctl.config import ConfigError, load_campaign  # noqa: E402
from reflexctl.optimize import Optimization  # noqa: E402


def checkpoint_mean(run_dir: Path):
    """(layout, (P,) CMA-ES mean, {generation, feedforward_scale?, std}) of run_dir's checkpoint."""
    run_dir = Path(run_dir)
    path = run_dir / "checkpoint.pkl"
    if not path.exists():
        raise FileNotFoundError(f"{path}: no checkpoint (has the run made a generation?)")
    opt = Optimization(load_campaign(str(run_dir / "campaign.yaml")), run_dir, workers=1, progress=False)
    st = pickle.loads(path.read_bytes())
    x = opt.mean_x(st)
    extra = {"generation": int(st["generation"])}
    if opt.c.optimizer.fade_to is not None:
        extra["feedforward_scale"] = float(st["scale"])
    extra["std"] = opt.layout.to_dict(opt.std_x(st))
    return opt.layout, x, extra


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir", type=Path)
    p.add_argument("out", type=Path)
    a = p.parse_args(argv)
    try:
        layout, x, extra = checkpoint_mean(a.run_dir)
    except (ConfigError, FileNotFoundError, pickle.UnpicklingError) as err:
        print(err, file=sys.stderr)
        return 2
    layout.write_file(a.out, x, extra=extra)
    print(f"wrote {a.out}: CMA-ES mean at generation {extra['generation']}"
          + (f", scale {extra['feedforward_scale']:g}" if "feedforward_scale" in extra else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
