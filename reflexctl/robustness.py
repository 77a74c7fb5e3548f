"""Is a controller stable, or was its one start lucky? Replays of a result under perturbations.

One parameter vector x (P,) is replayed

- ``nominal``: as it is, from the campaign's own start;
- ``parameters``: ``draws`` times with every parameter moved by N(0, eps) in its own units
  (clipped to its bounds), from the generator seeded with ``seed``;
- ``starts``: from the K - 1 perturbed starts of the campaign's optimizer.robust_* settings
  (``reflexctl.optimize.start_perturbations``: init.* speed, angle and velocity spreads and
  robust_parameter_sd, drawn from optimizer.robust_seed), every spread times ``spread_scale``.

Optionally a hybrid controller (one with a feedforward pattern, an add-on that is NOT the study's
pure reflex law) is replayed with its pattern at ``feedforward_scale`` instead of the campaign's. Each rollout reports
its time alive, mean speed and cost, and whether it fell before the campaign's duration.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .config import Campaign

__all__ = ["KINDS", "Replay", "perturbed_replays", "summary_lines"]

#: the kinds of rollout, in the order they are run and reported
KINDS = ("nominal", "parameters", "starts")
#: optimizer.robust_* spreads scaled by spread_scale
SPREADS = ("robust_speed_sd", "robust_angle_sd", "robust_velocity_sd", "robust_parameter_sd")


@dataclass(frozen=True)
class Replay:
    """Rollouts of one kind, R of them (1 nominal, ``draws`` parameter draws, K - 1 starts).

    time_simulated (R,) s alive; mean_speed (R,) m/s; cost (R,); fell (R,) bool: fell before
    the campaign's duration."""

    time_simulated: np.ndarray
    mean_speed: np.ndarray
    cost: np.ndarray
    fell: np.ndarray

    def __len__(self) -> int:
        return len(self.fell)

    def to_dict(self) -> dict[str, list]:
        """Plain lists (JSON-ready): time_simulated, mean_speed, cost, fell."""
        return {"time_simulated": [float(v) for v in self.time_simulated],
                "mean_speed": [float(v) for v in self.mean_speed], "cost": [float(v) for v in self.cost],
                "fell": [bool(v) for v in self.fell]}


def _campaign_for(campaign: Campaign, starts: int, spread_scale: float,
                  feedforward_scale: float | None) -> Campaign:
    """The campaign with K = starts robust starts, its spreads times spread_scale and, if given,
    its pattern at feedforward_scale."""
    c = campaign
    if starts < 2:  # one start: options that only perturbed starts have are off (the campaign check needs K >= 2)
        for key, off in (("robust_redraw", False), ("robust_parameter_sd", 0.0)):
            if getattr(c.optimizer, key) != off:
                c = c.with_value(f"optimizer.{key}", off)
    c = c.with_value("optimizer.robust_starts", int(starts))
    if feedforward_scale is not None:
        c = c.with_value("controller.feedforward_scale", float(feedforward_scale))
    for key in SPREADS:
        c = c.with_value(f"optimizer.{key}", getattr(c.optimizer, key) * spread_scale)
    return c


def perturbed_replays(campaign: Campaign, params_path: str | os.PathLike[str], draws: int = 6, eps: float = 1e-3,
                      starts: int = 4, seed: int = 0, spread_scale: float = 1.0,
                      feedforward_scale: float | None = None, workers: int | None = 1) -> dict[str, Replay]:
    """{'nominal': 1 rollout, 'parameters': ``draws``, 'starts': ``starts`` - 1} of the parameter
    file under the campaign (its simulation.duration and start), as described in the module.

    draws >= 0, eps >= 0 (each parameter's own units), starts >= 1, spread_scale >= 0,
    feedforward_scale None or >= 0 (needs controller.feedforward_harmonics > 0); workers: rollout processes (None: one per core). Raises ValueError for an argument out of
    range, ParameterFileError for a bad parameter file, ConfigError for a campaign the changes
    make invalid."""
    from .controllers import layout_from_campaign, read_parameter_file
    from .engine import LocalEvaluator
    from .optimize import start_perturbations

    if draws < 0 or eps < 0 or starts < 1 or spread_scale < 0:
        raise ValueError(f"draws ({draws}), eps ({eps}) and spread_scale ({spread_scale}) must be >= 0 "
                         f"and starts ({starts}) >= 1")
    if feedforward_scale is not None:
        if not feedforward_scale >= 0:
            raise ValueError(f"feedforward_scale must be >= 0, got {feedforward_scale}")
        if campaign.controller.feedforward_harmonics == 0:
            raise ValueError("controller.feedforward_harmonics is 0: the controller has no feedforward "
                             "pattern to scale")
    c = _campaign_for(campaign, starts, spread_scale, feedforward_scale)
    layout = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    layout.check_bounds(values, params_path)
    x, _, _ = layout.from_dict(values)
    rng = np.random.default_rng(seed)
    noisy = layout.clip(x[None] + eps * rng.standard_normal((draws, layout.size)))
    started = layout.clip(x[None] + start_perturbations(c, layout)[1:])
    rows = np.vstack([x[None], noisy, started])
    with LocalEvaluator(c, layout, workers=workers) as ev:
        r = ev.evaluate(rows)
    cols = (np.asarray(r.time_simulated, dtype=float), np.asarray(r.terms["mean_speed"], dtype=float),
            np.asarray(r.cost, dtype=float), np.asarray(r.fell, dtype=bool))
    cut = {"nominal": slice(0, 1), "parameters": slice(1, 1 + draws), "starts": slice(1 + draws, len(rows))}
    return {k: Replay(*(v[s] for v in cols)) for k, s in cut.items()}


def summary_lines(out: dict[str, Replay], duration: float) -> list[str]:
    """Report lines: one per rollout (kind, index, lived/fell, time alive, speed, cost), then
    how many lived the whole ``duration`` s, of all and of the perturbed ones."""
    lines = []
    for kind in KINDS:
        r = out[kind]
        for i in range(len(r)):
            state = "fell " if r.fell[i] else "lived"
            lines.append(f"  {kind:10s} {i:3d}  {state}  alive {r.time_simulated[i]:6.2f} s  "
                         f"{r.mean_speed[i]:5.2f} m/s  cost {r.cost[i]:9.2f}")
    total = sum(len(out[k]) for k in KINDS)
    lived = sum(int((~out[k].fell).sum()) for k in KINDS)
    perturbed = np.concatenate([out["parameters"].fell, out["starts"].fell])
    lines.append(f"lived the whole {duration:g} s: {lived} of {total} "
                 f"({int((~perturbed).sum())} of {len(perturbed)} perturbed)")
    return lines
