"""What does not stepping fallen rows save in a generation like the optimiser's?

    python tools/bench_fallen_rows.py RUN_DIR|PARAMS [--campaign C] [--duration T]
                                      [--candidates N] [--spread F] [--seed S]

Draws N candidates around the parameter file (its ``std`` block, the CMA-ES spread that
tools/checkpoint_mean.py and best.yaml write, times F; the layout's default spreads times F where
the file has none), rolls each out from the campaign's optimizer.robust_starts starts (as a
generation does, redrawn ones from its first generation), and runs that batch on one core twice:
every row stepped to the end of the batch (``step_dead=True``, the engine before session 21) and
only the rows still alive (the default). Prints both wall times, their ratio, the rows' summed
time alive against the batch's rows x duration, and whether every cost and term came out the same
(they must). A benchmark, not a test: the machine is shared, so read the ratio, not the seconds.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl import results  # noqa: E402
from reflexctl.cli import ranges_ok, replay_target_parser, replayed  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign, start_perturbations  # noqa: E402
from reflexctl.reflex import read_parameter_file  # noqa: E402
from reflexctl.rollout import _Worker  # noqa: E402


def generation_rows(campaign, params_path: str, candidates: int, spread: float, seed: int) -> np.ndarray:
    """(candidates x K, P) rows: candidates drawn around the file's parameters (its std x spread)
    and each from the campaign's K robust starts (generation 1's draw when they are redrawn)."""
    layout = layout_from_campaign(campaign)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x, _, _ = layout.from_dict(values)
    doc = results.read_yaml(params_path)
    std = doc.get("std") if isinstance(doc, dict) else None
    s = layout.from_dict(std, base=layout.std())[0] if isinstance(std, dict) else layout.std()
    rng = np.random.default_rng(seed)
    cand = layout.clip(x[None] + spread * s[None] * rng.standard_normal((candidates, layout.size)))
    gen = 1 if campaign.optimizer.robust_redraw else None
    offsets = start_perturbations(campaign, layout, gen)  # (K, P), row 0 zero
    return layout.clip((cand[:, None, :] + offsets[None]).reshape(-1, layout.size))


def compare(campaign, rows: np.ndarray) -> dict:
    """Wall times (s) of the (N, P) rows on one worker stepping every row and only live ones, the
    summed time alive (s), and whether costs, falls, times and terms are identical."""
    worker = _Worker(settings_from_campaign(campaign), layout_from_campaign(campaign))
    out = {}
    for mode, step_dead in (("all", True), ("live", False)):
        t0 = time.perf_counter()
        out[mode] = worker.run(rows, step_dead=step_dead)
        out[f"{mode}_s"] = time.perf_counter() - t0
    a, b = out["all"], out["live"]
    same = all(np.array_equal(a[k], b[k]) for k in ("cost", "fell", "time_simulated")) and \
        all(np.array_equal(a["terms"][k], b["terms"][k]) for k in a["terms"])
    return {"all_s": out["all_s"], "live_s": out["live_s"], "alive_s": float(b["time_simulated"].sum()),
            "rows": len(rows), "identical": same}


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--candidates", type=int, default=11)
    p.add_argument("--spread", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--candidates": a.candidates >= 1, "--spread": a.spread >= 0}):
        return 2
    got = replayed(a, lambda c, params: (c, generation_rows(c, params, a.candidates, a.spread, a.seed)))
    if got is None:
        return 2
    params, c, (c, rows) = got
    r = compare(c, rows)
    T = c.simulation.duration
    print(f"{params}: {r['rows']} rows ({a.candidates} candidates x {r['rows'] // a.candidates} starts), {T:g} s, "
          f"spread x {a.spread:g}, one core")
    print(f"  time alive {r['alive_s']:.1f} of {r['rows'] * T:.1f} row-s ({r['alive_s'] / (r['rows'] * T):.0%})")
    print(f"  every row stepped {r['all_s']:.1f} s, live rows only {r['live_s']:.1f} s: "
          f"{r['all_s'] / r['live_s']:.2f}x; identical costs and terms: {r['identical']}")
    return 0 if r["identical"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
