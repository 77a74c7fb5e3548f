"""How close does a gait run to the model's strength, and at what rhythm does the trunk rock?

    python tools/limb_loads.py RUN_DIR|PARAMS [--campaign C] [--duration T] [--skip S] [--top K]

Replays the parameter file (a run folder's best.yaml and campaign.yaml by default) and prints,
after the first S s (default 1):
- per limb: peak and 95th-percentile vertical GRF while loaded (body weights) and duty factor,
  next to the limb's single-limb support capacity on the campaign's model (horse_mjcf.info's
  coupled capacity: the most vertical load one set of full-or-less activations can balance at
  'stand', carpus on its limit);
- the K muscles most often saturated (activation >= SATURATED), left side, with their mean
  activation;
- the trunk pitch's dominant frequency (Hz) and RMS (deg), the COM height's likewise.
Session 11 used it to show that every gait found so far keeps triceps_long at full activation
and rocks at 1.37-1.42 Hz.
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

CONTACT_BW = 0.02  # vertical GRF per body weight below which a hoof counts as unloaded
SATURATED = 0.95  # activation at or above which a muscle counts as saturated


def dominant_frequency(signal: np.ndarray, dt: float) -> tuple[float, float]:
    """(frequency of the largest non-zero spectral peak, Hz; RMS about the mean) of a (T,)
    signal sampled every dt s (Hann window)."""
    x = np.asarray(signal, dtype=float) - np.mean(signal)
    if len(x) < 4:
        raise ValueError("need at least 4 samples")
    power = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    freq = np.fft.rfftfreq(len(x), dt)
    return float(freq[1 + int(np.argmax(power[1:]))]), float(np.sqrt(np.mean(x**2)))


def limb_loads(rec, skip: float = 1.0) -> dict:
    """Per limb (LIMBS order) {peak, p95, duty} of the vertical GRF in body weights after
    ``skip`` s, per muscle {saturated: fraction of samples with activation >= SATURATED, mean},
    and pitch / com_height: (dominant frequency Hz, RMS in deg / m)."""
    sel = rec.time >= skip
    if sel.sum() < 4:
        raise ValueError(f"fewer than 4 samples after {skip} s (the rollout lasted {rec.time[-1]:.2f} s)")
    grf = rec.grf[sel, :, 2] / (rec.body_mass * 9.81)
    limbs = {}
    for j, limb in enumerate(LIMBS):
        loaded = grf[:, j] > CONTACT_BW
        limbs[limb] = {"peak": float(grf[:, j].max()), "duty": float(loaded.mean()),
                       "p95": float(np.percentile(grf[loaded, j], 95)) if loaded.any() else 0.0}
    act = rec.activation[sel]
    muscles = {m: {"saturated": float(np.mean(act[:, i] >= SATURATED)), "mean": float(act[:, i].mean())}
               for i, m in enumerate(rec.muscle_names)}
    dt = float(rec.time[1] - rec.time[0])
    f, rms = dominant_frequency(rec.qpos[sel, 2], dt)
    fz, rmsz = dominant_frequency(rec.com[sel, 2], dt)
    return {"limbs": limbs, "muscles": muscles, "pitch": (f, float(np.degrees(rms))), "com_height": (fz, rmsz)}


def support_capacities(model) -> dict:
    """{limb: coupled single-limb support capacity in body weights} of a compiled horse model,
    the fore carpus left to its extension limit as in horse_mjcf.info."""
    from horse_mjcf.info import coupled_support_capacity

    out = {}
    for limb in LIMBS:
        side = limb[0].lower()
        free = (f"{side}_wrist",) if limb.endswith("F") else ()
        out[limb] = coupled_support_capacity(model, limb, free)[0]
    return out


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--skip", type=float, default=1.0, help="s of start-up left out")
    p.add_argument("--top", type=int, default=8, help="how many saturated muscles to list")
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--skip": a.skip >= 0, "--top": a.top >= 1}):
        return 2
    try:
        params, c = replay_target(a)
        metrics, rec, _ = evaluate_file(str(params), c, None)
        loads = limb_loads(rec, a.skip)
    except (ConfigError, ParameterFileError, FileNotFoundError, ValueError) as err:
        print(err, file=sys.stderr)
        return 2
    capacity = support_capacities(build_model(settings_from_campaign(c)))
    print(f"{params}: {'fell' if metrics['fell'] else 'alive'} at {metrics['time_simulated']:.2f} s, "
          f"{metrics['mean_speed']:.2f} m/s, muscle strength x{c.model.muscle_strength:g}")
    print("  limb | vGRF peak  p95 (BW) | duty | single-limb capacity (BW)")
    for limb, row in loads["limbs"].items():
        print(f"  {limb:4s} | {row['peak']:9.2f} {row['p95']:5.2f}     | {row['duty']:4.2f} | {capacity[limb]:.2f}")
    left = {m: r for m, r in loads["muscles"].items() if m.startswith("l_")}
    top = sorted(left.items(), key=lambda kv: -kv[1]["saturated"])[:a.top]
    print(f"  most saturated (activation >= {SATURATED}, share of samples; mean activation):")
    for m, r in top:
        print(f"    {m:16s} {r['saturated']:5.2f}  {r['mean']:.2f}")
    (f, rms), (fz, rmsz) = loads["pitch"], loads["com_height"]
    print(f"  trunk pitch: {f:.2f} Hz, RMS {rms:.1f} deg; COM height: {fz:.2f} Hz, RMS {100 * rmsz:.1f} cm")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
