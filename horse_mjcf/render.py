"""``python -m horse_mjcf.render [variant] [out.png]``: side view of the 'stand' pose.

Headless: set ``MUJOCO_GL=egl`` (Mesa, works out of the box) or ``osmesa`` (needs Debian's
libosmesa6). The default output is ``docs/horse_<variant>.png``.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from . import load  # noqa: E402


def render_stand(variant: str = "17D50M", width: int = 960, height: int = 600) -> np.ndarray:
    """RGB image (height, width, 3) uint8 of the horse in 'stand', from its left side."""
    m = load(variant)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("stand").id)
    mujoco.mj_forward(m, d)
    opt = mujoco.MjvOption()
    opt.geomgroup[3] = 0  # trunk floor capsule, wrap helpers
    for g in (1, 2):  # bones, hoof spheres
        opt.geomgroup[g] = 1
    opt.sitegroup[:] = 0
    opt.tendongroup[:] = 0
    opt.tendongroup[3] = 1
    cam = mujoco.MjvCamera()
    cam.lookat[:] = [0.05, 0.0, 0.85]
    cam.distance, cam.azimuth, cam.elevation = 3.6, 90.0, -5.0
    with mujoco.Renderer(m, height=height, width=width) as r:
        r.update_scene(d, camera=cam, scene_option=opt)
        return r.render()


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if "MUJOCO_GL" not in os.environ or os.environ.get("_HORSE_RENDER_EXEC") != "1":
        # mujoco picks its GL backend at import (already done by the package): restart with it set
        env = {**os.environ, "_HORSE_RENDER_EXEC": "1"}
        env.setdefault("MUJOCO_GL", "egl")
        os.execvpe(sys.executable, [sys.executable, "-m", "horse_mjcf.render", *argv], env)
    variant = argv[0] if argv else "17D50M"
    out = Path(argv[1]) if len(argv) > 1 else Path("docs") / f"horse_{variant}.png"
    import matplotlib.image

    out.parent.mkdir(parents=True, exist_ok=True)
    matplotlib.image.imsave(out, render_stand(variant))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
