"""Joints held fixed: a URDF whose named joints become fixed at given positions.

A robot's URDF often has joints that a log does not hold: a gripper's fingers, a camera mount,
a passive tool joint. ``graybox sysid --urdf R --lock NAME[=VALUE],...`` holds each at VALUE
(default 0, or the limit nearest 0): the joint becomes ``type="fixed"`` with the origin
``origin · T_axis(VALUE)`` (a rotation about its axis, or a translation along it), so every
reader of the URDF (Pinocchio, MuJoCo, yourdfpy, the identified URDF and MJCF) sees the
same rigid body. Pinocchio's ``buildReducedModel`` is the oracle (tests/test_locked_joints.py).

The derived URDF is written once into graybox's cache, named by a hash of the source's bytes
and the locks, with the source's file name. Its mesh references are made absolute where the
file is found (:mod:`graybox.robot.urdf_meshes`), so it reads the source's meshes from there.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pinocchio as pin

from graybox.atomic import atomic_write
from graybox.cache import cache_dir, content_hash
from graybox.errors import GrayboxError
from graybox.robot.urdf_meshes import find_mesh

MOVING = ("revolute", "continuous", "prismatic")


def parse_locks(text: str | None) -> dict[str, float | None]:
    """Parse ``--lock`` (``NAME[=VALUE],...``) into {joint: value or None (the default)}.

    Raises:
        GrayboxError: an empty name, a value that is not a finite number, a name given twice.
    """
    out: dict[str, float | None] = {}
    for item in (text or "").split(","):
        if not item.strip():
            continue
        name, _, value = item.partition("=")
        name = name.strip()
        if not name:
            raise GrayboxError(f"--lock: {item!r} names no joint (NAME[=VALUE],...)")
        if name in out:
            raise GrayboxError(f"--lock: {name} given twice")
        if value.strip():
            try:
                out[name] = float(value)
            except ValueError:
                raise GrayboxError(f"--lock: {name}={value}: not a number") from None
            if not math.isfinite(out[name]):
                raise GrayboxError(f"--lock: {name}={value}: not a finite number")
        else:
            out[name] = None
    return out


def lock_joints(urdf: str | Path, locks: Mapping[str, float | None]) -> Path:
    """Return the URDF ``urdf`` with the joints of ``locks`` fixed (module docstring).

    Raises:
        GrayboxError: a joint that does not exist, is not revolute, continuous or prismatic,
            is mimicked by another joint, or a value outside the joint's limits.
    """
    path = Path(urdf)
    tree = ET.parse(path)
    joints = {j.get("name"): j for j in tree.getroot().findall("joint")}  # not <transmission>
    values = {}
    for name, value in locks.items():
        joint = joints.get(name)
        if joint is None or joint.get("type") not in MOVING:
            moving = [n for n, j in joints.items() if j.get("type") in MOVING]
            what = "no such joint" if joint is None else f"a {joint.get('type')} joint"
            raise GrayboxError(f"--lock {name}: {what}; the moving joints: {', '.join(moving)}")
        _check_not_mimicked(name, joints, locks)
        values[name] = _fix(joint, value)
    _absolute_meshes(tree, path.resolve().parent)
    text = ET.tostring(tree.getroot(), encoding="unicode")
    key = content_hash(path.read_bytes(), repr(sorted(values.items())), length=16)
    out = cache_dir("locked_urdf", key) / path.name
    if not out.is_file() or out.read_text() != text:
        atomic_write(out, lambda fh: fh.write(text), text=True)
    return out


def _check_not_mimicked(name: str, joints: Mapping[str, ET.Element], locks: Mapping) -> None:
    for other, joint in joints.items():
        mimic = joint.find("mimic")
        if mimic is not None and mimic.get("joint") == name and other not in locks:
            raise GrayboxError(f"--lock {name}: joint {other} mimics it; lock {other} too")


def _fix(joint: ET.Element, value: float | None) -> float:
    """Make ``joint`` fixed at ``value``; return the value used."""
    kind = joint.get("type")
    limit = joint.find("limit")
    lo, hi = -math.inf, math.inf
    if kind != "continuous" and limit is not None:
        lo, hi = float(limit.get("lower", -math.inf)), float(limit.get("upper", math.inf))
    if value is None:
        value = min(max(0.0, lo), hi)
    elif not lo - 1e-12 <= value <= hi + 1e-12:
        raise GrayboxError(
            f"--lock {joint.get('name')}={value:g}: outside its limits [{lo:g}, {hi:g}]"
        )
    axis = _floats(joint.find("axis"), "xyz", "1 0 0")
    axis = axis / np.linalg.norm(axis)
    motion = (
        pin.SE3(np.eye(3), axis * value)
        if kind == "prismatic"
        else pin.SE3(pin.AngleAxis(value, axis).matrix(), np.zeros(3))
    )
    placed = _origin(joint) * motion
    origin = joint.find("origin")
    if origin is None:
        origin = ET.SubElement(joint, "origin")
    origin.set("xyz", " ".join(repr(float(c)) for c in placed.translation))
    origin.set("rpy", " ".join(repr(float(c)) for c in pin.rpy.matrixToRpy(placed.rotation)))
    for tag in ("axis", "limit", "dynamics", "safety_controller", "calibration"):
        for child in joint.findall(tag):
            joint.remove(child)
    joint.set("type", "fixed")
    return float(value)


def _origin(joint: ET.Element) -> pin.SE3:
    origin = joint.find("origin")
    rotation = pin.rpy.rpyToMatrix(*_floats(origin, "rpy", "0 0 0"))
    return pin.SE3(rotation, _floats(origin, "xyz", "0 0 0"))


def _floats(element: ET.Element | None, attribute: str, default: str) -> np.ndarray:
    text = element.get(attribute, default) if element is not None else default
    return np.array([float(c) for c in text.split()])


def _absolute_meshes(tree: ET.ElementTree, folder: Path) -> None:
    """Each mesh reference that is found becomes its absolute path (the copy lives elsewhere)."""
    for mesh in tree.getroot().iter("mesh"):
        reference = mesh.get("filename")
        found = find_mesh(reference, [folder]) if reference else None
        if found is not None:
            mesh.set("filename", str(found))
