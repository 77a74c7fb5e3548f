"""Does a result survive what a reader will do to it? Replays under named perturbations.

``robustness_table(campaign, params)`` replays one parameter file under a list of scenarios,
each a change to its campaign, and returns one row per scenario: how many of its rollouts lived
the whole duration and the gait measures of those that did (mean over them). The default
scenarios (``default_scenarios``) are the checks a published gait must pass:

- ``nominal``: the campaign as it is;
- ``speed x0.95`` / ``speed x1.05``: the start's forward trunk speed scaled
  (``simulation.initial_state.perturb_speed_scale``);
- ``pitch +0.02`` / ``pitch -0.02``: the start's trunk pitch moved by that many rad
  (``simulation.initial_state.perturb_pitch``);
- ``motor noise 1 %``: ``simulation.motor_noise`` 0.01 under seeds 0..seeds-1;
- ``dt 0.5 ms`` and ``dt 2 ms``: the physics step, the control step kept; where the control step
  is not a whole multiple of the new step, one row for each multiple either side of it (a 5 ms
  control step under dt 2 ms gives ``dt 2 ms, control 4 ms`` and ``dt 2 ms, control 6 ms``);
- ``60 s``: the campaign's duration made 60 s.

Gait measures per rollout come from ``runfolder.evaluate_file`` (the same as ``reflexctl
evaluate``): mean speed (m/s), MCOT (J/(kg m)), gait class, stride length (m) and frequency
(Hz), the mean duty factor of the hind and the fore limbs, the fewest steady strides of
any limb, and how many of the lived rollouts pass every walk check of ``gait.checks`` (true
walks). Rollouts run in ``workers`` processes, one rollout each.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .config import Campaign

__all__ = ["Scenario", "ScenarioRow", "default_scenarios", "markdown_table", "robustness_table"]


@dataclass(frozen=True)
class Scenario:
    """A named change to a campaign: ``changes`` is a list of rollouts, each a dict of
    dotted campaign keys -> values (one dict per rollout; ``[{}]`` is the campaign as it is)."""

    name: str
    changes: tuple[dict, ...]
    note: str = ""


@dataclass
class ScenarioRow:
    """One scenario's outcome: runs, lived (lived the whole duration), time_alive (s, per run),
    and over the lived runs: means of the numeric measures and the most common gait class."""

    name: str
    note: str
    runs: int
    lived: int
    time_alive: list[float]
    measures: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"scenario": self.name, "note": self.note, "runs": self.runs, "lived": self.lived,
                "time_alive": self.time_alive, **self.measures}


def _controls_for(campaign: Campaign, dt: float) -> list[float]:
    """Control steps (s) to pair with physics step dt: the campaign's own if a whole multiple of
    dt, else the whole multiples just below (if >= dt) and just above it. The control step moves
    the gait more than the physics step does, so the table shows both neighbours rather than one."""
    control = campaign.simulation.control_dt
    k = control / dt
    if abs(k - round(k)) < 1e-9 * k and round(k) >= 1:
        return [control]
    below, above = int(math.floor(k)), int(math.ceil(k))
    return [m * dt for m in (below, above) if m >= 1]


def _dt_scenarios(campaign: Campaign, dt: float) -> list[Scenario]:
    control0 = campaign.simulation.control_dt
    controls = _controls_for(campaign, dt)
    if controls == [control0]:
        return [Scenario(f"dt {dt * 1e3:g} ms", ({"simulation.dt": dt, "simulation.control_dt": control0},))]
    return [Scenario(f"dt {dt * 1e3:g} ms, control {c * 1e3:g} ms",
                     ({"simulation.dt": dt, "simulation.control_dt": c},),
                     f"control step {c * 1e3:g} ms (from {control0 * 1e3:g}): not a multiple of {dt * 1e3:g} ms")
            for c in controls]


def default_scenarios(campaign: Campaign, seeds: int = 10, long_duration: float = 60.0,
                      dts: tuple[float, ...] = (0.0005, 0.002)) -> list[Scenario]:
    """The checks of the module doc, for this campaign (its own start pitch and speed scale)."""
    init = campaign.simulation.initial_state
    s = [Scenario("nominal", ({},))]
    for f in (0.95, 1.05):
        s.append(Scenario(f"speed x{f:g}",
                          ({"simulation.initial_state.perturb_speed_scale": init.perturb_speed_scale * f},)))
    for d in (0.02, -0.02):
        s.append(Scenario(f"pitch {d:+g}", ({"simulation.initial_state.perturb_pitch": init.perturb_pitch + d},)))
    if seeds > 0:
        s.append(Scenario("motor noise 1 %", tuple({"simulation.motor_noise": 0.01, "simulation.motor_noise_seed": k}
                                                  for k in range(seeds)), f"seeds 0-{seeds - 1}"))
    for dt in dts:
        if abs(dt - campaign.simulation.dt) > 1e-12:
            s.extend(_dt_scenarios(campaign, dt))
    if long_duration > 0:
        s.append(Scenario(f"{long_duration:g} s", ({"simulation.duration": float(long_duration)},)))
    return s


_JOBS: list = []  # (campaign, params path) per rollout, set before the pool forks


def _run_job(i: int) -> dict[str, Any]:
    from .runfolder import evaluate_file  # noqa: PLC0415

    campaign, params, unknown_ok = _JOBS[i]
    metrics, _, _ = evaluate_file(params, campaign, unknown_ok=unknown_ok)
    return _measures(metrics)


def _measures(m: dict[str, Any]) -> dict[str, Any]:
    """The table's measures of one rollout's metrics (evaluate_file's)."""
    duty = m.get("duty_factor") or {}
    strides = m.get("strides") or {}

    def mean(keys):
        v = [duty[k] for k in keys if duty.get(k) is not None]
        return float(np.mean(v)) if v else math.nan

    return {"fell": bool(m["fell"]), "time_simulated": float(m["time_simulated"]),
            "mean_speed": float(m["mean_speed"]), "mcot": float(m["mcot"]), "cost": float(m["cost"]),
            "gait": m.get("gait"), "stride_length": _num(m.get("stride_length")),
            "stride_frequency": _num(m.get("stride_frequency")),
            "duty_hind": mean(("LH", "RH")), "duty_fore": mean(("LF", "RF")),
            "min_strides": int(min(strides.values())) if strides else 0,
            "true_walk": bool((m.get("checks") or {}).get("walk", False))}


def _num(v) -> float:
    return math.nan if v is None else float(v)


_NUMERIC = ("mean_speed", "mcot", "stride_length", "stride_frequency", "duty_hind", "duty_fore", "min_strides")


def _row(s: Scenario, outs: list[dict[str, Any]]) -> ScenarioRow:
    lived = [o for o in outs if not o["fell"]]
    meas: dict[str, Any] = {}
    for k in _NUMERIC:
        v = [o[k] for o in lived if o[k] is not None and not (isinstance(o[k], float) and math.isnan(o[k]))]
        meas[k] = float(np.mean(v)) if v else None
    gaits = Counter(o["gait"] for o in lived if o["gait"])
    meas["gait"] = gaits.most_common(1)[0][0] if gaits else None
    meas["true_walks"] = sum(o["true_walk"] for o in lived)
    return ScenarioRow(s.name, s.note, len(outs), len(lived), [o["time_simulated"] for o in outs], meas)


def robustness_table(campaign: Campaign, params_path: str | os.PathLike[str],
                     scenarios: list[Scenario] | None = None, workers: int | None = None,
                     unknown_ok: bool = False) -> list[ScenarioRow]:
    """One row per scenario (default: ``default_scenarios(campaign)``) of the parameter file
    replayed under the campaign. Every changed campaign is validated before any rollout runs
    (ConfigError names the key); the parameter file is checked once (ParameterFileError)."""
    from .controllers import layout_from_campaign, read_parameter_file  # noqa: PLC0415

    scenarios = default_scenarios(campaign) if scenarios is None else scenarios
    layout = layout_from_campaign(campaign)
    layout.check_bounds(read_parameter_file(params_path), params_path, unknown_ok=unknown_ok)
    jobs, owner = [], []
    for k, s in enumerate(scenarios):
        for change in s.changes:
            c = campaign.with_values(change) if change else campaign
            jobs.append((c, str(params_path), unknown_ok))
            owner.append(k)
    global _JOBS
    _JOBS = jobs
    try:
        n = max(1, min(workers or os.cpu_count() or 1, len(jobs)))
        if n == 1:
            outs = [_run_job(i) for i in range(len(jobs))]
        else:
            order = sorted(range(len(jobs)), key=lambda i: -jobs[i][0].simulation.duration / jobs[i][0].simulation.dt)
            with mp.get_context("fork").Pool(n) as pool:
                done = dict(zip(order, pool.map(_run_job, order, chunksize=1)))
            outs = [done[i] for i in range(len(jobs))]
    finally:
        _JOBS = []
    return [_row(s, [o for o, k in zip(outs, owner) if k == j]) for j, s in enumerate(scenarios)]


def _fmt(v, spec: str) -> str:
    return "-" if v is None else format(v, spec)


def markdown_table(rows: list[ScenarioRow]) -> str:
    """The rows as a Markdown table (measures are means over the rollouts that lived)."""
    head = ("| scenario | lived | shortest life s | gait | speed m/s | MCOT J/(kg m) | stride m | stride Hz "
            "| duty hind | duty fore | strides (fewest limb) | true walks | note |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        m = r.measures
        lines.append(f"| {r.name} | {r.lived}/{r.runs} | {min(r.time_alive):.2f} | {m.get('gait') or '-'} "
                     f"| {_fmt(m.get('mean_speed'), '.3f')} | {_fmt(m.get('mcot'), '.2f')} "
                     f"| {_fmt(m.get('stride_length'), '.3f')} | {_fmt(m.get('stride_frequency'), '.3f')} "
                     f"| {_fmt(m.get('duty_hind'), '.3f')} | {_fmt(m.get('duty_fore'), '.3f')} "
                     f"| {_fmt(m.get('min_strides'), '.0f')} | {m.get('true_walks', 0)}/{r.lived} | {r.note} |")
    return "\n".join(lines)
