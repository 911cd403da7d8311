"""Physical parameters: theta changes equal Pinocchio numerics on the changed model."""

from __future__ import annotations

import casadi as cs
import numpy as np
import pinocchio as pin
import pytest
from conftest import load_robot

from graybox.errors import GrayboxError
from graybox.robot import Contact
from graybox.robot.inertia import log_cholesky_to_pi, pi_to_log_cholesky
from graybox.robot.parameter_choice import link_length
from graybox.verify import random_state


def _aba(fn, q, v, tau, theta):
    return np.array(fn(q, v, tau, theta)).ravel()


def test_mass_change_matches_a_heavier_model(rng):
    """Scaling a link's mass in theta equals pin.aba on a model with that body scaled."""
    robot = load_robot("hopper")
    ps = robot.parameters(masses=["thigh", "foot"])
    fn = robot.forward_dynamics(params=ps)
    values = ps.nominal * np.array([1.3, 0.6])
    model = robot.model
    for link, r in zip(["thigh", "foot"], [1.3, 0.6]):
        j = model.frames[model.getFrameId(link)].parentJoint
        inertia = model.inertias[j]
        model.inertias[j] = pin.Inertia(inertia.mass * r, inertia.lever, inertia.inertia * r)
    data = model.createData()
    for _ in range(3):
        q, v, tau = random_state(model, rng)
        np.testing.assert_allclose(
            _aba(fn, q, v, tau, ps.to_theta(values)),
            pin.aba(model, data, q, v, tau),
            rtol=1e-9,
            atol=1e-9,
        )


@pytest.mark.parametrize("link", ["leg", "foot"])
def test_length_change_matches_a_longer_model(link, rng):
    """Scaling a link's length moves its child joint, com and frames, and scales I_C by s^2."""
    robot = load_robot("hopper")
    ps = robot.parameters(masses=False, lengths=[link])
    s = 1.25
    frames = ("toe",)
    fn = robot.forward_dynamics(Contact(frames=frames), params=ps)
    model = robot.model
    j = model.frames[model.getFrameId(link)].parentJoint
    inertia = model.inertias[j]
    model.inertias[j] = pin.Inertia(inertia.mass, s * inertia.lever, s**2 * inertia.inertia)
    for k in range(1, model.njoints):
        if model.parents[k] == j:
            model.jointPlacements[k].translation = s * model.jointPlacements[k].translation
    for i, frame in enumerate(model.frames):
        if frame.parentJoint == j and frame.type != pin.FrameType.JOINT:
            frame.placement.translation = s * frame.placement.translation
            model.frames[i] = frame
    scaled = load_robot("hopper").__class__(model)
    ref = scaled.forward_dynamics(Contact(frames=frames))
    theta = ps.to_theta(ps.nominal * s)
    assert np.isclose(link_length(model, j), s * ps.nominal[0])
    for _ in range(3):
        q, v, tau = random_state(model, rng)
        np.testing.assert_allclose(
            _aba(fn, q, v, tau, theta), _aba(ref, q, v, tau, np.zeros(0)), rtol=1e-9, atol=1e-9
        )


def test_gravity_pitch_tilts_gravity(rng):
    """A gravity pitch of delta equals a model whose gravity vector is rotated by delta."""
    robot = load_robot("hopper")
    ps = robot.parameters(masses=False, gravity=["pitch"])
    fn = robot.forward_dynamics(params=ps)
    delta = 0.2
    model = robot.model
    g = np.array([0, 0, -9.81])
    rot = np.array(
        [[np.cos(delta), 0, np.sin(delta)], [0, 1, 0], [-np.sin(delta), 0, np.cos(delta)]]
    )
    model.gravity.linear = rot @ g
    data = model.createData()
    q, v, tau = random_state(model, rng)
    np.testing.assert_allclose(
        _aba(fn, q, v, tau, [delta]), pin.aba(model, data, q, v, tau), rtol=1e-9, atol=1e-9
    )


def test_log_cholesky_round_trip_and_validity(rng):
    """log-Cholesky inverts exactly, and any theta gives a physically valid body."""
    robot = load_robot("ur5")
    model = robot.model
    pi = model.inertias[3].toDynamicParameters()
    back = np.array(cs.evalf(log_cholesky_to_pi(cs.DM(pi_to_log_cholesky(pi))))).ravel()
    np.testing.assert_allclose(back, pi, rtol=1e-10, atol=1e-12)
    for _ in range(20):
        body = pin.Inertia.FromDynamicParameters(
            np.array(cs.evalf(log_cholesky_to_pi(cs.DM(rng.standard_normal(10))))).ravel()
        )
        assert body.mass > 0
        moments = np.linalg.eigvalsh(body.inertia)
        assert moments.min() > 0
        assert moments[0] + moments[1] >= moments[2] * (1 - 1e-9)


def test_inertia_parameters_reproduce_nominal(rng):
    """Full-inertia parameters at their nominal theta reproduce the nominal dynamics."""
    robot = load_robot("ur5")
    ps = robot.parameters(masses=False, inertias=["forearm_link"])
    assert ps.size == 10
    fn = robot.forward_dynamics(params=ps)
    model, data = robot.model, robot.model.createData()
    q, v, tau = random_state(model, rng)
    np.testing.assert_allclose(
        _aba(fn, q, v, tau, ps.theta_nominal), pin.aba(model, data, q, v, tau), rtol=1e-8, atol=1e-8
    )


def test_theta_round_trip_and_positivity():
    """physical(to_theta(values)) == values; non-positive masses are refused."""
    ps = load_robot("hopper").parameters(masses=True, lengths=["thigh"], scalars={"k": 1e3})
    assert ps.names[-1] == "k" and "length:thigh" in ps.names
    np.testing.assert_allclose(ps.physical(ps.to_theta(ps.nominal * 1.7)), ps.nominal * 1.7)
    with pytest.raises(GrayboxError, match="positive"):
        ps.to_theta(-ps.nominal)


@pytest.mark.parametrize("value", [-1.0, 0.0, float("nan")])
def test_plain_scalar_must_start_positive(value):
    """A plain-named scalar (e.g. a wall's stiffness) must start positive, like every scalar."""
    with pytest.raises(GrayboxError, match=r"scalar 'wall:k' must start positive") as info:
        load_robot("hopper").parameters(masses=False, scalars={"wall:k": value})
    assert "\n" not in str(info.value)


def test_scalar_kinds_and_order():
    """scalars: contact:/limit: names get that kind after the drives, other names kind
    "scalar" before them (theta's layout of the former extra= entries)."""
    ps = load_robot("hopper").parameters(
        masses=False,
        drives={"damping": {"thigh_joint": 1.0}},
        scalars={"contact:stiffness": 2e3, "wall_stiffness": 500.0, "limit:damping": 5.0},
    )
    assert ps.names == (
        "wall_stiffness",
        "damping:thigh_joint",
        "contact:stiffness",
        "limit:damping",
    )
    assert ps.kinds == ("scalar", "damping", "contact", "limit")


def test_unknown_choice_is_refused():
    """A keyword that is no ParameterChoice field (e.g. the former extra=) lists the fields."""
    with pytest.raises(GrayboxError, match="unknown parameter choice.*extra.*scalars"):
        load_robot("hopper").parameters(extra={"k": 1.0})


def test_unknown_link_lists_links():
    """An unknown link name raises an error listing the moving links."""
    with pytest.raises(GrayboxError, match="thigh"):
        load_robot("hopper").parameters(masses=["shin"])
