"""Turn a symmetric controller's parameter file into an asymmetric one (left and right gains).

    python tools/split_sides.py PARAMS CAMPAIGN OUT

Every gain of the symmetric file (one value for both sides, e.g. ``glut_med.KL`` or
``iliopsoas-glut_med.KL``) is copied to the left and right parameters of the layout with
``controller.symmetric: false`` (``l_glut_med.KL``, ``r_glut_med.KL``, ``l_iliopsoas-l_glut_med.KL``,
...); ``init.*`` parameters are copied as they are. The sections ``parameters``, ``mean`` and
``std`` are converted where present, so the file serves as a ``controller.init_file`` with
``init_use: best`` or ``mean``. CAMPAIGN supplies the model and the layout options (its
``symmetric`` value is ignored). The split controller drives the model exactly as the
symmetric one did; only its search space doubles, and the left-right mirror state stops
being invariant under it.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import yaml  # noqa: E402

from reflexctl.config import load_campaign  # noqa: E402
from reflexctl.optimize import layout_from_campaign  # noqa: E402
from reflexctl.reflex import symmetric_parameter_name  # noqa: E402
from reflexctl.results import write_yaml  # noqa: E402

SECTIONS = ("parameters", "mean", "std")


def split(doc: dict, sym_names: list[str], asym_names: list[str], source: str) -> dict:
    """Asymmetric sections from a symmetric parameter document; raises ValueError naming the
    file and field when a section is not a mapping or lacks a parameter."""
    known = set(sym_names)
    out = {}
    for section in SECTIONS:
        values = doc.get(section)
        if values is None:
            continue
        if not isinstance(values, dict):
            raise ValueError(f"{source}: {section}: must be a mapping of parameter names to numbers")
        extra = sorted(set(values) - known)
        if extra and section == "parameters":
            raise ValueError(f"{source}: parameters.{extra[0]}: not a parameter of the symmetric layout "
                             f"({len(extra)} such); is the file already asymmetric?")
        converted = {}
        for name in asym_names:
            sym = symmetric_parameter_name(name)
            if sym not in values:
                raise ValueError(f"{source}: {section}.{sym}: missing (needed for {name})")
            converted[name] = float(values[sym])
        out[section] = converted
    if "parameters" not in out:
        raise ValueError(f"{source}: parameters: missing")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", type=Path)
    ap.add_argument("campaign", type=Path)
    ap.add_argument("out", type=Path)
    a = ap.parse_args(argv)
    campaign = load_campaign(a.campaign)
    sym = layout_from_campaign(campaign.with_value("controller.symmetric", True))
    asym = layout_from_campaign(campaign.with_value("controller.symmetric", False))
    doc = yaml.safe_load(a.params.read_text(encoding="utf-8"))
    if not isinstance(doc, dict):
        raise SystemExit(f"{a.params}: must be a mapping with a 'parameters' section")
    try:
        out = split(doc, sym.names, asym.names, str(a.params))
    except ValueError as exc:
        raise SystemExit(str(exc)) from None
    write_yaml(a.out, out)
    print(f"{a.out}: {len(asym.names)} parameters from {len(sym.names)} ({a.params})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
