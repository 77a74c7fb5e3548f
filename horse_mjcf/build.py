"""Generate the MJCF horse from the data tables with ``mujoco.MjSpec``.

``python -m horse_mjcf.build`` rewrites ``horse_mjcf/models/horse_<variant>.xml`` for all
variants. Never edit those files by hand: change the tables or this generator.

Frame: z up, x forward, y to the horse's left; every hinge turns about +y. All bodies are
aligned with the world in the 'stand' pose, each with its origin at its proximal joint
(the torso's at the trunk COM), so joint angle 0 is the standing posture.
"""

from __future__ import annotations

import functools
import math
import sys
from pathlib import Path

import mujoco
import numpy as np

from . import muscle_params as mp
from .variants import LIMB_ORDER, MODELS_DIR, VARIANTS, check_variant  # noqa: F401
from .tables import FORE_JOINTS, HIND_JOINTS, SIDES, TableError, Tables, load_tables

TIMESTEP = 0.001  # s, default simulation step (reflexctl may change it)
STAND_PENETRATION = 0.002  # m, hooves pressed this far into the floor in the 'stand' keyframe
LENGTHRANGE_PAD = 0.01  # fraction of the swept span added on each side of the length range
LIMB_CHAINS = {
    "fore": ("scapula", "humerus", "forearm", "fore_cannon", "fore_pastern", "fore_hoof"),
    "hind": ("thigh", "crus", "metatarsus", "hind_pastern", "hind_hoof"),
}
HOOF_OF = {"fore": "fore_hoof", "hind": "hind_hoof"}
LIMB_LABEL = {("l", "hind"): "LH", ("l", "fore"): "LF", ("r", "fore"): "RF", ("r", "hind"): "RH"}
VISUAL_RADIUS = {"scapula": 0.05, "humerus": 0.05, "forearm": 0.04, "fore_cannon": 0.025,
                 "fore_pastern": 0.025, "thigh": 0.07, "crus": 0.045, "metatarsus": 0.025,
                 "hind_pastern": 0.025}
_Y = np.array([0.0, 1.0, 0.0])
_Y_AXIS_QUAT = [math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0]  # cylinder z -> y


def _xz(p2: np.ndarray, y: float = 0.0) -> np.ndarray:
    return np.array([p2[0], y, p2[1]], dtype=float)


class _Geometry:
    """World positions at stand of landmarks, body origins and table points."""

    def __init__(self, t: Tables):
        self.t = t
        self.torso_origin = np.asarray(t.trunk["torso"].com.value, dtype=float)

    def limb_of(self, seg: str) -> str:
        return self.t.segments[seg].limb

    def origin(self, seg: str) -> np.ndarray:
        if seg == "torso":
            return self.torso_origin
        return self.t.landmark(self.t.segments[seg].proximal)

    def axis(self, seg: str) -> tuple[np.ndarray, np.ndarray, float]:
        """Unit axis proximal->distal, cranial perpendicular, and length of a limb segment."""
        s = self.t.segments[seg]
        d = self.t.landmark(s.distal) - self.t.landmark(s.proximal)
        length = float(np.linalg.norm(d))
        u = d / length
        return u, np.array([-u[1], u[0]]), length

    def point(self, seg: str, a: float, b: float) -> np.ndarray:
        """World [x, z] of a table point (see muscles.yaml)."""
        if seg == "torso":
            return np.array([a, b])
        u, perp, length = self.axis(seg)
        return self.origin(seg) + a * length * u + b * perp


def _parent_segment(t: Tables, seg: str) -> str:
    return t.segments[seg].parent


def _joint_of_child(t: Tables) -> dict:
    return {j.child: j for j in t.joints.values()}


def joints_between(t: Tables, proximal_seg: str, distal_seg: str) -> list[str]:
    """Table joints crossed going from proximal_seg down the chain to distal_seg."""
    by_child = _joint_of_child(t)
    crossed, seg = [], distal_seg
    while seg != proximal_seg:
        if seg == "torso":
            raise ValueError(f"{distal_seg} is not distal to {proximal_seg}")
        if seg in by_child:
            crossed.append(by_child[seg].name)
        seg = _parent_segment(t, seg)
    return crossed[::-1]


def muscle_route(t: Tables, name: str) -> list[tuple[int, str]]:
    """For each gap between consecutive path points: (gap index, joint crossed)."""
    m = t.muscles[name]
    route = []
    for k in range(len(m.path) - 1):
        js = joints_between(t, m.path[k][0], m.path[k + 1][0])
        if len(js) != 1:
            raise TableError("muscles.yaml", f"muscles.{name}.path[{k}..{k + 1}]",
                             f"consecutive points must be one joint apart, found {js}")
        route.append((k, js[0]))
    declared = list(m.crosses)
    if [j for _, j in route] != declared:
        raise TableError("muscles.yaml", f"muscles.{name}.crosses",
                         f"path crosses {[j for _, j in route]} but the table declares {declared}")
    return route


def _limb_of_muscle(t: Tables, name: str) -> str:
    segs = [p[0] for p in t.muscles[name].path if p[0] != "torso"]
    return t.segments[segs[0]].limb


def _add_inertial(body, mass: float, ipos: np.ndarray, iyy: float, ixx: float | None = None) -> None:
    body.mass = mass
    body.ipos = ipos
    ixx = iyy if ixx is None else ixx
    body.inertia = [ixx, iyy, iyy]
    body.explicitinertial = True


def _visual(body, **kw) -> None:
    g = body.add_geom(contype=0, conaffinity=0, group=1, **kw)
    g.mass = 0.0


def _build_trunk(spec: mujoco.MjSpec, t: Tables, geo: _Geometry):
    torso_o = geo.torso_origin
    torso = spec.worldbody.add_body(name="torso", pos=_xz(torso_o))
    torso.add_joint(name="root_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    torso.add_joint(name="root_z", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    torso.add_joint(name="root_pitch", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
    tp = t.trunk["torso"]
    _add_inertial(torso, tp.mass.value, np.zeros(3), tp.inertia.value, ixx=0.45 * tp.inertia.value)
    _visual(torso, type=mujoco.mjtGeom.mjGEOM_ELLIPSOID, size=[0.78, 0.28, 0.30],
            pos=_xz(np.array([-0.02, 1.26]) - torso_o), rgba=[0.55, 0.38, 0.25, 1])
    neck_base, atlas = np.array([0.72, 1.25]), np.array([1.18, 1.62])
    muzzle = np.array([1.42, 1.16])
    for name, a, b, r in (("neck", neck_base, atlas, 0.13), ("head", atlas, muzzle, 0.09)):
        part = t.trunk[name]
        com = np.asarray(part.com.value, dtype=float)
        body = torso.add_body(name=name, pos=_xz(com - torso_o))
        _add_inertial(body, part.mass.value, np.zeros(3), part.inertia.value)
        _visual(body, type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[r, 0, 0],
                fromto=np.concatenate([_xz(a - com), _xz(b - com)]), rgba=[0.55, 0.38, 0.25, 1])
    # A fallen horse lies on the floor instead of sinking through it (contacts.yaml: trunk).
    torso.add_geom(name="trunk_floor", type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[0.22, 0, 0],
                   fromto=np.concatenate([_xz(np.array([-0.55, 1.05]) - torso_o), _xz(np.array([0.55, 1.05]) - torso_o)]),
                   contype=1, conaffinity=0, condim=3, group=3, rgba=[0.5, 0.4, 0.3, 0.2])
    torso.add_site(name="withers", pos=_xz(t.landmark("withers") - torso_o), size=[0.02, 0, 0])
    return torso


def _build_limb(spec, t: Tables, geo: _Geometry, torso, side: str, limb: str, variant: str, bodies: dict):
    y = (1 if side == "l" else -1) * t.lateral_offset[limb].value
    by_child = _joint_of_child(t)
    jp = t.joint_params
    margin = math.radians(jp["hard_stop_margin"].value)
    parent_body, parent_origin = torso, geo.torso_origin
    for seg in LIMB_CHAINS[limb]:
        s = t.segments[seg]
        origin = geo.origin(seg)
        body = parent_body.add_body(name=f"{side}_{seg}", pos=_xz(origin - parent_origin, y if parent_body is torso else 0.0))
        u, _, length = geo.axis(seg)
        _add_inertial(body, s.mass.value, _xz(s.com.value * length * u), s.inertia.value)
        joint = by_child.get(seg)
        if joint is not None and variant not in joint.locked_in:
            lo, hi = joint.range_rad
            body.add_joint(name=f"{side}_{joint.name}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0],
                           range=[lo - margin, hi + margin], limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                           damping=jp["joint_damping"].value)
            ten = spec.add_tendon(name=f"{side}_{joint.name}_limit", stiffness=jp["limit_stiffness"].value,
                                  damping=jp["limit_damping"].value, springlength=[lo, hi], group=5)
            ten.wrap_joint(f"{side}_{joint.name}", 1.0)
        if seg in VISUAL_RADIUS:
            _visual(body, type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[VISUAL_RADIUS[seg], 0, 0],
                    fromto=np.concatenate([np.zeros(3), _xz(length * u)]),
                    rgba=[0.85, 0.8, 0.7, 1] if side == "l" else [0.7, 0.65, 0.55, 1])
        bodies[(side, seg)] = body
        parent_body, parent_origin = body, origin
    _add_hoof_contacts(t, geo, bodies[(side, HOOF_OF[limb])], side, limb)


def _add_hoof_contacts(t: Tables, geo: _Geometry, hoof, side: str, limb: str) -> None:
    c = t.contacts
    r = c["radius"].value
    sole = t.landmark(HOOF_OF[limb].replace("hoof", "sole"))
    rel = sole - geo.origin(HOOF_OF[limb])
    label = LIMB_LABEL[(side, limb)]
    mirror = 1.0 if side == "l" else -1.0
    _visual(hoof, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.065, 0.065, 0.03],
            pos=[rel[0], 0, rel[1] + 0.03], rgba=[0.2, 0.2, 0.2, 1])
    for name, off in c["spheres"].items():
        dx, dy = off.value
        hoof.add_geom(name=f"{label}_{name}", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0],
                      pos=[rel[0] + dx, mirror * dy, rel[1] + r], contype=1, conaffinity=0, condim=3,
                      friction=[c["friction"].value, 0.005, 0.0001], solref=list(c["solref"].value),

                      rgba=[0.9, 0.3, 0.2, 1], group=2)


def _add_muscle_paths(spec, t: Tables, geo: _Geometry, bodies: dict, torso, side: str) -> dict:
    """Spatial tendons: sites at the table points, a wrapping cylinder at every joint."""
    by_child = _joint_of_child(t)
    tendons = {}
    for name, m in t.muscles.items():
        limb = _limb_of_muscle(t, name)
        y = (1 if side == "l" else -1) * t.lateral_offset[limb].value
        route = dict(muscle_route(t, name))
        pts = [geo.point(*p) for p in m.path]
        ten = spec.add_tendon(name=f"{side}_{name}", group=3)
        tendons[name] = ten
        for k, (seg, _, _) in enumerate(m.path):
            body = torso if seg == "torso" else bodies[(side, seg)]
            local = pts[k] - geo.origin(seg)
            site = body.add_site(name=f"{side}_{name}_p{k}", pos=_xz(local, y if seg == "torso" else 0.0),
                                 size=[0.008, 0, 0], group=3)
            ten.wrap_site(site.name)
            if k in route:
                jname = route[k]
                action, radius = m.crosses[jname]
                sigma = t.joints[jname].directions[action]
                jpos = geo.origin(t.joints[jname].child)
                for p in (pts[k], pts[k + 1]):
                    if np.linalg.norm(p - jpos) <= radius:
                        raise TableError("muscles.yaml", f"muscles.{name}.path",
                                         f"point {p} lies inside the {jname} wrapping cylinder (r={radius})")
                u = (pts[k + 1] - jpos) / np.linalg.norm(pts[k + 1] - jpos)
                n = sigma * np.array([u[1], -u[0]])  # side whose wrap turns the child in direction sigma
                parent_seg = t.segments[t.joints[jname].child].parent
                pbody = torso if parent_seg == "torso" else bodies[(side, parent_seg)]
                prel = jpos - geo.origin(parent_seg)
                py = y if parent_seg == "torso" else 0.0
                cyl = pbody.add_geom(name=f"{side}_{name}_{jname}_wrap", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                                     size=[radius, 0.01, 0], pos=_xz(prel, py), quat=_Y_AXIS_QUAT,
                                     contype=0, conaffinity=0, group=4, rgba=[0.3, 0.3, 0.9, 0.3])
                cyl.mass = 0.0
                side_site = pbody.add_site(name=f"{side}_{name}_{jname}_side",
                                           pos=_xz(prel + 1.6 * radius * n, py), size=[0.005, 0, 0], group=4)
                ten.wrap_geom(cyl.name, side_site.name)
        del by_child
        by_child = _joint_of_child(t)
    return tendons


def _base_spec(variant: str, length_ranges: dict | None) -> mujoco.MjSpec:
    t = load_tables()
    geo = _Geometry(t)
    spec = mujoco.MjSpec()
    spec.modelname = f"horse_{variant}"
    spec.compiler.degree = False
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.LRopt.mode = mujoco.mjtLRMode.mjLRMODE_NONE
    spec.option.timestep = TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05],
                            contype=0, conaffinity=1, rgba=[0.75, 0.8, 0.75, 1])
    spec.worldbody.add_light(name="sun", pos=[0, -2, 4], dir=[0, 0.4, -1], type=int(mujoco.mjtLightType.mjLIGHT_DIRECTIONAL))
    spec.worldbody.add_camera(name="side", pos=[0.0, -5.2, 1.0], xyaxes=[1, 0, 0, 0, 0, 1])
    torso = _build_trunk(spec, t, geo)
    bodies: dict = {}
    for side in SIDES:
        for limb in ("fore", "hind"):
            _build_limb(spec, t, geo, torso, side, limb, variant, bodies)
    for side in SIDES:
        _add_muscle_paths(spec, t, geo, bodies, torso, side)
    for side in SIDES:
        for name, m in t.muscles.items():
            act = spec.add_actuator(name=f"{side}_{name}", trntype=mujoco.mjtTrn.mjTRN_TENDON,
                                    target=f"{side}_{name}")
            if length_ranges is None:
                lr, f0 = np.array([0.0, 1.0]), 1.0
            else:
                lr = length_ranges[name]
                f0 = float(mp.peak_force(m.mass.value, mp.optimal_fibre_length(lr, m.tuning_range)))
            act.set_to_muscle(timeconst=list(mp.TIMECONST), tausmooth=0.0, range=list(m.tuning_range),
                              force=f0, scale=-1, lmin=mp.LMIN, lmax=mp.LMAX, vmax=mp.VMAX,
                              fpmax=mp.FPMAX, fvmax=mp.FVMAX)
            act.lengthrange = list(lr)
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.ctrlrange = [0.0, 1.0]
    _add_sensors(spec, t)
    return spec


def _add_sensors(spec: mujoco.MjSpec, t: Tables) -> None:
    """Delayed proprioceptive sensors (reflex inputs), hoof GRFs and the whole-body COM."""
    # all length sensors, then all force sensors, each in actuator order: contiguous blocks
    for kind, stype in (("len", mujoco.mjtSensor.mjSENS_ACTUATORPOS), ("frc", mujoco.mjtSensor.mjSENS_ACTUATORFRC)):
        for side in SIDES:
            for name, m in t.muscles.items():
                delay = float(m.delay.value)
                s = spec.add_sensor(name=f"{side}_{name}_{kind}_delayed", type=stype,
                                    objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=f"{side}_{name}")
                s.delay = delay
                s.nsample = history_samples(delay, TIMESTEP)
                s.interp = 1  # linear interpolation between history samples (0 zoh, 2 cubic)
    for side in SIDES:
        for limb in ("fore", "hind"):
            label = LIMB_LABEL[(side, limb)]
            s = spec.add_sensor(name=f"{label}_grf", type=mujoco.mjtSensor.mjSENS_CONTACT,
                                objtype=mujoco.mjtObj.mjOBJ_XBODY, objname="world",
                                reftype=mujoco.mjtObj.mjOBJ_BODY, refname=f"{side}_{HOOF_OF[limb]}")
            # force that the world (floor) exerts on the hoof, world frame: [x, y, z] N
            s.intprm[0] = 1 << int(mujoco.mjtConDataField.mjCONDATA_FORCE)
            s.intprm[1] = 3  # reduce: netforce
            s.intprm[2] = 1  # one (synthetic) contact
    spec.add_sensor(name="com", type=mujoco.mjtSensor.mjSENS_SUBTREECOM,
                    objtype=mujoco.mjtObj.mjOBJ_BODY, objname="torso")


def history_samples(delay: float, timestep: float) -> int:
    """History buffer length that covers ``delay`` at ``timestep`` (with two spare samples)."""
    return int(math.ceil(delay / timestep - 1e-9)) + 2


def set_timestep(spec: mujoco.MjSpec, timestep: float, delay_scale: float = 1.0,
                 delays: dict | None = None) -> mujoco.MjSpec:
    """Change the step of a horse spec in place, resizing delayed-sensor histories.

    delays: optional sensor name -> delay (s) overrides; delay_scale multiplies all delays.
    """
    spec.option.timestep = timestep
    for s in spec.sensors:
        if s.nsample > 0:
            d = (delays or {}).get(s.name, s.delay) * delay_scale
            s.delay = d
            s.nsample = history_samples(d, timestep)
    return spec


@functools.lru_cache(maxsize=1)
def tuned_length_ranges() -> dict:
    """MTU length range (2,) m per muscle over its joints' tuning ranges (left side, 19D50M);
    for ``tuning: fascicle`` muscles, the range that makes L0 the anatomical fascicle length."""
    t = load_tables()
    base = _base_spec("19D50M", None)
    base.compile()
    # sweep the XML round-trip, exactly what the committed files load as
    m = mujoco.MjModel.from_xml_string(base.to_xml())
    d = mujoco.MjData(m)
    out = {}
    for name, mus in t.muscles.items():
        tid = m.tendon(f"l_{name}").id
        if mus.l0_from_fascicle:
            # L0 = the anatomical fascicle length, optimal at stand: the range spans the
            # tuning width (in L0) around the MTU length at stand
            d.qpos[:] = 0.0
            mujoco.mj_fwdPosition(m, d)
            l0, (r0, r1), stand = mus.fascicle.value, mus.tuning_range, float(d.ten_length[tid])
            out[name] = np.round(np.array([stand + (r0 - 1.0) * l0, stand + (r1 - 1.0) * l0]), 5)
            continue
        qadr = [m.jnt_qposadr[m.joint(f"l_{j}").id] for j in mus.crosses]
        grids = [np.linspace(*t.joints[j].tuning_rad, 9) for j in mus.crosses]
        lengths = []
        for combo in np.stack(np.meshgrid(*grids, indexing="ij"), -1).reshape(-1, len(grids)):
            d.qpos[:] = 0.0
            d.qpos[qadr] = combo
            mujoco.mj_fwdPosition(m, d)
            lengths.append(d.ten_length[tid])
        lo, hi = float(np.min(lengths)), float(np.max(lengths))
        pad = LENGTHRANGE_PAD * (hi - lo)
        out[name] = np.round(np.array([lo - pad, hi + pad]), 5)  # as many digits as the XML keeps
    return out


def build_spec(variant: str = "17D50M") -> mujoco.MjSpec:
    """The horse as an MjSpec, generated from the data tables."""
    check_variant(variant)
    spec = _base_spec(variant, tuned_length_ranges())
    m = spec.compile()
    qpos = np.zeros(m.nq)
    qpos[:3] = settled_stand(spec)
    qpos[0] = 0.0
    spec.add_key(name="stand", qpos=qpos.tolist())
    return spec


def add_reciprocal_apparatus(spec: mujoco.MjSpec, ratio: float | None = None, stiffness: float | None = None,
                             slack_deg: float | None = None) -> mujoco.MjSpec:
    """Add the hind limbs' reciprocal apparatus to a horse spec, in place.

    One fixed tendon per side, length = hock flexion - ratio x stifle flexion (rad, 0 at
    'stand'), with a spring of ``stiffness`` N m/rad outside +-slack_deg: flexing the stifle
    flexes the hock and the reverse, as the peroneus tertius and the SDF make them do. Values
    left None come from joints.yaml (reciprocal_*). Named ``<side>_reciprocal``.
    """
    tables = load_tables()
    jp, joints = tables.joint_params, tables.joints
    ratio = jp["reciprocal_ratio"].value if ratio is None else ratio
    stiffness = jp["reciprocal_stiffness"].value if stiffness is None else stiffness
    slack = math.radians(jp["reciprocal_slack"].value if slack_deg is None else slack_deg)
    names = {j.name for j in spec.joints}
    for side in ("l", "r"):
        knee, ankle = f"{side}_knee", f"{side}_ankle"
        if knee not in names or ankle not in names:
            raise ValueError(f"reciprocal apparatus needs joints {knee} and {ankle}")
        ten = spec.add_tendon(name=f"{side}_reciprocal", stiffness=stiffness, springlength=[-slack, slack], group=5)
        ten.wrap_joint(ankle, float(joints["ankle"].directions["flex"]))
        ten.wrap_joint(knee, -ratio * float(joints["knee"].directions["flex"]))
    return spec


def scale_muscle_strength(spec: mujoco.MjSpec, factor: float) -> mujoco.MjSpec:
    """Multiply every muscle's peak isometric force F0 (active and passive alike) by ``factor``, in place.

    NOT the study's model: its F0 = m sigma / (rho L0) with sigma 0.3 MPa, which is factor 1.
    A factor k stands for a specific tension of k x 0.3 MPa (or PCSAs k x larger) with the
    masses, L0, paths and activation dynamics unchanged; normalised force F / F0 and every
    reflex signal keep their meaning. For testing whether single-limb support capacity
    (horse_mjcf.info: 0.92 BW fore, 0.83 BW hind at full activation) limits the gaits.
    """
    if not (factor > 0.0 and math.isfinite(factor)):
        raise ValueError(f"muscle strength factor must be a finite number > 0, got {factor!r}")
    for act in spec.actuators:
        if act.gaintype == mujoco.mjtGain.mjGAIN_MUSCLE:
            act.gainprm[2] *= factor
            act.biasprm[2] *= factor
    return spec


def rigid_horse(spec: mujoco.MjSpec) -> mujoco.MjSpec:
    """A copy of a horse spec with every limb joint welded at 'stand' (root kept, no keyframes)."""
    rigid = mujoco.MjSpec.from_string(spec.to_xml())
    for j in list(rigid.joints):
        if not j.name.startswith("root_"):
            rigid.delete(j)
    for t in list(rigid.tendons):
        if t.name.endswith(("_limit", "_reciprocal")):
            rigid.delete(t)
    for k in list(rigid.keys):
        rigid.delete(k)
    return rigid


def settled_stand(spec: mujoco.MjSpec, seconds: float = 1.0) -> np.ndarray:
    """Standing qpos: limb joints at 0, root settled on the hooves of the rigid horse.

    The hooves then press into the floor by the static contact penetration, so a rollout
    from 'stand' starts with the floor already carrying the body weight.
    """
    m = rigid_horse(spec).compile()
    d = mujoco.MjData(m)
    d.qpos[1] = -STAND_PENETRATION
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
        d.qvel[:] *= 0.98  # settle quickly; only the end state matters
    return np.round(d.qpos[:3], 6)


def model_xml(variant: str) -> str:
    spec = build_spec(variant)
    spec.compile()
    return spec.to_xml()


def main(argv: list[str] | None = None) -> int:
    MODELS_DIR.mkdir(exist_ok=True)
    for variant in VARIANTS:
        path = MODELS_DIR / f"horse_{variant}.xml"
        path.write_text(model_xml(variant), encoding="utf-8")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
