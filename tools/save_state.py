"""Write the state of a rollout at a chosen time as a state file (an initial state for another campaign).

    python tools/save_state.py RUN_DIR|PARAMS [--campaign C] --time T --out STATE.yaml

Replays the parameter file (a run folder's best.yaml and campaign.yaml by default) for T s and
writes ``qpos`` and ``qvel`` (joint name -> value, root_x set to 0) and ``act`` (muscle name ->
activation) at the last recorded control step at or before T, for
``simulation.initial_state.state_file``: a rollout from it starts in mid-gait with the gait's own
activations (the delayed sensors' histories are prefilled with the state's values). A hybrid's
pattern clock restarts at 0, so save a hybrid's state at a whole number of clock periods; the
tool prints the clock phase at T. Fails (exit 2)
without writing anything if the rollout falls before T.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

from reflexctl.cli import _campaign, _params_of, evaluate_file
from reflexctl.optimize import settings_from_campaign
from reflexctl.reflex import read_parameter_file
from reflexctl.results import atomic_write
from reflexctl.rollout import build_model


def state_at(rec, model, t: float) -> dict:
    """{'qpos': {joint: value}, 'qvel': {joint: value}} at the last sample at or before t."""
    i = int(np.searchsorted(rec.time, t + 1e-9) - 1)
    if i < 0:
        raise ValueError(f"no recorded sample at or before t = {t}")
    out = {"qpos": {}, "qvel": {}}
    for j in range(model.njnt):
        name = model.joint(j).name
        out["qpos"][name] = 0.0 if name == "root_x" else float(rec.qpos[i, model.jnt_qposadr[j]])
        out["qvel"][name] = float(rec.qvel[i, model.jnt_dofadr[j]])
    out["act"] = {name: float(min(1.0, max(0.0, v))) for name, v in zip(rec.muscle_names, rec.activation[i])}
    out["time"] = float(rec.time[i])
    return out


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("target")
    p.add_argument("--campaign")
    p.add_argument("--time", type=float, required=True)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    params, camp = _params_of(a.target)
    camp = a.campaign or camp
    metrics, rec, _ = evaluate_file(str(params), camp, a.time + 0.01)
    if rec.time[-1] < a.time:
        print(f"{params}: the rollout ends (falls) at {rec.time[-1]:.3f} s, before {a.time} s", file=sys.stderr)
        return 2
    model = build_model(settings_from_campaign(_campaign(camp)))
    st = state_at(rec, model, a.time)
    doc = {"source": {"parameters": str(Path(params).resolve()), "campaign": str(Path(camp).resolve()) if camp else None,
                      "time": st.pop("time")}, **st}
    atomic_write(a.out, yaml.safe_dump(doc, sort_keys=False))
    print(f"wrote {a.out} (t = {doc['source']['time']:.3f} s)")
    f = read_parameter_file(params).get("ff.frequency")
    if f is not None:
        periods = doc["source"]["time"] * float(f)
        print(f"  pattern clock at {periods:.4f} periods of {1 / float(f):.4f} s: a rollout from this state "
              f"restarts it at 0 ({abs(periods - round(periods)):.4f} of a period out of phase)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
