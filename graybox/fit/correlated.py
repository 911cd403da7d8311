"""The covariance of a least-squares fit whose residuals are correlated along trajectories.

Gauss–Newton's covariance (J^T J)^-1 treats every row's residual as independent. Along a
trajectory they are not: a model mismatch makes the same error for many periods in a row
(on a simulated SO-101 log MWB's strongest score direction kept an autocorrelation of 0.8 at
1 period and 0.4 at 20), so N rows carry the information of far fewer, and Gauss–Newton's bars
come out several times too narrow. The Newey–West (1987) sandwich counts that:

    cov = H^-1 S H^-1,   H = sum_b J_b^T J_b,
    S = sum_{b, b' in one piece} k(|b - b'| / L) g_b g_b'^T,   g_b = J_b^T w_b,

with the Bartlett kernel k(z) = max(0, 1 - z) (which keeps S positive semi-definite) over
pairs of rows of the same unbroken trajectory piece, and the bandwidth L chosen from the data
by Andrews' (1991) AR(1) plug-in rule for that kernel, L = 1.1447 (alpha B)^(1/3), fitted to
the scores' directions each scaled to unit variance (the weakly determined directions, whose
error bars matter most, count as much as the strong ones). With independent rows (L <= 1)
S is the heteroskedasticity-robust sum_b g_b g_b^T, which equals H in expectation when the
whitened residuals have unit variance.

Pure numpy; :mod:`graybox.fit.uncertainty` calls it with the whitened, column-scaled rows.
"""

from __future__ import annotations

import numpy as np

ANDREWS_BARTLETT = 1.1447  # Andrews (1991), the Bartlett kernel's constant
RHO_MAX = 0.97  # an AR(1) coefficient is capped here before the plug-in rule (its 1/(1-rho))


def andrews_bandwidth(z: np.ndarray, piece: np.ndarray) -> float:
    """Return Andrews' plug-in bandwidth for the Bartlett kernel from the scores ``z`` (B,
    k): an AR(1) fitted to each column, scaled to unit variance, over the consecutive rows of
    one piece (0 without any)."""
    b = z.shape[0]
    same = piece[1:] == piece[:-1]
    if b < 3 or not same.any() or z.shape[1] == 0:
        return 0.0
    z = z - z.mean(axis=0)
    spread = z.std(axis=0)
    z = z[:, spread > 0] / spread[spread > 0]
    lead, lag = z[1:][same], z[:-1][same]
    denom = (lag**2).sum(axis=0)
    ok = denom > 0
    if not ok.any():
        return 0.0
    rho = np.clip((lead * lag).sum(axis=0)[ok] / denom[ok], -RHO_MAX, RHO_MAX)
    var = ((lead[:, ok] - rho * lag[:, ok]) ** 2).mean(axis=0)  # the innovations' variance
    num = (4 * rho**2 * var**2 / ((1 - rho) ** 6 * (1 + rho) ** 2)).sum()
    den = (var**2 / (1 - rho) ** 4).sum()
    if den <= 0:
        return 0.0
    return float(ANDREWS_BARTLETT * (num / den * b) ** (1 / 3))


def bartlett_weights(piece: np.ndarray, bandwidth: float) -> np.ndarray:
    """Return the (B, B) weights k(|b - b'| / L) of row pairs in one piece, 0 across (L <= 1:
    the identity, each row with itself only)."""
    idx = np.arange(piece.shape[0])
    lag = np.abs(idx[:, None] - idx[None, :])
    w = np.clip(1.0 - lag / max(bandwidth, 1.0), 0.0, None)
    return w * (piece[:, None] == piece[None, :])


def sandwich(
    jac: np.ndarray, resid: np.ndarray, h_inv: np.ndarray, piece: np.ndarray, basis: np.ndarray
) -> tuple[np.ndarray, float]:
    """Return (the Newey–West covariance (p, p), its bandwidth L) of a fit's rows.

    Args:
        jac: whitened Jacobian rows J_b (B, nx, p), in the coordinates of ``h_inv``.
        resid: whitened residuals w_b (B, nx).
        h_inv: the pseudo-inverse of H over the kept directions (p, p).
        piece: each row's trajectory piece (B,); rows must be in time order within a piece.
        basis: the kept directions (p, k), whose scores choose L.
    """
    g = np.einsum("bip,bi->bp", jac, resid)  # each row's score
    bandwidth = andrews_bandwidth(g @ basis, piece)
    meat = g.T @ bartlett_weights(piece, bandwidth) @ g
    cov = h_inv @ meat @ h_inv
    return (cov + cov.T) / 2, bandwidth
