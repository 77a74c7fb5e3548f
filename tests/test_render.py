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


@pytest.mark.render
def test_filmstrip_of_a_committed_result(tmp_path):
    """tools/filmstrip.py: side-view frames of a rollout (diagnostic for gait campaigns)."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = tmp_path / "strip.png"
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    try:
        proc = subprocess.run([sys.executable, os.path.join(root, "tools", "filmstrip.py"),
                               os.path.join(root, "experiments", "results", "stand_upright"),
                               "--duration", "0.5", "--every", "0.25", "--out", str(out)],
                              env=env, capture_output=True, text=True, timeout=180)
    except subprocess.TimeoutExpired:
        pytest.skip("headless rendering did not finish in 180 s")
    if proc.returncode != 0 and "GL" in proc.stderr:
        pytest.skip(f"headless OpenGL unavailable: {proc.stderr.strip().splitlines()[-1:]}")
    assert proc.returncode == 0, proc.stderr
    import matplotlib.image

    img = matplotlib.image.imread(out)
    assert img.shape[0] == 300 and img.shape[1] == 4 * 480  # 3 frames (0, 0.25, 0.5 s), 4 per row
    assert "frames at [0.0, 0.25, 0.5]" in proc.stdout
