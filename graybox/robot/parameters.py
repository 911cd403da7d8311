"""Trainable physical parameters of a robot and their map to the full rigid-body vector p.

The extension's ``rigid_body`` Function takes every physical parameter as an input ``p``
(see ``graybox/symbolic/native/api.cpp`` for its layout). A :class:`ParameterSet` chooses which
of them are trainable and how: a trainable vector ``theta`` (what an optimizer updates) maps to
``p`` through a casadi expression, so the non-trainable entries are constants that SX folds away.

Entries, their physical value and their theta (so that every theta is physically valid):

- ``mass:<link>``     body mass [kg]; theta = log(m). Scales m, m c and I together.
- ``length:<link>``   link length [m]: distance to its child joint (or its farthest attached
  frame); theta = log(L). With s = L / L_nominal, the child joint placements, the attached
  frames and the centre of mass scale by s, the inertia about the centre of mass by s^2.
- ``inertia:<link>:<k>`` (k = 0..9) the body's log-Cholesky coordinates (dimensionless); the
  physical value is theta itself. Any theta is a valid body.
- ``gravity:roll`` / ``gravity:pitch`` [rad], a tilt of the gravity vector about world x / y
  (e.g. an unknown rail or base inclination); theta is the angle.
- ``<name>`` for extra scalars (e.g. a wall's stiffness), positive; theta = log(value).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as cs
import numpy as np
import pinocchio as pin

from graybox.errors import GrayboxError
from graybox.robot.inertia import body_scaled, log_cholesky_to_pi, pi_to_log_cholesky

LOG_KINDS = ("mass", "length", "scalar")
DUMMY_MASS_RATIO = 1e-4  # masses=True skips links lighter than this fraction of the heaviest


@dataclass(frozen=True, eq=False)
class ParameterSet:
    """A choice of trainable physical parameters of one robot.

    Attributes:
        names: entry names, shape (n_theta,).
        nominal: nominal physical values of the entries (units by kind, see module doc).
        kinds: "mass" | "length" | "inertia" | "gravity" | "scalar" per entry.
    """

    names: tuple[str, ...]
    nominal: np.ndarray
    kinds: tuple[str, ...]
    model: pin.Model = field(repr=False)
    body_names: tuple[str, ...] = field(repr=False)

    @property
    def size(self) -> int:
        """Return n_theta."""
        return len(self.names)

    @property
    def theta_nominal(self) -> np.ndarray:
        """Return theta at the nominal physical values, shape (n_theta,)."""
        return self.to_theta(self.nominal)

    def to_theta(self, values: Sequence[float]) -> np.ndarray:
        """Map physical values (n_theta,) to theta (n_theta,)."""
        values = np.array(values, dtype=float)
        if values.shape != (self.size,):
            raise GrayboxError(f"expected {self.size} parameter values, got shape {values.shape}")
        log = np.array([k in LOG_KINDS for k in self.kinds], dtype=bool)
        if np.any(values[log] <= 0):
            bad = [n for n, v, lg in zip(self.names, values, log) if lg and v <= 0]
            raise GrayboxError(f"parameters must be positive: {', '.join(bad)}")
        out = values.copy()
        out[log] = np.log(values[log])
        return out

    def physical(self, theta) -> np.ndarray:
        """Map theta (n_theta,) (numpy or torch) back to physical values."""
        theta = np.array(theta.detach().cpu() if hasattr(theta, "detach") else theta, dtype=float)
        out = theta.copy()
        log = np.array([k in LOG_KINDS for k in self.kinds], dtype=bool)
        out[log] = np.exp(theta[log])
        return out

    def index(self, name: str) -> int:
        """Return the position of entry ``name`` in theta."""
        try:
            return self.names.index(name)
        except ValueError:
            raise GrayboxError(
                f"unknown parameter {name!r}; have: {', '.join(self.names)}"
            ) from None

    def value_expr(self, theta: cs.SX, name: str):
        """Return the physical value of entry ``name`` as a casadi expression of theta."""
        i = self.index(name)
        return cs.exp(theta[i]) if self.kinds[i] in LOG_KINDS else theta[i]

    def full_vector(self, theta: cs.SX, frame_ids: Sequence[int]) -> cs.SX:
        """Return the extension's p (see api.cpp) as an expression of theta.

        Args:
            theta: symbolic trainable vector, shape (n_theta, 1).
            frame_ids: the frames requested from the extension, in order.
        """
        model = self.model
        entries = dict(zip(self.names, range(self.size)))

        def scale(kind: str, joint: int):
            i = entries.get(f"{kind}:{self.body_names[joint]}") if joint > 0 else None
            if i is None:
                return 1.0
            return cs.exp(theta[i]) / float(self.nominal[i])

        parts = []
        for j in range(1, model.njoints):
            pi_nom = model.inertias[j].toDynamicParameters()
            key = f"inertia:{self.body_names[j]}:0"
            if key in entries:
                k0 = entries[key]
                parts.append(log_cholesky_to_pi(theta[k0 : k0 + 10]))
            else:
                parts.append(body_scaled(pi_nom, scale("mass", j), scale("length", j)))
            parent_scale = scale("length", model.parents[j])
            parts.append(parent_scale * cs.DM(model.jointPlacements[j].translation))
        for f in frame_ids:
            frame = model.frames[f]
            parts.append(scale("length", frame.parentJoint) * cs.DM(frame.placement.translation))
        gravity = cs.DM(model.gravity.linear)
        if "gravity:roll" in entries or "gravity:pitch" in entries:
            roll = theta[entries["gravity:roll"]] if "gravity:roll" in entries else 0
            pitch = theta[entries["gravity:pitch"]] if "gravity:pitch" in entries else 0
            rx = cs.vertcat(
                cs.horzcat(1, 0, 0),
                cs.horzcat(0, cs.cos(roll), -cs.sin(roll)),
                cs.horzcat(0, cs.sin(roll), cs.cos(roll)),
            )
            ry = cs.vertcat(
                cs.horzcat(cs.cos(pitch), 0, cs.sin(pitch)),
                cs.horzcat(0, 1, 0),
                cs.horzcat(-cs.sin(pitch), 0, cs.cos(pitch)),
            )
            gravity = rx @ ry @ gravity
        parts.append(gravity)
        return cs.vertcat(*parts)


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


def build_parameter_set(
    model: pin.Model,
    masses: bool | Sequence[str] = True,
    lengths: Sequence[str] = (),
    inertias: bool | Sequence[str] = False,
    gravity: Sequence[str] = (),
    extra: dict[str, float] | None = None,
) -> ParameterSet:
    """Return the ParameterSet of the given choice (see ``Robot.parameters``)."""
    bodies = body_names(model)
    joint_of = {name: j for j, name in enumerate(bodies) if j > 0}

    def pick(choice, what: str) -> list[int]:
        if choice is True:
            # Massless or near-massless dummy links (a planar root chain) are not parameters.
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

    names, nominal, kinds = [], [], []

    def add(name: str, value: float, kind: str) -> None:
        names.append(name), nominal.append(float(value)), kinds.append(kind)

    inertia_joints = pick(inertias, "inertias")
    for j in pick(masses, "masses"):
        if j in inertia_joints:
            continue
        if model.inertias[j].mass <= 0:
            raise GrayboxError(f"link {bodies[j]!r} has zero mass: it cannot be scaled")
        add(f"mass:{bodies[j]}", model.inertias[j].mass, "mass")
    for j in pick(list(lengths), "lengths"):
        if j in inertia_joints:
            raise GrayboxError(f"link {bodies[j]!r}: choose either its length or its inertia")
        add(f"length:{bodies[j]}", link_length(model, j), "length")
    for j in inertia_joints:
        try:
            coords = pi_to_log_cholesky(model.inertias[j].toDynamicParameters())
        except ValueError as exc:
            raise GrayboxError(
                f"link {bodies[j]!r}: {exc}; it cannot be an inertia parameter"
            ) from None
        for k in range(10):
            add(f"inertia:{bodies[j]}:{k}", coords[k], "inertia")
    for axis in gravity:
        if axis not in ("roll", "pitch"):
            raise GrayboxError(f"gravity tilt axis must be 'roll' or 'pitch', got {axis!r}")
        add(f"gravity:{axis}", 0.0, "gravity")
    for name, value in (extra or {}).items():
        add(name, value, "scalar")
    if len(set(names)) != len(names):
        raise GrayboxError(f"duplicated parameter names: {names}")
    return ParameterSet(
        tuple(names), np.array(nominal, dtype=float), tuple(kinds), model.copy(), bodies
    )
