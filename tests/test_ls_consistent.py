"""Physically consistent least squares (graybox.kinds.ls_consistent) against plain LS."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from graybox.kinds.ls import RIDGE, solve
from graybox.kinds.ls_consistent import (
    from_pseudo_inertia,
    parameters,
    pseudo_inertia,
    solve_consistent,
)
from graybox.robot.inertia import pi_to_log_cholesky


@pytest.fixture(scope="module")
def in_class():
    """(Phi, tau, w0, n_bodies) of noise-free UR5 torques from the URDF's bodies and drives
    (armature 0.1, damping 1, friction 0.5), the prior w0 the URDF's bodies with their
    masses off by up to 40 %, 200 training rows and 100 held out."""
    from conftest import load_robot

    model = load_robot("ur5").model
    data = model.createData()
    rng = np.random.default_rng(0)
    rows = []
    for _ in range(300):
        q, v = rng.uniform(-3, 3, model.nv), rng.uniform(-2, 2, model.nv)
        a = rng.uniform(-5, 5, model.nv)
        drive = np.zeros((model.nv, 3 * model.nv))
        for j in range(model.nv):
            drive[j, 3 * j : 3 * j + 3] = a[j], v[j], np.tanh(v[j] / 0.01)
        rows.append(np.hstack([pin.computeJointTorqueRegressor(model, data, q, v, a), drive]))
    phi = np.vstack(rows)
    bodies = [model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)]
    truth = np.concatenate([*bodies, np.tile([0.1, 1.0, 0.5], model.nv)])
    w0 = np.concatenate([*(b * rng.uniform(0.6, 1.4) for b in bodies), np.zeros(3 * model.nv)])
    return phi, phi @ truth, w0, model.njoints - 1


def test_consistent_bodies_are_valid_and_predict_as_well_as_plain(in_class):
    """Every identified body's pseudo-inertia is positive (semi)definite up to rounding and
    its drives positive, where plain LS's is not; on held-out noise-free in-class rows its
    torque error is within 10 % of plain LS's, both tiny against the torques."""
    phi, tau, w0, n_bodies = in_class
    fit, held = slice(0, 6 * 200), slice(6 * 200, None)
    plain = solve(phi[fit], tau[fit], w0)
    consistent = solve_consistent(phi[fit], tau[fit], w0, n_bodies, RIDGE, plain)

    def smallest(w):
        out = []
        for b in range(n_bodies):
            eig = np.linalg.eigvalsh(pseudo_inertia(w[10 * b : 10 * b + 10]))
            out.append(eig.min() / eig.max())
        return np.array(out)

    assert smallest(consistent).min() > -1e-12 and (consistent[10 * n_bodies :] > 0).all()
    assert smallest(plain).min() < -1e-3  # the test is not vacuous: plain LS breaks a body

    def rmse(w):
        return float(np.sqrt(np.mean((phi[held] @ w - tau[held]) ** 2)))

    assert rmse(consistent) <= 1.1 * rmse(plain) + 1e-9
    assert rmse(consistent) < 1e-4 * np.sqrt(np.mean(tau**2))


def test_log_cholesky_round_trip_and_jacobian():
    """parameters() inverts pi_to_log_cholesky and its Jacobian matches central differences."""
    pi = np.array([2.0, 0.1, -0.2, 0.3, 0.2, 0.01, 0.25, -0.02, 0.03, 0.3])
    eta = np.concatenate([pi_to_log_cholesky(pi), [np.log(0.5)]])
    w, jac = parameters(eta, 1)
    np.testing.assert_allclose(w, [*pi, 0.5], rtol=1e-10, atol=1e-12)
    h = 1e-6
    steps = [parameters(eta + h * e, 1)[0] - parameters(eta - h * e, 1)[0] for e in np.eye(11)]
    fd = np.stack(steps, axis=1) / (2 * h)
    np.testing.assert_allclose(jac, fd, atol=1e-7)
    np.testing.assert_allclose(from_pseudo_inertia(pseudo_inertia(pi)), pi, atol=1e-14)
