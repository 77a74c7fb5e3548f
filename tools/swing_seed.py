"""Write a gait-state seed: stance = a base (pure) parameter file, swing = stance with the
extensors switched off and the flexors / protractors given a constant drive.

    python tools/swing_seed.py BASE.yaml --campaign GAIT_STATE_CAMPAIGN.yaml \
        --off glut_med vasti ... --drive iliopsoas=0.4 biceps=0.5 ... --out SEED.yaml

For ``--off`` muscles the swing C0, KL and KF are 0 (their antagonistic inputs stay as in
stance); for ``--drive NAME=C0`` the swing C0 is set to C0 (KL, KF kept). Every other swing
parameter equals its stance value, so a limb in contact behaves exactly as under the base
controller. ``std`` carries the base spreads (swing copies the stance spread, at least
--min-std). For campaigns with ``controller.gait_state: true`` only (not the study's controller).
"""
from __future__ import annotations

import argparse
import sys

import yaml

from reflexctl.cli import _campaign
from reflexctl.optimize import layout_from_campaign
from reflexctl.reflex import read_parameter_file
from reflexctl.results import atomic_write


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("base")
    p.add_argument("--campaign", required=True)
    p.add_argument("--off", nargs="*", default=[])
    p.add_argument("--drive", nargs="*", default=[], help="muscle=C0")
    p.add_argument("--min-std", type=float, default=0.05)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    layout = layout_from_campaign(_campaign(a.campaign))
    if not layout.gait_state:
        print(f"{a.campaign}: controller.gait_state is not true", file=sys.stderr)
        return 2
    values = read_parameter_file(a.base)
    base_doc = yaml.safe_load(open(a.base, encoding="utf-8"))
    stds = dict(base_doc.get("std", {})) if isinstance(base_doc, dict) else {}
    out, out_std = {}, {}
    for name in layout.names:
        stance = name.replace(".swing.", ".")
        if stance in values:
            out[name] = values[stance]
        out_std[name] = max(float(stds.get(stance, a.min_std)), a.min_std if ".swing." in name else 0.0)
    drives = {}
    for item in a.drive:
        muscle, _, c0 = item.partition("=")
        drives[muscle] = float(c0)
    for muscle in [*a.off, *drives]:
        if f"{muscle}.swing.C0" not in layout.names:
            print(f"{muscle}: not a (symmetric) muscle name of this layout", file=sys.stderr)
            return 2
    for muscle in a.off:
        for kind in ("C0", "KL", "KF"):
            out[f"{muscle}.swing.{kind}"] = 0.0
    for muscle, c0 in drives.items():
        out[f"{muscle}.swing.C0"] = c0
    layout.check_bounds(out, a.out)
    atomic_write(a.out, yaml.safe_dump({"parameters": out, "std": {k: v for k, v in out_std.items() if v > 0}},
                                       sort_keys=False))
    print(f"wrote {a.out}: {len(a.off)} extensors off, {len(drives)} driven in swing")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
