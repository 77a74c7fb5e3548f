"""Read the horse's data tables (``horse_mjcf/data/*.yaml``).

Every figure in the tables is stored as ``[value, tag, source]`` with tag R (read in the
source), D (derived from read values) or E (estimate). :class:`Tagged` keeps all three so
that tools such as ``python -m horse_mjcf.info`` can say which numbers are estimates.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

DATA_DIR = Path(__file__).parent / "data"
TAGS = {"R": "read", "D": "derived", "E": "estimated"}
FORE_JOINTS = ("sct", "shoulder", "elbow", "wrist")
HIND_JOINTS = ("hip", "knee", "ankle", "mtp")
SIDES = ("l", "r")


class TableError(ValueError):
    """A data table is malformed: names the file, the field and the reason."""

    def __init__(self, file: str, field: str, reason: str):
        super().__init__(f"{file}: {field}: {reason}")
        self.file, self.field, self.reason = file, field, reason


@dataclass(frozen=True)
class Tagged:
    """One figure of a data table with its provenance tag (R/D/E) and source."""

    value: Any
    tag: str
    source: str

    @property
    def estimated(self) -> bool:
        return self.tag == "E"


def _tagged(raw: Any, file: str, field: str) -> Tagged:
    if not (isinstance(raw, list) and len(raw) == 3 and raw[1] in TAGS):
        raise TableError(file, field, f"expected [value, tag (one of {list(TAGS)}), source], got {raw!r}")
    return Tagged(raw[0], raw[1], str(raw[2]))


def _read(name: str) -> dict:
    path = DATA_DIR / name
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    if not isinstance(data, dict):
        raise TableError(name, "<top>", "expected a mapping")
    return data


@dataclass(frozen=True)
class LimbSegment:
    """A limb segment of one side. com: fraction from proximal to distal landmark."""

    name: str
    limb: str  # "fore" or "hind"
    parent: str
    proximal: str
    distal: str
    mass: Tagged  # kg
    com: Tagged  # fraction
    inertia: Tagged  # kg m^2 about y through the COM


@dataclass(frozen=True)
class TrunkPart:
    name: str
    mass: Tagged  # kg
    com: Tagged  # world [x, z] m at stand
    inertia: Tagged  # kg m^2 about y


@dataclass(frozen=True)
class Joint:
    """A limb hinge of one side, at its child segment's proximal landmark."""

    name: str
    child: str
    directions: dict  # motion name -> +1 / -1 (sign of the angle change)
    range_deg: Tagged  # [min, max] relative to stand: joint-limit torque beyond it
    tuning_deg: Tagged  # [min, max] relative to stand: muscle L0 tuning range
    locked_in: tuple

    @property
    def range_rad(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.range_deg.value, dtype=float))

    @property
    def tuning_rad(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.tuning_deg.value, dtype=float))


@dataclass(frozen=True)
class Muscle:
    """A muscle group of one side.

    crosses: joint -> (action, wrap radius m); path: list of (segment, a, b) points
    (see muscles.yaml for their meaning).
    """

    name: str
    members: str
    mass: Tagged  # kg
    fascicle: Tagged  # m
    tuning: str  # proximal | distal | fascicle
    delay: Tagged  # s
    crosses: dict
    path: tuple

    @property
    def tuning_range(self) -> tuple[float, float]:
        return (0.75, 1.25) if self.tuning == "proximal" else (0.5, 1.5)

    @property
    def l0_from_fascicle(self) -> bool:
        """True: L0 is the anatomical fascicle length (optimum at stand), not fitted."""
        return self.tuning == "fascicle"


@dataclass(frozen=True)
class Tables:
    body_mass: Tagged
    lateral_offset: dict  # fore/hind -> Tagged
    landmarks: dict  # name -> Tagged([x, z])
    trunk: dict  # name -> TrunkPart
    segments: dict  # name -> LimbSegment
    joints: dict  # name -> Joint
    joint_params: dict  # limit_stiffness etc. -> Tagged
    muscles: dict  # name -> Muscle
    contacts: dict  # radius, friction, solref -> Tagged; spheres -> {name: Tagged}
    sources: dict

    def landmark(self, name: str) -> np.ndarray:
        return np.asarray(self.landmarks[name].value, dtype=float)


def _segments(data: dict) -> tuple[dict, dict, dict, dict]:
    f = "segments.yaml"
    landmarks = {k: _tagged(v, f, f"landmarks.{k}") for k, v in data["landmarks"].items()}
    trunk = {}
    for name, row in data["trunk"].items():
        trunk[name] = TrunkPart(name, *(_tagged(row[k], f, f"trunk.{name}.{k}") for k in ("mass", "com", "inertia")))
    segs = {}
    for name, row in data["limbs"].items():
        for key in ("proximal", "distal"):
            if row[key] not in landmarks:
                raise TableError(f, f"limbs.{name}.{key}", f"unknown landmark {row[key]!r}")
        segs[name] = LimbSegment(
            name, row["limb"], row["parent"], row["proximal"], row["distal"],
            *(_tagged(row[k], f, f"limbs.{name}.{k}") for k in ("mass", "com", "inertia")),
        )
    lateral = {k: _tagged(v, f, f"lateral_offset.{k}") for k, v in data["lateral_offset"].items()}
    return landmarks, trunk, segs, lateral


def _joints(data: dict, segments: dict) -> tuple[dict, dict]:
    f = "joints.yaml"
    joints = {}
    for name, row in data["joints"].items():
        if row["child"] not in segments:
            raise TableError(f, f"joints.{name}.child", f"unknown segment {row['child']!r}")
        joints[name] = Joint(name, row["child"], dict(row["directions"]),
                             _tagged(row["range"], f, f"joints.{name}.range"),
                             _tagged(row["tuning"], f, f"joints.{name}.tuning"), tuple(row["locked_in"]))
    params = {k: _tagged(v, f, k) for k, v in data.items() if k != "joints"}
    return joints, params


def _muscles(data: dict, segments: dict, joints: dict) -> dict:
    f = "muscles.yaml"
    muscles = {}
    for name, row in data["muscles"].items():
        crosses = {}
        for jname, (action, radius) in row["crosses"].items():
            if jname not in joints:
                raise TableError(f, f"muscles.{name}.crosses.{jname}", "unknown joint")
            if action not in joints[jname].directions:
                raise TableError(f, f"muscles.{name}.crosses.{jname}",
                                 f"action {action!r} not one of {list(joints[jname].directions)}")
            crosses[jname] = (action, float(radius))
        path = []
        for i, (seg, a, b) in enumerate(row["path"]):
            if seg != "torso" and seg not in segments:
                raise TableError(f, f"muscles.{name}.path[{i}]", f"unknown segment {seg!r}")
            path.append((seg, float(a), float(b)))
        if row["tuning"] not in ("proximal", "distal", "fascicle"):
            raise TableError(f, f"muscles.{name}.tuning", "must be proximal, distal or fascicle")
        muscles[name] = Muscle(
            name, str(row["members"]), _tagged(row["mass"], f, f"muscles.{name}.mass"),
            _tagged(row["fascicle"], f, f"muscles.{name}.fascicle"), row["tuning"],
            _tagged(row["delay"], f, f"muscles.{name}.delay"), crosses, tuple(path),
        )
    return muscles


@functools.lru_cache(maxsize=1)
def load_tables() -> Tables:
    """Parse and check all data tables (cached; the tables are read-only)."""
    seg_data = _read("segments.yaml")
    landmarks, trunk, segments, lateral = _segments(seg_data)
    joints, joint_params = _joints(_read("joints.yaml"), segments)
    muscles = _muscles(_read("muscles.yaml"), segments, joints)
    cdata = _read("contacts.yaml")
    contacts = {k: _tagged(cdata[k], "contacts.yaml", k) for k in ("radius", "friction", "solref")}
    contacts["spheres"] = {k: _tagged(v, "contacts.yaml", f"spheres.{k}") for k, v in cdata["spheres"].items()}
    return Tables(
        body_mass=_tagged(seg_data["body_mass"], "segments.yaml", "body_mass"),
        lateral_offset=lateral, landmarks=landmarks, trunk=trunk, segments=segments,
        joints=joints, joint_params=joint_params, muscles=muscles, contacts=contacts,
        sources=_read("sources.yaml"),
    )
