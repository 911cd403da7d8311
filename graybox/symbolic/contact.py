"""Contact-mode dynamics on casadi SX: the projected forward dynamics of the paper's appendix.

For a contact Jacobian J_c (rows chosen per contact) and joint-space terms A (mass matrix),
b + g (nonlinear effects) and generalized force tau, the paper's white-box acceleration is

    ddq = A^-1 (N_c^T (tau - b - g) - J_c^T Lambda_c Jdot_c qdot),
    Lambda_c = (J_c A^-1 J_c^T)^-1,  Jbar_c = A^-1 J_c^T Lambda_c,  N_c = I - Jbar_c J_c.

Expanding N_c^T = I - J_c^T Lambda_c J_c A^-1 gives the same value as

    ddq = ddq_free + A^-1 J_c^T lambda,  lambda = -Lambda_c (J_c ddq_free + Jdot_c qdot),

with ddq_free = A^-1 (tau - b - g) (Pinocchio's ABA). We build this second form: it is the same
function with fewer operations (tests check it against the literal formula and against
Pinocchio's KKT solver). Lambda_c^-1 + damping * I is solved by Cholesky, so rank-deficient
contact sets (toe and heel of one rigid foot) give finite accelerations with J ddq + Jdot qdot
~ 0, exactly as ``pin.forwardDynamics(..., damping)`` does.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as cs

DEFAULT_DAMPING = 1e-8  # [m/N per unit of J A^-1 J^T]: Tikhonov term of the contact solve


def projected_acceleration(ddq_free, minv_jt, jc, jdot_v, damping: float = DEFAULT_DAMPING):
    """Return the contact-projected ddq (nv, 1).

    Args:
        ddq_free: unconstrained acceleration A^-1 (tau - b - g), shape (nv, 1).
        minv_jt: A^-1 J_c^T, shape (nv, k).
        jc: contact Jacobian, shape (k, nv).
        jdot_v: Jdot_c qdot, shape (k, 1).
        damping: added to the diagonal of J_c A^-1 J_c^T before the solve.
    """
    if jc.shape[0] == 0:
        return ddq_free
    lam_inv = jc @ minv_jt + damping * cs.SX.eye(jc.shape[0])  # Lambda_c^-1 (damped)
    r = cs.chol(lam_inv)  # lam_inv = r^T r, r upper triangular
    rhs = jc @ ddq_free + jdot_v
    lam = -cs.solve(r, cs.solve(r.T, rhs))
    return ddq_free + minv_jt @ lam


@dataclass(frozen=True)
class CompliantContact:
    """A spring-damper surface touched by a frame, acting in the modes that list it.

    The white box applies it throughout such a mode (it pulls too when the frame is outside;
    the top gate decides where the mode holds); only the simulator's wall is one-sided.

    The surface is {p : normal . p = offset} in the world; the force on the frame is
    F = k (offset - normal . p) - b (normal . v) along ``normal`` (the paper's elastic wall:
    k (x0 - x) - b xdot). ``stiffness`` and ``damping`` are ParameterSet entry names (trainable)
    or numbers [N/m], [N s/m].
    """

    frame: str
    normal: tuple[float, float, float]
    offset: float
    stiffness: str | float
    damping: str | float


def compliant_acceleration(jac_lin, minv_jt_lin, frame_pos, v, normal, offset, k, b):
    """Return A^-1 J^T n F, the acceleration a compliant contact's force F adds (nv, 1).

    Args:
        jac_lin: the frame's linear Jacobian, shape (3, nv).
        minv_jt_lin: A^-1 of its transpose, shape (nv, 3).
        frame_pos: the frame's world position, shape (3, 1).
    """
    n = cs.DM(normal)
    force = k * (offset - n.T @ frame_pos) - b * (n.T @ jac_lin @ v)
    return minv_jt_lin @ n @ force
