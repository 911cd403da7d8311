"""The Gauss–Newton covariance of white-box parameters (graybox.fit.uncertainty) against oracles."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from conftest import pendulum_samples
from torch import nn

from graybox.fit.uncertainty import (
    NETWORKS_FIXED,
    WHITE_BOX_ONLY,
    gauss_newton,
    output_jacobian,
    parameter_uncertainty,
    physical_gradient,
    spaced_rows,
)
from graybox.nn.expert import Expert


class LinearWhiteBox(Expert):
    """A white box linear in its parameters: x_next = [x, u, 1] @ theta (nx = nu = 1)."""

    nx, nu = 1, 1

    def __init__(self, theta):
        super().__init__()
        self.theta = nn.Parameter(torch.as_tensor(theta, dtype=torch.float64))
        self.param_names = ("a", "b", "c")

    def forward(self, x, u):
        features = torch.cat([x, u, torch.ones_like(x)], dim=1)
        return (features * self.theta).sum(dim=1, keepdim=True)

    def is_white_box(self):
        return True


class WithNetwork(Expert):
    """The linear white box plus a (fixed) linear network on x."""

    nx, nu = 1, 1

    def __init__(self, white):
        super().__init__()
        self.white, self.net = white, nn.Linear(1, 1).double()

    def forward(self, x, u):
        return self.white(x, u) + self.net(x)


@pytest.fixture(scope="module")
def linear_data():
    """(features X (N, 3), x, u, y) of a noisy linear model."""
    rng = np.random.default_rng(0)
    n = 200
    x, u = rng.normal(size=(n, 1)), rng.normal(size=(n, 1))
    features = np.hstack([x, u, np.ones((n, 1))])
    y = features @ np.array([0.7, -1.3, 0.2]) + 0.05 * rng.normal(size=n)
    return features, torch.as_tensor(x), torch.as_tensor(u), torch.as_tensor(y[:, None])


def test_linear_model_gives_the_textbook_ols_covariance(linear_data):
    """On a model linear in theta, at the OLS optimum, cov = s^2 (X^T X)^-1, s^2 = RSS/(N-p)."""
    features, x, u, y = linear_data
    theta, *_ = np.linalg.lstsq(features, y.numpy().ravel(), rcond=None)
    result = parameter_uncertainty(LinearWhiteBox(theta), "white_box", x, u, y)
    resid = y.numpy().ravel() - features @ theta
    s2 = resid @ resid / (len(resid) - 3)
    ols = s2 * np.linalg.inv(features.T @ features)
    np.testing.assert_allclose(result.covariance, ols, rtol=1e-9)
    np.testing.assert_allclose(result.std, np.sqrt(np.diag(ols)), rtol=1e-9)
    assert result.identifiable.all() and result.scope == WHITE_BOX_ONLY
    lo, hi = result.interval95.T
    np.testing.assert_allclose(hi - lo, 2 * 1.959963984540054 * result.std, rtol=1e-9)
    assert result.distance_to_optimum < 1e-9  # at the OLS optimum the step is 0


def test_gauss_newton_step_measures_the_distance_to_the_optimum(linear_data):
    """Away from the OLS optimum (linear model: one step reaches it) the step is exactly the
    offset, reported in units of the std estimated there."""
    features, x, u, y = linear_data
    theta, *_ = np.linalg.lstsq(features, y.numpy().ravel(), rcond=None)
    at = parameter_uncertainty(LinearWhiteBox(theta), "white_box", x, u, y)
    offset = 5 * at.std * np.array([1.0, -1.0, 0.5])
    away = parameter_uncertainty(LinearWhiteBox(theta + offset), "white_box", x, u, y)
    np.testing.assert_allclose(away.step_in_std * away.std, np.abs(offset), rtol=1e-8)
    assert away.distance_to_optimum > 3  # several std: the fit has not reached its optimum


def test_networks_are_held_fixed_and_said_so(linear_data):
    """With a network beside it, the covariance is the white box's alone, and scope says so."""
    features, x, u, y = linear_data
    theta, *_ = np.linalg.lstsq(features, y.numpy().ravel(), rcond=None)
    model = WithNetwork(LinearWhiteBox(theta))
    with torch.no_grad():
        model.net.weight.zero_(), model.net.bias.zero_()
    result = parameter_uncertainty(model, "white", x, u, y)
    alone = parameter_uncertainty(LinearWhiteBox(theta), "white_box", x, u, y)
    np.testing.assert_allclose(result.covariance, alone.covariance, rtol=1e-9)
    assert result.scope == NETWORKS_FIXED


def test_output_jacobian_matches_finite_differences(linear_data):
    """J from the per-row theta copies equals central differences of the model's output."""
    _, x, u, _ = linear_data
    model = WithNetwork(LinearWhiteBox([0.3, 0.5, -0.1]))
    pred, jac = output_jacobian(model, "white", x, u)
    h = 1e-6
    for k in range(3):
        with torch.no_grad():
            model.white.theta[k] += h
            up = model(x, u)
            model.white.theta[k] -= 2 * h
            down = model(x, u)
            model.white.theta[k] += h
        np.testing.assert_allclose(jac[:, :, k], (up - down) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(pred, model(x, u).detach())


@pytest.fixture(scope="module")
def pendulum():
    """(ParameterSet, op, x, u, x_next) of the double pendulum's step with noisy targets."""
    ps, op, x, u, x_next, g = pendulum_samples(256)
    x_next = x_next + 1e-4 * torch.randn(x_next.shape, generator=g, dtype=torch.float64)
    return ps, op, x, u, x_next


def test_delta_method_matches_finite_differences(pendulum):
    """cov(physical) = G cov(theta) G^T with G the finite-difference Jacobian of physical()."""
    from graybox.nn import WhiteBoxExpert

    ps, op, x, u, x_next = pendulum
    wb = WhiteBoxExpert(op, ps.theta_nominal, params=ps)
    result = parameter_uncertainty(wb, "white_box", x, u, x_next)
    theta, h = ps.theta_nominal, 1e-6
    g_fd = np.stack(
        [(ps.physical(theta + h * e) - ps.physical(theta - h * e)) / (2 * h) for e in np.eye(2)],
        axis=1,
    )
    np.testing.assert_allclose(np.diag(physical_gradient(ps, theta)), g_fd, rtol=1e-7, atol=1e-12)
    pred, jac = output_jacobian(wb, "white_box", x, u)
    cov_theta, _, _, _, _ = gauss_newton(jac.numpy(), (x_next - pred).numpy(), ps.names)
    np.testing.assert_allclose(result.covariance, g_fd @ cov_theta @ g_fd.T, rtol=1e-6)
    # the masses are determined to a small fraction of themselves by 256 noisy steps
    assert result.identifiable.all() and np.all(result.std < 1e-2 * result.identified)


def test_rows_are_capped_and_evenly_spaced():
    """At most the cap's rows are used, spread over the whole set, the first and last included."""
    rows = spaced_rows(5000, 1024)
    assert len(rows) == 1024 and rows[0] == 0 and rows[-1] == 4999
    assert np.all(np.diff(rows) > 0)
    np.testing.assert_array_equal(spaced_rows(10, 1024), np.arange(10))


def test_report_carries_std_intervals_and_identifiability():
    """An identification's report gives every white-box parameter std, interval95 and
    identifiable, the model its identifiability and cost, LS its base parameters, and the
    table prints them one line per parameter; LS's plain solve (consistent = false) too."""
    import dataclasses

    from graybox.data import collect
    from graybox.spec import load_spec, spec_path
    from graybox.sysid.pipeline import identify
    from graybox.sysid.report import format_table

    spec = load_spec(spec_path("reacher"))
    train, test = collect(spec, 64, seed=0), collect(spec, 32, seed=1)
    plain = dataclasses.replace(
        spec, networks=dataclasses.replace(spec.networks, kinds={"ls": {"consistent": False}})
    )
    for system in (spec, plain):
        report = identify(system, train, test, ["ls"], progress=False).report
        entry = report.to_dict()["models"]["ls"]
        assert entry["uncertainty"] == WHITE_BOX_ONLY and entry["uncertainty_seconds"] > 0
        assert entry["distance_to_optimum"] >= 0
        assert {"rank", "condition_number", "unidentifiable", "combinations"} <= set(
            entry["identifiability"]
        )
        rows = entry["parameters"].values()
        assert all({"std", "interval95", "identifiable"} <= set(row) for row in rows)
        for row in rows:
            if row["identifiable"]:
                lo, hi = row["interval95"]
                assert lo <= row["identified"] <= hi and row["std"] >= 0
            else:
                assert row["std"] is None and row["interval95"] is None
        assert 0 < entry["base_parameters"]["rank"] < entry["base_parameters"]["n_columns"]
        table = format_table(report)
        assert "identifiability rank" in table and " ± " in table
        assert "(not identifiable)" in table  # the reacher's first link sees no gravity
