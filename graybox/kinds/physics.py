"""From a spec's ``[whitebox]`` table to the white box's physics and trainable coefficients.

A learned coefficient is a ParameterSet entry (``damping:<joint>``, ``contact:stiffness``,
``limit:damping``, ``contact:radius:<frame>``, ...) starting at the spec's value (a radius: its
estimate, ``graybox.robot.contact_radius``); a known one is a number in the step.
"""

from __future__ import annotations

import functools
import logging
import math
from pathlib import Path

from graybox.errors import SpecError
from graybox.robot import Robot
from graybox.spec.schema import SystemSpec
from graybox.spec.whitebox_schema import TermSpec
from graybox.symbolic.physics import Drive, GroundContact, JointLimit, Physics
from graybox.vocabulary import DRIVE_NEUTRAL, ConstraintSolver, FrictionModel

_log = logging.getLogger(__name__)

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
    if uses_ground(spec):
        scalars.update({radius_entry(f): r for f, r in learned_radii(spec).items()})
    return drives, scalars


def spec_physics(spec: SystemSpec, robot: Robot, names: tuple[str, ...]) -> Physics:
    """Return the step's Physics; ``names`` are the ParameterSet's entries (learned terms)."""
    wb = spec.whitebox
    model = robot.model

    def value(entry: str, term: TermSpec, key: str = "", neutral: float = 0.0):
        """A learned coefficient's entry name, else its known number."""
        return entry if entry in names else term.values.get(key, neutral)

    drives = []
    for joint in spec.actuated_joints:
        jm = model.joints[model.getJointId(joint)]
        terms = {
            t: value(f"{t}:{joint}", wb.drives[t], joint, DRIVE_NEUTRAL.get(t, 0.0))
            for t in wb.drives
            if t != "armature"
        }
        limit = effort_limit(spec, joint, float(model.effortLimit[jm.idx_v]))
        drives.append(Drive(joint, jm.idx_q, jm.idx_v, **terms, effort_limit=limit))
    limits = joint_limits(spec, robot) if wb.joint_limits else ()
    ground = None
    if uses_ground(spec):
        radii = tuple(
            radius_entry(f) if radius_entry(f) in names else r
            for f, r in zip(spec.contact_frames, contact_radii(spec))
        )
        ground = GroundContact(
            tuple(spec.contact_frames),
            radii,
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
        implicit_damping=wb.implicit_damping,
        friction_constraint=wb.friction_model == FrictionModel.CONSTRAINT,
        coupled=wb.constraint_solver == ConstraintSolver.COUPLED,
    )


def _active(d: Drive) -> bool:
    return (
        any(v != 0.0 for v in (d.damping, d.friction, d.stiffness, d.offset))
        or d.gain != 1.0
        or math.isfinite(d.effort_limit)
    )


def effort_limit(spec: SystemSpec, joint: str, urdf_limit: float) -> float:
    """Return the largest effort ``joint``'s drive applies (inf: none): the white box's
    ``effort_limits`` entry, else the URDF's ``urdf_limit`` with ``effort_limits = "urdf"``
    (where it is > 0)."""
    wb = spec.whitebox
    if joint in wb.effort_limits:
        return float(wb.effort_limits[joint])
    if wb.effort_limits_from_urdf and urdf_limit > 0 and math.isfinite(urdf_limit):
        return urdf_limit
    return math.inf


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
    """Return each contact frame's sphere radius [m]: the spec's (its key "": every frame's),
    else estimated from the URDF's geometry (``graybox.robot.contact_radius``: its collision
    sphere, a fit to its meshes, 0 for primitives, else a default).

    Raises:
        SpecError: the spec's radius table names a frame that is not a contact frame.
    """
    return tuple(e.radius for e in _estimates(spec))


def learned_radii(spec: SystemSpec) -> dict[str, float]:
    """Return {contact frame: start [m]} of the trainable radii: every frame's with
    ``contact_radius_learn`` (but a point contact's, 0), and always an estimated one (a mesh
    fit or the default, from at least :data:`MIN_LEARNED_RADIUS`): the URDF beside a saved
    run has no meshes, so a model rebuilt from it gets the radius back from its theta."""
    from graybox.robot.contact_radius import RadiusSource

    out = {}
    for e in _estimates(spec):
        if e.source in (RadiusSource.MESH_FIT, RadiusSource.DEFAULT):
            out[e.frame] = max(e.radius, MIN_LEARNED_RADIUS)
        elif spec.whitebox.contact_radius_learn and e.radius > 0:
            out[e.frame] = e.radius
        elif spec.whitebox.contact_radius_learn:
            _log.warning(
                "contact frame %r: radius 0 (a point contact) is not learned; give it a "
                "start > 0 to learn it (--contact-radius)",
                e.frame,
            )
    return out


MIN_LEARNED_RADIUS = 1e-3  # [m] the least start of an estimated radius (log-parameterized)


def _estimates(spec: SystemSpec):
    """The contact frames' RadiusEstimates (see :func:`contact_radii`)."""
    given = dict(spec.whitebox.contact_radius)
    unknown = sorted(set(given) - {"", *spec.contact_frames})
    if unknown:
        raise SpecError(
            spec.path or spec.name,
            "whitebox.contact.radius",
            f"{unknown[0]!r} is not a contact frame "
            f"(contact frames: {', '.join(spec.contact_frames) or 'none'})",
        )
    every = given.pop("", None)
    given = {f: given.get(f, every) for f in spec.contact_frames if given.get(f, every) is not None}
    return _estimated(
        str(Path(spec.urdf)), tuple(spec.contact_frames), tuple(given.items()), spec.root_joint
    )


@functools.lru_cache(maxsize=32)
def _estimated(urdf: str, frames: tuple, given: tuple, root_joint: str | None):
    """The estimates, once per URDF and choice (reading meshes takes a while)."""
    from graybox.robot.contact_radius import estimate_radii

    return estimate_radii(urdf, frames, dict(given), root_joint)


def radius_entry(frame: str) -> str:
    """Return the ParameterSet entry of a contact frame's trainable radius."""
    return f"contact:radius:{frame}"


def _tangents(robot: Robot, spec: SystemSpec) -> tuple[tuple[float, float, float], ...]:
    """The friction directions: the ground's tangents the contact frames can move along."""
    rows = robot.contact_rows(tuple(spec.contact_frames))
    axes = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
    return tuple(a for r, a in enumerate(axes) if r in rows)


def true_values(spec: SystemSpec, names, nominal) -> dict[str, float]:
    """Return the simulator's true value of each ParameterSet entry that has one.

    The URDF's (the entries' nominal values) are the truth of its geometry and inertias; a
    drive term's truth is the simulator's ``[effects]`` (armature: the actuator's plus the
    effect's). The soft contact's and limits' coefficients are MuJoCo's own with the coupled
    solver (:func:`_soft_truth`); the independent solver's are effective values with no
    counterpart in MuJoCo, and are left out. A drive's gain is the simulator's ``actuator_gain``
    (its motors apply gain * u) and its offset 0.
    """
    fx = spec.effects
    soft = _soft_truth(spec) if spec.whitebox.constraint_solver == ConstraintSolver.COUPLED else {}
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
        elif kind == "gain":
            out[name] = float(fx.actuator_gain)
        elif kind == "offset":
            out[name] = 0.0
        elif kind in ("contact", "limit"):
            if name in soft:
                out[name] = soft[name]
        else:
            out[name] = float(value)
    return out


def _soft_truth(spec: SystemSpec) -> dict[str, float]:
    """The coupled solver's contact and limit coefficients of the simulator: graybox's k is
    MuJoCo's K dmax = 1 / (dmax tc^2 zeta^2), its b MuJoCo's B = 2 / (dmax tc); the joints'
    limits keep MuJoCo's default solref (0.02 s, 1) and solimp. The contact's are the truth
    only where the spec's solimp is MuJoCo's default, the one the white box assumes, and its
    solref the (time constant, damping ratio) form."""
    from graybox.symbolic.soft_constraints import SOLIMP, gains

    fx = spec.effects
    k_lim, b_lim = gains()
    out = {"limit:stiffness": k_lim, "limit:damping": b_lim}
    if tuple(fx.contact_solimp) == SOLIMP and fx.contact_solref[0] > 0:
        k, b = gains(fx.contact_solref)
        out.update({"contact:stiffness": k, "contact:damping": b})
    out["contact:friction"] = float(fx.contact_friction)
    return out
