"""Side-view filmstrip of a recorded rollout: frames every few tenths of a second, tiled in rows.

Rendering needs an OpenGL context; headless, set ``MUJOCO_GL=egl`` (Mesa) or ``osmesa`` before
mujoco is imported (``reflexctl filmstrip`` sets egl when it can). Without one, `filmstrip`
raises `NoRenderer`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import mujoco

    from .recording import Recording

__all__ = ["NoRenderer", "filmstrip", "frame_times"]


class NoRenderer(RuntimeError):
    """No OpenGL context for offscreen rendering could be made."""


def frame_times(rec: Recording, every: float) -> np.ndarray:
    """(F,) s: 0, every, 2 every, ... up to the recording's last sample."""
    if not every > 0:
        raise ValueError(f"every must be > 0 s, got {every}")
    return np.arange(0.0, float(rec.time[-1]) + 1e-9, every)


def filmstrip(rec: Recording, model: mujoco.MjModel, every: float = 0.25, columns: int = 4,
              height: int = 300, width: int = 480) -> np.ndarray:
    """(rows x height, columns x width, 3) uint8 RGB sheet of side views of the recording (of
    ``model``) at ``frame_times(rec, every)``, ``columns`` frames a row, left to right, white
    where a row is short; the camera looks at the COM from the horse's left, 3.6 m away."""
    import mujoco

    times = frame_times(rec, every)
    d = mujoco.MjData(model)
    opt = mujoco.MjvOption()
    opt.geomgroup[3] = 0  # trunk floor capsule, wrap helpers
    opt.sitegroup[:] = 0
    cam = mujoco.MjvCamera()
    cam.distance, cam.azimuth, cam.elevation = 3.6, 90.0, -5.0
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as err:  # mujoco raises several kinds when it has no GL context
        raise NoRenderer(f"no OpenGL context for offscreen rendering ({err}); set MUJOCO_GL=egl or osmesa") from err
    frames = []
    with renderer as r:
        for t in times:
            i = int(np.argmin(np.abs(rec.time - t)))
            d.qpos[:] = rec.qpos[i]
            mujoco.mj_forward(model, d)
            cam.lookat[:] = [rec.com[i, 0], 0.0, 0.85]
            r.update_scene(d, camera=cam, scene_option=opt)
            frames.append(r.render())
    rows = -(-len(frames) // columns)
    sheet = np.full((rows * height, columns * width, 3), 255, np.uint8)
    for k, f in enumerate(frames):
        sheet[(k // columns) * height:(k // columns + 1) * height, (k % columns) * width:(k % columns + 1) * width] = f
    return sheet
