"""Per-step signals of one recorded rollout (what replay, gait analysis and reports read).

Shapes: T = recorded samples, M = muscles, nq/nv = model sizes, limbs in the order
LH, LF, RF, RH (``horse_mjcf.LIMB_ORDER``). Stored as a compressed ``.npz``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

LIMBS = ("LH", "LF", "RF", "RH")


@dataclass
class Recording:
    variant: str
    muscle_names: list[str]
    time: np.ndarray  # (T,) s
    qpos: np.ndarray  # (T, nq)
    qvel: np.ndarray  # (T, nv)
    excitation: np.ndarray  # (T, M) in [0, 1]
    activation: np.ndarray  # (T, M) in [0, 1]
    muscle_force: np.ndarray  # (T, M) N, tension positive (passive included)
    fibre_length: np.ndarray  # (T, M) normalised (1 = L0)
    grf: np.ndarray  # (T, 4, 3) N, force of the floor on each hoof, world frame
    hoof_pos: np.ndarray  # (T, 4, 3) m, world position of each hoof body
    com: np.ndarray  # (T, 3) m, whole-body centre of mass
    metabolic_power: np.ndarray  # (T,) W, whole body (basal included)
    body_mass: float = 545.0
    meta: dict = field(default_factory=dict)

    @property
    def dt(self) -> float:
        return float(self.time[1] - self.time[0]) if len(self.time) > 1 else 0.0

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        arrays = {f.name: np.asarray(getattr(self, f.name)) for f in fields(self) if f.name != "meta"}
        arrays["meta"] = np.array(repr(self.meta))
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, **arrays)
        tmp.replace(path)
        return path

    @classmethod
    def load(cls, path: str | Path) -> "Recording":
        import ast

        with np.load(path, allow_pickle=False) as z:
            kw = {k: z[k] for k in z.files}
        kw["variant"] = str(kw["variant"])
        kw["muscle_names"] = [str(n) for n in kw["muscle_names"]]
        kw["body_mass"] = float(kw["body_mass"])
        kw["meta"] = ast.literal_eval(str(kw["meta"]))
        return cls(**kw)
