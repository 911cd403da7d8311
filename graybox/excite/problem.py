"""The excitation design problem on its design grid: the criterion, its gradient, the limits.

Criteria (:class:`Criterion`), on the stacked base regressor ``W`` (rows: samples x joints) and
its information matrix ``M = W^T W / rows``: ``cond``: ``log(sigma_max / sigma_min)`` (the
max and min smoothed by p-norms); ``logdet``: ``-log det M`` (D-optimal); ``eigmin``:
``-log lambda_min(M)`` (E-optimal, smoothed); ``trace``: ``log tr M^-1`` (A-optimal: under
white torque noise, the expected squared error of the base parameters is proportional to it).
The gradient is exact in the Fourier coefficients, with forward differences of the regressor
in q and v (:func:`graybox.excite.regressor.regressor_derivatives`). The constraints keep the
position and velocity (linear in the coefficients) and the nominal model's inverse-dynamics
effort ``u = Y(q, v, a) theta_nominal`` (Pinocchio's RNEA, through the regressor so that its
derivatives come with it) within the limits at every design sample.
"""

from __future__ import annotations

import numpy as np

from graybox.excite.regressor import regressor, regressor_derivatives
from graybox.vocabulary import ExcitationCriterion

SMOOTHING = 8.0  # p of the p-norms that smooth the largest and smallest eigenvalue


Criterion = ExcitationCriterion  # what the design minimizes (graybox.vocabulary)


def criteria(stacked_base: np.ndarray) -> tuple[float, float]:
    """Return (condition number, log det(W^T W / rows)) of a stacked base regressor.

    Both come from the eigenvalues of the small information matrix ``W^T W`` (p x p) rather
    than an SVD of the tall W: exact to ~1e-16 cond^2, and far cheaper where BLAS threads
    compete for cores.
    """
    lam = np.linalg.eigvalsh(stacked_base.T @ stacked_base / len(stacked_base))
    if lam[0] <= 0:
        return float("inf"), float("-inf")
    return float(np.sqrt(lam[-1] / lam[0])), float(np.sum(np.log(lam)))


class Problem:
    """The design problem on the design grid: trajectory, criterion and limit constraints."""

    def __init__(self, layout, basis, limits, base, criterion, times):
        self.layout, self.basis, self.limits, self.criterion = layout, basis, limits, criterion
        self.bq, self.bv, self.ba = basis.matrices(times)
        self.cols = list(base.independent)
        self.theta = layout.parameters()
        self.n, self.m = len(layout.joints), basis.size
        self._key, self._value = None, None

    def states(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return (q, v, a) on the design grid, each (N, n), of flat coefficients x."""
        c = x.reshape(self.n, self.m)
        return self.bq @ c.T, self.bv @ c.T, self.ba @ c.T

    def effort(self, x: np.ndarray) -> np.ndarray:
        return regressor(self.layout, *self.states(x)) @ self.theta

    def objective(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        return self._evaluate(x)[:2]

    def constraints(self, x: np.ndarray) -> np.ndarray:
        return self._evaluate(x)[2]

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        return self._evaluate(x)[3]

    def _evaluate(self, x: np.ndarray):
        """Return (f, df/dx, c, dc/dx), cached for the last x (SLSQP asks for each apart)."""
        key = x.tobytes()
        if key != self._key:
            self._key, self._value = key, self._compute(x)
        return self._value

    def _compute(self, x: np.ndarray):
        q, v, a = self.states(x)
        y, dq, dv, da = regressor_derivatives(self.layout, q, v, a)
        w = y[..., self.cols].reshape(-1, len(self.cols))
        f, g = _criterion(self.criterion, w)
        g = g.reshape(len(q), self.n, len(self.cols))
        grad = sum(
            np.einsum("ij,im->jm", np.einsum("irc,ijrc->ij", g, d[..., self.cols]), b)
            for d, b in ((dq, self.bq), (dv, self.bv), (da, self.ba))
        )
        u = y @ self.theta
        du = sum(
            np.einsum("ijr,im->irjm", d @ self.theta, b)
            for d, b in ((dq, self.bq), (dv, self.bv), (da, self.ba))
        )
        du = du.reshape(-1, self.n * self.m)
        eye = np.eye(self.n)
        jq = np.einsum("im,jk->ijkm", self.bq, eye).reshape(-1, self.n * self.m)
        jv = np.einsum("im,jk->ijkm", self.bv, eye).reshape(-1, self.n * self.m)
        lim = self.limits
        c = np.concatenate(
            [
                (lim.upper - q).ravel(),
                (q - lim.lower).ravel(),
                (lim.velocity - v).ravel(),
                (lim.velocity + v).ravel(),
                (lim.effort - u).ravel(),
                (lim.effort + u).ravel(),
            ]
        )
        jac = np.vstack([-jq, jq, -jv, jv, -du, du])
        return f, grad.ravel(), c, jac


def _criterion(criterion: Criterion, w: np.ndarray) -> tuple[float, np.ndarray]:
    """Return the criterion of a stacked base regressor w and its gradient dF/dw."""
    if criterion is Criterion.LOG_DET:
        info = w.T @ w
        sign, logdet = np.linalg.slogdet(info / len(w))
        if sign <= 0:
            return 1e3, np.zeros_like(w)
        return -float(logdet), -2.0 * w @ np.linalg.inv(info)
    # sigma_i^2 = lam_i, the eigenvalues of W^T W, with d lam_i = 2 (W v_i)^T dW v_i. The max
    # and min are smoothed by p-norms (log-sum-exp of log lam), an upper bound of log cond that
    # lets SLSQP move several near-smallest eigenvalues at once instead of stalling where they
    # cross.
    lam, vec = np.linalg.eigh(w.T @ w)
    if lam[0] <= 1e-24 * lam[-1]:
        return float(np.log(1e12)), np.zeros_like(w)
    log_lam = np.log(lam)
    hi, lo = _softmax(SMOOTHING * log_lam), _softmax(-SMOOTHING * log_lam)
    if criterion is Criterion.MIN_EIGENVALUE:  # -log lam_min of W^T W / rows, smoothed
        f = lo[0] / SMOOTHING + np.log(len(w))
        c = -lo[1] / lam
    elif criterion is Criterion.TRACE:  # log tr (W^T W / rows)^-1
        inv = 1.0 / lam
        f = np.log(inv.sum() * len(w))
        c = -(inv**2) / inv.sum()
    else:
        f = 0.5 * (hi[0] + lo[0]) / SMOOTHING
        c = 0.5 * (hi[1] - lo[1]) / lam  # d f / d lam_i
    return float(f), 2.0 * (w @ vec) * c @ vec.T


def _softmax(x: np.ndarray) -> tuple[float, np.ndarray]:
    """Return (log sum exp x, its gradient softmax x)."""
    top = np.max(x)
    e = np.exp(x - top)
    return float(top + np.log(e.sum())), e / e.sum()
