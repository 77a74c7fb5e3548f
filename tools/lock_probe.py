"""Is a girdle's left-right lock an attractor? Push the two limbs apart and watch them come back.

    python tools/lock_probe.py RUN_DIR|PARAMS --state STATE.yaml [--campaign C] [--girdle fore|hind]
                               [--push 0,0.5,2,5,10] [--duration T] [--window W]

Starts the controller (a run folder's best.yaml and campaign.yaml by default) from a saved state
(``tools/save_state.py``, e.g. a locked gait at 4 s) with its own init.* parameters zeroed, once
per push P (deg): every joint of the girdle's left limb moved by +P/2 and the right limb's by -P/2.
Prints, per push, the time alive and the left-right joint-angle RMS difference per window of W s
(``tools/girdle_sync.py``). Differences that shrink back to the unpushed row's mean the in-phase
motion attracts; a push that grows into a lasting difference has found a second, alternating
motion. Session 10: walk_pure_split's locked forelimbs come back from pushes up to 5 deg (+-2.5)
within 1-2 s (the 5 deg push then falls at 3.6 s, the unpushed row lives the 4 s) and pushes of 10
deg or more fall within 2 s. The replay from a state is not the original rollout
continued: the sensor history starts constant, so compare pushes with the unpushed row only.
Since session 24 a state carries its activations (before, they started from the controller's
excitation): from walk_sup_st20's state at 3 s a 2 deg push then halves within 0.5 s and settles
at ~0.45 deg for the 4 s instead of dying out.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import girdle_sync  # noqa: E402

from reflexctl.cli import ranges_ok, replay_target, replay_target_parser  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import layout_from_campaign, settings_from_campaign  # noqa: E402
from reflexctl.reflex import ParameterFileError, read_parameter_file  # noqa: E402
from reflexctl.rollout import _Worker  # noqa: E402

GIRDLE_JOINTS = {"fore": ("sct", "shoulder", "elbow", "wrist"), "hind": ("hip", "knee", "ankle", "mtp")}


def lock_probe(campaign, params_path: str, state: str, girdle: str, pushes_deg, window: float) -> list[dict]:
    """One dict per push: push (deg, total left-right), time_simulated (s), rows (girdle_sync's
    windows). The campaign must have init.* parameters (controller.optimize_initial_state)."""
    if girdle not in GIRDLE_JOINTS:
        raise ValueError(f"girdle must be one of {tuple(GIRDLE_JOINTS)}, got {girdle!r}")
    c = (campaign.with_value("simulation.initial_state.state_file", state)
         .with_value("simulation.initial_state.ground_contact", False)
         .with_value("simulation.initial_state.stance_at_rest", False))
    lay = layout_from_campaign(c)
    values = read_parameter_file(params_path)
    lay.check_bounds(values, params_path)
    values = {k: (0.0 if k.startswith("init.") else v) for k, v in values.items()}
    rows = []
    for push in pushes_deg:
        v = dict(values)
        for j in GIRDLE_JOINTS[girdle]:
            for side, sign in (("l", 1.0), ("r", -1.0)):
                if f"init.{side}_{j}" in lay.names:
                    v[f"init.{side}_{j}"] = sign * np.radians(push) / 2
        rows.append(lay.from_dict(v)[0])
    w = _Worker(settings_from_campaign(c), lay)
    out = w.run(np.array(rows), record=True)
    return [{"push": float(p), "time_simulated": float(t), "rows": girdle_sync.girdle_sync(rec, w.model, window)}
            for p, t, rec in zip(pushes_deg, out["time_simulated"], out["recordings"])]


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--state", required=True)
    p.add_argument("--girdle", default="fore", choices=tuple(GIRDLE_JOINTS))
    p.add_argument("--push", default="0,0.5,2,5,10")
    p.add_argument("--window", type=float, default=0.5)
    a = p.parse_args(argv)
    try:
        pushes = [float(x) for x in a.push.split(",")]
    except ValueError:
        print(f"--push: comma-separated degrees, got {a.push!r}", file=sys.stderr)
        return 2
    if not ranges_ok(a, {"--window": a.window > 0, "--push": bool(pushes) and min(pushes) >= 0}):
        return 2
    try:
        params, c = replay_target(a)
        if not c.controller.optimize_initial_state:
            print("the campaign has no init.* parameters to push (controller.optimize_initial_state is false)",
                  file=sys.stderr)
            return 2
        out = lock_probe(c, str(params), a.state, a.girdle, pushes, a.window)
    except (ConfigError, ParameterFileError, FileNotFoundError) as err:
        print(err, file=sys.stderr)
        return 2
    print(f"{params} from {a.state}: {a.girdle} left-right RMS joint difference (deg) per {a.window:g} s")
    for r in out:
        print(f"  push {r['push']:5.1f} deg  alive {r['time_simulated']:5.2f} s |",
              " ".join(f"{x[a.girdle + '_asymmetry']:6.2f}" for x in r["rows"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
