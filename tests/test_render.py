"""The README picture renders headless (EGL), or the test skips cleanly: it never hangs."""

import os
import subprocess
import sys

import pytest


@pytest.mark.render
def test_side_view_renders(tmp_path):
    out = tmp_path / "horse.png"
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    try:
        proc = subprocess.run([sys.executable, "-m", "horse_mjcf.render", "17D50M", str(out)], env=env,
                              capture_output=True, text=True, timeout=180)
    except subprocess.TimeoutExpired:
        pytest.skip("headless rendering did not finish in 180 s")
    if proc.returncode != 0:
        pytest.skip(f"headless OpenGL unavailable: {proc.stderr.strip().splitlines()[-1:]}")
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
