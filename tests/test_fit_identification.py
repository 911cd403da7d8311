"""Gray-box identification on oracle data from the engine's double-pendulum step."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from conftest import pendulum_samples

from graybox.fit import FitConfig, evaluate, fit, model_dtype
from graybox.nn import Normalizer, WhiteBoxExpert, mwb, nmoe, perturbed_theta


@pytest.fixture(scope="module")
def oracle():
    """(ParameterSet, op, (x, u, x_next)) with 512 uniform samples of the nominal 10 ms step."""
    ps, op, x, u, x_next, _ = pendulum_samples(512)
    return ps, op, (x, u, x_next)


def relative_error(ps, values):
    return np.abs(np.asarray(values) / ps.nominal - 1)


def test_white_box_recovers_masses_from_50_percent_error(oracle):
    """MWB (one mode) fitted on nominal-step data brings ±50 % masses within 5 % of the truth."""
    ps, op, data = oracle
    theta0 = perturbed_theta(ps, 0.5, torch.Generator().manual_seed(1))
    wb = WhiteBoxExpert(op, theta0, params=ps)
    model = mwb([wb], 4, 2, Normalizer.fit(*data), seed=0)
    config = FitConfig(epochs=30, batch_size=64, lr=3e-2, seed=0)
    result = fit(model, data, config, progress=False)
    before = relative_error(ps, ps.physical(theta0))
    after = relative_error(ps, wb.physical())
    assert before.max() > 0.2 and after.max() < 0.05, (before, after)
    trajectory = result.theta_trajectory["experts.0"]
    assert trajectory.shape == (len(result.history) + 1, 2)
    np.testing.assert_allclose(trajectory[0], ps.physical(theta0))
    report = evaluate(model, *data, true_params=dict(zip(ps.names, ps.nominal, strict=True)))
    np.testing.assert_allclose(report.parameters["experts.0"].relative_error, after, rtol=1e-6)


def test_nmoe_learns_and_moves_masses_towards_truth(oracle):
    """NMOE's validation loss drops below its initial loss and its white-box masses improve."""
    ps, op, data = oracle
    theta0 = perturbed_theta(ps, 0.5, torch.Generator().manual_seed(1))
    wb = WhiteBoxExpert(op, theta0, params=ps)
    model = nmoe([wb], 4, 2, Normalizer.fit(*data), seed=0)
    result = fit(model, data, FitConfig(epochs=20, batch_size=64, lr=1e-2, seed=0), progress=False)
    assert result.best_val_loss < 0.05 * result.initial_val_loss
    assert np.all(relative_error(ps, wb.physical()) < relative_error(ps, ps.physical(theta0)))
    report = evaluate(model, *data, mode=torch.zeros(len(data[0]), dtype=torch.long))
    with torch.no_grad():  # the reported share is the cooperative gate's white-box weight
        x, u = (t.to(model_dtype(model)) for t in data[:2])
        g_wb = model.experts[0].gate(x, u)[:, 1].mean()
    assert report.gate.white_box_share[0] == pytest.approx(float(g_wb), rel=1e-12)
    assert report.gate.white_box_share_per_mode[0] == pytest.approx(float(g_wb), rel=1e-12)
    assert report.rmse_per_mode[0] == pytest.approx(report.rmse)


def test_diverging_white_box_stops_with_nan(oracle):
    """A huge learning rate overflows exp(theta): the fit stops as "nan" with theta restored."""
    from graybox.fit import FitWarning

    ps, op, data = oracle
    theta0 = perturbed_theta(ps, 0.5, torch.Generator().manual_seed(1))
    wb = WhiteBoxExpert(op, theta0, params=ps)
    model = mwb([wb], 4, 2, Normalizer.fit(*data), seed=0)
    with pytest.warns(FitWarning, match="restored the weights of epoch 0"):
        result = fit(model, data, FitConfig(epochs=3, lr=1e3, grad_clip=None), progress=False)
    assert result.stopped_reason == "nan" and result.best_epoch == 0
    assert torch.equal(wb.theta.detach(), theta0)
