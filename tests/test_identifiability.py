"""Identifiability from the column-scaled Jacobian, and LS's base parameters, against oracles."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import torch
from torch import nn

from graybox.fit.identifiability import identifiability
from graybox.fit.uncertainty import parameter_uncertainty
from graybox.kinds.ls_base import base_parameters
from graybox.nn.expert import Expert


class DampedJoint(Expert):
    """A joint x = [q, v] whose damping is the sum of two drives' (``a``, ``b``: structurally
    tied) and whose input has a gain ``k``, all log-parameterized."""

    nx, nu, dt = 2, 1, 0.01

    def __init__(self, a, b, k):
        super().__init__()
        self.theta = nn.Parameter(torch.log(torch.tensor([a, b, k], dtype=torch.float64)))
        self.param_names = ("damping:a", "damping:b", "gain:k")

    def forward(self, x, u):
        a, b, k = torch.exp(self.theta).unbind(-1)
        q, v = x[:, :1], x[:, 1:]
        v_next = v + self.dt * (k[..., None] * u - (a + b)[..., None] * v)
        return torch.cat([q + self.dt * v_next, v_next], dim=1)

    def is_white_box(self):
        return True


def test_tied_pair_is_flagged_as_one_combination():
    """Two parameters entering only through their sum are one near-null combination (weights
    +-1/sqrt 2), both not identifiable, and the third parameter stays identifiable."""
    g = torch.Generator().manual_seed(0)
    x = torch.randn(300, 2, generator=g, dtype=torch.float64)
    u = torch.randn(300, 1, generator=g, dtype=torch.float64)
    model = DampedJoint(0.3, 0.7, 2.0)
    with torch.no_grad():
        x_next = model(x, u) + 1e-4 * torch.randn(300, 2, generator=g, dtype=torch.float64)
    result = parameter_uncertainty(model, "white_box", x, u, x_next)
    ident = result.identifiability
    assert ident.unidentifiable == ("damping:a", "damping:b")
    assert list(result.identifiable) == [False, False, True]
    (combo,) = ident.combinations
    assert combo.singular_value < 1e-8 and set(combo.loadings) == {"damping:a", "damping:b"}
    weights = np.array(list(combo.loadings.values()))
    np.testing.assert_allclose(np.abs(weights), 2**-0.5, rtol=1e-6)
    assert weights[0] * weights[1] < 0  # a up, b down
    assert ident.rank == 2 and ident.condition_number > 1e8
    assert np.isnan(result.std[:2]).all() and np.isfinite(result.std[2])


def test_units_do_not_decide():
    """Scaling a column (another unit for a parameter) changes neither rank nor singular values."""
    rng = np.random.default_rng(0)
    jac = rng.normal(size=(50, 4))
    jac[:, 3] = jac[:, 0] + 1e-5 * rng.normal(size=50)  # nearly tied to the first
    names = ("a", "b", "c", "d")
    plain = identifiability(jac, names)
    scaled = identifiability(jac * np.array([1e6, 1.0, 1e-4, 1.0]), names)
    assert plain.rank == scaled.rank == 3
    np.testing.assert_allclose(plain.singular_values, scaled.singular_values, rtol=1e-6)
    assert plain.unidentifiable == scaled.unidentifiable == ("a", "d")


def test_a_parameter_without_effect_is_unidentifiable_alone():
    """An all-zero column is its own combination with loading 1; the others are unaffected."""
    rng = np.random.default_rng(1)
    jac = np.hstack([rng.normal(size=(20, 2)), np.zeros((20, 1))])
    ident = identifiability(jac, ("a", "b", "limit:stiffness"))
    assert ident.rank == 2 and ident.unidentifiable == ("limit:stiffness",)
    assert [c.loadings for c in ident.combinations] == [{"limit:stiffness": 1.0}]


@pytest.fixture(scope="module")
def ur5_regression():
    """(Phi, column names) of UR5 torque-regressor rows with drive columns at random states."""
    from conftest import load_robot

    model = load_robot("ur5").model
    data = model.createData()
    rng = np.random.default_rng(0)
    rows = []
    for _ in range(60):
        q, v, a = (rng.uniform(-2, 2, model.nv) for _ in range(3))
        drive = np.zeros((model.nv, 3 * model.nv))
        for j in range(model.nv):
            drive[j, 3 * j : 3 * j + 3] = a[j], v[j], np.tanh(v[j] / 0.01)
        rows.append(np.hstack([pin.computeJointTorqueRegressor(model, data, q, v, a), drive]))
    names = [f"pi:{model.names[j]}:{c}" for j in range(1, model.njoints) for c in range(10)]
    names += [f"{t}:{model.names[j]}" for j in range(1, model.njoints) for t in "adf"]
    return np.vstack(rows), names


def test_base_parameters_count_the_rank_and_reproduce_the_torques(ur5_regression):
    """As many base parameters as the regressor's rank; Phi_base beta(w) = Phi w for any w."""
    phi, names = ur5_regression
    base = base_parameters(phi, names)
    assert base.rank == np.linalg.matrix_rank(phi) < phi.shape[1]
    w = np.random.default_rng(2).normal(size=phi.shape[1])
    np.testing.assert_allclose(phi[:, base.independent] @ base.values(w), phi @ w, atol=1e-9)
    assert len(base.names) == base.rank
    # the pan joint's armature never stands alone: it sums with the first body's inertia
    assert any("a:shoulder_pan_joint" in n and "pi:shoulder_pan_joint:9" in n for n in base.names)
