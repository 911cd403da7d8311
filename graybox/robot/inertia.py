"""Physically consistent parameterizations of a rigid body's 10 dynamic parameters.

Pinocchio's dynamic parameters of a body are pi = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy,
I_xz, I_yz, I_zz], with I the rotational inertia about the body frame's origin.

The log-Cholesky map (Rucker & Wensing, "Smooth parameterization of rigid-body inertia", RA-L
2022) sends any theta in R^10 to a pi whose pseudo-inertia J = [[Sigma, h], [h^T, m]] is positive
definite, i.e. a physically valid body (positive mass, triangle inequalities). Every function
here is written on casadi SX/MX/DM or numpy arrays alike.
"""

from __future__ import annotations

import casadi as cs
import numpy as np


def body_scaled(pi_nominal: np.ndarray, mass_scale, length_scale) -> cs.SX:
    """Return pi of a body whose mass is scaled by r and whose size by s.

    The centre of mass moves to s * c and the rotational inertia about the centre of mass
    becomes r * s^2 * I_C (a body stretched uniformly along its own frame), so the result is
    physically valid whenever the nominal body is and r, s > 0.

    Args:
        pi_nominal: nominal dynamic parameters, shape (10,).
        mass_scale: r, a casadi scalar or float.
        length_scale: s, a casadi scalar or float.
    """
    m = float(pi_nominal[0])
    c = np.asarray(pi_nominal[1:4]) / m if m > 0 else np.zeros(3)
    i_o = unpack_inertia(np.asarray(pi_nominal[4:10]))
    i_c = i_o - m * (float(c @ c) * np.eye(3) - np.outer(c, c))
    r, s = mass_scale, length_scale
    m_new = r * m
    c_new = s * cs.DM(c)
    i_new = r * s**2 * cs.DM(i_c) + m_new * (cs.dot(c_new, c_new) * cs.DM.eye(3) - c_new @ c_new.T)
    return cs.vertcat(m_new, m_new * c_new, pack_inertia(i_new))


def unpack_inertia(i6) -> np.ndarray:
    """Return the symmetric 3x3 matrix of Pinocchio's (xx, xy, yy, xz, yz, zz) ordering."""
    xx, xy, yy, xz, yz, zz = (i6[k] for k in range(6))
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=float)


def pack_inertia(i33):
    """Return (xx, xy, yy, xz, yz, zz) of a symmetric 3x3 casadi matrix, as a column."""
    return cs.vertcat(i33[0, 0], i33[0, 1], i33[1, 1], i33[0, 2], i33[1, 2], i33[2, 2])


def log_cholesky_to_pi(theta):
    """Map theta (10,) = (alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3) to pi (10,)."""
    a, d1, d2, d3, s12, s23, s13, t1, t2, t3 = (theta[k] for k in range(10))
    ea = cs.exp(a)
    u = ea * cs.vertcat(
        cs.horzcat(cs.exp(d1), s12, s13, t1),
        cs.horzcat(0, cs.exp(d2), s23, t2),
        cs.horzcat(0, 0, cs.exp(d3), t3),
        cs.horzcat(0, 0, 0, 1),
    )
    j = u @ u.T
    sigma, h, m = j[:3, :3], j[:3, 3], j[3, 3]
    i_o = cs.trace(sigma) * cs.DM.eye(3) - sigma
    return cs.vertcat(m, h, pack_inertia(i_o))


def pi_to_log_cholesky(pi: np.ndarray) -> np.ndarray:
    """Inverse of :func:`log_cholesky_to_pi` for a body with positive definite pseudo-inertia.

    Raises:
        ValueError: the body is not strictly physically valid (e.g. zero mass or a point mass).
    """
    pi = np.asarray(pi, dtype=float)
    i_o = unpack_inertia(pi[4:10])
    sigma = 0.5 * np.trace(i_o) * np.eye(3) - i_o
    j = np.zeros((4, 4))
    j[:3, :3], j[:3, 3], j[3, :3], j[3, 3] = sigma, pi[1:4], pi[1:4], pi[0]
    # J = U U^T with U upper triangular: the Cholesky factor of J with rows/cols reversed.
    p = np.eye(4)[::-1]
    try:
        lower = np.linalg.cholesky(p @ j @ p)
    except np.linalg.LinAlgError as exc:
        raise ValueError("pseudo-inertia is not positive definite") from exc
    u = p @ lower @ p
    a = np.log(u[3, 3])
    u = u / u[3, 3]
    return np.array(
        [
            a,
            np.log(u[0, 0]),
            np.log(u[1, 1]),
            np.log(u[2, 2]),
            u[0, 1],
            u[1, 2],
            u[0, 2],
            u[0, 3],
            u[1, 3],
            u[2, 3],
        ]
    )
