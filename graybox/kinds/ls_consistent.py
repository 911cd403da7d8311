"""Physically consistent least squares: LS's regression over valid bodies and positive drives.

Plain LS (:mod:`graybox.kinds.ls`) solves for raw inertial parameters, which may describe no
body at all (a negative mass, an inertia that breaks the triangle inequality). Here each
body's 10 parameters are the log-Cholesky map of 10 free coordinates (Rucker & Wensing 2022,
:func:`graybox.robot.inertia.log_cholesky_to_pi`: any coordinates give a positive definite
pseudo-inertia) and each drive term is exp of a free coordinate (positive), and the same
objective as plain LS,

    min_eta ||Phi w(eta) - tau||^2 + lambda ||w(eta) - w0||^2,

is solved by ``scipy.optimize.least_squares`` (trust region, exact Jacobian). The objective is
reduced once to p residuals through the Cholesky factor L of Phi^T Phi + lambda I
(||L^T w - L^-1 b||^2 plus a constant, b = Phi^T tau + lambda w0), so each iteration costs
O(p^2) whatever the number of samples. It starts from the plain solution projected onto the
valid bodies and positive drives (:func:`start`) and uses Levenberg–Marquardt (the ridge
makes the problem very ill-conditioned). Measured on the UR5's regressor, 300 noise-free
samples: from the projected start LM matches plain LS's torque error in 1 s; from the URDF's
bodies LM stopped at its budget 18x worse, and a trust region (trf) took 27 s.

Where plain LS's body is invalid, the consistent optimum lies on the boundary of the valid
bodies, which the log-Cholesky map reaches only in the limit: the returned pseudo-inertia's
smallest eigenvalue is then tiny (a flat body), positive up to rounding.
"""

from __future__ import annotations

from functools import cache

import casadi as cs
import numpy as np
import scipy.linalg
from scipy.optimize import least_squares

from graybox.robot.inertia import log_cholesky_to_pi, pi_to_log_cholesky

DRIVE_START_MIN = 1e-6  # drive terms start at least here (their log must be finite)
EIGEN_FLOOR = 1e-6  # the start's pseudo-inertia eigenvalues, at least this times the largest
MAX_EVALUATIONS = 300
TOLERANCE = 1e-10  # least_squares' ftol, xtol and gtol


@cache
def _body_map(n_bodies: int) -> cs.Function:
    """Return ``(eta (10, n_bodies)) -> (pi (10, n_bodies), dpi/deta (10, 10 n_bodies))``."""
    eta = cs.SX.sym("eta", 10)
    pi = log_cholesky_to_pi(eta)
    return cs.Function("log_cholesky", [eta], [pi, cs.jacobian(pi, eta)]).map(n_bodies)


def parameters(eta: np.ndarray, n_bodies: int) -> tuple[np.ndarray, np.ndarray]:
    """Return w (n,) and dw/deta (n, n) of the coordinates eta (n,): n_bodies log-Cholesky
    blocks of 10, then one log per drive term."""
    eta = np.asarray(eta, dtype=float)
    w, jac = np.empty_like(eta), np.zeros((len(eta), len(eta)))
    pi, dpi = _body_map(n_bodies)(eta[: 10 * n_bodies].reshape(n_bodies, 10).T)
    pi, dpi = np.asarray(pi), np.asarray(dpi)
    for b in range(n_bodies):
        s = slice(10 * b, 10 * b + 10)
        w[s], jac[s, s] = pi[:, b], dpi[:, s]
    drive = slice(10 * n_bodies, len(eta))
    with np.errstate(over="ignore"):  # a trial point far out: inf (see the residual)
        w[drive] = np.exp(eta[drive])
    jac[drive, drive] = np.diag(w[drive])
    return w, jac


def start(w_plain: np.ndarray, n_bodies: int) -> np.ndarray:
    """Return the starting eta: the plain solution with each body's pseudo-inertia projected
    onto the valid ones (eigenvalues floored at :data:`EIGEN_FLOOR` of the largest) and its
    drive terms floored at :data:`DRIVE_START_MIN`."""
    eta = np.empty(len(w_plain))
    for b in range(n_bodies):
        s = slice(10 * b, 10 * b + 10)
        eigen, vectors = np.linalg.eigh(pseudo_inertia(w_plain[s]))
        floor = EIGEN_FLOOR * max(float(eigen.max()), EIGEN_FLOOR)
        valid = (vectors * np.maximum(eigen, floor)) @ vectors.T
        eta[s] = pi_to_log_cholesky(from_pseudo_inertia(valid))
    drive = slice(10 * n_bodies, len(w_plain))
    eta[drive] = np.log(np.maximum(w_plain[drive], DRIVE_START_MIN))
    return eta


def solve_consistent(
    phi: np.ndarray, tau: np.ndarray, w0: np.ndarray, n_bodies: int, ridge: float, w_plain
) -> np.ndarray:
    """Return the physically consistent w (n,) (see the module docstring).

    Args:
        phi: the stacked regressor, shape (rows, n): 10 columns per body, then drive terms.
        tau: the efforts, shape (rows,).
        w0: the prior (the URDF's bodies, zero drives), shape (n,).
        n_bodies: the number of bodies (the first 10 n_bodies columns).
        ridge: lambda relative to the columns' mean squared norm (as plain LS).
        w_plain: the plain LS solution, shape (n,) (its drive terms start the solve).
    """
    gram = phi.T @ phi
    lam = ridge * np.trace(gram) / gram.shape[0]
    lower = scipy.linalg.cholesky(gram + lam * np.eye(len(w0)), lower=True)
    target = scipy.linalg.solve_triangular(lower, phi.T @ tau + lam * w0, lower=True)

    def residual(eta):  # a trial point far out gives inf/nan, which the solver refuses
        with np.errstate(over="ignore", invalid="ignore"):
            return lower.T @ parameters(eta, n_bodies)[0] - target

    def jacobian(eta):
        with np.errstate(over="ignore", invalid="ignore"):
            return lower.T @ parameters(eta, n_bodies)[1]

    fit = least_squares(
        residual,
        start(np.asarray(w_plain, dtype=float), n_bodies),
        jac=jacobian,
        method="lm",
        ftol=TOLERANCE,
        xtol=TOLERANCE,
        gtol=TOLERANCE,
        max_nfev=MAX_EVALUATIONS,
    )
    return parameters(fit.x, n_bodies)[0]


def pseudo_inertia(pi: np.ndarray) -> np.ndarray:
    """Return a body's 4x4 pseudo-inertia [[Sigma, h], [h^T, m]] of pi (10,)."""
    m, h = pi[0], np.asarray(pi[1:4])
    xx, xy, yy, xz, yz, zz = pi[4:10]
    i_o = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    out = np.zeros((4, 4))
    out[:3, :3] = 0.5 * np.trace(i_o) * np.eye(3) - i_o
    out[:3, 3] = out[3, :3] = h
    out[3, 3] = m
    return out


def from_pseudo_inertia(j: np.ndarray) -> np.ndarray:
    """Return pi (10,) of a 4x4 pseudo-inertia (the inverse of :func:`pseudo_inertia`)."""
    sigma = j[:3, :3]
    i_o = np.trace(sigma) * np.eye(3) - sigma
    return np.array(
        [j[3, 3], *j[:3, 3], i_o[0, 0], i_o[0, 1], i_o[1, 1], i_o[0, 2], i_o[1, 2], i_o[2, 2]]
    )
