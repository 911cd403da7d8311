"""The physics a roboticist adds to the rigid body: drives, joint limits, compliant ground contact.

Every function is pure: casadi SX expressions from the rigid body's terms (joint positions and
velocities, frame positions and Jacobians, the inverse mass matrix) and parameter values, each
a number (a known value) or an expression of the trainable theta.

- Drives (per actuated joint j): viscous damping, Coulomb friction and an optional spring,
  ``tau_j = -b v_j - mu tanh(v_j / v_s) - k (q_j - q0)``, or with ``friction_constraint``
  MuJoCo's friction loss instead of the tanh (:func:`friction_acceleration`); the armature
  (reflected rotor inertia) is not a torque but an input of the mass matrix (the
  extension's ``p``).
  Coulomb friction is smoothed by ``tanh(v / v_s)`` with ``v_s`` = :data:`FRICTION_SMOOTHING`
  [rad/s or m/s]: within about ``v_s`` of rest the friction grows linearly, beyond ``3 v_s``
  it is within 1 % of ``mu sign(v)``.
- Joint limits and ground contact are compliant, one-sided constraints at the acceleration
  level, the way MuJoCo's soft constraints are: a constraint coordinate ``c`` (a joint past its
  limit; a contact frame's normal and tangential motion) has a reference acceleration, a
  spring-damper ``a_ref = k r - b c_dot`` (``r`` the penetration; friction rows: ``-b c_dot``),
  and gets the force ``f = d (a_ref - a_c) / A_cc`` that moves its acceleration ``a_c`` (from
  the inputs, drives and rigid-body terms) the share ``d`` = :data:`IMPEDANCE` of the way to
  ``a_ref``; ``A_cc = J M^-1 J^T`` is the coordinate's inverse effective mass, so ``k`` [1/s^2]
  and ``b`` [1/s] mean the same on any link. Limit forces never pull (``f >= 0``, 0 without
  penetration). A contact's Coulomb friction is its friction pyramid, MuJoCo's default cone:
  the constraint rows are the edges ``n +- mu t`` (t each tangent the frame can move along),
  each with ``f >= 0``, so the normal force is the edges' sum and the friction ``mu`` times
  their difference. Each row is solved on its own, with MuJoCo's regularizer R = (1 - d) / d A
  (the coupling between simultaneous rows is left out: a Jacobi step, not MuJoCo's full solve;
  measured on the Hopper it predicts MuJoCo's contact labels 96 % of the time).
- Ground contact geometry: each contact frame is a sphere of radius ``r``; its signed distance
  to the plane ``n . p = offset`` is ``phi = n . p - offset - r``, its penetration ``-phi``.
  ``r`` is a Value too: a trainable ``contact:radius:<frame>`` moves where contact begins.

The defaults of ``k`` and ``b`` (``[whitebox]`` specs) are MuJoCo's default solref (time
constant 0.02 s, damping ratio 1) at d = 0.95: k = 1 / (d tc)^2 * d = 2632, b = 2 / (d tc) = 105.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as cs

from graybox.symbolic.soft_constraints import (
    FRICTION_LOSS_DAMPING,
    SOLIMP,
    coupled_acceleration,
)
from graybox.vocabulary import Integrator, choices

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
        gain, offset: the applied effort is gain * commanded + offset [-, N m or N]
            (:func:`input_effort`).
        effort_limit: the applied effort is clipped into [-limit, limit] (a drive that
            saturates, as MuJoCo's ``actuatorfrcrange``); inf: never.
    """

    joint: str
    idx_q: int
    idx_v: int
    damping: Value = 0.0
    friction: Value = 0.0
    stiffness: Value = 0.0
    rest: Value = 0.0
    gain: Value = 1.0
    offset: Value = 0.0
    effort_limit: float = math.inf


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
        frames: contact frame names; radius: each frame's sphere radius [m], a number or an
            entry name.
        stiffness: k [1/s^2]; damping: b [1/s]; friction: mu; each a number or entry name.
        normal, offset: the plane.
        tangents: the directions friction acts along (default: two orthogonal to the normal;
            a planar robot gives only its in-plane one: the other has no Jacobian row).
    """

    frames: tuple[str, ...]
    radius: tuple[Value, ...]
    stiffness: Value
    damping: Value
    friction: Value
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)
    offset: float = 0.0
    tangents: tuple[tuple[float, float, float], ...] = ()

    def friction_directions(self) -> tuple[tuple[float, float, float], ...]:
        """The tangents friction acts along."""
        return self.tangents or tuple(_tangents(self.normal))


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
        implicit_damping: integrate the drives' viscous damping implicitly, as MuJoCo's
            Euler integrator does (``eulerdamp``): the step's acceleration a becomes
            (M + h D)^-1 M a, D the drives' damping on their velocity coordinates, h the
            substep (see :func:`implicit_damping`).
        friction_constraint: a drive's Coulomb friction is MuJoCo's friction loss, a soft
            constraint row on its joint (:func:`friction_acceleration`), not the smoothed
            torque of :func:`drive_torque`.
        coupled: every friction-loss, limit and contact row solved together, as MuJoCo does
            (:mod:`graybox.symbolic.soft_constraints`); False: each limit and contact row
            alone, the friction rows among themselves.
        unroll_limit: above this many SX operations (one substep's times the substeps) the
            substeps are not unrolled: the step becomes an MX loop calling one SX substep
            function, so the generated C and its VJP hold one substep instead of all of them
            (solo12 with 4 feet and 5 substeps: 109k operations unrolled). Below it the
            unrolled SX is kept (the Hopper's: 8.9k). A build choice: both are the same step.
    """

    substeps: int = 1
    integrator: str = "euler"
    drives: tuple[Drive, ...] = ()
    limits: tuple[JointLimit, ...] = ()
    limit_stiffness: Value = 2500.0
    limit_damping: Value = 100.0
    ground: GroundContact | None = None
    implicit_damping: bool = False
    friction_constraint: bool = False
    coupled: bool = False
    unroll_limit: float = 40_000

    @property
    def is_paper(self) -> bool:
        """Whether this is the paper's white box: one explicit Euler step, nothing added."""
        return (self.substeps, self.integrator) == (1, "euler") and not (
            self.drives or self.limits or self.ground
        )


INTEGRATORS = choices(Integrator)


def input_effort(drives: Sequence[Drive], tau, value):
    """Return the generalized input with each drive's gain and offset applied (nv, 1):
    tau_j -> gain_j * tau_j + offset_j on the drive's velocity coordinate (tau = S^T u, plus
    a generalized-force residual's F where there is one, which the gain then scales too),
    clipped into the drive's effort limit where it has one."""
    mapped = [d for d in drives if d.gain != 1.0 or d.offset != 0.0]
    limited = [d for d in drives if math.isfinite(d.effort_limit)]
    if not mapped and not limited:
        return tau
    out = cs.SX(tau)
    for d in mapped:
        out[d.idx_v] = value(d.gain) * tau[d.idx_v] + value(d.offset)
    for d in limited:
        out[d.idx_v] = cs.fmin(cs.fmax(out[d.idx_v], -d.effort_limit), d.effort_limit)
    return out


def drive_torque(drives: Sequence[Drive], q, v, value, nv: int, friction: bool = True):
    """Return the drives' generalized force (nv, 1); ``value(entry)`` evaluates a Value.
    ``friction`` False leaves the Coulomb term out (a friction-loss constraint holds it)."""
    tau = cs.SX.zeros(nv, 1)
    for d in drives:
        qj, vj = q[d.idx_q], v[d.idx_v]
        t = -value(d.damping) * vj
        if friction:
            t = t - value(d.friction) * cs.tanh(vj / FRICTION_SMOOTHING)
        t = t - value(d.stiffness) * (qj - value(d.rest))
        tau[d.idx_v] += t
    return tau


def implicit_damping(drives: Sequence[Drive], mass, ddq, h: float, value):
    """Return the acceleration of MuJoCo's Euler step with implicit damping (nv, 1):
    (M + h D)^-1 M ddq = ddq - (M + h D)^-1 h D ddq, with D = diag(b_j) on the drives'
    velocity coordinates, ``mass`` M (armature included) and ``ddq`` the explicit
    acceleration, every force (drives, limits, contact) in it. ``value`` evaluates a Value.
    """
    nv = mass.shape[0]
    d = cs.SX.zeros(nv, 1)
    for dr in drives:
        d[dr.idx_v] += value(dr.damping)
    r = cs.chol(mass + h * cs.diag(d))  # M + h D = r^T r
    return ddq - cs.solve(r, cs.solve(r.T, h * d * ddq))


def ground_geometry(ground: GroundContact, positions, velocities, value=float):
    """Return (signed distances phi (n,), normal velocities (n,)) of the contact frames, from
    their world positions and velocities (3 each, stacked); ``value`` evaluates a radius."""
    n = cs.DM(ground.normal)
    phi, vn = [], []
    for i, r in enumerate(ground.radius):
        p, pdot = positions[3 * i : 3 * i + 3], velocities[3 * i : 3 * i + 3]
        phi.append(n.T @ p - ground.offset - value(r))
        vn.append(n.T @ pdot)
    return cs.vertcat(*phi), cs.vertcat(*vn)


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


IMPEDANCE = 0.95  # d: the share of the reference acceleration a soft constraint achieves


def _soft_force(a_ref, a_unc, inv_mass, d=IMPEDANCE):
    """The force of a soft constraint on one coordinate: d (a_ref - a_unc) / A, with A the
    coordinate's inverse effective mass (MuJoCo's solution for one constraint)."""
    return d * (a_ref - a_unc) / inv_mass


def constraint_acceleration(
    physics: Physics,
    out: dict,
    q,
    v,
    frame_ids: Sequence[int],
    ground_ids: Sequence[int],
    value,
    record: list | None = None,
    reference: dict | None = None,
):
    """Return the acceleration (nv, 1) the joint limits, the friction loss and the ground
    contact add.

    Both are soft constraints on ``a0 = out["ddq_chol"]``, the acceleration of the inputs,
    the drives (in the rigid body's tau) and the rigid-body terms (see the module docstring).
    M^-1 enters through the sparse Cholesky solves the extension makes (``Minv_Jt``) and, for
    the limited joints, a dense Cholesky of M.

    Args:
        out: the rigid body's outputs by name (M, ddq_chol, frame positions, J, Jdot v,
            M^-1 J^T).
        frame_ids: the frames the rigid body was built for; ground_ids: the ground's frames.
        value: evaluates a Value (a number, or an entry of theta).
        record: receives (ground frame index, normal force [N]) per ground frame.
        reference: the rigid body's outputs at the reference (neutral) configuration, for the
            regularizers (MuJoCo's ``dof_invweight0`` and ``body_invweight0``; None: the
            friction rows take the current inertia). Required when ``physics.coupled``.
    """
    if physics.coupled:
        return coupled_acceleration(
            physics, out, q, v, frame_ids, ground_ids, value, record, reference
        )
    mass0 = reference["M"] if reference is not None else None
    a0 = out["ddq_chol"]
    dq = cs.SX.zeros(a0.shape[0], 1)
    factors: list = []

    def factor():  # M's Cholesky factor, once for the limit and the friction rows
        if not factors:
            factors.append(cs.chol(out["M"]))
        return factors[0]

    if physics.limits:
        dq += _limit_acceleration(physics, out["M"], q, v, a0, value, factor())
    if physics.friction_constraint and any(d.friction != 0.0 for d in physics.drives):
        weight = None
        if mass0 is not None:  # diag(M0^-1) of the friction rows' joints
            r0 = cs.chol(mass0)
            weight = []
            for dr in physics.drives:
                if dr.friction != 0.0:
                    ej = cs.DM.zeros(mass0.shape[0], 1)
                    ej[dr.idx_v] = 1.0
                    weight.append(cs.solve(r0, cs.solve(r0.T, ej))[dr.idx_v])
        dq += friction_acceleration(physics.drives, out["M"], v, a0, value, weight, factor())
    g = physics.ground
    if g is not None:
        dq += _soft_ground(g, out, v, a0, frame_ids, ground_ids, value, record)
    return dq


# MuJoCo's defaults for a joint's friction loss row: solref (0.02 s, damping ratio 1) and
# solimp's d0 = 0.9 (a friction row has no violation, so its impedance is d0): the reference
# acceleration is -b v with b = 2 / (d_max tc), d_max = 0.95.
FRICTION_LOSS_IMPEDANCE = SOLIMP[0]  # d


FRICTION_SWEEPS = 12  # projected Gauss-Seidel sweeps over the friction rows


def friction_acceleration(drives: Sequence[Drive], mass, v, a0, value, inv_weight=None, chol=None):
    """Return the acceleration (nv, 1) of the drives' friction loss, MuJoCo's way: per
    joint j a soft constraint row with reference acceleration -b v_j, regularizer
    R_j = (1 - d) / d w_j, force |f_j| <= mu_j, the rows solved together as MuJoCo's dual
    problem min 1/2 f^T (A + R) f + f^T (a0 - a_ref), A = E^T M^-1 E, by
    :data:`FRICTION_SWEEPS` projected Gauss-Seidel sweeps. A sliding row gives
    -mu_j sign(v_j + a0_j / b) (the velocity the step heads for); rows near rest hold their
    joints together (static friction). ``inv_weight`` w (n_rows,): MuJoCo's
    ``dof_invweight0``, the inverse inertia at the reference configuration (None: the
    current A_jj). ``chol``: M's Cholesky factor r (M = r^T r), if already at hand."""
    b, d = FRICTION_LOSS_DAMPING, FRICTION_LOSS_IMPEDANCE
    rows = [dr for dr in drives if dr.friction != 0.0]
    r = cs.chol(mass) if chol is None else chol  # M = r^T r
    e = cs.DM.zeros(mass.shape[0], len(rows))
    for i, dr in enumerate(rows):
        e[dr.idx_v, i] = 1.0
    cols = cs.solve(r, cs.solve(r.T, e))  # M^-1 E (nv, n)
    a = e.T @ cols  # A (n, n)
    idx = [dr.idx_v for dr in rows]
    mu = [value(dr.friction) for dr in rows]
    w = [a[i, i] for i in range(len(rows))] if inv_weight is None else list(inv_weight)
    diag = [a[i, i] + (1 - d) / d * w[i] for i in range(len(rows))]
    rhs = [a0[j] + b * v[j] for j in idx]  # a0 - a_ref
    f = [0] * len(rows)
    for _ in range(FRICTION_SWEEPS):
        for i in range(len(rows)):
            g = rhs[i] + sum(a[i, k] * f[k] for k in range(len(rows)) if k != i)
            f[i] = cs.fmin(cs.fmax(-g / diag[i], -mu[i]), mu[i])
    return cols @ cs.vertcat(*f)


def _limit_acceleration(physics: Physics, mass, q, v, a0, value, chol):
    """Each limited joint's soft constraint, through its column of M^-1."""
    k, b = value(physics.limit_stiffness), value(physics.limit_damping)
    r = chol  # M = r^T r
    dq = 0
    for lim in physics.limits:
        i, j = lim.idx_q, lim.idx_v
        e = cs.DM.zeros(mass.shape[0], 1)
        e[j] = 1.0
        col = cs.solve(r, cs.solve(r.T, e))  # M^-1 e_j
        f = 0
        if lim.lower > -float("inf"):
            pen = lim.lower - q[i]
            push = cs.fmax(0, _soft_force(k * pen - b * v[j], a0[j], col[j]))
            f = f + cs.if_else(pen > 0, push, 0)
        if lim.upper < float("inf"):
            pen = q[i] - lim.upper
            push = cs.fmax(0, _soft_force(k * pen + b * v[j], -a0[j], col[j]))
            f = f - cs.if_else(pen > 0, push, 0)
        dq = dq + col * f
    return dq


def _soft_ground(g: GroundContact, out, v, a0, frame_ids, ground_ids, value, record=None):
    """The ground's acceleration: each frame's friction pyramid (MuJoCo's default cone), its
    edges ``n +- mu t`` soft constraints with ``f >= 0`` solved one by one; the frames' normal
    forces are appended to ``record`` if given."""
    k, b, mu = value(g.stiffness), value(g.damping), value(g.friction)
    n = cs.DM(g.normal)
    dq = 0
    for c, f_id in enumerate(ground_ids):
        i = list(frame_ids).index(f_id)
        jac, jdv = out["J"][6 * i : 6 * i + 3, :], out["Jdot_v"][6 * i : 6 * i + 3]
        minv_jt = out["Minv_Jt"][:, 6 * i : 6 * i + 3]  # M^-1 J^T, linear rows
        inv_a = jac @ minv_jt  # J M^-1 J^T (3 x 3)
        pen = g.offset + value(g.radius[c]) - n.T @ out["frame_pos"][3 * i : 3 * i + 3]
        edges = [n + sign * mu * cs.DM(t) for t in g.friction_directions() for sign in (1, -1)]
        force, f_normal = 0, 0
        for e in edges:
            f = _soft_force(
                k * pen - b * (e.T @ jac @ v),
                e.T @ (jac @ a0 + jdv),
                (e.T @ inv_a @ e) * (1 + (1 - IMPEDANCE) / IMPEDANCE),
                d=1.0,
            )
            f = cs.if_else(pen > 0, cs.fmax(0, f), 0)
            force, f_normal = force + f * e, f_normal + f
        if record is not None:
            record.append((c, f_normal))
        dq = dq + minv_jt @ force
    return dq


def _tangents(normal) -> list[tuple[float, float, float]]:
    """Two unit vectors orthogonal to ``normal`` and to each other."""
    import numpy as np

    n = np.asarray(normal, dtype=float)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = a - n * (a @ n)
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    return [tuple(t1), tuple(t2)]
