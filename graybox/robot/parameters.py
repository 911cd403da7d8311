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
- ``pi:<link>:<k>`` (k = 0..9) the body's raw dynamic parameters (m, m c, I about the body
  origin), theta itself: what linear least squares on the joint-torque regressor identifies
  (not constrained to a physically valid body).
- ``armature:<joint>`` [kg m^2 or kg], the drive's reflected rotor inertia on the mass
  matrix's diagonal; ``damping:<joint>``, ``friction:<joint>``, ``stiffness:<joint>``: its
  viscous damping, Coulomb friction and spring (``graybox.symbolic.physics``); positive,
  theta = log(value). ``rest:<joint>``: the spring's rest position, theta itself.
  ``gain:<joint>`` (positive, theta = log) and ``offset:<joint>`` [N m or N] (theta itself):
  the applied effort is gain * commanded + offset.
- ``contact:<name>``, ``limit:<name>``: the compliant ground contact's and joint limits'
  stiffness, damping and friction coefficient; positive, theta = log(value).
  ``contact:radius:<frame>`` [m]: a contact frame's sphere radius (where its contact begins);
  positive, theta = log(value).
- ``<name>``, any other name: a further scalar (e.g. a wall's stiffness), positive;
  theta = log(value).

Kinds: :data:`LOG_KINDS` are positive (theta is the log); the others are theta itself.
:data:`GEOMETRIC_KINDS` are the URDF's own values (what an initial error perturbs).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as cs
import numpy as np
import pinocchio as pin

from graybox.errors import GrayboxError
from graybox.robot.inertia import body_scaled, log_cholesky_to_pi

LOG_KINDS = (
    "mass",
    "length",
    "scalar",
    "armature",
    "damping",
    "friction",
    "stiffness",
    "gain",
    "contact",
    "limit",
)
GEOMETRIC_KINDS = ("mass", "length", "inertia", "gravity", "scalar", "pi")


@dataclass(frozen=True, eq=False)
class ParameterSet:
    """A choice of trainable physical parameters of one robot.

    Attributes:
        names: entry names, shape (n_theta,).
        nominal: nominal physical values of the entries (units by kind, see module doc).
        kinds: the entry kinds (see the module docstring), one per entry.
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
            key, raw = f"inertia:{self.body_names[j]}:0", f"pi:{self.body_names[j]}:0"
            if key in entries:
                k0 = entries[key]
                parts.append(log_cholesky_to_pi(theta[k0 : k0 + 10]))
            elif raw in entries:
                parts.append(theta[entries[raw] : entries[raw] + 10])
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
        parts.append(self._armature(theta, entries))
        return cs.vertcat(*parts)

    def _armature(self, theta: cs.SX, entries: dict[str, int]) -> cs.SX:
        """The armature per velocity index: trainable entries, else the model's own."""
        model = self.model
        out = cs.SX(cs.DM(np.asarray(model.armature, dtype=float)))
        for j in range(1, model.njoints):
            i = entries.get(f"armature:{model.names[j]}")
            if i is not None:
                out[model.joints[j].idx_v] = cs.exp(theta[i])
        return out
