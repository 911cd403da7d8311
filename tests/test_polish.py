"""The Levenberg–Marquardt polish of white-box theta (graybox.fit.polish) against oracles."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from conftest import pendulum_samples
from test_uncertainty import LinearWhiteBox, WithNetwork

from graybox.fit import FitConfig, fit
from graybox.fit.polish import polish
from graybox.nn import Normalizer, WhiteBoxExpert, mwb, nmoe, perturbed_theta


def _losses(model, x, u, y):
    def loss():
        with torch.no_grad():
            return float(model.loss(x, u, y))

    return loss


def test_linear_model_reaches_the_least_squares_solution():
    """On a model linear in theta, the polish lands on numpy's least-squares solution."""
    rng = np.random.default_rng(0)
    x, u = rng.normal(size=(300, 1)), rng.normal(size=(300, 1))
    features = np.hstack([x, u, np.ones_like(x)])
    y = features @ np.array([0.7, -1.3, 0.2]) + 0.05 * rng.normal(size=300)
    x, u, y = torch.as_tensor(x), torch.as_tensor(u), torch.as_tensor(y[:, None])
    model = LinearWhiteBox([5.0, 5.0, -5.0])
    loss = _losses(model, x, u, y)
    record = polish(model, x, u, y, loss, loss, iterations=10)
    best, *_ = np.linalg.lstsq(features, y.numpy().ravel(), rcond=None)
    np.testing.assert_allclose(model.theta.detach().numpy(), best, rtol=1e-8, atol=1e-10)
    assert record.kept and 1 <= record.steps <= 10
    assert record.train_after < 1e-2 * record.train_before


def test_polish_recovers_the_pendulum_masses_that_adam_left_short():
    """One Adam epoch from ±50 % masses leaves them off; the polish inside ``fit`` brings the
    double pendulum's masses to the truth (noise-free data of the nominal step) to 1e-7."""
    ps, op, x, u, x_next, _ = pendulum_samples(256)
    theta0 = perturbed_theta(ps, 0.5, torch.Generator().manual_seed(1))
    data = (x, u, x_next)
    errors = {}
    for n in (0, 20):
        wb = WhiteBoxExpert(op, theta0, params=ps)
        model = mwb([wb], 4, 2, Normalizer.fit(*data), seed=0)
        config = FitConfig(epochs=1, batch_size=64, lr=1e-2, seed=0, polish_iterations=n)
        result = fit(model, data, config, progress=False)
        errors[n] = np.abs(wb.physical() / ps.nominal - 1).max()
        if n:
            record = result.details["polish"]
            assert record["kept"] and record["steps"] >= 1
            assert record["val_after"] <= record["val_before"]
            assert result.best_val_loss == pytest.approx(record["val_after"])
        else:
            assert "polish" not in result.details
    assert errors[0] > 0.05 and errors[20] < 1e-7, errors


def test_polish_is_refused_where_validation_gets_worse():
    """A step that lowers the training loss but raises the validation loss is undone."""
    rng = np.random.default_rng(1)
    x, u = rng.normal(size=(40, 1)), rng.normal(size=(40, 1))
    y = x * 0.7 - 1.3 * u
    x, u, y = torch.as_tensor(x), torch.as_tensor(u), torch.as_tensor(y)
    model = LinearWhiteBox([0.7, -1.3, 0.0])  # the truth: any move is worse on held-out data
    train = _losses(model, x, u, y + 0.5)  # a training split shifted by 0.5
    held_out = _losses(model, x, u, y)
    record = polish(model, x, u, y + 0.5, train, held_out, iterations=5)
    assert record.steps >= 1 and not record.kept
    np.testing.assert_array_equal(model.theta.detach().numpy(), [0.7, -1.3, 0.0])
    assert record.train_after == record.train_before


def test_nmoe_is_polished_only_when_its_network_is_switched_off(monkeypatch):
    """NMOE on data its white box holds exactly (the nominal step). From the true theta the
    fall-back reverts to it and nothing is polished. When the fall-back switches the network
    off and keeps the fitted theta ("off", forced here), that theta is polished to the truth."""
    import graybox.fit.loop as loop
    from graybox.fit.fallback import set_residual

    ps, op, x, u, x_next, _ = pendulum_samples(256)
    data = (x, u, x_next)
    config = FitConfig(epochs=3, lr=1e-2, seed=0, polish_iterations=20)
    wb = WhiteBoxExpert(op, ps.theta_nominal, params=ps)
    result = fit(nmoe([wb], 4, 2, Normalizer.fit(*data), seed=0), data, config, progress=False)
    assert result.residual == "reverted" and "polish" not in result.details

    def off(model, errors, start=None):
        set_residual(model, False)
        return "off"

    monkeypatch.setattr(loop, "choose_residual", off)
    wb = WhiteBoxExpert(op, perturbed_theta(ps, 0.5, torch.Generator().manual_seed(1)), params=ps)
    result = fit(nmoe([wb], 4, 2, Normalizer.fit(*data), seed=0), data, config, progress=False)
    assert result.residual == "off" and result.details["polish"]["kept"]
    assert np.abs(wb.physical() / ps.nominal - 1).max() < 1e-7


def test_polish_holds_networks_fixed():
    """Called on a model with a network, only theta moves: to the least-squares solution of
    what the (fixed) network leaves."""
    rng = np.random.default_rng(2)
    x, u = rng.normal(size=(100, 1)), rng.normal(size=(100, 1))
    y = 0.3 * x - 0.8 * u + 0.1
    x, u, y = torch.as_tensor(x), torch.as_tensor(u), torch.as_tensor(y)
    model = WithNetwork(LinearWhiteBox([0.0, 0.0, 0.0]))
    net = [p.detach().clone() for p in model.net.parameters()]
    loss = _losses(model, x, u, y)
    polish(model, x, u, y, loss, loss, iterations=5)
    with torch.no_grad():
        target = (y - model.net(x)).numpy().ravel()
    features = np.hstack([x.numpy(), u.numpy(), np.ones_like(x.numpy())])
    best, *_ = np.linalg.lstsq(features, target, rcond=None)
    np.testing.assert_allclose(model.white.theta.detach().numpy(), best, rtol=1e-8, atol=1e-10)
    for before, after in zip(net, model.net.parameters()):
        torch.testing.assert_close(before, after.detach(), rtol=0, atol=0)


def test_the_fit_line_says_what_the_polish_did():
    """`graybox sysid`'s line per model names the polish's steps and validation change."""
    from types import SimpleNamespace

    from graybox.sysid.pipeline import _polished

    record = {"steps": 7, "kept": True, "val_before": 1.03e-5, "val_after": 1.55e-6}
    assert _polished(SimpleNamespace(details={"polish": record})) == (
        "; theta polished in 7 LM steps: validation loss 1.03e-05 -> 1.55e-06"
    )
    record = {**record, "kept": False, "val_after": 1.1e-5}
    assert "refused" in _polished(SimpleNamespace(details={"polish": record}))
    assert _polished(SimpleNamespace(details={})) == ""
