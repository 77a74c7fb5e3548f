"""Tracking a reference gait (NOT the study's method): the starts and reference of a campaign's
``tracking`` section, for the ``tracking`` cost term (``costs.tracking``).

The reference controller (a run folder, or a parameter file with its campaign) is replayed
once, long enough to cover the last start time plus the window (``simulation.duration``). Its
states (joint positions and velocities, muscle activations) at ``tracking.start_times`` become
the rollout starts, and its tracked channels at the rollout's sample times after each start
become the reference values. The optimiser then scores every candidate from every start (one
rollout each) and averages; growing windows are stages of a pipeline, each from the previous
best (``optimize.runner``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..controllers import layout_from_campaign, read_parameter_file
from ..costs.tracking import Channels, TrackingReference
from ..engine import MEASURE_DT, LocalEvaluator, RolloutSpec, StartState

_CACHE: dict = {}


def reference_files(tracking) -> tuple[Path, Path]:
    """(parameter file, campaign file) of the reference: a run folder's best.yaml and
    campaign.yaml, or a parameter file with ``tracking.reference_campaign``."""
    ref = Path(tracking.reference)
    if ref.is_dir():
        return ref / "best.yaml", Path(tracking.reference_campaign or ref / "campaign.yaml")
    if tracking.reference_campaign is None:
        raise ValueError(f"tracking.reference: {ref} is a parameter file; name its campaign in tracking.reference_campaign")
    return ref, Path(tracking.reference_campaign)


def rollout_spec(campaign) -> RolloutSpec:
    """The rollout spec of a campaign: its own start, or with a ``tracking`` section the
    reference's states and trajectories (computed once per process and cached)."""
    t = getattr(campaign, "tracking", None)
    if t is None:
        return RolloutSpec(campaign)
    key = (str(t.reference), str(t.reference_campaign), tuple(t.start_times), t.hoof_scale, t.alive_cap, t.speed_band,
           campaign.simulation.duration, campaign.simulation.dt, campaign.simulation.control_dt)
    if key not in _CACHE:
        try:
            _CACHE[key] = _build(campaign, t)
        except ValueError as err:  # the reference cannot give these starts: bad input, named
            from ..config import ConfigError  # noqa: PLC0415

            field, _, reason = str(err).partition(": ")
            raise ConfigError(campaign.context.file or f"campaign {campaign.name!r}", field, reason) from None
    starts, reference = _CACHE[key]
    return RolloutSpec(campaign, starts, reference)


def _build(campaign, t) -> tuple[tuple, TrackingReference]:
    from ..config import load_campaign  # noqa: PLC0415

    params_file, campaign_file = reference_files(t)
    sim = campaign.simulation
    horizon = max(t.start_times) + sim.duration
    ref_c = load_campaign(campaign_file).with_value("simulation.duration", horizon)
    if ref_c.simulation.dt != sim.dt or ref_c.simulation.control_dt != sim.control_dt:
        raise ValueError(f"tracking.reference: {campaign_file} steps at dt {ref_c.simulation.dt}, control_dt "
                         f"{ref_c.simulation.control_dt} s; the campaign at {sim.dt}, {sim.control_dt} s: use the same")
    layout = layout_from_campaign(ref_c)
    x, _, _ = layout.from_dict(read_parameter_file(params_file))
    with LocalEvaluator(ref_c, layout, workers=1) as ev:
        res = ev.evaluate(x[None], record=True)
        rec, model = res.recordings[0], ev.model
    if res.fell[0]:
        raise ValueError(f"tracking.reference: {params_file} falls at {res.time_simulated[0]:.2f} s, before the "
                         f"last start time plus the window ({horizon:g} s)")
    channels = Channels.of_model(model, t.hoof_scale)
    values = channels.values(rec.qpos, rec.qvel, rec.hoof_pos)  # (T, C) at rec.time
    control_dt = rec.time[0]
    every = max(1, int(round(MEASURE_DT / control_dt)))
    n_samples = len(range(every - 1, int(round(sim.duration / control_dt)), every))
    starts, refs = [], []
    for t0 in t.start_times:
        i = int(round(t0 / control_dt)) - 1  # rec.time[i] == t0
        if i < 0 or abs(rec.time[i] - t0) > 1e-6:
            raise ValueError(f"tracking.start_times: {t0} s is not a multiple of control_dt ({control_dt:g} s) > 0")
        starts.append(StartState(rec.qpos[i].copy(), rec.qvel[i].copy(), rec.activation[i].copy()))
        idx = i + every * (np.arange(n_samples) + 1)
        refs.append(values[idx])
    return tuple(starts), TrackingReference(np.stack(refs), channels, t.alive_cap, t.speed_band)
