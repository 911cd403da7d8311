"""Contact-projected forward dynamics: the paper's formula, Pinocchio's KKT, rank deficiency."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import scipy.linalg
from conftest import load_robot

from graybox.robot import Contact
from graybox.symbolic.contact import DEFAULT_DAMPING, CompliantContact
from graybox.verify import kkt_reference, random_state


def _terms(robot, frames, rows, q, v):
    model, data = robot.model, robot.model.createData()
    pin.computeJointJacobians(model, data, q)
    pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
    pin.updateFramePlacements(model, data)
    ids = [robot.frame_id(f) for f in frames]
    jac = np.vstack(
        [pin.getFrameJacobian(model, data, i, pin.LOCAL_WORLD_ALIGNED)[list(rows)] for i in ids]
    )
    jdv = np.concatenate(
        [
            pin.getFrameClassicalAcceleration(model, data, i, pin.LOCAL_WORLD_ALIGNED).vector[
                list(rows)
            ]
            for i in ids
        ]
    )
    a = pin.crba(model, data, q)
    a = np.triu(a) + np.triu(a, 1).T
    return model, data, a, pin.nonLinearEffects(model, data, q, v), jac, jdv


def test_equals_the_papers_formula(rng):
    """ddq = A^-1 (N^T (tau - b - g) - J^T Lambda Jdot qdot) for the hopper's toe contact."""
    robot = load_robot("hopper")
    fn = robot.forward_dynamics(Contact(frames=("toe",), damping=0.0))
    for _ in range(5):
        q, v, tau = random_state(robot.model, rng)
        _, _, a, h, jc, jdv = _terms(robot, ["toe"], (0, 2), q, v)
        ainv = np.linalg.inv(a)
        lam = np.linalg.inv(jc @ ainv @ jc.T)  # Lambda_c
        jbar = ainv @ jc.T @ lam  # dynamically consistent inverse
        n_c = np.eye(robot.nv) - jbar @ jc
        paper = ainv @ (n_c.T @ (tau - h) - jc.T @ lam @ jdv)
        got = np.array(fn(q, v, tau, np.zeros(0))).ravel()
        np.testing.assert_allclose(got, paper, rtol=1e-9, atol=1e-9 * np.abs(paper).max())


@pytest.mark.parametrize("feet", [2, 3, 4])
def test_solo12_feet_down_equal_kkt(feet, rng):
    """Solo12 with two to four feet down equals pin.forwardDynamics (KKT) to 1e-9."""
    robot = load_robot("solo12")
    frames = ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT")[:feet]
    fn = robot.forward_dynamics(Contact(frames=frames))
    model, data = robot.model, robot.model.createData()
    for _ in range(3):
        q, v, tau = random_state(model, rng)
        ref = kkt_reference(model, data, q, v, tau, [robot.frame_id(f) for f in frames], (0, 1, 2))
        got = np.array(fn(q, v, tau, np.zeros(0))).ravel()
        assert np.abs(got - ref).max() <= 1e-9 * max(1.0, np.abs(ref).max())


def test_rank_deficient_toe_and_heel_is_finite_and_consistent(rng):
    """Toe + heel of one rigid foot (4 rows, rank 3): finite ddq with J ddq + Jdot v ~ 0."""
    robot = load_robot("hopper")
    fn = robot.forward_dynamics(Contact(frames=("toe", "heel")))
    for _ in range(5):
        q, _, tau = random_state(robot.model, rng)
        _, _, _, _, jc, _ = _terms(robot, ["toe", "heel"], (0, 2), q, np.zeros(robot.nv))
        assert np.linalg.matrix_rank(jc) == 3
        null = scipy.linalg.null_space(jc)
        v = null @ rng.standard_normal(null.shape[1])  # consistent velocities: J v = 0
        _, _, _, _, jc, jdv = _terms(robot, ["toe", "heel"], (0, 2), q, v)
        ddq = np.array(fn(q, v, tau, np.zeros(0))).ravel()
        assert np.all(np.isfinite(ddq))
        residual = jc @ ddq + jdv
        assert np.abs(residual).max() <= 1e-6 * max(1.0, np.abs(ddq).max())
        model, data = robot.model, robot.model.createData()
        ref = kkt_reference(
            model,
            data,
            q,
            v,
            tau,
            [robot.frame_id("toe"), robot.frame_id("heel")],
            (0, 2),
            DEFAULT_DAMPING,
        )
        np.testing.assert_allclose(ddq, ref, atol=1e-6 * max(1.0, np.abs(ref).max()))


def test_compliant_wall_adds_its_spring_damper_force(rng):
    """A compliant surface adds J^T n (k (offset - n.p) - b n.v) to the free dynamics."""
    robot = load_robot("hopper")
    wall = CompliantContact("toe", (0.0, 0.0, 1.0), 0.1, 2000.0, 30.0)
    free = robot.forward_dynamics()
    walled = robot.forward_dynamics(Contact(compliant=(wall,)))
    model, data = robot.model, robot.model.createData()
    for _ in range(3):
        q, v, tau = random_state(model, rng)
        pin.framesForwardKinematics(model, data, q)
        fid = robot.frame_id("toe")
        jac = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        n = np.array(wall.normal)
        force = wall.stiffness * (wall.offset - n @ data.oMf[fid].translation) - wall.damping * (
            n @ jac @ v
        )
        expected = np.array(free(q, v, tau + jac.T @ n * force, np.zeros(0))).ravel()
        got = np.array(walled(q, v, tau, np.zeros(0))).ravel()
        np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9)
