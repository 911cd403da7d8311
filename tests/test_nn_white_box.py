"""WhiteBoxExpert, perturbed_theta and Normalizer on the double pendulum's engine step."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from graybox.errors import GrayboxError, ShapeError
from graybox.nn import MLPExpert, Normalizer, WhiteBoxExpert, perturbed_theta


@pytest.fixture(scope="module")
def pendulum():
    """(ParameterSet, torch op) of the double pendulum's 10 ms step with trainable masses."""
    from graybox.robot import Robot
    from graybox.torchop import to_torch

    robot = Robot.from_urdf("double_pendulum")
    ps = robot.parameters(masses=True)
    return ps, to_torch(robot.step(0.01, robot.joint_names, params=ps), backend="c")


def test_white_box_equals_the_op_and_keeps_dtype(pendulum):
    """WhiteBoxExpert(x, u) == op(x, u, theta), in the input's dtype, with grad to theta."""
    ps, op = pendulum
    g = torch.Generator().manual_seed(0)
    x, u = torch.randn(5, 4, generator=g, dtype=torch.float64), torch.randn(5, 2, generator=g)
    wb = WhiteBoxExpert(op, ps.theta_nominal, params=ps)
    y = wb(x, u.double())
    assert y.dtype == torch.float64
    assert torch.allclose(y, op(x, u.double(), torch.tensor(ps.theta_nominal)))
    assert wb(x.float(), u).dtype == torch.float32
    y.sum().backward()
    assert wb.theta.grad is not None and bool(torch.isfinite(wb.theta.grad).all())
    assert wb.param_names == ps.names
    np.testing.assert_allclose(wb.physical(), ps.nominal)


def test_white_box_copies_its_initial_theta(pendulum):
    """theta_init is copied, not aliased."""
    ps, op = pendulum
    init = torch.tensor(ps.theta_nominal)
    wb = WhiteBoxExpert(op, init, params=ps)
    with torch.no_grad():
        wb.theta.add_(1.0)
    assert torch.equal(init, torch.tensor(ps.theta_nominal))


def test_white_box_rejects_wrong_theta_size(pendulum):
    """A theta_init of the wrong size raises ShapeError naming both sizes."""
    _, op = pendulum
    with pytest.raises(ShapeError, match=r"\(2,\)"):
        WhiteBoxExpert(op, np.zeros(3))


def test_perturbed_theta_stays_within_margin_and_is_seeded(pendulum):
    """Physical values lie within ±initial_error of nominal; the same generator seed repeats."""
    ps, _ = pendulum
    draws = [
        ps.physical(perturbed_theta(ps, 0.5, torch.Generator().manual_seed(s))) for s in range(20)
    ]
    rel = np.abs(np.array(draws) / ps.nominal - 1)
    assert rel.max() <= 0.5 and rel.max() > 0.2
    again = perturbed_theta(ps, 0.5, torch.Generator().manual_seed(3))
    assert torch.equal(again, perturbed_theta(ps, 0.5, torch.Generator().manual_seed(3)))
    with pytest.raises(GrayboxError):
        perturbed_theta(ps, 1.0, torch.Generator())


def test_normalizer_statistics_floor_and_state_dict():
    """Normalizer holds mean/std of x, u, dx as buffers; a constant dimension gets min_std."""
    g = torch.Generator().manual_seed(0)
    x = torch.randn(100, 3, generator=g, dtype=torch.float64)
    u = torch.zeros(100, 1, dtype=torch.float64)  # constant input: std floored
    xn = x + 2.0 + 0.5 * torch.randn(100, 3, generator=g, dtype=torch.float64)
    norm = Normalizer.fit(x, u, xn, min_std=1e-3)
    assert torch.allclose(norm.dx_mean.double(), (xn - x).mean(0).float().double(), atol=1e-6)
    assert torch.equal(norm.u_std, torch.full((1,), 1e-3))
    fresh = Normalizer(3, 1)
    fresh.load_state_dict(norm.state_dict())
    assert torch.equal(fresh.dx_std, norm.dx_std)
    assert set(norm.state_dict()) == {f"{k}_{s}" for k in ("x", "u", "dx") for s in ("mean", "std")}


def test_mlp_expert_predicts_a_normalised_delta():
    """With a zero last layer the MLP predicts x + dx_mean (its output is a normalised delta)."""
    g = torch.Generator().manual_seed(0)
    x, u = torch.randn(50, 2, generator=g), torch.randn(50, 1, generator=g)
    norm = Normalizer.fit(x, u, x + 3.0 + torch.randn(50, 2, generator=g))
    mlp = MLPExpert(2, 1, hidden=(8,), normalizer=norm)
    with torch.no_grad():
        mlp.mlp[-1].weight.zero_()
        mlp.mlp[-1].bias.fill_(1.0)
    assert torch.allclose(mlp(x, u), x + norm.dx_mean + norm.dx_std)
