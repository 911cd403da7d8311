"""Each contact frame's sphere radius for the compliant ground contact, from the URDF's geometry.

The white box models a contact frame as a sphere of radius ``r`` centred at the frame: its
signed distance to the ground is ``phi = n . p - offset - r`` (``graybox.symbolic.physics``).
The radius of each frame comes from the first of these that applies (its :class:`RadiusSource`):

1. ``user``: the spec's ``[whitebox.contact] radius`` or ``graybox sysid --contact-radius``.
2. ``collision sphere``: the largest collision sphere of the frame's own link (a link frame).
3. ``mesh fit``: the meshes of the frame's rigid body (the links that move with the frame's
   joint; their collision meshes, else their visual meshes), placed at the robot's neutral
   configuration. The radius is the frame's *support height*: how far the geometry reaches
   below the frame, ``r = max(-z)`` over the mesh vertices within :data:`CONE_DEG` of the
   downward vertical through the frame (coordinates relative to the frame, world-aligned).
   That is the height of the frame above a flat ground when the geometry first touches it:
   a frame at a ball foot's centre gets the ball's radius, a frame at its bottom (no vertex
   below it in the cone) gets 0.
4. ``primitive``: only boxes, cylinders or capsules on the rigid body (no sphere on the
   frame's link, no mesh): 0, a point contact at the frame (graybox's behaviour before the
   estimate existed; the bundled URDFs give their contact frames spheres).
5. ``default``: no geometry near the frame at all: :data:`DEFAULT_RADIUS`, with a warning.

The core (:func:`support_radius`, :func:`choose_radius`) is pure numpy; reading the URDF and
its meshes (yourdfpy, trimesh) is :func:`link_geometry`, at the edge.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path

import numpy as np

_log = logging.getLogger(__name__)

CONE_DEG = 30.0  # half-angle [deg] of the downward cone whose vertices the support height uses
DEFAULT_RADIUS = 0.01  # [m] a contact frame's radius when nothing in the URDF says one
LARGE_RADIUS = 0.1  # [m] a radius above this is warned about (a frame far above its geometry)


class RadiusSource(StrEnum):
    """Where a contact frame's radius came from (see the module docstring)."""

    USER = "user"
    COLLISION_SPHERE = "collision sphere"
    MESH_FIT = "mesh fit"
    PRIMITIVE = "primitive"
    DEFAULT = "default"


@dataclass(frozen=True)
class RadiusEstimate:
    """One contact frame's radius [m] and its source."""

    frame: str
    radius: float
    source: RadiusSource


@dataclass(frozen=True)
class LinkGeometry:
    """A link's geometry as the estimate needs it.

    Attributes:
        spheres: radii [m] of its collision spheres.
        vertices: mesh vertices in the link's coordinates [m], shape (n, 3) (collision meshes,
            else visual meshes; (0, 3) without any).
        primitives: whether it has boxes, cylinders or capsules.
    """

    spheres: tuple[float, ...] = ()
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    primitives: bool = False


def support_radius(points: np.ndarray, cone_deg: float = CONE_DEG) -> float | None:
    """Return how far ``points`` reach below the origin within a downward cone, else None.

    Args:
        points: positions relative to the contact frame, world-aligned (z up) [m], shape (n, 3).
        cone_deg: the cone's half-angle about -z [deg].
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    depth = -pts[:, 2]
    inside = (depth > 0) & (
        np.hypot(pts[:, 0], pts[:, 1]) <= math.tan(math.radians(cone_deg)) * depth
    )
    if not inside.any():
        return None
    return float(depth[inside].max())


def choose_radius(
    frame: str,
    given: float | None,
    own_spheres: Sequence[float],
    body_points: np.ndarray,
    body_primitives: bool,
) -> RadiusEstimate:
    """Return one frame's radius by the module docstring's order of sources.

    Args:
        given: the user's radius [m], or None.
        own_spheres: the radii of the frame's own link's collision spheres [m].
        body_points: the rigid body's mesh vertices relative to the frame, world-aligned at
            the neutral configuration [m], shape (n, 3).
        body_primitives: whether the rigid body has boxes, cylinders or capsules.
    """
    if given is not None:
        return RadiusEstimate(frame, float(given), RadiusSource.USER)
    if own_spheres:
        return RadiusEstimate(frame, float(max(own_spheres)), RadiusSource.COLLISION_SPHERE)
    if len(body_points):  # nothing below the frame: it is its geometry's lowest point
        return RadiusEstimate(frame, support_radius(body_points) or 0.0, RadiusSource.MESH_FIT)
    if body_primitives:
        return RadiusEstimate(frame, 0.0, RadiusSource.PRIMITIVE)
    _log.warning(
        "contact frame %r: no geometry near it in the URDF; its radius is the default %g m "
        "(set it with --contact-radius or [whitebox.contact] radius)",
        frame,
        DEFAULT_RADIUS,
    )
    return RadiusEstimate(frame, DEFAULT_RADIUS, RadiusSource.DEFAULT)


def estimate_radii(
    urdf: str | Path,
    frames: Sequence[str],
    given: Mapping[str, float],
    root_joint: str | None = None,
    spheres: bool = True,
) -> tuple[RadiusEstimate, ...]:
    """Return each contact frame's radius (see the module docstring), logging its source.

    Args:
        urdf: the URDF file; frames: contact frame names (Pinocchio frames of its model).
        given: the user's radii by frame [m]; root_joint: as ``Robot.from_urdf``.
        spheres: False ignores the collision spheres (to check the mesh fit against them).
    """
    import pinocchio as pin

    from graybox.robot import Robot

    model = Robot.from_urdf(urdf, root_joint=root_joint).model
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    bodies = {model.frames[model.getFrameId(f)].parentJoint for f in frames if f not in given}
    wanted = {
        f.name for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint in bodies
    }
    links = link_geometry(Path(urdf), wanted) if wanted else {}
    out = []
    for name in frames:
        fid = model.getFrameId(name)
        joint, origin = model.frames[fid].parentJoint, data.oMf[fid].translation
        points, primitives = [np.zeros((0, 3))], False
        for i, frame in enumerate(model.frames):
            geo = links.get(frame.name)
            if frame.type != pin.FrameType.BODY or frame.parentJoint != joint or geo is None:
                continue
            pose = data.oMf[i]
            points.append(geo.vertices @ pose.rotation.T + pose.translation - origin)
            primitives = primitives or geo.primitives or (spheres and bool(geo.spheres))
        own = links.get(name, LinkGeometry()).spheres if spheres else ()
        est = choose_radius(name, given.get(name), own, np.vstack(points), primitives)
        _log.info("contact frame %r: radius %.4g m (%s)", name, est.radius, est.source)
        if est.radius > LARGE_RADIUS:
            _log.warning(
                "contact frame %r: radius %.3g m (%s) is large: is it a foot? (--contact-radius)",
                name,
                est.radius,
                est.source,
            )
        out.append(est)
    return tuple(out)


def link_geometry(urdf: Path, links: set[str] | None = None) -> dict[str, LinkGeometry]:
    """Return the :class:`LinkGeometry` of each link (of ``links``, default all), its meshes
    read with yourdfpy and trimesh."""
    import yourdfpy

    robot = yourdfpy.URDF.load(
        str(urdf),
        load_meshes=False,
        build_scene_graph=False,
        build_collision_scene_graph=False,
        load_collision_meshes=False,
    )
    out = {}
    for link in robot.robot.links:
        if links is not None and link.name not in links:
            continue
        spheres, primitives = [], False
        for c in link.collisions:
            g = c.geometry
            if g is not None and g.sphere is not None:
                spheres.append(float(g.sphere.radius))
            primitives = primitives or (g is not None and _is_primitive(g))
        meshes = _mesh_vertices(robot, link.collisions) or _mesh_vertices(robot, link.visuals)
        vertices = np.vstack(meshes) if meshes else np.zeros((0, 3))
        out[link.name] = LinkGeometry(tuple(spheres), vertices, primitives)
    return out


def _is_primitive(g) -> bool:
    return any(getattr(g, k, None) is not None for k in ("box", "cylinder", "capsule"))


def _mesh_vertices(robot, elements) -> list[np.ndarray]:
    """The vertices of the mesh elements (collisions or visuals) in the link's coordinates."""
    import trimesh

    out = []
    for e in elements:
        mesh = e.geometry.mesh if e.geometry is not None else None
        if mesh is None:
            continue
        path = robot._filename_handler(mesh.filename)
        try:
            loaded = trimesh.load(path, force="mesh")
        except Exception as exc:  # noqa: BLE001  trimesh raises many kinds on unreadable files
            _log.warning("mesh %s: cannot read it (%s); ignored for the contact radius", path, exc)
            continue
        v = np.asarray(loaded.vertices, dtype=float)
        if mesh.scale is not None:
            v = v * np.broadcast_to(np.asarray(mesh.scale, dtype=float), (3,))
        origin = np.eye(4) if e.origin is None else np.asarray(e.origin, dtype=float)
        out.append(v @ origin[:3, :3].T + origin[:3, 3])
    return out
