"""Curricula: drivers around the CMA-ES loop that change the campaign between generations.

The loop (``optimize.search``) asks its curriculum which campaign to evaluate with, and tells it
each generation's results; the curriculum decides when to move on. ``FixedCampaign`` never
changes (the study's method). ``FeedforwardFade`` (NOT the study's method; ``optimizer.fade_to``)
lowers the feedforward pattern's scale one ``fade_step`` after every generation whose best cost
is at most ``fade_below``, down to ``fade_to``, keeping the CMA-ES state; the best so far is kept
per scale. Staged campaigns (growing tracking windows, a speed sweep) are sequences of runs,
each from the previous best (``optimize.runner``).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import results


class FixedCampaign:
    """The campaign as given, every generation."""

    def __init__(self, campaign) -> None:
        self.base = campaign

    def start(self, st) -> None:
        """Fill in the curriculum's fields of a new or resumed search state."""

    def campaign(self, st):
        return self.base

    def label(self, st) -> str:
        """Shown on the progress line."""
        return ""

    def history_fields(self, st) -> dict:
        return {}

    def at_end(self, st) -> bool:
        """Whether the curriculum has reached its last campaign (target_fitness counts only then)."""
        return True

    def after_generation(self, opt, st, costs: np.ndarray, res, x: np.ndarray) -> bool:
        """React to a generation; True when the campaign changed (the evaluator is rebuilt)."""
        return False

    def best_extra(self, run_dir: Path, st) -> dict:
        """Extra fields of best.yaml (and files written beside it)."""
        return {}


class FeedforwardFade(FixedCampaign):
    """The feedforward pattern faded within one run (see the module docstring)."""

    def start(self, st) -> None:
        if st.scale is None:
            st.scale = st.best_scale = float(self.base.controller.feedforward_scale)

    def campaign(self, st):
        return self.base.with_value("controller.feedforward_scale", float(st.scale))

    def label(self, st) -> str:
        return f"scale {st.scale:.4g} "

    def history_fields(self, st) -> dict:
        return {"feedforward_scale": st.scale}

    def at_end(self, st) -> bool:
        return st.scale <= self.base.optimizer.fade_to

    def after_generation(self, opt, st, costs: np.ndarray, res, x: np.ndarray) -> bool:
        o = self.base.optimizer
        if self.at_end(st):
            return False
        ok = costs <= o.fade_below
        if not ok.any():
            return False
        k = int(np.flatnonzero(ok)[np.argmin(costs[ok])])
        d = opt.dir / "fade_reached"  # the candidate that made this step, at the scale it met fade_below
        d.mkdir(exist_ok=True)
        results.atomic_write(d / "campaign.yaml", self.campaign(st).to_yaml())
        opt.layout.write_file(d / "best.yaml", x[k], extra={
            "generation": st.generation, "cost": float(costs[k]), "measures": res.row(k),
            "feedforward_scale": float(st.scale), "std": opt.layout.to_dict(opt.std_x(st))})
        st.scale = max(o.fade_to, round(st.scale - o.fade_step, 10))
        st.best_cost = math.inf  # the best so far is per scale
        st.progress_from = st.generation
        return True

    def best_extra(self, run_dir: Path, st) -> dict:
        results.atomic_write(run_dir / "best_campaign.yaml",
                             self.base.with_value("controller.feedforward_scale", float(st.best_scale)).to_yaml())
        return {"feedforward_scale": float(st.best_scale)}


def curriculum_for(campaign) -> FixedCampaign:
    """The curriculum a campaign asks for."""
    return FeedforwardFade(campaign) if campaign.optimizer.fade_to is not None else FixedCampaign(campaign)
