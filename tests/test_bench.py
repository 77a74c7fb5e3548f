"""`reflexctl bench --json` prints the documented figures (values are not asserted: noisy)."""

import json

from reflexctl import bench


def test_bench_json_keys(capsys):
    assert bench.main(["--json", "--duration", "0.05", "--population", "2", "--workers", "1"]) == 0
    doc = json.loads(capsys.readouterr().out)
    keys = ("dt", "control_dt", "workers", "limit_sim_s_per_s", "closed_loop_sim_s_per_s", "ratio")
    assert len(doc["results"]) == 2  # control_dt = dt and the default control_dt
    for row in doc["results"]:
        assert all(k in row for k in keys) and row["ratio"] > 0
    for k in keys:
        assert len(doc[k]) == 2
