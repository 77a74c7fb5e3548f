import os

import pytest


def pytest_collection_modifyitems(config, items):
    if os.environ.get("REFLEXCTL_SLOW") == "1":
        return
    skip = pytest.mark.skip(reason="slow: set REFLEXCTL_SLOW=1 to run")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


def make_campaign(*, name: str = "t", base_dir=None, **sections):
    """A typed Campaign from campaign-YAML sections, keys as in a campaign file; every other key
    takes its default. Example: ``make_campaign(simulation={"duration": 0.5,
    "initial_state": {"ground_contact": True}}, measures={"target_speed": 1.4})``.
    Tests import it with ``from conftest import make_campaign``."""
    from reflexctl.config import campaign_from_dict

    return campaign_from_dict({"name": name, **sections}, base_dir=base_dir)


def falling_gait(tmp_path, pitch: float = 0.3):
    """A copy of the published gait (experiments/results/walk_track87 and the two results its
    campaign names) under tmp_path, its start pitched ``pitch`` rad forward (parameter
    init.pitch): a reference that falls within about a second on any MuJoCo release, where the
    published gait's own fall (at about 43 s) moves with the floating-point path. Returns its folder."""
    import shutil
    from pathlib import Path

    import yaml

    results = Path(__file__).resolve().parents[1] / "experiments" / "results"
    for name in ("walk_track86", "walk_track86_start", "walk_track87"):
        shutil.copytree(results / name, tmp_path / name)
    best = tmp_path / "walk_track87" / "best.yaml"
    doc = yaml.safe_load(best.read_text())
    doc["parameters"]["init.pitch"] += pitch
    best.write_text(yaml.safe_dump(doc, sort_keys=False))
    return tmp_path / "walk_track87"
