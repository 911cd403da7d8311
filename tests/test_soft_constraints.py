"""The coupled soft-constraint solver (graybox.symbolic.soft_constraints) against oracles:
MuJoCo's own impedance and constraint forces, a bounded QP solved by scipy, and whole white-box
steps against the MuJoCo simulator at the true parameters."""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import casadi as cs
import mujoco
import numpy as np
import pytest
from scipy.optimize import minimize

from graybox.data import collect
from graybox.kinds.physics import true_values
from graybox.kinds.white_box import mode_steps, spec_parameters, spec_robot
from graybox.sim import Simulator
from graybox.spec import load_spec
from graybox.symbolic.soft_constraints import Rows, impedance, solve

REPO = Path(__file__).resolve().parents[1]


@cache
def spec_of(name: str, solver: str = "coupled"):
    spec = load_spec(REPO / "models" / f"{name}.toml")
    wb = dataclasses.replace(spec.whitebox, constraint_solver=solver)
    return dataclasses.replace(spec, whitebox=wb)


def test_impedance_is_mujocos_on_contact_rows():
    """MuJoCo's impedance of each contact row (efc_KBIP[:, 2]) from its violation."""
    spec = spec_of("hopper")
    sim = Simulator(spec)
    m, d = sim.model, sim.data
    data = collect(spec, 64, seed=3)
    checked = 0
    for x in data.x:
        sim.set_state(x)
        mujoco.mj_forward(m, d)
        for i in range(d.nefc):
            if d.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL:
                got = float(cs.evalf(impedance(float(d.efc_pos[i]))))
                assert got == pytest.approx(d.efc_KBIP[i, 2], abs=1e-12)
                checked += 1
    assert checked > 20


def _random_problem(rng, n, nv):
    jac = rng.normal(size=(n, nv))
    mass = np.eye(nv) + 0.3 * np.ones((nv, nv))
    cols = np.linalg.solve(mass, jac.T)
    rows = Rows()
    lo = np.where(rng.random(n) < 0.4, -rng.uniform(0.1, 1, n), 0.0)
    hi = np.where(lo < 0, -lo, np.inf)
    for i in range(n):
        rows.add(
            cs.DM(jac[i : i + 1]),
            cs.DM(cols[:, i]),
            float(rng.normal(scale=5)),
            float(rng.uniform(0.05, 0.5)),
            float(lo[i]),
            float(hi[i]),
            float(rng.random() < 0.8),
        )
    return rows, jac @ cols, lo, hi


@pytest.mark.parametrize("seed", range(6))
def test_solve_is_the_bounded_qps_minimizer(seed):
    """The forces minimize 1/2 f^T (A + R) f + f^T (J a0 - a_ref) within the bounds, inactive
    rows at 0 (scipy's L-BFGS-B on the same problem as the oracle)."""
    rng = np.random.default_rng(seed)
    rows, a, lo, hi = _random_problem(rng, 8, 5)
    a0 = rng.normal(size=(5, 1))
    f = np.asarray(cs.evalf(solve(rows, cs.DM(a0)))).ravel()
    act = np.array(rows.active, dtype=bool)
    jac = np.vstack([np.asarray(j) for j in rows.jac])
    h = a + np.diag(rows.reg)
    c = (jac @ a0).ravel() - np.array(rows.aref)
    idx = np.flatnonzero(act)
    sub_h, sub_c = h[np.ix_(idx, idx)], c[idx]
    bounds = [(lo[i], None if np.isinf(hi[i]) else hi[i]) for i in idx]
    ref = minimize(
        lambda z: 0.5 * z @ sub_h @ z + sub_c @ z,
        np.zeros(len(idx)),
        jac=lambda z: sub_h @ z + sub_c,
        bounds=bounds,
        method="L-BFGS-B",
        options={"ftol": 1e-15, "gtol": 1e-12, "maxiter": 10_000},
    )
    assert np.all(f[~act] == 0.0)
    np.testing.assert_allclose(f[idx], ref.x, atol=1e-5 * max(1.0, np.abs(ref.x).max()))


def _true_theta(spec, params):
    truth = true_values(spec, list(params.names), list(params.nominal))
    return params.to_theta(
        [
            max(truth[n], 1e-12) if truth.get(n) is not None else params.nominal[i]
            for i, n in enumerate(params.names)
        ]
    )


@cache
def _step_error(name: str, solver: str) -> float:
    """RMSE of the white box at the true parameters against the simulator, 128 samples."""
    spec = spec_of(name, solver)
    robot = spec_robot(spec)
    params = spec_parameters(spec, robot)
    (step,) = mode_steps(spec, robot, params)
    data = collect(spec, 128, seed=11)
    theta = np.repeat(np.asarray(_true_theta(spec, params)).reshape(-1, 1), len(data.x), 1)
    got = np.asarray(step.map(len(data.x))(data.x.T, data.u.T, theta))[: data.x.shape[1]].T
    return float(np.sqrt(np.mean((got - data.x_next) ** 2)))


@pytest.mark.parametrize("name", ["hopper", "half_cheetah"])
def test_coupled_white_box_steps_as_mujoco_at_the_truth(name):
    """With every row solved together (MuJoCo's problem, rows, impedance and regularizers),
    the legged white boxes at the true parameters step as the MuJoCo simulator: contact,
    limits and friction loss included (uniform samples, half of them in contact). Measured:
    Hopper 1.4e-3, HalfCheetah 1.0e-3 on 256 samples; the independent rows: 0.57, 0.59."""
    assert _step_error(name, "coupled") < 0.01
    assert _step_error(name, "independent") > 0.2
