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
