"""Is each girdle locked in phase, and is the trunk rocking? A window-by-window diagnostic.

    python tools/girdle_sync.py RUN_DIR|PARAMS [--campaign C] [--duration T] [--window W]

Replays the parameter file (a run folder's best.yaml and campaign.yaml by default) and prints,
per window of W s (default 1): the RMS difference between the left and right joint angles of
each girdle, deg (0 = the two limbs move as one: a bound or pronk in that girdle), the share of
the window in which both hooves of the girdle are off the ground, and the trunk's pitch mean
and SD, deg, about the stand's. In session 9 this showed how pure controllers lock their
forelimbs: the trunk's rocking lifts both forelimbs together in the first stride and the
difference falls to 0 within ~2 s.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import evaluate_file, ranges_ok, replay_target, replay_target_parser  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.optimize import settings_from_campaign  # noqa: E402
from reflexctl.recording import LIMBS  # noqa: E402
from reflexctl.reflex import ParameterFileError  # noqa: E402
from reflexctl.rollout import build_model  # noqa: E402

FORE_JOINTS = ("sct", "shoulder", "elbow", "wrist", "mcp")
CONTACT_BW = 0.02  # vertical GRF per body weight below which a hoof counts as off the ground


def joint_pairs(model) -> dict[str, list[tuple[int, int]]]:
    """{'fore': [(l qpos adr, r qpos adr), ...], 'hind': [...]} over the model's limb hinges."""
    pairs: dict[str, list[tuple[int, int]]] = {"fore": [], "hind": []}
    names = [model.joint(j).name for j in range(model.njnt)]
    for n in names:
        if n.startswith("l_") and "r_" + n[2:] in names:
            girdle = "fore" if n[2:] in FORE_JOINTS else "hind"
            pairs[girdle].append((int(model.jnt_qposadr[model.joint(n).id]),
                                  int(model.jnt_qposadr[model.joint("r_" + n[2:]).id])))
    return pairs


def girdle_sync(rec, model, window: float = 1.0, stand_pitch: float = 0.0) -> list[dict]:
    """One dict per window [k W, (k+1) W) of the recording: start (s), fore/hind asymmetry
    (deg, RMS over joints and samples of left - right), fore/hind both_off (fraction of samples
    with both hooves below CONTACT_BW), pitch_mean / pitch_sd (deg, about stand_pitch)."""
    if window <= 0:
        raise ValueError("window must be > 0")
    t = rec.time
    bw = rec.body_mass * 9.81
    off = rec.grf[:, :, 2] < CONTACT_BW * bw  # (T, 4) in LIMBS order
    idx = {"fore": (LIMBS.index("LF"), LIMBS.index("RF")), "hind": (LIMBS.index("LH"), LIMBS.index("RH"))}
    pairs = joint_pairs(model)
    pitch = np.degrees(rec.qpos[:, model.jnt_qposadr[model.joint("root_pitch").id]] - stand_pitch)
    rows = []
    for k in range(int(np.ceil(t[-1] / window - 1e-9))):
        sel = (t >= k * window) & (t < (k + 1) * window)
        if not sel.any():
            continue
        row = {"start": k * window}
        for g, pr in pairs.items():
            d = np.array([rec.qpos[sel, a] - rec.qpos[sel, b] for a, b in pr])
            row[f"{g}_asymmetry"] = float(np.degrees(np.sqrt(np.mean(d**2))))
            row[f"{g}_both_off"] = float(np.mean(off[sel, idx[g][0]] & off[sel, idx[g][1]]))
        row["pitch_mean"], row["pitch_sd"] = float(pitch[sel].mean()), float(pitch[sel].std())
        rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--window", type=float, default=1.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--window": a.window > 0}):
        return 2
    try:
        params, c = replay_target(a)
        metrics, rec, _ = evaluate_file(str(params), c, None)
    except (ConfigError, ParameterFileError, FileNotFoundError) as err:
        print(err, file=sys.stderr)
        return 2
    model = build_model(settings_from_campaign(c))
    import mujoco

    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, model.key("stand").id)
    rows = girdle_sync(rec, model, a.window, float(d.qpos[model.jnt_qposadr[model.joint("root_pitch").id]]))
    print(f"{params}: {'fell' if metrics['fell'] else 'alive'} at {metrics['time_simulated']:.2f} s, "
          f"{metrics['mean_speed']:.2f} m/s")
    print("  from s | fore L-R deg  both off | hind L-R deg  both off | pitch mean  SD deg")
    for r in rows:
        print(f"  {r['start']:6.1f} | {r['fore_asymmetry']:12.2f} {r['fore_both_off']:9.2f} | "
              f"{r['hind_asymmetry']:12.2f} {r['hind_both_off']:9.2f} | {r['pitch_mean']:+10.1f} {r['pitch_sd']:5.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
