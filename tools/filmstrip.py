"""Diagnostic: render a side-view filmstrip of one parameter file's rollout.

    python tools/filmstrip.py <run-folder-or-params> [--campaign C] [--duration S] [--every S] [--out PNG]

Headless (MUJOCO_GL=egl, re-exec like horse_mjcf.render). Frames every ``--every`` s,
tiled 4 per row; the camera follows the trunk.
"""
from __future__ import annotations

import argparse
import os
import sys

if os.environ.get("_FILMSTRIP_EXEC") != "1":
    env = {**os.environ, "_FILMSTRIP_EXEC": "1"}
    env.setdefault("MUJOCO_GL", "egl")
    os.execvpe(sys.executable, [sys.executable, *sys.argv], env)

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from reflexctl.cli import _params_of, evaluate_file  # noqa: E402
from reflexctl.optimize import settings_from_campaign  # noqa: E402
from reflexctl.rollout import build_model  # noqa: E402
from reflexctl.cli import _campaign  # noqa: E402


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("target")
    p.add_argument("--campaign")
    p.add_argument("--duration", type=float)
    p.add_argument("--every", type=float, default=0.25)
    p.add_argument("--out", default="/tmp/filmstrip.png")
    a = p.parse_args()
    params, camp = _params_of(a.target)
    camp = a.campaign or camp
    metrics, rec, _ = evaluate_file(str(params), camp, a.duration)
    print(metrics)
    c = _campaign(camp)
    m = build_model(settings_from_campaign(c))
    d = mujoco.MjData(m)
    opt = mujoco.MjvOption()
    opt.geomgroup[3] = 0
    opt.sitegroup[:] = 0
    cam = mujoco.MjvCamera()
    cam.distance, cam.azimuth, cam.elevation = 3.6, 90.0, -5.0
    frames = []
    times = np.arange(0.0, rec.time[-1] + 1e-9, a.every)
    with mujoco.Renderer(m, height=300, width=480) as r:
        for t in times:
            i = int(np.argmin(np.abs(rec.time - t)))
            d.qpos[:] = rec.qpos[i]
            mujoco.mj_forward(m, d)
            cam.lookat[:] = [rec.com[i, 0], 0.0, 0.85]
            r.update_scene(d, camera=cam, scene_option=opt)
            frames.append(r.render())
    cols = 4
    rows = -(-len(frames) // cols)
    h, w, _ = frames[0].shape
    sheet = np.full((rows * h, cols * w, 3), 255, np.uint8)
    for k, f in enumerate(frames):
        sheet[(k // cols) * h:(k // cols + 1) * h, (k % cols) * w:(k % cols + 1) * w] = f
    import matplotlib.image
    matplotlib.image.imsave(a.out, sheet)
    print("wrote", a.out, "frames at", [round(float(t), 2) for t in times])
    return 0


if __name__ == "__main__":
    sys.exit(main())
