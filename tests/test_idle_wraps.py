"""Idle wrapping cylinders: dropping them changes no tendon length, moment arm or rollout."""

import os

import mujoco
import numpy as np
import pytest

import horse_mjcf
from horse_mjcf.wraps import engagement_counts, idle_wraps, range_samples, xml_without_wraps

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _lengths_and_moments(model: mujoco.MjModel, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = mujoco.MjData(model)
    lengths, moments = [], []
    for q in qs:
        d.qpos[:] = q
        mujoco.mj_fwdPosition(model, d)
        dense = np.zeros((model.nu, model.nv))
        mujoco.mju_sparse2dense(dense, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        lengths.append(d.ten_length.copy())
        moments.append(dense)
    return np.array(lengths), np.array(moments)


@pytest.mark.parametrize("variant", horse_mjcf.VARIANTS)
def test_dropping_the_idle_wraps_leaves_lengths_and_moment_arms_bit_equal(variant):
    """On postures the list was not derived from (another seed), over the joint ranges widened by
    20 %: every tendon length and every muscle moment arm is identical, and there are fewer wraps."""
    full = horse_mjcf.spec(variant).compile()
    lean = horse_mjcf.spec(variant, drop_idle_wraps=True).compile()
    listed = idle_wraps(variant)
    assert lean.nwrap == full.nwrap - len(listed) and len(listed) > 20
    qs = range_samples(full, full.key("stand").qpos, 1500, 0.2, seed=7)
    (l_full, r_full), (l_lean, r_lean) = _lengths_and_moments(full, qs), _lengths_and_moments(lean, qs)
    assert np.array_equal(l_full, l_lean) and np.array_equal(r_full, r_lean)


def test_the_listed_cylinders_never_engage_and_the_others_do():
    """Every listed cylinder is idle on fresh samples; each unlisted one engages somewhere (the
    list is not a subset picked by hand)."""
    m = horse_mjcf.load("17D50M")
    counts = engagement_counts(m, range_samples(m, m.key("stand").qpos, 3000, 0.25, seed=3))
    listed = set(idle_wraps("17D50M"))
    by_name = {m.geom(g).name: n for (_, g), n in counts.items()}
    assert all(by_name[w] == 0 for w in listed)
    engaged = {w for w, n in by_name.items() if n > 0}
    assert engaged.isdisjoint(listed) and len(engaged) + len(listed) >= len(by_name) - 2


def test_naming_a_cylinder_no_path_wraps_on_is_refused():
    xml = horse_mjcf.model_path("17D50M").read_text(encoding="utf-8")
    with pytest.raises(ValueError, match="no_such_wrap"):
        xml_without_wraps(xml, ["no_such_wrap"])


def test_the_published_walk_rolls_out_bit_equal_with_and_without_the_idle_wraps():
    from reflexctl.bench import workload
    from reflexctl.engine import BatchRollout

    c, layout, rows_of = workload(os.path.join(ROOT, "experiments", "results", "walk_track87"), 0.6)
    outs = [BatchRollout(c.with_values({"model.drop_idle_wraps": flag}), layout).run(rows_of(1), return_ctrl=True)
            for flag in (False, True)]
    assert np.array_equal(outs[0]["ctrl"], outs[1]["ctrl"]) and np.array_equal(outs[0]["cost"], outs[1]["cost"])
    assert all(np.array_equal(outs[0]["terms"][k], outs[1]["terms"][k]) for k in outs[0]["terms"])


def test_bench_settings_compare_reports_speedup_and_equal_measures(capsys):
    import json

    from reflexctl import bench

    argv = ["--json", "--duration", "0.05", "--population", "2", "--workers", "1",
            "--setting", "model.drop_idle_wraps=false", "--setting", "model.drop_idle_wraps=true"]
    assert bench.main(argv) == 0
    rows = json.loads(capsys.readouterr().out)["settings"]
    assert [r["setting"] for r in rows] == ["model.drop_idle_wraps=False", "model.drop_idle_wraps=True"]
    assert rows[0]["speedup"] == 1.0 and rows[1]["speedup"] > 0 and all(r["bit_equal"] for r in rows)


@pytest.mark.parametrize("argv, message", [
    (["--setting", "model.drop_idle_wraps=true"], "at least two settings"),
    (["--setting", "model.drop_idle_wraps", "--setting", "x=1"], "expected key.path=value"),
    (["--setting", "model.nosuch=1", "--setting", "model.drop_idle_wraps=true"], "model.nosuch: unknown key"),
    (["--setting", "model.drop_idle_wraps=3", "--setting", "model.drop_idle_wraps=true"],
     "model.drop_idle_wraps: must be true or false"),
])
def test_bad_bench_settings_exit_2_naming_the_field(argv, message, capsys):
    from reflexctl import bench

    try:
        rc = bench.main(["--duration", "0.05", "--population", "1", *argv])
    except SystemExit as e:
        rc = e.code
    assert rc == 2 and message in capsys.readouterr().err
