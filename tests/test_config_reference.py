"""The generated configuration reference (docs/configuration.md) is current and complete."""

import subprocess
import sys

from reflexctl.config import Campaign
from reflexctl.config.introspect import section_class
from reflexctl.config.reference import DEFAULT_OUTPUT, main, render


def test_committed_reference_is_current():
    assert DEFAULT_OUTPUT.is_file(), f"{DEFAULT_OUTPUT} is missing: run python -m reflexctl.config.reference"
    assert DEFAULT_OUTPUT.read_text(encoding="utf-8") == render(), (
        f"{DEFAULT_OUTPUT} is stale: run python -m reflexctl.config.reference and commit it")


def test_reference_lists_every_key_under_its_section():
    text = render()

    def walk(cls, path):
        heading = f"## `{path}`" if path else "## Top level"
        assert heading in text
        table = text.split(heading, 1)[1].split("\n## ", 1)[0]
        for name, info in cls.model_fields.items():
            assert f"| `{name}` |" in table, f"{path}.{name}"
            assert info.description, f"{path}.{name} has no description"
            sub = section_class(info)
            if sub is not None:
                walk(sub, f"{path}.{name}" if path else name)

    walk(Campaign, "")
    assert "`(0, 3600] s`" in text and "`[2, 10000]`" in text  # ranges, e.g. duration and population


def test_check_exits_1_on_a_stale_file_and_writes_nothing(tmp_path):
    out = tmp_path / "configuration.md"
    assert main(["--check", "--output", str(out)]) == 1 and not out.exists()
    assert main(["--output", str(out)]) == 0 and out.read_text(encoding="utf-8") == render()
    assert main(["--check", "--output", str(out)]) == 0
    out.write_text(render() + "\nedited\n", encoding="utf-8")
    assert main(["--check", "--output", str(out)]) == 1


def test_module_entry_point_checks_the_committed_file():
    proc = subprocess.run([sys.executable, "-m", "reflexctl.config.reference", "--check"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
