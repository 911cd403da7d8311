"""From a system spec to its white-box models: trainable parameters and one step per mode."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import casadi as cs

from graybox.robot import ParameterSet, Robot
from graybox.spec.schema import SystemSpec
from graybox.symbolic.contact import CompliantContact

WALL_STIFFNESS, WALL_DAMPING, RAIL_ANGLE = "wall_stiffness", "wall_damping", "gravity:pitch"


@dataclass(frozen=True)
class WhiteBoxModels:
    """A spec's white-box side.

    Attributes:
        robot: the nominal robot.
        params: the trainable parameters (theta's meaning).
        steps: one casadi step ``(x, u, theta) -> x_next`` per spec mode, in spec order.
    """

    robot: Robot
    params: ParameterSet
    steps: tuple[cs.Function, ...]


def spec_robot(spec: SystemSpec) -> Robot:
    """Return the spec's robot: its URDF plus the drives' known armature."""
    model = Robot.from_urdf(spec.urdf).model
    for act in spec.actuators:
        if act.armature:
            joint = model.joints[model.getJointId(act.joint)]
            model.armature[joint.idx_v] = act.armature
    return Robot(model, Path(spec.urdf))


def spec_parameters(spec: SystemSpec, robot: Robot) -> ParameterSet:
    """Return the ParameterSet the spec's ``[parameters]`` table asks for.

    The cart's rail angle is identified as a tilt of gravity about world y (the rail lies in
    the x-z plane): a tilt delta makes the rail's effective incline theta_nominal + delta.
    """
    p = spec.parameters
    extra = {}
    if spec.wall is not None and p.wall_stiffness:
        extra[WALL_STIFFNESS] = spec.wall.stiffness
    if spec.wall is not None and p.wall_damping:
        extra[WALL_DAMPING] = spec.wall.damping
    gravity = ("pitch",) if p.rail_angle else ()
    return robot.parameters(masses=p.masses, lengths=p.lengths, gravity=gravity, extra=extra)


def _wall(spec: SystemSpec, params: ParameterSet) -> CompliantContact:
    wall = spec.wall
    return CompliantContact(
        wall.frame, tuple(wall.normal), wall.offset,
        WALL_STIFFNESS if WALL_STIFFNESS in params.names else wall.stiffness,
        WALL_DAMPING if WALL_DAMPING in params.names else wall.damping)


def build_white_box(spec: SystemSpec, robot: Robot | None = None) -> WhiteBoxModels:
    """Return the spec's robot, parameters and per-mode steps.

    A mode whose frames are the wall's frame is the compliant wall contact (the paper's cart);
    any other mode holds its frames in rigid point contact (the paper's appendix B).
    """
    robot = robot or spec_robot(spec)
    params = spec_parameters(spec, robot)
    steps = []
    for mode in spec.modes:
        if spec.wall is not None and tuple(mode.contacts) == (spec.wall.frame,):
            kwargs = {"contact": (), "compliant": [_wall(spec, params)]}
        else:
            kwargs = {"contact": tuple(mode.contacts)}
        steps.append(robot.step(spec.simulation.dt, spec.actuated_joints, params=params,
                                name=_identifier(f"{spec.name}_{mode.name}"), **kwargs))
    return WhiteBoxModels(robot, params, tuple(steps))


def _identifier(text: str) -> str:
    """Return ``text`` as a valid casadi Function name (letters, digits, underscores)."""
    out = re.sub(r"\W", "_", text)
    return out if out[:1].isalpha() else f"f_{out}"

