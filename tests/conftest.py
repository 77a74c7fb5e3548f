import os

import pytest


def pytest_collection_modifyitems(config, items):
    if os.environ.get("REFLEXCTL_SLOW") == "1":
        return
    skip = pytest.mark.skip(reason="slow: set REFLEXCTL_SLOW=1 to run")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def tool_refuses():
    """assert_refused(tool, args, field, out=None): tools/<tool>.py with args exits 2 naming field
    on stderr and, when out is given, writes nothing there."""
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    def assert_refused(tool, args, field, out=None):
        proc = subprocess.run([sys.executable, os.path.join(root, "tools", f"{tool}.py"), *map(str, args)],
                              capture_output=True, text=True, timeout=300)
        assert proc.returncode == 2 and field in proc.stderr, proc.stderr
        if out is not None:
            assert not os.path.exists(out)

    return assert_refused
