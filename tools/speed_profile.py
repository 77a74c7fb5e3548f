"""Is a walk steady, or does it speed up (or slow down) until it falls just past the horizon?

    python tools/speed_profile.py RUN_DIR|PARAMS [--campaign C] [--duration T] [--window W]
                                  [--settle S]

Replays the parameter file from the campaign's own start (as ``reflexctl evaluate``) and prints,
for every window of W s (default 1), the COM's forward speed over it (m/s) and its lowest COM
height (m); then the drift: the least-squares slope of the window speeds after S s (default 5;
m/s per s) and their range. A mean speed over the whole rollout hides a walk that starts at 1.0
m/s and dives at 1.5: session 14 found the 10 s fade's bests below scale 0.42 doing that (falls at
10.3-12.5 s when run 20 s), while its 0.43 best holds 1.25-1.28 m/s from 5 s to 20 s. Exit 2 with
the reason on bad input.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.cli import evaluate_file, ranges_ok, replay_target, replay_target_parser  # noqa: E402
from reflexctl.config import ConfigError  # noqa: E402
from reflexctl.reflex import ParameterFileError  # noqa: E402


def speed_profile(time: np.ndarray, com: np.ndarray, window: float) -> dict[str, np.ndarray]:
    """Per window of ``window`` s from time[0]: 'start' and 'mid' (s), 'speed' (forward COM
    displacement over the window / its length, m/s) and 'min_height' (lowest COM z, m).
    time: (T,) s, increasing; com: (T, 3) m. A last window cut short by the end (a fall)
    is dropped when it holds fewer than 2 samples, else scored over the time it has."""
    time = np.asarray(time, dtype=float)
    com = np.asarray(com, dtype=float)
    if window <= 0:
        raise ValueError("window must be > 0 s")
    starts, mids, speeds, heights = [], [], [], []
    t0 = time[0]
    while t0 < time[-1]:
        i = (time >= t0 - 1e-12) & (time <= t0 + window + 1e-12)
        if i.sum() >= 2:
            t, x = time[i], com[i, 0]
            starts.append(t0)
            mids.append(0.5 * (t[0] + t[-1]))
            speeds.append((x[-1] - x[0]) / (t[-1] - t[0]))
            heights.append(com[i, 2].min())
        t0 += window
    return {"start": np.array(starts), "mid": np.array(mids), "speed": np.array(speeds), "min_height": np.array(heights)}


def drift(profile: dict[str, np.ndarray], settle: float) -> tuple[float, float]:
    """(slope m/s per s, range m/s) of the window speeds whose window starts at or after
    ``settle`` s, the slope fitted against the windows' midpoints; (nan, nan) with fewer than 2
    such windows."""
    keep = profile["start"] >= settle - 1e-12
    s, v = profile["mid"][keep], profile["speed"][keep]
    if len(v) < 2:
        return float("nan"), float("nan")
    return float(np.polyfit(s, v, 1)[0]), float(v.max() - v.min())


def main(argv: list[str] | None = None) -> int:
    p = replay_target_parser(__doc__.split("\n\n")[0])
    p.add_argument("--window", type=float, default=1.0)
    p.add_argument("--settle", type=float, default=5.0)
    a = p.parse_args(argv)
    if not ranges_ok(a, {"--window": a.window > 0, "--settle": a.settle >= 0}):
        return 2
    try:
        params, c = replay_target(a)
        metrics, rec, _ = evaluate_file(str(params), c, duration=None)
    except (ConfigError, ParameterFileError, FileNotFoundError) as err:
        print(err, file=sys.stderr)
        return 2
    prof = speed_profile(rec.time, rec.com, a.window)
    fell = f"falls at {metrics['time_simulated']:.2f} s" if metrics["fell"] else "no fall"
    print(f"{params}: {c.simulation.duration:g} s, {fell}, mean speed {metrics['mean_speed']:.3f} m/s")
    print("  from s   speed m/s   min COM height m")
    for t, v, z in zip(prof["start"], prof["speed"], prof["min_height"]):
        print(f"  {t:6.1f}   {v:9.3f}   {z:8.3f}")
    slope, spread = drift(prof, a.settle)
    print(f"after {a.settle:g} s: drift {slope:+.4f} m/s per s, range {spread:.3f} m/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
