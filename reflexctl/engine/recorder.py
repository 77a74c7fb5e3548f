"""Per-control-step copies of a rollout's signals, turned into ``Recording`` objects."""

from __future__ import annotations

import numpy as np

from ..recording import Recording


class Recorder:
    """Collects what a Recording needs at every control step (meant for small N)."""

    def __init__(self) -> None:
        self.rows: list = []

    def add(self, t: float, qpos, qvel, u, act, force, ln, grf, hoof_pos, com, power) -> None:
        """One control step: each argument (N, ...) is copied."""
        self.rows.append((t, qpos.copy(), qvel.copy(), u.copy(), act.copy(), force.copy(), ln.copy(), grf.copy(),
                          hoof_pos.copy(), com.copy(), power.copy()))

    def finish(self, variant: str, muscle_names: list[str], body_mass: float, meta: dict) -> list[Recording]:
        """One Recording per row."""
        if not self.rows:
            return []
        cols = list(zip(*self.rows))
        t = np.array(cols[0])
        arrays = [np.stack(c, axis=1) for c in cols[1:]]
        out = []
        for i in range(arrays[0].shape[0]):
            a = [x[i] for x in arrays]
            out.append(Recording(variant=variant, muscle_names=list(muscle_names), time=t, qpos=a[0], qvel=a[1],
                                 excitation=a[2], activation=a[3], muscle_force=a[4], fibre_length=a[5], grf=a[6],
                                 hoof_pos=a[7], com=a[8], metabolic_power=a[9], body_mass=body_mass, meta=dict(meta)))
        return out
