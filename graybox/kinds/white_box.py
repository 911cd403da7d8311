"""From a system spec to its white box: the robot, the trainable parameters, the steps, their
torch ops, the gates' geometric features, and the white-box experts built on them.

With ``[whitebox] contact_model = "projected"`` (the paper's) there is one step per mode: a
mode whose frames are the wall's frame is the compliant wall contact (the paper's cart); any
other mode holds its frames in rigid point contact (the paper's appendix B). With
``"compliant"`` the ground contact is decided by geometry, so one step serves every mode.
Both add the spec's drives, joint limits, substeps and integrator (``graybox.kinds.physics``).
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field
from pathlib import Path

import casadi as cs
import torch

from graybox.kinds.physics import contact_radii, learned_entries, spec_physics, uses_ground
from graybox.nn import WhiteBoxExpert
from graybox.nn.step_bank import StepBank, combined_step
from graybox.robot import Contact, ParameterSet, Robot
from graybox.spec.schema import SystemSpec
from graybox.symbolic.contact import CompliantContact
from graybox.symbolic.physics import GroundContact
from graybox.torchop import LazyOp, to_torch

WALL_STIFFNESS, WALL_DAMPING, RAIL_ANGLE = "wall_stiffness", "wall_damping", "gravity:pitch"


def spec_robot(spec: SystemSpec) -> Robot:
    """Return the spec's robot: its URDF plus the drives' known armature (the actuators'
    ``armature`` and a known ``[whitebox.drives] armature``)."""
    model = Robot.from_urdf(spec.urdf, root_joint=spec.root_joint).model
    known = spec.whitebox.drives.get("armature")
    for act in spec.actuators:
        extra = known.values.get(act.joint, 0.0) if known is not None and not known.learn else 0
        if act.armature or extra:
            joint = model.joints[model.getJointId(act.joint)]
            model.armature[joint.idx_v] = act.armature + extra
    return Robot(model, Path(spec.urdf))


def spec_parameters(spec: SystemSpec, robot: Robot) -> ParameterSet:
    """Return the ParameterSet the spec's ``[parameters]`` table asks for.

    The cart's rail angle is identified as a tilt of gravity about world y (the rail lies in
    the x-z plane): a tilt delta makes the rail's effective incline theta_nominal + delta.
    """
    p = spec.parameters
    wall = {}
    if spec.wall is not None and p.wall_stiffness:
        wall[WALL_STIFFNESS] = spec.wall.stiffness
    if spec.wall is not None and p.wall_damping:
        wall[WALL_DAMPING] = spec.wall.damping
    gravity = ("pitch",) if p.rail_angle else ()
    drives, scalars = learned_entries(spec, robot)
    return robot.parameters(
        masses=p.masses,
        lengths=p.lengths,
        gravity=gravity,
        drives=drives,
        scalars={**wall, **scalars},
    )


def _wall(spec: SystemSpec, params: ParameterSet) -> CompliantContact:
    wall = spec.wall
    return CompliantContact(
        wall.frame,
        tuple(wall.normal),
        wall.offset,
        WALL_STIFFNESS if WALL_STIFFNESS in params.names else wall.stiffness,
        WALL_DAMPING if WALL_DAMPING in params.names else wall.damping,
    )


def mode_steps(
    spec: SystemSpec,
    robot: Robot,
    params: ParameterSet,
    generalized_force: bool = False,
    *,
    unroll_limit: float | None = None,
) -> tuple[cs.Function, ...]:
    """Return the casadi steps ``(x, u, theta) -> x_next``: one per spec mode, in spec order,
    or one for every mode with compliant ground contact (``generalized_force``: u is
    [efforts; F], see ``Robot.step``). ``unroll_limit`` overrides
    ``Physics.unroll_limit`` (a build choice: the same step, unrolled or looped)."""
    physics = spec_physics(spec, robot, params.names)
    if unroll_limit is not None:
        physics = dataclasses.replace(physics, unroll_limit=unroll_limit)
    suffix = "_force" if generalized_force else ""
    if uses_ground(spec):
        return (
            robot.step(
                spec.simulation.dt,
                spec.actuated_joints,
                params=params,
                physics=physics,
                name=_identifier(f"{spec.name}_compliant{suffix}"),
                contact_forces=spec.whitebox.gate_features,
                generalized_force=generalized_force,
            ),
        )
    steps = []
    for mode in spec.modes:
        if spec.wall is not None and tuple(mode.contacts) == (spec.wall.frame,):
            contact = Contact(compliant=(_wall(spec, params),))
        else:
            contact = Contact(frames=tuple(mode.contacts))
        steps.append(
            robot.step(
                spec.simulation.dt,
                spec.actuated_joints,
                params=params,
                contact=contact,
                physics=physics,
                name=_identifier(f"{spec.name}_{mode.name}{suffix}"),
                generalized_force=generalized_force,
            )
        )
    return tuple(steps)


def spec_steps(
    spec: SystemSpec, *, unroll_limit: float | None = None
) -> tuple[Robot, ParameterSet, tuple[cs.Function, ...]]:
    """Return the spec's robot, its parameter set and its white-box steps (:func:`mode_steps`),
    the sequence every model's white box starts from (benchmarks and tools build it here)."""
    robot = spec_robot(spec)
    params = spec_parameters(spec, robot)
    return robot, params, mode_steps(spec, robot, params, unroll_limit=unroll_limit)


@dataclass
class WhiteBox:
    """A spec's white-box side, compiled.

    Attributes:
        robot: the nominal robot.
        params: the trainable parameters (theta's meaning).
        steps: one casadi step per spec mode.
        ops: their torch ops (compiled once; shared by every model built on them).
        theta0: the initial theta of every model built on them, shape (n_theta,).
    """

    robot: Robot
    params: ParameterSet
    steps: tuple[cs.Function, ...]
    ops: list
    theta0: torch.Tensor
    _combined: object = field(default=None, repr=False)

    @classmethod
    def build(
        cls,
        spec: SystemSpec,
        robot: Robot,
        backend: str,
        theta0: torch.Tensor | None = None,
        params: ParameterSet | None = None,
        generalized_force: bool = False,
    ) -> WhiteBox:
        """Return the spec's white box with ops of ``backend``; theta0 defaults to nominal
        (``generalized_force``: steps over u = [efforts; F], see ``Robot.step``)."""
        params = params if params is not None else spec_parameters(spec, robot)
        steps = mode_steps(spec, robot, params, generalized_force)
        theta = theta0 if theta0 is not None else torch.as_tensor(params.theta_nominal)
        # one op per mode, compiled only if a model calls it (the merged op serves the modes)
        return cls(robot, params, steps, [LazyOp(s, backend) for s in steps], theta)

    def combined_op(self):
        """Return the torch op of all modes' steps in one function (built once)."""
        if self._combined is None:
            self._combined = to_torch(combined_step(self.steps), self.ops[0].backend)
        return self._combined

    def experts(self, n_modes: int | None = None) -> list[WhiteBoxExpert]:
        """Return one WhiteBoxExpert per mode, sharing one theta (one robot) and, with several
        modes, one StepBank (all modes' steps evaluated at once). With one step for every mode
        (compliant contact), the ``n_modes`` experts share that step's single evaluation."""
        n = len(self.ops) if n_modes is None else n_modes
        ops = self.ops if len(self.ops) == n else [self.ops[0]] * n
        experts = [WhiteBoxExpert(op, self.theta0, params=self.params) for op in ops]
        for wb in experts[1:]:
            wb.theta = experts[0].theta  # one robot, one set of physical parameters
        if n > 1:
            bank = StepBank(self.combined_op() if len(self.ops) > 1 else self.ops[0], len(self.ops))
            for i, wb in enumerate(experts):
                wb.share(bank, i if len(self.ops) > 1 else 0)
        return experts


def geometry_op(spec: SystemSpec, robot: Robot, params: ParameterSet, backend: str):
    """Return the torch op of the contact frames' ``geometry(x, theta) -> [phi; vn]`` (the
    gates' features), None for a spec without contact frames or without gate features."""
    if not (spec.whitebox.gate_features and spec.contact_frames):
        return None
    ground = GroundContact(tuple(spec.contact_frames), contact_radii(spec), 0.0, 0.0, 0.0)
    return to_torch(robot.geometry(ground, params, _identifier(f"{spec.name}_geometry")), backend)


def step_name(spec: SystemSpec, suffix: str) -> str:
    """Return the casadi Function name of one of ``spec``'s steps, ``<system>_<suffix>``."""
    return _identifier(f"{spec.name}_{suffix}")


def _identifier(text: str) -> str:
    """Return ``text`` as a valid casadi Function name (letters, digits, underscores)."""
    out = re.sub(r"\W", "_", text)
    return out if out[:1].isalpha() else f"f_{out}"
