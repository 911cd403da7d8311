"""The identified white box as MJCF: ``identified.xml`` beside a sysid run's identified.urdf.

The MJCF is built the way graybox builds its MuJoCo truth (``graybox.sim.build.model_spec``),
from the identified URDF (masses, inertias, lengths) and a spec whose MuJoCo-side values are
the white box's, identified or known, never the simulator's ``[effects]``:

- each actuated joint: armature (the total the white box has), damping, friction loss,
  spring; one motor with gear 1, so ``ctrl`` is the joint effort u [N·m or N] in
  ``[-limit, limit]`` (with a drive ``gain`` / ``offset``: gear = gain and an affine bias, so
  the motor applies gain * ctrl + offset);
- the white box's joint limits (its ranges) with its limit softness, other URDF limits kept
  with MuJoCo's default softness;
- compliant ground contact: each contact frame's sphere (the white box's radius) is the only
  geometry that collides with the floor, with the white box's softness and friction;
- ``timestep = dt / substeps`` of the white box, MuJoCo's Euler integrator (semi-implicit,
  the white box's ``semi_implicit``), its implicit damping (``eulerdamp``) on exactly when
  the white box's ``implicit_damping`` is; gravity tilted by identified ``gravity:roll`` /
  ``gravity:pitch``.

Softness. With the coupled solver (graybox's default) the white box's rows are MuJoCo's at
its default solimp, k = 1 / (dmax tc^2 zeta^2) and b = 2 / (dmax tc): the MJCF gets the
positive solref ``(tc, zeta) = (2 / (dmax b), 1 / (tc sqrt(dmax k)))`` and the default
solimp. With the independent rows the soft constraint has the reference acceleration
``k r - b c_dot`` at impedance d = :data:`graybox.symbolic.physics.IMPEDANCE`; MuJoCo's
negative solref ``(-K, -B)`` at constant impedance d (solimp ``(d, d, ...)``) gives
``K/d r - B/d c_dot``, so the MJCF's solref is ``(-k d, -b d)``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path

import mujoco
import numpy as np

from graybox.errors import URDFError
from graybox.kinds.physics import (
    contact_radii,
    effort_limit,
    joint_limits,
    radius_entry,
    uses_ground,
)
from graybox.kinds.white_box import spec_robot
from graybox.sim.build import model_spec
from graybox.spec.schema import SystemSpec
from graybox.symbolic.physics import IMPEDANCE
from graybox.symbolic.soft_constraints import SOLIMP as MUJOCO_SOLIMP
from graybox.symbolic.soft_constraints import solref_of
from graybox.vocabulary import DRIVE_NEUTRAL, ConstraintSolver

SOLIMP = (IMPEDANCE, IMPEDANCE, 0.001, 0.5, 2.0)  # constant impedance d: the independent rows'


def softness(spec: SystemSpec, k: float, b: float) -> tuple[tuple, tuple]:
    """Return MuJoCo's (solref, solimp) of a white-box row with stiffness k and damping b."""
    if spec.whitebox.constraint_solver == ConstraintSolver.COUPLED:
        return solref_of(k, b), MUJOCO_SOLIMP
    return (-k * IMPEDANCE, -b * IMPEDANCE), SOLIMP


DRIVE_EFFECTS = (("damping", "damping"), ("friction", "frictionloss"))
SPRING_EFFECTS = (("stiffness", "stiffness"), ("rest", "springref"))


def identified_mjcf(
    spec: SystemSpec,
    urdf: str | Path,
    values: Mapping[str, float],
    dropped: list[str] | None = None,
) -> str:
    """Return the MJCF text of ``spec``'s white box at identified ``values``.

    Collision meshes are the URDF's, found as :mod:`graybox.robot.urdf_meshes` finds them
    (``package://`` URIs also above ``spec.urdf``, the source the identified URDF was written
    from). One that is not found, or not a format MuJoCo reads, is left out: no geometry but
    the contact spheres touches anything in the MJCF, and the inertias are the URDF's.

    Args:
        spec: the system spec the white box was built from.
        urdf: the identified URDF (:func:`graybox.sysid.files.write_identified_urdf`).
        values: identified physical values by ParameterSet entry (``damping:<joint>``,
            ``contact:stiffness``, ...); an entry not given takes the white box's known value
            (a learned one: its start).
        dropped: receives the references of the collision meshes left out.

    Raises:
        URDFError, FrameNotFound: the URDF does not load or lacks a joint or frame of spec.
    """
    values = dict(values)
    identified = _identified_spec(spec, str(urdf), values)
    left_out: list[str] = []
    mj = model_spec(identified, mesh_search=[spec.urdf], dropped=left_out)
    if dropped is not None:
        dropped.extend(left_out)
    mj.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    if not spec.whitebox.implicit_damping:  # the white box's damping is explicit
        mj.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_EULERDAMP
    mj.option.gravity = _gravity(values)
    _set_limits(mj, spec, values)
    _set_input_maps(mj, spec, values)
    if uses_ground(spec):
        _set_contact_geometry(mj, spec, values)
    mj.add_numeric(name="graybox_dt", data=[spec.simulation.dt], size=1)
    mj.add_numeric(name="graybox_substeps", data=[float(spec.whitebox.substeps)], size=1)
    try:
        mj.compile()
    except ValueError as exc:  # MuJoCo's own message (a mesh it cannot read, a bad value)
        raise URDFError(str(urdf), str(exc)) from exc
    return mj.to_xml()


def _set_input_maps(mj, spec: SystemSpec, values: Mapping[str, float]) -> None:
    """Each motor applies gain * ctrl + offset, as the white box's drive: gear = gain and an
    affine bias offset / gain (MuJoCo: torque = gear * (ctrl + bias)). The control range
    stays the actuator's limit on ctrl, the commanded effort. A drive that saturates gets its
    joint's ``actuatorfrcrange``, which clips the applied effort as the white box does."""
    model = spec_robot(spec).model
    for joint in spec.actuated_joints:
        jm = model.joints[model.getJointId(joint)]
        limit = effort_limit(spec, joint, float(model.effortLimit[jm.idx_v]))
        if np.isfinite(limit):
            mj.joint(joint).actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
            mj.joint(joint).actfrcrange = [-limit, limit]
    for joint in spec.actuated_joints:
        gain = white_box_value(spec, values, "gain", joint)
        offset = white_box_value(spec, values, "offset", joint)
        if gain == 1.0 and offset == 0.0:
            continue
        act = mj.actuator(joint)
        act.gear[0] = gain
        if offset != 0.0:
            act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
            act.biasprm[0] = offset / gain


def white_box_value(spec: SystemSpec, values: Mapping[str, float], term: str, joint: str):
    """Return a drive term's value on ``joint``: identified, else the white box's known one
    (armature: the actuator's plus a known ``[whitebox.drives] armature``)."""
    name = f"{term}:{joint}"
    if name in values:
        return float(values[name])
    drive = spec.whitebox.drives.get(term)
    neutral = DRIVE_NEUTRAL.get(term, 0.0)
    known = float(drive.values.get(joint, neutral)) if drive is not None else neutral
    if term == "armature":
        act = next(a for a in spec.actuators if a.joint == joint)
        return act.armature + known
    return known


def drive_dynamics(spec: SystemSpec, values: Mapping[str, float]) -> dict:
    """Return {actuated joint: (damping, friction)} of the white box (identified or known),
    for the URDF's ``<dynamics>`` tags."""
    return {
        j: tuple(white_box_value(spec, values, term, j) for term in ("damping", "friction"))
        for j in spec.actuated_joints
    }


def _identified_spec(spec: SystemSpec, urdf: str, values: dict) -> SystemSpec:
    """Return ``spec`` on ``urdf`` with the white box's values where the build reads effects."""
    wb = spec.whitebox
    joints = spec.actuated_joints
    drives = {
        effect: {j: white_box_value(spec, values, term, j) for j in joints}
        for term, effect in DRIVE_EFFECTS + SPRING_EFFECTS
    }
    contact_solref, contact_solimp = contact_softness(spec, values)
    effects = dataclasses.replace(
        spec.effects,
        armature={},
        contact_solref=contact_solref,
        contact_solimp=contact_solimp,
        contact_friction=_contact_friction(spec, values),
        actuator_gain=1.0,
        **drives,
    )
    armature = {j: white_box_value(spec, values, "armature", j) for j in joints}
    actuators = tuple(
        dataclasses.replace(a, gear=1.0, armature=armature[a.joint]) for a in spec.actuators
    )
    simulation = dataclasses.replace(spec.simulation, substeps=wb.substeps)
    return dataclasses.replace(
        spec, urdf=urdf, effects=effects, actuators=actuators, simulation=simulation
    )


def _gravity(values: Mapping[str, float]) -> np.ndarray:
    """Gravity tilted as the white box's: R_x(roll) R_y(pitch) (0, 0, -9.81) [m/s^2]."""
    roll, pitch = values.get("gravity:roll", 0.0), values.get("gravity:pitch", 0.0)
    cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    return rx @ ry @ np.array([0.0, 0.0, -9.81])


def _set_limits(mj: mujoco.MjSpec, spec: SystemSpec, values: Mapping[str, float]) -> None:
    """Give the white box's limited joints its ranges and softness (other joints keep the
    URDF's range with MuJoCo's default softness)."""
    wb = spec.whitebox
    if not wb.joint_limits:
        return
    k = values.get("limit:stiffness", wb.limit_stiffness.value)
    b = values.get("limit:damping", wb.limit_damping.value)
    solref, solimp = softness(spec, k, b)
    for limit in joint_limits(spec, spec_robot(spec)):
        joint = mj.joint(limit.joint)
        joint.range = [limit.lower, limit.upper]
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.solref_limit = list(solref)
        joint.solimp_limit = list(solimp)


def _set_contact_geometry(mj: mujoco.MjSpec, spec: SystemSpec, values: Mapping[str, float]):
    """Make each contact frame's sphere (the white box's radius, at the frame) the only robot
    geometry touching the floor: the white box's contact is those spheres."""
    frames = set(spec.contact_frames)
    for geom in mj.geoms:
        if geom.name != "floor" and geom.parent.name not in frames:
            geom.contype = geom.conaffinity = 0
    for frame, radius in zip(spec.contact_frames, contact_radii(spec)):
        radius = max(float(values.get(radius_entry(frame), radius)), 1e-6)
        body = mj.body(frame)
        spheres = [
            g
            for g in body.geoms
            if g.type == mujoco.mjtGeom.mjGEOM_SPHERE and not np.any(np.asarray(g.pos))
        ]
        if not spheres:  # a frame without its own sphere gets one, as the floor's other geoms
            sphere = body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, name=f"{frame}_contact")
            sphere.contype, sphere.conaffinity = 1, 0
            solref, solimp = contact_softness(spec, values)
            sphere.solref, sphere.solimp = list(solref), list(solimp)
            sphere.friction = [_contact_friction(spec, values), 0.005, 0.0001]
            spheres = [sphere]
        for g in spheres:
            g.size = [radius, 0.0, 0.0]


def contact_softness(spec: SystemSpec, values: Mapping[str, float]) -> tuple[tuple, tuple]:
    """Return MuJoCo's (solref, solimp) of the white box's ground contact (:func:`softness`)."""
    wb = spec.whitebox
    k = values.get("contact:stiffness", wb.contact_stiffness.value)
    b = values.get("contact:damping", wb.contact_damping.value)
    return softness(spec, k, b)


def _contact_friction(spec: SystemSpec, values: Mapping[str, float]) -> float:
    return float(values.get("contact:friction", spec.whitebox.contact_friction.value))
