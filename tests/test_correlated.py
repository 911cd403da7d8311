"""The Newey–West covariance of trajectory rows (graybox.fit.correlated) against Monte Carlo."""

from __future__ import annotations

import numpy as np
import torch
from test_uncertainty import LinearWhiteBox

from graybox.fit.correlated import andrews_bandwidth, bartlett_weights, sandwich
from graybox.fit.uncertainty import gauss_newton, parameter_uncertainty, trajectory_pieces


def _ar1(rng, n, rho, k=1):
    """k AR(1) series of n steps with unit marginal variance."""
    out = np.empty((n, k))
    out[0] = rng.normal(size=k)
    for t in range(1, n):
        out[t] = rho * out[t - 1] + np.sqrt(1 - rho**2) * rng.normal(size=k)
    return out


def _ols_spread(rho, reps=300, n=400, seed=0):
    """Over ``reps`` regressions y = X beta + e with X and e AR(1) of ``rho``: the slopes'
    sd across them, and the mean sd that Gauss–Newton and the sandwich each give."""
    rng = np.random.default_rng(seed)
    piece = np.zeros(n, dtype=int)
    slopes, gn, nw = [], [], []
    for _ in range(reps):
        x = _ar1(rng, n, rho, 2)
        e = 0.1 * _ar1(rng, n, rho)[:, 0]
        y = x @ np.array([1.0, -0.5]) + e
        h_inv = np.linalg.inv(x.T @ x)
        beta = h_inv @ x.T @ y
        r = y - x @ beta
        slopes.append(beta)
        gn.append(np.sqrt(np.diag(h_inv) * (r @ r) / (n - 2)))
        cov, _ = sandwich(x[:, None, :], r[:, None], h_inv, piece, np.eye(2))
        nw.append(np.sqrt(np.diag(cov)))
    return np.std(slopes, axis=0), np.mean(gn, axis=0), np.mean(nw, axis=0)


def test_the_sandwich_matches_the_spread_of_autocorrelated_fits():
    """With regressors and errors AR(1) at 0.9 (each row worth about a tenth of an
    independent one), Gauss–Newton's std is about a third of the estimates' true spread;
    the Newey–West sandwich with Andrews' lag comes within 25 % of it."""
    truth, gn, nw = _ols_spread(0.9)
    assert np.all(gn < 0.5 * truth)
    assert np.all(np.abs(nw / truth - 1) < 0.25), (nw / truth, gn / truth)


def test_the_sandwich_of_independent_rows_is_gauss_newtons():
    """Without correlation the plug-in lag is small and the sandwich's std is Gauss–Newton's
    (both within 10 % of the estimates' spread)."""
    truth, gn, nw = _ols_spread(0.0, reps=200)
    assert np.all(np.abs(gn / truth - 1) < 0.1)
    assert np.all(np.abs(nw / gn - 1) < 0.1)
    rng = np.random.default_rng(1)
    assert andrews_bandwidth(rng.normal(size=(400, 3)), np.zeros(400, dtype=int)) < 3


def test_weights_are_bartlett_within_a_piece_and_zero_across():
    """k(|b - b'| / L) = 1 - |b - b'| / L inside a piece (Andrews' bandwidth L), 0 between
    pieces; L <= 1 is the identity; the matrix is positive semi-definite, so the sandwich's
    middle is too."""
    piece = np.array([0, 0, 0, 0, 1, 1, 1])
    w = bartlett_weights(piece, 3.0)
    np.testing.assert_allclose(w[0, :4], [1, 2 / 3, 1 / 3, 0])
    np.testing.assert_array_equal(bartlett_weights(piece, 0.4), np.eye(7))
    assert np.all(w[:4, 4:] == 0) and np.all(w[4:, :4] == 0)
    assert np.linalg.eigvalsh(w).min() > -1e-12


def test_pieces_follow_the_chain_through_spaced_rows():
    """Rows chosen from a longer log share a piece unless a break of the chain lies between
    them; data that are not trajectories get none (Gauss–Newton's covariance)."""
    states = torch.arange(11, dtype=torch.float64)[:, None]
    x, x_next = states[:-1].clone(), states[1:].clone()
    x_next[4] += 100.0  # the chain breaks after row 4
    np.testing.assert_array_equal(
        trajectory_pieces(x, x_next, np.array([0, 2, 4, 6, 8])), [0, 0, 0, 1, 1]
    )
    g = torch.Generator().manual_seed(0)
    unlinked = torch.randn(10, 1, generator=g, dtype=torch.float64)
    assert trajectory_pieces(unlinked, unlinked + 1, np.arange(10)) is None


def test_a_trajectory_gets_the_sandwich():
    """parameter_uncertainty on a logged trajectory whose residuals are AR(1) gives the
    textbook Newey–West covariance (X^T X)^-1 X^T (W o r r^T) X (X^T X)^-1 at its reported
    lag, whatever the whitening; the intercept, which the slow error moves most, gets
    several times Gauss–Newton's std."""
    rng = np.random.default_rng(3)
    n = 400
    u = _ar1(rng, n, 0.95)
    e = 0.05 * _ar1(rng, n, 0.9)[:, 0]
    x = np.zeros(n + 1)
    for t in range(n):
        x[t + 1] = 0.5 * x[t] + u[t, 0] + 0.1 + e[t]
    xs, xn, ut = torch.as_tensor(x[:-1, None]), torch.as_tensor(x[1:, None]), torch.as_tensor(u)
    features = np.hstack([x[:-1, None], u, np.ones((n, 1))])
    theta, *_ = np.linalg.lstsq(features, x[1:], rcond=None)
    result = parameter_uncertainty(LinearWhiteBox(theta), "white_box", xs, ut, xn)
    assert (
        result.bandwidth is not None and result.bandwidth > 3 and "Newey–West" in result.estimator
    )
    r = x[1:] - features @ theta
    h_inv = np.linalg.inv(features.T @ features)
    w = bartlett_weights(np.zeros(n, dtype=int), result.bandwidth)
    textbook = h_inv @ features.T @ (w * np.outer(r, r)) @ features @ h_inv
    np.testing.assert_allclose(result.covariance, textbook, rtol=1e-8)
    cov_gn = gauss_newton(features[:, None, :], r[:, None], ("a", "b", "c"))[0]
    assert result.std[2] > 2 * np.sqrt(cov_gn[2, 2])


def test_independent_rows_keep_gauss_newtons_covariance_bit_for_bit():
    """Rows that are no trajectory get exactly what correlated=False (Gauss–Newton) gives."""
    rng = np.random.default_rng(2)
    x, u = rng.normal(size=(120, 1)), rng.normal(size=(120, 1))
    y = 0.7 * x - 1.3 * u + 0.2 + 0.05 * rng.normal(size=(120, 1))
    model = LinearWhiteBox(np.array([0.69, -1.31, 0.21]))
    args = (model, "white_box", *(torch.as_tensor(a) for a in (x, u, y)))
    auto, plain = parameter_uncertainty(*args), parameter_uncertainty(*args, correlated=False)
    assert auto.bandwidth is None and auto.estimator.startswith("Gauss–Newton")
    assert np.array_equal(auto.covariance, plain.covariance)
