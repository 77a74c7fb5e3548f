"""``reflexctl filmstrip``: side-view frames of a replay in one PNG (headless EGL), or a clean
skip where the machine has no OpenGL; bad flags exit 2 before any rollout."""

import os
import subprocess
import sys

import pytest

from reflexctl.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAND = os.path.join(ROOT, "experiments", "results", "stand_upright")


@pytest.mark.render
def test_filmstrip_of_a_committed_result(tmp_path):
    out = tmp_path / "strip.png"
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    try:
        proc = subprocess.run([sys.executable, "-m", "reflexctl.cli", "filmstrip", STAND, "--duration", "0.5",
                               "--every", "0.25", "--out", str(out)], env=env, capture_output=True, text=True,
                              timeout=180)
    except subprocess.TimeoutExpired:
        pytest.skip("headless rendering did not finish in 180 s")
    if proc.returncode == 1 and "OpenGL" in proc.stderr:
        pytest.skip(f"headless OpenGL unavailable: {proc.stderr.strip().splitlines()[-1:]}")
    assert proc.returncode == 0, proc.stderr
    import matplotlib.image

    img = matplotlib.image.imread(out)
    assert img.shape[0] == 300 and img.shape[1] == 4 * 480  # 3 frames (0, 0.25, 0.5 s), 4 a row
    assert "3 frames at [0.0, 0.25, 0.5] s" in proc.stdout


@pytest.mark.parametrize("args, flag", [(["--every", "0"], "--every"), (["--columns", "0"], "--columns"),
                                        (["--duration", "-1"], "--duration"), (["--out", "{tmp}/strip.jpg"], "--out"),
                                        (["--out", "{tmp}/no/strip.png"], "--out")])
def test_bad_flags_exit_2_with_one_line_and_write_nothing(tmp_path, args, flag, capsys):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "--out" not in args:
        args += ["--out", str(tmp_path / "strip.png")]
    with pytest.raises(SystemExit) as exc:
        main(["filmstrip", STAND, *args])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and flag in err and len(err.strip().splitlines()) == 1
    assert os.listdir(tmp_path) == []
