"""Build the ground-truth MuJoCo model from a system's URDF and spec.

The URDF gives the kinematics and inertias (the same file Pinocchio reads); the spec adds
what only the simulator has: the floor, motors, joint damping / friction loss / armature,
contact softness and friction. With ``effects=False`` those effects are left out, so the
MuJoCo model's mass matrix and bias forces equal Pinocchio's for the same URDF.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from graybox.errors import FrameNotFound, URDFError
from graybox.robot.urdf_meshes import resolve_meshes
from graybox.sim.floating import ROOT
from graybox.spec import SystemSpec
from graybox.vocabulary import RootJoint


@dataclass(frozen=True)
class BuiltModel:
    """A compiled MuJoCo model and the indices the simulator needs.

    Attributes:
        model: the compiled ``mujoco.MjModel``.
        frame_bodies: body id of each contact frame, in ``spec.contact_frames`` order.
        frame_geoms: geom ids (tuple per frame) of each contact frame's collision geoms.
        floor_geom: geom id of the floor, or -1.
    """

    model: mujoco.MjModel
    frame_bodies: tuple[int, ...]
    frame_geoms: tuple[tuple[int, ...], ...]
    floor_geom: int


def build_model(spec: SystemSpec, *, effects: bool = True) -> BuiltModel:
    """Compile the MuJoCo model of ``spec``.

    Args:
        spec: the system spec (its ``urdf`` is read here).
        effects: apply the spec's hard-to-model effects; False gives the plain rigid body
            model (no damping, friction loss, armature; MuJoCo's default contact softness).

    Raises:
        URDFError: the URDF does not load.
        FrameNotFound: a contact frame or actuated joint the spec names is not in the URDF.
    """
    model = model_spec(spec, effects=effects).compile()
    frame_bodies = tuple(model.body(f).id for f in spec.contact_frames)
    frame_geoms = tuple(
        tuple(int(g) for g in np.flatnonzero(model.geom_bodyid == b)) for b in frame_bodies
    )
    floor_geom = model.geom("floor").id if spec.simulation.floor else -1
    return BuiltModel(model, frame_bodies, frame_geoms, floor_geom)


def model_spec(
    spec: SystemSpec,
    *,
    effects: bool = True,
    mesh_search: Sequence[str] = (),
    dropped: list[str] | None = None,
) -> mujoco.MjSpec:
    """Return the uncompiled ``mujoco.MjSpec`` of ``spec`` (see :func:`build_model`), for
    callers that edit it further (graybox.sysid.identified_mjcf writes an identified one).

    Collision meshes MuJoCo cannot open as written (``package://`` URIs) are resolved
    (:mod:`graybox.robot.urdf_meshes`, also above ``mesh_search``); with a ``dropped`` list,
    one still not found or not readable is left out and named there.

    Raises:
        URDFError: the URDF does not load.
        FrameNotFound: a contact frame or actuated joint the spec names is not in the URDF.
    """
    mj = _load_urdf(spec.urdf, mesh_search, dropped)
    _compiler_settings(mj)
    mj.option.timestep = spec.simulation.timestep
    mj.option.integrator = mujoco.mjtIntegrator.mjINT_EULER

    if spec.root_joint == RootJoint.FREE_FLYER:  # Pinocchio's free-flyer root: a free joint first
        mj.worldbody.first_body().add_freejoint(name=ROOT)
    bodies = [b.name for b in mj.bodies]
    joints = [j.name for j in mj.joints]
    for frame in spec.contact_frames:
        if frame not in bodies:
            raise FrameNotFound(frame, [b for b in bodies if b != "world"])
    for act in spec.actuators:
        if act.joint not in joints:
            raise FrameNotFound(act.joint, joints)

    fx = spec.effects
    for geom in mj.geoms:
        # Robot geoms collide with the floor only, never with each other.
        geom.contype, geom.conaffinity = 1, 0
        if effects:
            geom.solref = list(fx.contact_solref)
            geom.solimp = list(fx.contact_solimp)
            geom.friction = [fx.contact_friction, 0.005, 0.0001]
    if spec.simulation.floor:
        floor = mj.worldbody.add_geom(
            name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[50.0, 50.0, 0.1]
        )
        floor.contype, floor.conaffinity = 0, 1
        if effects:
            floor.solref = list(fx.contact_solref)
            floor.solimp = list(fx.contact_solimp)
            floor.friction = [fx.contact_friction, 0.005, 0.0001]

    gain = fx.actuator_gain if effects else 1.0
    for act in spec.actuators:
        a = mj.add_actuator(name=act.joint, target=act.joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        a.set_to_motor()
        a.gear[0] = act.gear * gain
        if np.isfinite(act.limit):  # an unlimited one (spec_from_urdf's) stays unlimited:
            a.ctrllimited = True  # an infinite range would be written to MJCF as "0 0"
            a.ctrlrange = [-act.limit / act.gear, act.limit / act.gear]
        else:
            a.ctrllimited = False
        joint = mj.joint(act.joint)
        # MuJoCo 4 joint damping is a polynomial in the velocity: [linear, quadratic, cubic].
        joint.damping = [fx.damping.get(act.joint, 0.0) if effects else 0.0, 0.0, 0.0]
        joint.frictionloss = fx.frictionloss.get(act.joint, 0.0) if effects else 0.0
        joint.stiffness = [fx.stiffness.get(act.joint, 0.0) if effects else 0.0, 0.0, 0.0]
        joint.springref = fx.springref.get(act.joint, 0.0) if effects else 0.0
        # The drive's known armature always; the spec's extra (unmodelled) armature as an effect.
        joint.armature = act.armature + (fx.armature.get(act.joint, 0.0) if effects else 0.0)
        # The URDF's effort limit would clip the (gain-scaled) actuator force; the
        # ctrlrange already bounds the input.
        joint.actfrclimited = mujoco.mjtLimited.mjLIMITED_FALSE
    return mj


def _compiler_settings(mj: mujoco.MjSpec) -> None:
    """The settings of the URDF's <mujoco><compiler> tag, in case a user URDF lacks it."""
    mj.compiler.boundmass = 1e-9
    mj.compiler.boundinertia = 1e-12
    # A degenerate inertia that MuJoCo refuses (go1's dummy root link: every entry 1e-6, rank
    # one) is made valid; a valid one is left as it is.
    mj.compiler.balanceinertia = True
    mj.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    mj.compiler.fusestatic = False


def _load_urdf(urdf: str, mesh_search: Sequence[str], dropped: list[str] | None):
    """MuJoCo's import of the URDF file, its meshes resolved where MuJoCo cannot open them."""
    try:
        resolved = resolve_meshes(urdf, mesh_search, drop=dropped is not None)
    except (OSError, ET.ParseError):  # MuJoCo's own reading says what is wrong with the file
        resolved = None
    try:
        if resolved is None or not resolved.needed:
            return mujoco.MjSpec.from_file(urdf)
        mj = mujoco.MjSpec.from_string(resolved.text)
    except Exception as exc:  # MuJoCo raises ValueError with its own message
        raise URDFError(urdf, str(exc)) from exc
    if dropped is not None:
        dropped.extend(resolved.dropped)
    return mj
