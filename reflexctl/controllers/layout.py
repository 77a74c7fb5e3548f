"""The controller's parameter vector: names, defaults, bounds, parameter and state files.

A ``ReflexLayout`` maps an (N, P) parameter array to what the controllers read: the reflex
gains of the study's law (``controllers.reflex``), the add-ons' parameters (feedforward
pattern, gait-state swing gains) and the initial-state offsets. Parameters have names, so a
parameter file is readable, diffable and can seed another campaign whose layout grew.

Pathways of the study's law (van Bijlert et al. 2024):

- monosynaptic (j = i) for every muscle: KL >= 0 (always excitatory), KF either sign;
- antagonistic (i != j, same side) for every ordered pair with opposite moment-arm signs
  on a joint both cross, at 'stand': KL <= 0 (always inhibitory), KF either sign.

Optional length offset (``length_offset``): "free" uses KL (L - L0ref), "rectified" uses
KL max(0, L - L0ref) with one L0ref per length pathway, as SCONE's MuscleReflex allows
(L0ref in [0, 2]; C0, the excitation at L = L0ref, then in [-2, 2]).

Parameter names: ``<muscle>.C0``, ``<muscle>.KL``, ``<muscle>.KF``,
``<target>-<source>.KL`` / ``.KF`` (and ``.L0`` with a length offset); the gait-state add-on's
``<muscle>.swing.C0`` / ``.KL`` / ``.KF``; the feedforward add-on's ``ff.frequency`` (Hz) and
``<muscle>.ff.a<k>`` / ``.ff.b<k>``. With ``symmetric=True`` (default) left and right share one
parameter and names drop the ``l_``/``r_`` prefix. Initial-state parameters (``init.*``):
forward speed (m/s), root pitch (rad) and joint-angle offsets from 'stand' (rad, one per joint
and side), optionally joint angular velocities (``init.<joint>.vel``, rad/s) and the trunk's
height, vertical speed and pitch rate (``init.height`` m, ``init.vertical_speed`` m/s,
``init.pitch_rate`` rad/s) and the muscles' activations (``init.<muscle>.act``, per side).

Shapes: N = population, P = parameters, M = muscles.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import yaml

from horse_mjcf import LIMB_ORDER
from horse_mjcf.info import moment_arms, stand_data
from .reflex import ReflexGains

LENGTH_OFFSETS = ("none", "free", "rectified")


class ParameterFileError(ValueError):
    """A parameter or state file is unreadable or malformed: names the file, and for each
    problem the field and the reason (every problem found, one a line)."""

    def __init__(self, file: str, field: str, reason: str, *more: tuple[str, str]):
        self.file, self.field, self.reason = str(file), field, reason
        self.problems = [(field, reason), *more]
        super().__init__("\n".join(f"{file}: {f}: {r}" for f, r in self.problems))


@dataclass(frozen=True)
class ParamSpec:
    """Default distribution and bounds of one named parameter."""

    name: str
    mean: float
    std: float
    lower: float
    upper: float


@dataclass
class InitialState:
    """Per-simulation initial-state offsets: speed (N,) m/s, pitch (N,) rad, joints (N, J) rad,
    joint velocities (N, J) rad/s (zeros unless the layout optimises them), the trunk's height (N,) m,
    vertical speed (N,) m/s and pitch rate (N,) rad/s (the campaign's fixed values unless optimised)."""

    forward_speed: np.ndarray
    pitch: np.ndarray
    joint_offsets: np.ndarray
    joint_names: tuple
    joint_velocities: np.ndarray | None = None
    height: np.ndarray | None = None  # (N,) m, trunk
    vertical_speed: np.ndarray | None = None  # (N,) m/s, trunk
    pitch_rate: np.ndarray | None = None  # (N,) rad/s, trunk


def side_free(muscle: str) -> str:
    """A muscle's name without its side prefix (``l_glut_med`` -> ``glut_med``): the name a
    symmetric layout gives the gains it shares between sides."""
    return muscle[2:] if muscle[:2] in ("l_", "r_") else muscle


def symmetric_parameter_name(name: str) -> str:
    """The symmetric layout's parameter that an asymmetric one shares its value with
    (``l_iliopsoas-l_glut_med.KL`` -> ``iliopsoas-glut_med.KL``); ``init.*`` unchanged."""
    if name.startswith("init."):
        return name
    base, _, rest = name.partition(".")
    return "-".join(side_free(m) for m in base.split("-")) + "." + rest


@dataclass
class ReflexLayout:
    """Maps (N, P) parameter arrays to controller gains and initial states, by name."""

    muscle_names: tuple  # (M,) actuator names
    pathways: tuple  # ((target, source), ...) antagonistic, actuator indices
    params: tuple  # (ParamSpec, ...) in vector order
    symmetric: bool = True
    length_offset: str = "none"
    init_joints: tuple = ()
    init_velocities: bool = False
    gait_state: bool = False
    feedforward_harmonics: int = 0
    feedforward_scale: float = 1.0  # multiplies the pattern; 0 gives exactly the pure controller
    muscle_limb: tuple = ()  # (M,) limb index (LIMB_ORDER) of each muscle
    fixed_init: dict = field(default_factory=dict)  # init.* name -> value used when it is not a parameter
    init_trunk_state: bool = False  # init.height, init.vertical_speed and init.pitch_rate are parameters
    init_activations: bool = False  # init.<muscle>.act are parameters
    _index: dict = field(default_factory=dict, repr=False)
    _slots: dict = field(default_factory=dict, repr=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_model(cls, model: mujoco.MjModel, *, symmetric: bool = True, antagonistic: bool = True,
                   length_offset: str = "none", optimize_initial_state: bool = True,
                   forward_speed: float = 0.0, pitch: float = 0.0,
                   joint_offsets: dict | None = None, optimize_initial_velocities: bool = False,
                   joint_velocities: dict | None = None, gait_state: bool = False,
                   feedforward_harmonics: int = 0, feedforward_scale: float = 1.0,
                   optimize_initial_trunk_state: bool = False, height: float = 0.0,
                   vertical_speed: float = 0.0, pitch_rate: float = 0.0,
                   optimize_initial_activations: bool = False, activations: dict | None = None) -> "ReflexLayout":
        """The layout of a model's muscles; options as the campaign's controller section."""
        if length_offset not in LENGTH_OFFSETS:
            raise ValueError(f"length_offset must be one of {LENGTH_OFFSETS}, got {length_offset!r}")
        muscles = tuple(model.actuator(i).name for i in range(model.nu))
        pathways = antagonistic_pairs(model) if antagonistic else ()
        limb_joints = tuple(model.joint(j).name for j in range(model.njnt) if not model.joint(j).name.startswith("root_"))
        if int(feedforward_harmonics) != feedforward_harmonics or feedforward_harmonics < 0:
            raise ValueError(f"feedforward_harmonics must be a whole number >= 0, got {feedforward_harmonics!r}")
        if not feedforward_scale >= 0:
            raise ValueError(f"feedforward_scale must be >= 0, got {feedforward_scale!r}")
        if optimize_initial_velocities and not optimize_initial_state:
            raise ValueError("optimize_initial_velocities needs optimize_initial_state")
        if optimize_initial_activations and not optimize_initial_state:
            raise ValueError("optimize_initial_activations needs optimize_initial_state")
        if optimize_initial_trunk_state and not optimize_initial_velocities:
            raise ValueError("optimize_initial_trunk_state needs optimize_initial_velocities")
        # without optimize_initial_state the campaign's speed, pitch and joint offsets still
        # set the start: they are held fixed instead of becoming init.* parameters
        fixed = {} if optimize_initial_state else {
            "init.forward_speed": float(forward_speed), "init.pitch": float(pitch),
            **{f"init.{j}": float(v) for j, v in (joint_offsets or {}).items()}}
        if not optimize_initial_trunk_state:
            fixed.update({"init.height": float(height), "init.vertical_speed": float(vertical_speed),
                          "init.pitch_rate": float(pitch_rate)})
        layout = cls(muscles, pathways, (), symmetric, length_offset,
                     limb_joints if optimize_initial_state else tuple(j for j in limb_joints if f"init.{j}" in fixed),
                     optimize_initial_velocities, gait_state, int(feedforward_harmonics), float(feedforward_scale),
                     muscle_limbs(model), fixed)
        layout.init_trunk_state = bool(optimize_initial_trunk_state)
        layout.init_activations = bool(optimize_initial_activations)
        layout.params = tuple(layout._build_specs(optimize_initial_state, forward_speed, pitch, joint_offsets or {},
                                                  joint_velocities or {},
                                                  (float(height), float(vertical_speed), float(pitch_rate)),
                                                  activations or {}))
        layout._finish()
        return layout

    def _pname(self, muscle: str) -> str:
        return side_free(muscle) if self.symmetric else muscle

    def _build_specs(self, with_init: bool, speed: float, pitch: float, offsets: dict, velocities: dict,
                     trunk: tuple[float, float, float] = (0.0, 0.0, 0.0), activations: dict | None = None):
        seen = set()

        def add(name, mean, std, lo, hi):
            if name not in seen:
                seen.add(name)
                specs.append(ParamSpec(name, mean, std, lo, hi))

        specs: list[ParamSpec] = []
        offset = self.length_offset != "none"
        # with a length offset C0 is the excitation at L = L0ref, which may lie below 0 or above 1
        c0_lo, c0_hi = (-2.0, 2.0) if offset else (0.0, 1.0)
        for m in self.muscle_names:
            p = self._pname(m)
            add(f"{p}.C0", 0.05, 0.05, c0_lo, c0_hi)
            add(f"{p}.KL", 0.1, 0.1, 0.0, 5.0)
            add(f"{p}.KF", 0.0, 0.1, -5.0, 5.0)
            if offset:
                add(f"{p}.L0", 1.0, 0.05, 0.0, 2.0)
        if self.gait_state:
            for m in self.muscle_names:
                p = self._pname(m)
                add(f"{p}.swing.C0", 0.05, 0.05, 0.0, 1.0)
                add(f"{p}.swing.KL", 0.1, 0.1, 0.0, 5.0)
                add(f"{p}.swing.KF", 0.0, 0.1, -5.0, 5.0)
        if self.feedforward_harmonics:
            add("ff.frequency", 0.9, 0.1, 0.3, 3.0)  # Hz: a horse's walk strides at ~0.8-1 Hz
            for m in self.muscle_names:
                for k in range(1, self.feedforward_harmonics + 1):
                    add(f"{self._pname(m)}.ff.a{k}", 0.0, 0.1, -1.0, 1.0)
                    add(f"{self._pname(m)}.ff.b{k}", 0.0, 0.1, -1.0, 1.0)
        for t, s in self.pathways:
            name = f"{self._pname(self.muscle_names[t])}-{self._pname(self.muscle_names[s])}"
            add(f"{name}.KL", -0.01, 0.05, -5.0, 0.0)
            add(f"{name}.KF", 0.0, 0.05, -5.0, 5.0)
            if offset:
                add(f"{name}.L0", 1.0, 0.05, 0.0, 2.0)
        if with_init:
            add("init.forward_speed", speed, max(0.1, 0.1 * abs(speed)), min(0.0, speed), max(5.0, speed + 1.0))
            add("init.pitch", pitch, 0.02, pitch - 0.3, pitch + 0.3)
            for j in self.init_joints:
                off = float(offsets.get(j, 0.0))
                add(f"init.{j}", off, 0.15, off - 0.5, off + 0.5)  # rad: room for limbs in different phases
            if self.init_velocities:
                for j in self.init_joints:
                    vel = float(velocities.get(j, 0.0))
                    add(f"init.{j}.vel", vel, 0.5, vel - 5.0, vel + 5.0)  # rad/s
            if self.init_trunk_state:
                add("init.height", trunk[0], 0.005, trunk[0] - 0.1, trunk[0] + 0.1)  # m
                add("init.vertical_speed", trunk[1], 0.05, trunk[1] - 1.0, trunk[1] + 1.0)  # m/s
                add("init.pitch_rate", trunk[2], 0.1, trunk[2] - 2.0, trunk[2] + 2.0)  # rad/s
            if self.init_activations:
                for m in self.muscle_names:  # per side: in mid-gait left and right differ
                    add(f"init.{m}.act", float((activations or {}).get(m, 0.05)), 0.05, 0.0, 1.0)
        return specs

    def _finish(self) -> None:
        self._index = {p.name: k for k, p in enumerate(self.params)}
        M = len(self.muscle_names)
        idx = {}
        for i, m in enumerate(self.muscle_names):
            p = self._pname(m)
            idx[("C0", i, i)] = self._index[f"{p}.C0"]
            idx[("KL", i, i)] = self._index[f"{p}.KL"]
            idx[("KF", i, i)] = self._index[f"{p}.KF"]
            if self.length_offset != "none":
                idx[("L0", i, i)] = self._index[f"{p}.L0"]
        for t, s in self.pathways:
            name = f"{self._pname(self.muscle_names[t])}-{self._pname(self.muscle_names[s])}"
            for kind in ("KL", "KF") + (("L0",) if self.length_offset != "none" else ()):
                idx[(kind, t, s)] = self._index[f"{name}.{kind}"]
        swing = dict(idx)
        if self.gait_state:
            for i, m in enumerate(self.muscle_names):
                for kind in ("C0", "KL", "KF"):
                    swing[(kind, i, i)] = self._index[f"{self._pname(m)}.swing.{kind}"]
        self._slots = self._slot_arrays(idx)
        self._slots_swing = self._slot_arrays(swing)
        self._M = M

    @staticmethod
    def _slot_arrays(idx: dict) -> dict:
        slots = {}
        for kind in ("C0", "KL", "KF", "L0"):
            keys = [k for k in idx if k[0] == kind]
            if keys:
                slots[kind] = (np.array([k[1] for k in keys]), np.array([k[2] for k in keys]),
                               np.array([idx[k] for k in keys]))
        return slots

    def gain_slots(self) -> dict:
        """kind ("C0", "KL", "KF", "L0") -> (targets, sources, parameter indices), each (S,):
        where each parameter enters the stance-phase gain arrays (C0 has source = target)."""
        return {k: tuple(a.copy() for a in v) for k, v in self._slots.items()}

    # ------------------------------------------------------------------ vectors
    @property
    def names(self) -> list[str]:
        return [p.name for p in self.params]

    @property
    def size(self) -> int:
        return len(self.params)

    def index(self, name: str) -> int:
        return self._index[name]

    def mean(self) -> np.ndarray:
        return np.array([p.mean for p in self.params])

    def std(self) -> np.ndarray:
        return np.array([p.std for p in self.params])

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array([p.lower for p in self.params]), np.array([p.upper for p in self.params])

    def select(self, patterns) -> np.ndarray:
        """Boolean (P,) mask: names matching any glob pattern and no ``!``-prefixed one.

        Example: ``["*", "!*-*"]`` selects everything but the antagonistic pathways.
        """
        inc = [p for p in patterns if not p.startswith("!")]
        exc = [p[1:] for p in patterns if p.startswith("!")]
        return np.array([any(fnmatch.fnmatchcase(n, p) for p in inc) and not any(fnmatch.fnmatchcase(n, p) for p in exc)
                         for n in self.names])

    def gains(self, params: np.ndarray, phase: str = "stance") -> ReflexGains:
        """(N, P) parameters -> ReflexGains with (N, M) and (N, M, M) arrays.

        phase "swing" takes the ``.swing.`` monosynaptic parameters of a gait-state layout
        (the same gains as "stance" otherwise).
        """
        x = np.atleast_2d(np.asarray(params, dtype=float))
        if x.shape[1] != self.size:
            raise ValueError(f"expected (N, {self.size}) parameters, got {x.shape}")
        if phase not in ("stance", "swing"):
            raise ValueError(f"phase must be 'stance' or 'swing', got {phase!r}")
        slots = self._slots if phase == "stance" else self._slots_swing
        n, M = x.shape[0], self._M
        t, s, k = slots["C0"]
        c0 = np.zeros((n, M))
        c0[:, t] = x[:, k]
        mats = {}
        for kind in ("KL", "KF", "L0"):
            if kind not in slots:
                continue
            a = np.zeros((n, M, M)) if kind != "L0" else np.ones((n, M, M))
            t, s, k = slots[kind]
            a[:, t, s] = x[:, k]
            mats[kind] = a
        return ReflexGains(c0, mats["KF"], mats["KL"], mats.get("L0"), self.length_offset == "rectified")

    def pattern_coefficients(self, params: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The feedforward add-on's (N, M, K) cosine and sine coefficients a, b of harmonics 1..K."""
        x = np.atleast_2d(np.asarray(params, dtype=float))
        K = self.feedforward_harmonics
        idx = lambda c, k: [self._index[f"{self._pname(m)}.ff.{c}{k}"] for m in self.muscle_names]  # noqa: E731
        a = np.stack([x[:, idx("a", k)] for k in range(1, K + 1)], axis=2)
        b = np.stack([x[:, idx("b", k)] for k in range(1, K + 1)], axis=2)
        return a, b

    def initial_state(self, params: np.ndarray) -> InitialState:
        """The (N, P) rows' initial-state offsets (fixed values where init.* are not parameters)."""
        x = np.atleast_2d(np.asarray(params, dtype=float))
        n = x.shape[0]

        def col(name):
            return x[:, self._index[name]] if name in self._index else np.full(n, self.fixed_init.get(name, 0.0))

        joints = np.stack([col(f"init.{j}") for j in self.init_joints], axis=1) if self.init_joints else np.zeros((n, 0))
        vels = (np.stack([col(f"init.{j}.vel") for j in self.init_joints], axis=1) if self.init_joints
                else np.zeros((n, 0)))
        return InitialState(col("init.forward_speed"), col("init.pitch"), joints, self.init_joints, vels,
                            col("init.height"), col("init.vertical_speed"), col("init.pitch_rate"))

    def initial_activations(self, params: np.ndarray) -> np.ndarray | None:
        """(N, M) the rows' activations at the start (init.<muscle>.act), None unless optimised."""
        if not self.init_activations:
            return None
        x = np.atleast_2d(np.asarray(params, dtype=float))
        return x[:, [self._index[f"init.{m}.act"] for m in self.muscle_names]]

    # ------------------------------------------------------------------ files
    def to_dict(self, vector: np.ndarray) -> dict:
        return {name: float(v) for name, v in zip(self.names, np.asarray(vector, dtype=float))}

    def from_dict(self, values: dict, *, base: np.ndarray | None = None) -> tuple[np.ndarray, list, list]:
        """Vector from name -> value; returns (vector, names filled from defaults, unused names)."""
        vec = self.mean() if base is None else np.array(base, dtype=float)
        missing = [n for n in self.names if n not in values]
        unused = [n for n in values if n not in self._index]
        for n, v in values.items():
            if n in self._index:
                vec[self._index[n]] = float(v)
        return vec, missing, unused

    def check_bounds(self, values: dict, file: str | Path, *, unknown_ok: bool = True) -> None:
        """Raise ParameterFileError listing every value outside its parameter's bounds and, unless
        ``unknown_ok``, every name this layout does not have (a misspelling, or another layout's)."""
        problems = []
        for name, v in values.items():
            if name in self._index:
                p = self.params[self._index[name]]
                if not p.lower <= v <= p.upper:
                    problems.append((f"parameters.{name}", f"{v!r} outside its bounds [{p.lower}, {p.upper}]"))
            elif not unknown_ok:
                import difflib  # noqa: PLC0415

                close = difflib.get_close_matches(name, self.names, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                problems.append((f"parameters.{name}", f"not a parameter of this controller layout{hint} "
                                                       "(--ignore-unknown-parameters ignores such names)"))
        if problems:
            raise ParameterFileError(file, problems[0][0], problems[0][1], *problems[1:])

    def write_file(self, path: str | Path, vector: np.ndarray, extra: dict | None = None) -> Path:
        """YAML parameter file (name -> value, under 'parameters'), written atomically."""
        from ..results import atomic_write  # noqa: PLC0415

        doc = {"parameters": self.to_dict(vector)}
        if extra:
            doc.update(extra)
        return atomic_write(path, yaml.safe_dump(doc, sort_keys=False))

    def read_file(self, path: str | Path, *, base: np.ndarray | None = None) -> tuple[np.ndarray, list, list]:
        return self.from_dict(read_parameter_file(path), base=base)

    def pathway_mask(self) -> np.ndarray:
        """(M, M) bool [target, source]: monosynaptic and antagonistic pathways."""
        mask = np.eye(len(self.muscle_names), dtype=bool)
        for t, s in self.pathways:
            mask[t, s] = True
        return mask

    # ------------------------------------------------------------------ control law
    def clip(self, params: np.ndarray) -> np.ndarray:
        lo, hi = self.bounds()
        return np.clip(params, lo, hi)


def _load_yaml(path: Path):
    """The YAML document of path, numbers read as in campaign files (``2e0`` is a float, a repeated
    key is an error); ParameterFileError if missing or not YAML."""
    from ..config import ConfigError  # noqa: PLC0415  (the campaign files' YAML reader)
    from ..config.yaml_loader import parse_yaml  # noqa: PLC0415

    try:
        return parse_yaml(path.read_text(encoding="utf-8"), str(path))
    except FileNotFoundError:
        raise ParameterFileError(path, "<file>", "file not found") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ParameterFileError(path, "<file>", f"cannot read: {err}") from None
    except ConfigError as err:
        raise ParameterFileError(path, err.errors[0][0], err.errors[0][1], *err.errors[1:]) from None


def read_state_file(path: str | Path, model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(qpos (nq,), qvel (nv,), act (M,) or None) from a state YAML: ``qpos`` and ``qvel`` mappings
    joint name -> rad or m (rad/s, m/s), every 1-DoF joint of the model named in both, and
    optionally ``act``: muscle (actuator) name -> activation in [0, 1], every muscle named
    (``reflexctl save-state`` writes all three). Without ``act`` a rollout's activations start from the
    controller's own excitation, which a state taken in mid-gait does not match. Raises
    ParameterFileError naming the file, the field and the reason."""
    path = Path(path)
    doc = _load_yaml(path)
    if not isinstance(doc, dict):
        raise ParameterFileError(path, "<file>", "expected a mapping with 'qpos' and 'qvel'")
    joints = [model.joint(j).name for j in range(model.njnt)]
    muscles = [model.actuator(i).name for i in range(model.nu)]
    out = []
    for key, adr, names in (("qpos", model.jnt_qposadr, joints), ("qvel", model.jnt_dofadr, joints),
                            ("act", np.arange(model.nu), muscles)):
        section = doc.get(key)
        if key == "act" and section is None:
            out.append(None)
            continue
        what = "muscle" if key == "act" else "joint"
        if not isinstance(section, dict):
            raise ParameterFileError(path, key, f"expected a mapping of {what} name -> number")
        missing = [j for j in names if j not in section]
        if missing:
            raise ParameterFileError(path, key, f"missing {what}s of this model: {', '.join(missing)}")
        unknown = [j for j in section if j not in names]
        if unknown:
            raise ParameterFileError(path, f"{key}.{unknown[0]}", f"not a {what} of this model")
        vec = np.zeros({"qpos": model.nq, "qvel": model.nv, "act": model.nu}[key])
        for j, name in enumerate(names):
            v = section[name]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
                raise ParameterFileError(path, f"{key}.{name}", f"expected a finite number, got {v!r}")
            if key == "act" and not 0.0 <= v <= 1.0:
                raise ParameterFileError(path, f"{key}.{name}", f"an activation must be in [0, 1], got {v!r}")
            vec[adr[j]] = float(v)
        out.append(vec)
    return out[0], out[1], out[2]


def read_parameter_file(path: str | Path, column: str = "value") -> dict:
    """name -> float from a parameter YAML: a flat mapping, or one under 'parameters'.

    Entries may be numbers or mappings with 'value' / 'mean' / 'std' (column picks one).
    """
    path = Path(path)
    doc = _load_yaml(path)
    if isinstance(doc, dict) and "parameters" in doc:
        doc = doc["parameters"]
    if not isinstance(doc, dict) or not doc:
        raise ParameterFileError(path, "parameters", "expected a non-empty mapping of name -> value")
    out, problems = {}, []
    for name, v in doc.items():
        if isinstance(v, dict):
            if column not in v:
                problems.append((f"parameters.{name}", f"has no {column!r} entry"))
                continue
            v = v[column]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
            problems.append((f"parameters.{name}", f"expected a finite number, got {v!r}"))
            continue
        out[str(name)] = float(v)
    if problems:
        raise ParameterFileError(path, problems[0][0], problems[0][1], *problems[1:])
    return out


_FORE_JOINTS = ("sct", "shoulder", "elbow", "wrist", "mcp")


def muscle_limbs(model: mujoco.MjModel, min_arm: float = 1e-3) -> tuple:
    """(M,) index into LIMB_ORDER of the limb each muscle acts on (from the joints it crosses at 'stand')."""
    arms = moment_arms(model, stand_data(model))
    out = []
    for i in range(model.nu):
        joints = {model.joint(j).name for j in range(model.njnt) if not model.joint(j).name.startswith("root_")
                  and abs(arms[i, model.jnt_dofadr[j]]) > min_arm}
        if not joints:
            raise ValueError(f"muscle {model.actuator(i).name!r} crosses no limb joint")
        sides = {j[0] for j in joints}
        fore = {j.split("_", 1)[1] in _FORE_JOINTS for j in joints}
        if len(sides) != 1 or len(fore) != 1:
            raise ValueError(f"muscle {model.actuator(i).name!r} crosses joints of several limbs: {sorted(joints)}")
        side, is_fore = sides.pop(), fore.pop()
        out.append(LIMB_ORDER.index(side.upper() + ("F" if is_fore else "H")))
    return tuple(out)


def antagonistic_pairs(model: mujoco.MjModel, min_arm: float = 1e-3) -> tuple:
    """Ordered (target, source) actuator pairs, same side, opposite moment-arm signs at 'stand'."""
    d = stand_data(model)
    arms = moment_arms(model, d)
    limb_dofs = [model.jnt_dofadr[j] for j in range(model.njnt) if not model.joint(j).name.startswith("root_")]
    sign = np.where(np.abs(arms[:, limb_dofs]) > min_arm, np.sign(arms[:, limb_dofs]), 0)
    names = [model.actuator(i).name for i in range(model.nu)]
    pairs = []
    for t in range(model.nu):
        for s in range(model.nu):
            if t != s and names[t][:2] == names[s][:2] and np.any(sign[t] * sign[s] < 0):
                pairs.append((t, s))
    return tuple(pairs)




def layout_from_campaign(campaign, model: mujoco.MjModel | None = None) -> ReflexLayout:
    """The layout of a campaign's controller section (and its initial-state section, whose
    speed, pitch and joint offsets are the init.* parameters' means or fixed values)."""
    import horse_mjcf  # noqa: PLC0415  (only to load the variant when no model is given)

    c = campaign.controller
    init = campaign.simulation.initial_state
    model = model if model is not None else horse_mjcf.load(campaign.model.variant)
    return ReflexLayout.from_model(model, symmetric=c.symmetric, antagonistic=c.antagonistic,
                                   length_offset=c.length_offset, optimize_initial_state=c.optimize_initial_state,
                                   forward_speed=init.forward_speed, pitch=init.pitch,
                                   joint_offsets=dict(init.joint_offsets),
                                   optimize_initial_velocities=c.optimize_initial_velocities,
                                   joint_velocities=dict(init.joint_velocities), gait_state=c.gait_state,
                                   feedforward_harmonics=c.feedforward_harmonics,
                                   feedforward_scale=c.feedforward_scale,
                                   optimize_initial_trunk_state=c.optimize_initial_trunk_state,
                                   height=init.height, vertical_speed=init.vertical_speed,
                                   pitch_rate=init.pitch_rate,
                                   optimize_initial_activations=c.optimize_initial_activations,
                                   activations=dict(init.activations))
