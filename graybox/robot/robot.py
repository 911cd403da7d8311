"""A robot: its nominal Pinocchio model and the symbolic dynamics built from it."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path

import casadi as cs
import numpy as np
import pinocchio as pin

from graybox.errors import FrameNotFound, GrayboxError, URDFError
from graybox.robot.contact_choice import Contact, check_contact
from graybox.robot.parameter_choice import ParameterChoice, build_parameter_set
from graybox.robot.parameters import ParameterSet
from graybox.robot.sources import resolve
from graybox.symbolic import extension
from graybox.symbolic.dynamics import (
    forward_dynamics_expr,
    frames_of,
    selection_matrix,
    step_function,
)
from graybox.symbolic.modes import check_mode
from graybox.symbolic.physics import (
    INTEGRATORS,
    GroundContact,
    Physics,
    constraint_acceleration,
    drive_torque,
    frame_kinematics,
    ground_geometry,
    implicit_damping,
    input_effort,
)
from graybox.vocabulary import parse_root_joint


class Robot:
    """A rigid-body robot loaded through Pinocchio.

    Attributes:
        name: the URDF's robot name.
        urdf_path: where it was loaded from (None for a model given directly).
    """

    def __init__(self, model: pin.Model, urdf_path: Path | None = None):
        self._model = model.copy()
        self.urdf_path = urdf_path
        self.name = model.name
        self._rigid_body: dict[tuple[int, ...], cs.Function] = {}
        self._integrate: cs.Function | None = None

    @classmethod
    def from_urdf(cls, source: str | Path, root_joint: str | None = "auto") -> Robot:
        """Load a robot from a URDF path or an example-robot-data name.

        Args:
            source: a URDF file, or one of "double_pendulum", "ur5", "panda", "solo12", "go1".
            root_joint: a :class:`~graybox.vocabulary.RootJoint` value, or None (fixed).
                "fixed": a fixed base (planar robots are URDF chains and need nothing else);
                "free_flyer": a floating base; "auto": the natural root of a named robot
                (solo12, go1 are free-flyers), fixed for a file.

        Raises:
            URDFError: the file does not exist or does not parse (one line, with urdfdom's
                reason; urdfdom's own stderr output is captured, see ``parse_urdf``).
            GrayboxError: ``root_joint`` is none of RootJoint's values (the text lists them).
        """
        from graybox.robot.sources import parse_urdf

        path, natural = resolve(source)
        try:
            root = parse_root_joint(root_joint, "root_joint", natural)
        except ValueError as exc:
            raise GrayboxError(str(exc)) from None
        model, reason = parse_urdf(path, pin.JointModelFreeFlyer() if root else None)
        if model is None:
            raise URDFError(str(path), reason)
        return cls(model, path)

    @property
    def model(self) -> pin.Model:
        """Return the nominal pinocchio.Model (a copy)."""
        return self._model.copy()

    @property
    def nq(self) -> int:
        return self._model.nq

    @property
    def nv(self) -> int:
        return self._model.nv

    @property
    def frame_names(self) -> tuple[str, ...]:
        """Return the names of the model's frames."""
        return tuple(f.name for f in self._model.frames)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Return the names of the moving joints, in Pinocchio's order."""
        return tuple(self._model.names[1:])

    @property
    def unit_blocks(self) -> tuple[tuple[int, int], ...]:
        """Return the (start, length) of each unit-norm block of q: a free-flyer's or a
        spherical joint's quaternion (x, y, z, w), a continuous joint's (cos, sin)."""
        blocks = []
        for joint in self._model.joints[1:]:
            if joint.nq == 7 and joint.nv == 6:  # free flyer: position, then the quaternion
                blocks.append((joint.idx_q + 3, 4))
            elif joint.nq > joint.nv:  # spherical (4, 3) or unbounded revolute (2, 1)
                blocks.append((joint.idx_q, joint.nq))
        return tuple(blocks)

    @property
    def angle_coordinates(self) -> tuple[int, ...]:
        """Return, in a log's q (one angle per continuous joint, Pinocchio's q otherwise), the
        index of each continuous joint's angle: Pinocchio's q holds its (cos, sin)."""
        out, k = [], 0
        for joint in self._model.joints[1:]:
            if joint.nq == 2 and joint.nv == 1:
                out.append(k)
                k += 1
            else:
                k += joint.nq
        return tuple(out)

    def frame_id(self, name: str) -> int:
        """Return a frame's index; raise FrameNotFound listing the frames otherwise."""
        if not self._model.existFrame(name):
            raise FrameNotFound(name, self.frame_names)
        return self._model.getFrameId(name)

    def parameters(self, **fields) -> ParameterSet:
        """Return a ParameterSet: which physical parameters are trainable.

        Args:
            **fields: the fields of a :class:`~graybox.robot.ParameterChoice` (masses,
                lengths, inertias, raw_inertias, gravity, drives, scalars), e.g.
                ``parameters(masses=True, scalars={"wall_stiffness": 500.0})``.

        Raises:
            GrayboxError: a keyword that is none of those fields (the text lists them).
        """
        known = [f.name for f in dataclasses.fields(ParameterChoice)]
        unknown = [k for k in fields if k not in known]
        if unknown:
            raise GrayboxError(
                f"unknown parameter choice(s) {', '.join(unknown)}; choose among {', '.join(known)}"
            )
        return build_parameter_set(self._model, ParameterChoice(**fields))

    def rigid_body(self, frame_ids: Sequence[int]) -> cs.Function:
        """Return the extension's rigid_body Function for these frames (cached)."""
        key = tuple(frame_ids)
        if key not in self._rigid_body:
            self._rigid_body[key] = extension.rigid_body_function(self._model, key)
        return self._rigid_body[key]

    def integrate_function(self) -> cs.Function:
        """Return Pinocchio's ``integrate(q, dq) -> q_next`` on SX (cached)."""
        if self._integrate is None:
            self._integrate = extension.integrate_function(self._model)
        return self._integrate

    def contact_rows(self, frames: Sequence[str], seed: int = 0) -> tuple[int, ...]:
        """Return the linear Jacobian rows (0=x, 1=y, 2=z) a point contact can move along.

        A planar robot's frames never move out of its plane, so its out-of-plane row is zero at
        every configuration and is dropped; a spatial robot keeps all three.
        """
        if not frames:
            return (0, 1, 2)
        model, data = self._model, self._model.createData()
        rng = np.random.default_rng(seed)
        used = np.zeros(3, dtype=bool)
        for _ in range(4):
            q = _random_configuration(model, rng)
            for name in frames:
                jac = pin.computeFrameJacobian(
                    model, data, q, self.frame_id(name), pin.LOCAL_WORLD_ALIGNED
                )
                used |= np.abs(jac[:3]).max(axis=1) > 1e-12
        return tuple(int(r) for r in np.flatnonzero(used))

    def forward_dynamics(
        self, contact: Contact | None = None, params: ParameterSet | None = None
    ) -> cs.Function:
        """Return ``ddq(q, v, tau, theta)``: the contact-projected forward dynamics of a mode.

        Args:
            contact: the mode's rigid frames and compliant surfaces (:class:`Contact`);
                None: free, plain ABA.
            params: trainable parameters (theta's meaning); None: none trainable (theta empty).
        """
        fn = self._ddq_builder(check_contact(contact), params)
        q, v = cs.SX.sym("q", self.nq), cs.SX.sym("v", self.nv)
        tau, theta = cs.SX.sym("tau", self.nv), cs.SX.sym("theta", _n_theta(params))
        ddq = fn(q, v, tau, theta)
        return cs.Function(
            "ddq", [q, v, tau, theta], [cs.densify(ddq)], ["q", "v", "tau", "theta"], ["ddq"]
        )

    def step(
        self,
        dt: float,
        actuated: Sequence[str],
        params: ParameterSet | None = None,
        contact: Contact | None = None,
        physics: Physics | None = None,
        *,
        name: str = "step",
        contact_forces: bool = False,
        generalized_force: bool = False,
    ) -> cs.Function:
        """Return ``step(x, u, theta) -> x_next``, x = [q; v], u the actuated joints' efforts.

        ``contact`` is the mode's rigid frames and compliant surfaces (:class:`Contact`; None:
        free). ``physics`` adds drives, joint limits, compliant ground contact, substeps and the
        integrator (``graybox.symbolic.physics``); None is the paper's explicit Euler step of
        the rigid body. ``contact_forces`` (with compliant ground contact) appends each ground
        frame's largest normal force over the step [N] to the output. ``generalized_force``
        makes u = [efforts; F] with F (nv,) a generalized force added to S^T efforts, held
        over the step like the efforts (graybox.nn.force).
        """
        contact = check_contact(contact)
        physics = physics if physics is not None else Physics()
        if physics.integrator not in INTEGRATORS or physics.substeps < 1:
            raise GrayboxError(
                f"integrator must be one of {', '.join(INTEGRATORS)} with "
                f"substeps >= 1, got {physics.integrator!r}, {physics.substeps}"
            )
        if dt <= 0:
            raise GrayboxError(f"dt must be positive, got {dt}")
        for joint in actuated:
            if joint not in self.joint_names:
                raise GrayboxError(
                    f"unknown actuated joint {joint!r}; joints: {', '.join(self.joint_names)}"
                )
            if self._model.joints[self._model.getJointId(joint)].nv != 1:
                raise GrayboxError(f"actuated joint {joint!r} must have one degree of freedom")
        ddq_of = self._ddq_builder(contact, params, physics, dt / physics.substeps)
        st = selection_matrix(self._model, actuated)
        if generalized_force:
            st = np.hstack([st, np.eye(self.nv)])
        n_forces = len(physics.ground.frames) if contact_forces and physics.ground else 0
        return step_function(
            name,
            self._model,
            self.integrate_function(),
            ddq_of,
            st,
            _n_theta(params),
            dt,
            physics.substeps,
            physics.integrator,
            n_forces,
            unroll_limit=physics.unroll_limit,
        )

    def geometry(
        self, ground: GroundContact, params: ParameterSet | None = None, name: str = "geometry"
    ) -> cs.Function:
        """Return ``geometry(x, theta) -> [phi; vn]``: each contact frame's signed distance to
        the ground [m] and normal velocity [m/s], by forward kinematics (the gates' features).
        """
        params = params if params is not None else self.parameters(masses=False)
        ids = [self.frame_id(f) for f in ground.frames]
        x = cs.SX.sym("x", self.nq + self.nv)
        theta = cs.SX.sym("theta", params.size)
        q, v = x[: self.nq], x[self.nq :]
        fn = self.rigid_body(ids)
        out = dict(
            zip(fn.name_out(), fn(q, v, cs.SX.zeros(self.nv), params.full_vector(theta, ids)))
        )
        pos, vel, _ = frame_kinematics(out, ids, ids, v)
        phi, vn = ground_geometry(ground, pos, vel)
        return cs.Function(
            name, [x, theta], [cs.densify(cs.vertcat(phi, vn))], ["x", "theta"], ["features"]
        )

    def _ddq_builder(self, contact: Contact, params, physics=None, h=None):
        mode = check_mode(contact.frames, self.frame_names)
        params = params if params is not None else self.parameters(masses=False)
        rows = contact.rows if contact.rows is not None else self.contact_rows(mode)
        compliant, damping = contact.compliant, contact.damping
        ids = [self.frame_id(n) for n in mode]

        def value(entry, theta):
            return params.value_expr(theta, entry) if isinstance(entry, str) else float(entry)

        ground = physics.ground if physics is not None else None
        ground_ids = [self.frame_id(f) for f in ground.frames] if ground is not None else []
        drives = physics.drives if physics is not None else ()
        friction_rows = physics is not None and physics.friction_constraint
        constrained = physics is not None and bool(
            physics.limits or ground or (friction_rows and any(d.friction != 0.0 for d in drives))
        )
        damped = [d for d in drives if d.damping != 0.0]
        implicit = physics is not None and physics.implicit_damping and bool(damped) and h

        def reference(frame_ids, p):
            """The rigid body's outputs at the neutral configuration (MuJoCo's qpos0)."""
            rigid = self.rigid_body(frame_ids)
            q0, zero = pin.neutral(self._model), np.zeros(self.nv)
            return dict(zip(rigid.name_out(), rigid(q0, zero, zero, p)))

        def ddq_of(q, v, tau, theta, record=None):
            if drives:  # gain and offset on the inputs, then the drives' own torques (q, v)
                tau = input_effort(drives, tau, lambda e: value(e, theta))
                tau = tau + drive_torque(
                    drives, q, v, lambda e: value(e, theta), self.nv, friction=not friction_rows
                )
            surfaces = [
                (self.frame_id(c.frame), c, value(c.stiffness, theta), value(c.damping, theta))
                for c in compliant
            ]
            frame_ids = frames_of([*ids, *ground_ids], surfaces)
            p = params.full_vector(theta, frame_ids)

            def val(e):
                return value(e, theta)

            def extra(out):
                return constraint_acceleration(
                    physics,
                    out,
                    q,
                    v,
                    frame_ids,
                    ground_ids,
                    lambda e: value(e, theta),
                    record,
                    reference(frame_ids, p) if friction_rows or physics.coupled else None,
                )

            return forward_dynamics_expr(
                self.rigid_body(frame_ids),
                q,
                v,
                tau,
                p,
                ids,
                rows,
                surfaces,
                damping,
                extra if constrained else None,
                frame_ids,
                (
                    (lambda out, ddq: implicit_damping(damped, out["M"], ddq, h, val))
                    if implicit
                    else None
                ),
            )

        return ddq_of


def _n_theta(params: ParameterSet | None) -> int:
    return 0 if params is None else params.size


def _random_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """Return a random configuration with unbounded joints drawn in [-1, 1]."""
    lo = np.where(np.isfinite(model.lowerPositionLimit), model.lowerPositionLimit, -1.0)
    hi = np.where(np.isfinite(model.upperPositionLimit), model.upperPositionLimit, 1.0)
    lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
    return pin.normalize(model, lo + (hi - lo) * rng.random(model.nq))
