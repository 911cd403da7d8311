"""From a spec's ``[whitebox]`` table to the white box's physics and trainable coefficients.

A learned coefficient is a ParameterSet entry (``damping:<joint>``, ``contact:stiffness``,
``limit:damping``, ...) starting at the spec's value; a known one is a number in the step.
"""

from __future__ import annotations

import math
from pathlib import Path

from graybox.errors import SpecError
from graybox.robot import Robot
from graybox.spec.schema import SystemSpec
from graybox.spec.whitebox_schema import TermSpec
from graybox.symbolic.physics import Drive, GroundContact, JointLimit, Physics

SCALARS = (
    ("limit", "stiffness"),
    ("limit", "damping"),
    ("contact", "stiffness"),
    ("contact", "damping"),
    ("contact", "friction"),
)


def _scalar_term(spec: SystemSpec, kind: str, name: str) -> TermSpec:
    return getattr(spec.whitebox, f"{kind}_{name}")


def uses_ground(spec: SystemSpec) -> bool:
    """Whether the white box has compliant ground contact (frames and a floor)."""
    return spec.whitebox.contact_model == "compliant" and bool(spec.contact_frames)


def learned_entries(spec: SystemSpec, robot: Robot) -> tuple[dict, dict]:
    """Return the trainable (drives {term: {joint: start}}, scalars {name: (start, kind)})."""
    wb = spec.whitebox
    model = robot.model
    drives = {}
    for term, ts in wb.drives.items():
        if not ts.learn:
            continue
        starts = dict(ts.values)
        if term == "armature":  # the learned armature is the total: known drive's + the rest
            for joint in starts:
                starts[joint] += float(model.armature[model.joints[model.getJointId(joint)].idx_v])
        drives[term] = starts
    scalars = {}
    for kind, name in SCALARS:
        active = wb.joint_limits if kind == "limit" else uses_ground(spec)
        term = _scalar_term(spec, kind, name)
        if active and term.learn:
            scalars[f"{kind}:{name}"] = term.value
    return drives, scalars


def spec_physics(spec: SystemSpec, robot: Robot, names: tuple[str, ...]) -> Physics:
    """Return the step's Physics; ``names`` are the ParameterSet's entries (learned terms)."""
    wb = spec.whitebox
    model = robot.model

    def value(entry: str, term: TermSpec, key: str = ""):
        """A learned coefficient's entry name, else its known number."""
        return entry if entry in names else term.values.get(key, 0.0)

    drives = []
    for joint in spec.actuated_joints:
        jm = model.joints[model.getJointId(joint)]
        terms = {
            t: value(f"{t}:{joint}", wb.drives[t], joint) for t in wb.drives if t != "armature"
        }
        drives.append(Drive(joint, jm.idx_q, jm.idx_v, **terms))
    limits = joint_limits(spec, robot) if wb.joint_limits else ()
    ground = None
    if uses_ground(spec):
        ground = GroundContact(
            tuple(spec.contact_frames),
            contact_radii(spec),
            value("contact:stiffness", wb.contact_stiffness),
            value("contact:damping", wb.contact_damping),
            value("contact:friction", wb.contact_friction),
            tangents=_tangents(robot, spec),
        )
    return Physics(
        wb.substeps,
        wb.integrator,
        tuple(d for d in drives if _active(d)),
        limits,
        value("limit:stiffness", wb.limit_stiffness),
        value("limit:damping", wb.limit_damping),
        ground,
    )


def _active(d: Drive) -> bool:
    return any(v != 0.0 for v in (d.damping, d.friction, d.stiffness))


def joint_limits(spec: SystemSpec, robot: Robot) -> tuple[JointLimit, ...]:
    """Return the limits that act: the URDF's (or the spec's ranges) of the chosen joints."""
    wb = spec.whitebox
    model = robot.model
    names = tuple(model.names[1:])
    for joint in (*wb.limit_ranges, *(wb.limit_joints or ())):
        if joint not in names:
            key = "whitebox.limits." + ("ranges." + joint if joint in wb.limit_ranges else "joints")
            raise SpecError(
                spec.path, key, f"{joint!r} is not a joint of the URDF (joints: {', '.join(names)})"
            )
    chosen = wb.limit_joints if wb.limit_joints is not None else names
    out = []
    for joint in chosen:
        jm = model.joints[model.getJointId(joint)]
        if jm.nq != 1 or jm.nv != 1:
            continue  # continuous (cos, sin) and multi-dof joints have no limits
        lo, hi = wb.limit_ranges.get(
            joint, (model.lowerPositionLimit[jm.idx_q], model.upperPositionLimit[jm.idx_q])
        )
        if math.isfinite(lo) or math.isfinite(hi):
            out.append(JointLimit(joint, jm.idx_q, jm.idx_v, float(lo), float(hi)))
    return tuple(out)


def contact_radii(spec: SystemSpec) -> tuple[float, ...]:
    """Return each contact frame's sphere radius: the spec's, else the URDF's collision sphere
    on that frame's link (0 without one)."""
    given = spec.whitebox.contact_radius
    urdf = _urdf_spheres(spec.urdf)
    return tuple(float(given.get(f, urdf.get(f, 0.0))) for f in spec.contact_frames)


def _urdf_spheres(path: str) -> dict[str, float]:
    """Return {link: radius of its largest collision sphere} read with yourdfpy."""
    import yourdfpy

    urdf = yourdfpy.URDF.load(
        str(Path(path)),
        load_meshes=False,
        build_scene_graph=False,
        build_collision_scene_graph=False,
        load_collision_meshes=False,
    )
    out = {}
    for link in urdf.robot.links:
        radii = [
            c.geometry.sphere.radius
            for c in link.collisions
            if c.geometry is not None and c.geometry.sphere is not None
        ]
        if radii:
            out[link.name] = float(max(radii))
    return out


def _tangents(robot: Robot, spec: SystemSpec) -> tuple[tuple[float, float, float], ...]:
    """The friction directions: the ground's tangents the contact frames can move along."""
    rows = robot.contact_rows(tuple(spec.contact_frames))
    axes = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
    return tuple(a for r, a in enumerate(axes) if r in rows)


def true_values(spec: SystemSpec, names, nominal) -> dict[str, float]:
    """Return the simulator's true value of each ParameterSet entry that has one.

    The URDF's (the entries' nominal values) are the truth of its geometry and inertias; a
    drive term's truth is the simulator's ``[effects]`` (armature: the actuator's plus the
    effect's); the soft contact's and limits' coefficients have no counterpart in MuJoCo's
    constraint solver and are left out.
    """
    fx = spec.effects
    known_armature = {a.joint: a.armature for a in spec.actuators}
    effects = {
        "damping": fx.damping,
        "friction": fx.frictionloss,
        "stiffness": fx.stiffness,
        "rest": fx.springref,
    }
    out = {}
    for name, value in zip(names, nominal):
        kind, _, rest = name.partition(":")
        if kind == "armature":
            out[name] = known_armature.get(rest, 0.0) + fx.armature.get(rest, 0.0)
        elif kind in effects:
            out[name] = effects[kind].get(rest, 0.0)
        elif kind not in ("contact", "limit"):
            out[name] = float(value)
    return out
