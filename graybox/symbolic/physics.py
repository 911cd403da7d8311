"""The physics a roboticist adds to the rigid body: drives, joint limits, compliant ground contact.

Every function is pure: casadi SX expressions from the rigid body's terms (joint positions and
velocities, frame positions and Jacobians, the inverse mass matrix) and parameter values, each
a number (a known value) or an expression of the trainable theta.

- Drives (per actuated joint j): viscous damping, smoothed Coulomb friction and an optional
  spring, ``tau_j = -b v_j - mu tanh(v_j / v_s) - k (q_j - q0)``; the armature (reflected
  rotor inertia) is not a torque but an input of the mass matrix (the extension's ``p``).
  Coulomb friction is smoothed by ``tanh(v / v_s)`` with ``v_s`` = :data:`FRICTION_SMOOTHING`
  [rad/s or m/s]: within about ``v_s`` of rest the friction grows linearly, beyond ``3 v_s``
  it is within 1 % of ``mu sign(v)``.
- Joint limits: one-sided, compliant, at the acceleration level like MuJoCo's soft limits:
  past a limit by ``r`` the joint gets ``tau = (k r - b v_into) / (M^-1)_jj`` (never pulling),
  so that its own acceleration changes by ``k r - b v_into`` whatever its inertia; ``k``
  [1/s^2] and ``b`` [1/s] are shared by the joints.
- Ground contact: each contact frame is a sphere of radius ``r`` on a plane ``n . p = offset``.
  Its signed distance is ``phi = n . p - offset - r``; while ``phi < 0`` the ground pushes with
  ``f_n = max(0, -k phi - b n . pdot)`` (a spring-damper that never pulls) and rubs with
  smoothed Coulomb friction ``f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2)``, ``v_t`` the
  tangential velocity and ``v_s`` = :data:`FRICTION_SMOOTHING` [m/s].
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as cs

FRICTION_SMOOTHING = 0.01  # v_s [rad/s or m/s] of the smoothed Coulomb friction (see above)
Value = float | str  # a known number, or the name of a ParameterSet entry (trainable)


@dataclass(frozen=True)
class Drive:
    """One actuated joint's drive terms, each a known number or a trainable entry's name.

    Attributes:
        joint: the joint's name; idx_q, idx_v: its position and velocity index.
        damping: viscous damping b [N m s/rad or N s/m].
        friction: Coulomb friction mu [N m or N].
        stiffness: spring k [N m/rad or N/m]; rest: its rest position q0 [rad or m].
    """

    joint: str
    idx_q: int
    idx_v: int
    damping: Value = 0.0
    friction: Value = 0.0
    stiffness: Value = 0.0
    rest: Value = 0.0


@dataclass(frozen=True)
class JointLimit:
    """The position range [lower, upper] of a one-dof joint (a limit may be infinite)."""

    joint: str
    idx_q: int
    idx_v: int
    lower: float
    upper: float


@dataclass(frozen=True)
class GroundContact:
    """The ground plane ``normal . p = offset`` and the contact frames that touch it.

    Attributes:
        frames: contact frame names; radius: each frame's sphere radius [m].
        stiffness: k [N/m]; damping: b [N s/m]; friction: mu; each a number or entry name.
    """

    frames: tuple[str, ...]
    radius: tuple[float, ...]
    stiffness: Value
    damping: Value
    friction: Value
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)
    offset: float = 0.0


@dataclass(frozen=True)
class Physics:
    """What a white-box step models beyond the paper's rigid body.

    Attributes:
        substeps: integration steps per sample interval (the step is dt / substeps).
        integrator: "euler" (the paper's: q advances with the old velocity) or
            "semi_implicit" (q advances with the new velocity, as MuJoCo's Euler integrator).
        drives: the actuated joints' drive terms.
        limits: joint ranges enforced by compliant limits; limit_stiffness, limit_damping:
            their k [1/s^2] and b [1/s].
        ground: compliant ground contact (None: contacts are the modes' rigid constraints).
    """

    substeps: int = 1
    integrator: str = "euler"
    drives: tuple[Drive, ...] = ()
    limits: tuple[JointLimit, ...] = ()
    limit_stiffness: Value = 2500.0
    limit_damping: Value = 100.0
    ground: GroundContact | None = None

    @property
    def is_paper(self) -> bool:
        """Whether this is the paper's white box: one explicit Euler step, nothing added."""
        return (self.substeps, self.integrator) == (1, "euler") and not (
            self.drives or self.limits or self.ground)


INTEGRATORS = ("euler", "semi_implicit")


def drive_torque(drives: Sequence[Drive], q, v, value, nv: int):
    """Return the drives' generalized force (nv, 1); ``value(entry)`` evaluates a Value."""
    tau = cs.SX.zeros(nv, 1)
    for d in drives:
        qj, vj = q[d.idx_q], v[d.idx_v]
        t = -value(d.damping) * vj - value(d.friction) * cs.tanh(vj / FRICTION_SMOOTHING)
        t = t - value(d.stiffness) * (qj - value(d.rest))
        tau[d.idx_v] += t
    return tau


def limit_torque(limits: Sequence[JointLimit], q, v, minv, k, b, nv: int):
    """Return the joint limits' generalized force (nv, 1), with ``minv`` = M^-1 (nv, nv)."""
    tau = cs.SX.zeros(nv, 1)
    for lim in limits:
        qj, vj = q[lim.idx_q], v[lim.idx_v]
        accel = 0
        if lim.lower > -float("inf"):  # below the lower limit: push up, damp downward motion
            pen = lim.lower - qj
            accel = accel + cs.if_else(pen > 0, cs.fmax(0, k * pen - b * vj), 0)
        if lim.upper < float("inf"):
            pen = qj - lim.upper
            accel = accel - cs.if_else(pen > 0, cs.fmax(0, k * pen + b * vj), 0)
        tau[lim.idx_v] += accel / minv[lim.idx_v, lim.idx_v]
    return tau


def ground_geometry(ground: GroundContact, positions, velocities):
    """Return (signed distances phi (n,), normal velocities (n,)) of the contact frames, from
    their world positions and velocities (3 each, stacked)."""
    n = cs.DM(ground.normal)
    phi, vn = [], []
    for i, r in enumerate(ground.radius):
        p, pdot = positions[3 * i : 3 * i + 3], velocities[3 * i : 3 * i + 3]
        phi.append(n.T @ p - ground.offset - r)
        vn.append(n.T @ pdot)
    return cs.vertcat(*phi), cs.vertcat(*vn)


def ground_forces(ground: GroundContact, positions, velocities, k, b, mu):
    """Return each frame's contact force in the world (3 per frame, stacked)."""
    n = cs.DM(ground.normal)
    phi, vn = ground_geometry(ground, positions, velocities)
    forces = []
    for i in range(len(ground.radius)):
        pdot = velocities[3 * i : 3 * i + 3]
        f_n = cs.if_else(phi[i] < 0, cs.fmax(0, -k * phi[i] - b * vn[i]), 0)
        v_t = pdot - vn[i] * n
        slip = cs.sqrt(cs.sumsqr(v_t) + FRICTION_SMOOTHING**2)
        forces.append(f_n * n - mu * f_n * v_t / slip)
    return cs.vertcat(*forces)


def frame_kinematics(out: dict, frame_ids: Sequence[int], wanted: Sequence[int], v):
    """Return (positions, velocities, linear Jacobians) of the ``wanted`` frames from the
    rigid body's outputs (``frame_ids``: the frames it was built for, in order)."""
    pos, vel, jacs = [], [], []
    for f in wanted:
        i = list(frame_ids).index(f)
        jac = out["J"][6 * i : 6 * i + 3, :]
        pos.append(out["frame_pos"][3 * i : 3 * i + 3])
        vel.append(jac @ v)
        jacs.append(jac)
    return cs.vertcat(*pos), cs.vertcat(*vel), jacs


def passive_torque(physics: Physics, out: dict, q, v, frame_ids: Sequence[int],
                   ground_ids: Sequence[int], value, nv: int):
    """Return the generalized force of the drives, joint limits and ground contact (nv, 1).

    Args:
        out: the rigid body's outputs by name (M^-1, frame positions and Jacobians).
        frame_ids: the frames the rigid body was built for; ground_ids: the ground's frames.
        value: evaluates a Value (a number, or an entry of theta).
    """
    tau = drive_torque(physics.drives, q, v, value, nv)
    if physics.limits:
        tau += limit_torque(physics.limits, q, v, out["Minv"], value(physics.limit_stiffness),
                            value(physics.limit_damping), nv)
    g = physics.ground
    if g is not None:
        pos, vel, jacs = frame_kinematics(out, frame_ids, ground_ids, v)
        forces = ground_forces(g, pos, vel, value(g.stiffness), value(g.damping),
                               value(g.friction))
        for i, jac in enumerate(jacs):
            tau += jac.T @ forces[3 * i : 3 * i + 3]
    return tau
