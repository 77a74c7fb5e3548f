"""Wrapping cylinders that never engage, and the horse without them.

Every muscle path has a wrapping cylinder at each joint it crosses (``build``). Many never
touch the path anywhere in the joint ranges: the straight segment between the path's sites
passes clear of the cylinder on its side-site's side in every posture. MuJoCo still tests
each one on every step (``mj_tendon``), so they cost time and change nothing.

``find_idle_wraps`` finds them empirically: it samples postures with every limited joint
uniform over its range widened by ``margin`` of the range on each side (the other joints as
at 'stand') and lists the cylinders that no sampled path wraps on. Because a tendon's path
depends only on the joints between its end bodies (at most three), a few thousand samples
cover that box densely. The list is committed as ``data/idle_wraps.yaml`` (regenerate with
``python -m horse_mjcf.wraps``); a test checks that dropping the listed cylinders leaves the
tendon lengths and moment arms bit-equal on fresh samples.

``spec(variant, drop_idle_wraps=True)`` (the package's loader) parses the committed XML without
those path elements; the cylinder geoms themselves stay (massless, no contact; drawn in group 4).
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import yaml

from .variants import VARIANTS, check_variant

__all__ = ["DEFAULT_MARGIN", "DEFAULT_SAMPLES", "IDLE_WRAPS_PATH", "engagement_counts", "find_idle_wraps",
           "idle_wraps", "range_samples", "xml_without_wraps"]

IDLE_WRAPS_PATH = Path(__file__).parent / "data" / "idle_wraps.yaml"
DEFAULT_SAMPLES = 20000
DEFAULT_MARGIN = 0.25


def engagement_counts(model: mujoco.MjModel, qpos: np.ndarray) -> dict[tuple[int, int], int]:
    """(tendon id, cylinder geom id) -> number of the (K, nq) postures ``qpos`` in which the
    tendon's path wraps on that cylinder; every (tendon, cylinder) pair of the model is a key."""
    d = mujoco.MjData(model)
    counts = {}
    for t in range(model.ntendon):
        for j in range(model.tendon_adr[t], model.tendon_adr[t] + model.tendon_num[t]):
            if model.wrap_type[j] == mujoco.mjtWrap.mjWRAP_CYLINDER:
                counts[(t, int(model.wrap_objid[j]))] = 0
    for q in np.atleast_2d(qpos):
        d.qpos[:] = q
        mujoco.mj_kinematics(model, d)
        mujoco.mj_comPos(model, d)
        mujoco.mj_tendon(model, d)
        obj = d.wrap_obj.reshape(-1)
        for t in range(model.ntendon):
            a = d.ten_wrapadr[t]
            for g in set(obj[a: a + d.ten_wrapnum[t]].tolist()):
                if g >= 0 and (t, g) in counts:
                    counts[(t, g)] += 1
    return counts


def range_samples(model: mujoco.MjModel, base_qpos: np.ndarray, samples: int, margin: float,
                  seed: int = 0) -> np.ndarray:
    """(samples, nq) postures: ``base_qpos`` with every limited joint uniform over its range
    widened by ``margin`` x its width on each side (seeded)."""
    rng = np.random.default_rng(seed)
    qs = np.repeat(np.asarray(base_qpos, dtype=float)[None], samples, axis=0)
    for j in range(model.njnt):
        if model.jnt_limited[j]:
            lo, hi = model.jnt_range[j]
            pad = margin * (hi - lo)
            qs[:, model.jnt_qposadr[j]] = rng.uniform(lo - pad, hi + pad, samples)
    return qs


def _stand_qpos(model: mujoco.MjModel) -> np.ndarray:
    return model.key("stand").qpos.copy()


def find_idle_wraps(variant: str = "17D50M", samples: int = DEFAULT_SAMPLES, margin: float = DEFAULT_MARGIN,
                    seed: int = 0) -> list[str]:
    """Names of the variant's wrapping cylinders that no tendon path wraps on in ``samples``
    postures over the joint ranges widened by ``margin`` (sorted)."""
    from . import load

    m = load(check_variant(variant))
    counts = engagement_counts(m, range_samples(m, _stand_qpos(m), samples, margin, seed))
    return sorted(m.geom(g).name for (_, g), n in counts.items() if n == 0)


def idle_wraps(variant: str = "17D50M") -> tuple[str, ...]:
    """The committed list of ``variant``'s idle wrapping cylinders (geom names)."""
    data = yaml.safe_load(IDLE_WRAPS_PATH.read_text(encoding="utf-8"))
    return tuple(data["variants"][check_variant(variant)])


def xml_without_wraps(xml: str, names) -> str:
    """``xml`` (a horse MJCF document) with every spatial tendon's ``<geom geom=NAME>`` path
    element for NAME in ``names`` removed; a NAME that no path names raises ValueError."""
    names = set(names)
    root = ET.fromstring(xml)
    found = set()
    for spatial in root.iter("spatial"):
        for el in list(spatial):
            if el.tag == "geom" and el.get("geom") in names:
                spatial.remove(el)
                found.add(el.get("geom"))
    if names - found:
        raise ValueError(f"no tendon path wraps on {', '.join(sorted(names - found))}")
    return ET.tostring(root, encoding="unicode")


def main(argv: list[str] | None = None) -> int:
    """Regenerate data/idle_wraps.yaml for every variant."""
    argv = sys.argv[1:] if argv is None else argv
    if argv:
        print("usage: python -m horse_mjcf.wraps   (rewrites horse_mjcf/data/idle_wraps.yaml)", file=sys.stderr)
        return 2
    out = {"samples": DEFAULT_SAMPLES, "margin": DEFAULT_MARGIN, "seed": 0,
           "variants": {v: find_idle_wraps(v) for v in VARIANTS}}
    header = ("# Wrapping cylinders no muscle path wraps on anywhere in the joint ranges widened by\n"
              "# `margin` of each range per side (`samples` random postures). Derived by\n"
              "# `python -m horse_mjcf.wraps` (horse_mjcf/wraps.py); the loader drops them from the\n"
              "# tendon paths, which leaves tendon lengths and moment arms bit-equal.\n")
    IDLE_WRAPS_PATH.write_text(header + yaml.safe_dump(out, sort_keys=False), encoding="utf-8")
    for v in VARIANTS:
        print(f"{v}: {len(out['variants'][v])} idle wrapping cylinders")
    print(f"wrote {IDLE_WRAPS_PATH}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
