"""Choosing a robot's trainable parameters: a :class:`ParameterChoice`, the ParameterSet
:func:`build_parameter_set` builds from it (see :meth:`graybox.robot.Robot.parameters`), and
the link names and lengths it reads off the model.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from graybox.errors import GrayboxError
from graybox.robot.inertia import pi_to_log_cholesky
from graybox.robot.parameters import ParameterSet
from graybox.vocabulary import DRIVE_TERMS, SIGNED_DRIVE_TERMS

DUMMY_MASS_RATIO = 1e-4  # masses=True skips links lighter than this fraction of the heaviest


def body_names(model: pin.Model) -> tuple[str, ...]:
    """Return, per joint index, the name of the URDF link it moves ("universe" for 0)."""
    names = ["universe"] + [""] * (model.njoints - 1)
    for frame in model.frames:
        if (
            frame.type == pin.FrameType.BODY
            and frame.parentJoint > 0
            and not names[frame.parentJoint]
        ):
            names[frame.parentJoint] = frame.name
    return tuple(n or model.names[j] for j, n in enumerate(names))


def link_length(model: pin.Model, joint: int) -> float:
    """Return the nominal length of a joint's link: to its child joint, else its farthest frame."""
    children = [j for j in range(1, model.njoints) if model.parents[j] == joint]
    if len(children) == 1:
        length = float(np.linalg.norm(model.jointPlacements[children[0]].translation))
    else:
        attached = [
            np.linalg.norm(f.placement.translation)
            for f in model.frames
            if f.parentJoint == joint and f.type != pin.FrameType.JOINT
        ]
        length = float(max(attached, default=0.0))
    if length <= 0:
        raise GrayboxError(f"link of joint {model.names[joint]!r} has no measurable length")
    return length


def pick_links(model: pin.Model, choice, what: str) -> list[int]:
    """Return the joint indices of the links ``choice`` names (True: every link with mass;
    massless dummy links, a planar root chain's, are not parameters)."""
    bodies = body_names(model)
    joint_of = {name: j for j, name in enumerate(bodies) if j > 0}
    if choice is True:
        heaviest = max(model.inertias[j].mass for j in range(model.njoints))
        return [
            j
            for j in range(1, model.njoints)
            if model.inertias[j].mass > DUMMY_MASS_RATIO * heaviest
        ]
    if choice is False or choice is None:
        return []
    unknown = [c for c in choice if c not in joint_of]
    if unknown:
        raise GrayboxError(
            f"unknown link(s) for {what}: {', '.join(unknown)}; moving links: "
            f"{', '.join(bodies[1:])}"
        )
    return [joint_of[c] for c in choice]


class _Entries:
    """The entries being chosen: names, nominal values and kinds, each name once."""

    def __init__(self):
        self.names, self.nominal, self.kinds = [], [], []

    def add(self, name: str, value: float, kind: str) -> None:
        if name in self.names:
            raise GrayboxError(f"parameter {name!r} chosen twice")
        self.names.append(name), self.nominal.append(float(value)), self.kinds.append(kind)


@dataclass(frozen=True)
class ParameterChoice:
    """Which physical parameters of a robot are trainable (see ``Robot.parameters``).

    Attributes:
        masses: True for every link with mass, or the link names.
        lengths: link names whose length is trainable.
        inertias: True or link names whose full 10 inertial parameters are trainable
            (log-Cholesky, always physically valid).
        raw_inertias: True or link names whose 10 raw dynamic parameters are trainable
            (linear least squares; not constrained to a valid body).
        gravity: tilt angles of gravity to identify, among "roll", "pitch".
        drives: trainable drive terms, {term: {joint: start value}}, terms among
            armature, damping, friction, stiffness, rest.
        scalars: further trainable positive scalars by entry name and start value. A name
            ``contact:<x>`` or ``limit:<x>`` is a compliant ground contact's or a joint
            limit's coefficient (kind "contact" / "limit", e.g. {"contact:stiffness": 2632.0});
            any other name is kind "scalar" (e.g. a wall's stiffness), a URDF-like value that
            an initial model error perturbs. Every start must be positive.
    """

    masses: bool | Sequence[str] = True
    lengths: Sequence[str] = ()
    inertias: bool | Sequence[str] = False
    raw_inertias: bool | Sequence[str] = False
    gravity: Sequence[str] = ()
    drives: Mapping[str, Mapping[str, float]] | None = None
    scalars: Mapping[str, float] | None = None


def scalar_kind(name: str) -> str:
    """Return the kind of a ``scalars`` entry: contact or limit by its prefix, else scalar."""
    kind = name.split(":", 1)[0]
    return kind if ":" in name and kind in ("contact", "limit") else "scalar"


def build_parameter_set(model: pin.Model, choice: ParameterChoice) -> ParameterSet:
    """Return the ParameterSet of the given choice.

    Its entries (theta's layout) come in the order masses, lengths, inertias, raw inertias,
    gravity, plain-named scalars, drives, then contact and limit scalars.
    """
    if not isinstance(choice, ParameterChoice):
        raise GrayboxError(f"choice must be a ParameterChoice, got {type(choice).__name__}")
    masses, lengths, inertias = choice.masses, choice.lengths, choice.inertias
    raw_inertias, gravity, drives = choice.raw_inertias, choice.gravity, choice.drives
    scalars = dict(choice.scalars or {})
    for name, value in scalars.items():
        if not value > 0:
            raise GrayboxError(f"scalar {name!r} must start positive, got {value}")
    bodies = body_names(model)
    e = _Entries()
    inertia_joints = pick_links(model, inertias, "inertias")
    raw_joints = pick_links(model, raw_inertias, "raw inertias")
    if set(inertia_joints) & set(raw_joints):
        raise GrayboxError("a link's inertia is either log-Cholesky or raw, not both")
    for j in pick_links(model, masses, "masses"):
        if j in inertia_joints or j in raw_joints:
            continue
        if model.inertias[j].mass <= 0:
            raise GrayboxError(f"link {bodies[j]!r} has zero mass: it cannot be scaled")
        e.add(f"mass:{bodies[j]}", model.inertias[j].mass, "mass")
    for j in pick_links(model, list(lengths), "lengths"):
        if j in inertia_joints or j in raw_joints:
            raise GrayboxError(f"link {bodies[j]!r}: choose either its length or its inertia")
        e.add(f"length:{bodies[j]}", link_length(model, j), "length")
    _inertia_entries(model, bodies, inertia_joints, raw_joints, e)
    for axis in gravity:
        if axis not in ("roll", "pitch"):
            raise GrayboxError(f"gravity tilt axis must be 'roll' or 'pitch', got {axis!r}")
        e.add(f"gravity:{axis}", 0.0, "gravity")
    for name, value in scalars.items():  # before the drives, where theta has always had them
        if scalar_kind(name) == "scalar":
            e.add(name, value, "scalar")
    _drive_entries(model, drives or {}, e)
    for name, value in scalars.items():
        if scalar_kind(name) != "scalar":
            e.add(name, value, scalar_kind(name))
    return ParameterSet(
        tuple(e.names), np.array(e.nominal, dtype=float), tuple(e.kinds), model.copy(), bodies
    )


def _inertia_entries(model, bodies, inertia_joints, raw_joints, e: _Entries) -> None:
    for j in inertia_joints:
        try:
            coords = pi_to_log_cholesky(model.inertias[j].toDynamicParameters())
        except ValueError as exc:
            raise GrayboxError(
                f"link {bodies[j]!r}: {exc}; it cannot be an inertia parameter"
            ) from None
        for k in range(10):
            e.add(f"inertia:{bodies[j]}:{k}", coords[k], "inertia")
    for j in raw_joints:
        for k, value in enumerate(model.inertias[j].toDynamicParameters()):
            e.add(f"pi:{bodies[j]}:{k}", value, "pi")


def _drive_entries(
    model: pin.Model, drives: Mapping[str, Mapping[str, float]], e: _Entries
) -> None:
    """Add trainable drive terms: {term: {joint: start value}}."""
    for term, per_joint in drives.items():
        if term not in DRIVE_TERMS:
            raise GrayboxError(f"unknown drive term {term!r}; terms: {', '.join(DRIVE_TERMS)}")
        for joint, value in per_joint.items():
            if joint not in model.names or model.joints[model.getJointId(joint)].nv != 1:
                raise GrayboxError(f"drive {term}: {joint!r} is not a one-dof joint of the robot")
            if term not in SIGNED_DRIVE_TERMS and not value > 0:
                raise GrayboxError(f"drive {term} of {joint!r} must start positive, got {value}")
            e.add(f"{term}:{joint}", value, term)
