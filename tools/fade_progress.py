"""How fast is a fade going? One line per pattern scale a fading run (optimizer.fade_to) held.

    python tools/fade_progress.py RUN_DIR [RUN_DIR ...]

Reads each run folder's history.csv (its feedforward_scale column, written since session 13) and
prints, for every scale in the order the run held it: the first generation there, how many
generations it held, the best cost there with that candidate's mean speed (m/s) and time alive (s,
mean over the robust starts), and the generation that met fade_below (the step) if one did; then
the whole run's scale drop per generation and per hour of wall time.
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reflexctl.results import read_history  # noqa: E402


class HistoryError(ValueError):
    """A history that cannot be read as a fade (file and field named)."""


def fade_segments(rows: list[dict], source: str = "history.csv") -> list[dict]:
    """Consecutive generations at one feedforward_scale, in order: dicts with scale, first
    (generation), held (generations), best (cost), speed (m/s), alive (s) of the best there, and
    wall_s (s) at the segment's last generation."""
    segments: list[dict] = []
    for r in rows:
        scale = r.get("feedforward_scale")
        if scale is None:
            raise HistoryError(f"{source}: generation {r.get('generation', 0):.0f}: feedforward_scale: missing "
                               "(a run from before session 13, or not a history.csv)")
        if not segments or segments[-1]["scale"] != scale:
            segments.append({"scale": scale, "first": int(r["generation"]), "held": 0, "best": float("inf"),
                             "speed": None, "alive": None, "wall_s": None})
        s = segments[-1]
        s["held"] += 1
        s["wall_s"] = r.get("wall_s")
        if r["best"] < s["best"]:
            s["best"], s["speed"], s["alive"] = r["best"], r.get("best_mean_speed"), r.get("best_time_simulated")
    return segments


def summary(segments: list[dict]) -> dict:
    """Scale drop over the run: drop (scale units), generations, per_generation, per_hour (None
    without wall time)."""
    gens = sum(s["held"] for s in segments)
    drop = segments[0]["scale"] - segments[-1]["scale"] if segments else 0.0
    wall = segments[-1]["wall_s"] if segments else None
    return {"drop": drop, "generations": gens, "per_generation": drop / gens if gens else 0.0,
            "per_hour": drop / wall * 3600 if wall else None}


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if args else 2
    for run in args:
        path = Path(run) / "history.csv"
        if not path.is_file():
            print(f"{run}: no history.csv", file=sys.stderr)
            return 2
        try:
            segments = fade_segments(read_history(path), str(path))
        except HistoryError as e:
            print(e, file=sys.stderr)
            return 2
        print(f"{run}")
        print(f"  {'scale':>7} {'from gen':>8} {'held':>5} {'best':>8} {'speed':>6} {'alive':>6}")
        for s in segments:
            speed = f"{s['speed']:.2f}" if s["speed"] is not None else "-"
            alive = f"{s['alive']:.2f}" if s["alive"] is not None else "-"
            print(f"  {s['scale']:7.4g} {s['first']:8d} {s['held']:5d} {s['best']:8.2f} {speed:>6} {alive:>6}")
        t = summary(segments)
        per_hour = f", {t['per_hour']:.3g} an hour" if t["per_hour"] is not None else ""
        print(f"  scale {segments[0]['scale']:g} -> {segments[-1]['scale']:g} in {t['generations']} generations: "
              f"{t['per_generation']:.2g} a generation{per_hour}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
