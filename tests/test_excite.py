"""graybox.excite: the Fourier series, the regressor and base parameters, the design, the CLI."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from graybox.cli import main
from graybox.errors import GrayboxError
from graybox.excite import (
    Criterion,
    DesignOptions,
    FourierBasis,
    Layout,
    LimitError,
    design_excitation,
    limits_of,
)
from graybox.excite.design import experiment_base
from graybox.excite.io import read_csv
from graybox.excite.problem import Problem
from graybox.excite.regressor import random_states, regressor
from graybox.robot import Robot
from graybox.symbolic.physics import FRICTION_SMOOTHING

PENDULUM = ("joint1", "joint2")
OVERRIDES = dict(  # double_pendulum's URDF has zero limits
    positions=dict.fromkeys(PENDULUM, (-2.5, 2.5)),
    velocities=dict.fromkeys(PENDULUM, 6.0),
    efforts=dict.fromkeys(PENDULUM, 1.0),
)
SMALL = DesignOptions(
    harmonics=2, base_frequency=1.0, duration=1.5, starts=1, iterations=40, random_trajectories=8
)


@pytest.fixture(scope="module")
def pendulum():
    layout = Layout.of(Robot.from_urdf("double_pendulum").model, PENDULUM)
    return layout, limits_of(layout, **OVERRIDES)


@pytest.fixture(scope="module")
def designed(pendulum):
    layout, limits = pendulum
    return design_excitation(layout, limits, SMALL)


def _coefficients(basis: FourierBasis, n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=(n, basis.size))


def test_series_derivatives_match_finite_differences():
    """B_v is the time derivative of B_q and B_a that of B_v (central differences), with the
    rest correction active (a duration that is not a whole number of periods)."""
    basis = FourierBasis(3, 0.5, 3.3)
    x = _coefficients(basis, 2, seed=0)
    t = np.linspace(0.1, 3.2, 17)
    h = 1e-5
    bq, bv, ba = basis.matrices(t)
    (qp, vp, _), (qm, vm, _) = basis.matrices(t + h), basis.matrices(t - h)
    np.testing.assert_allclose((qp - qm) @ x.T / (2 * h), bv @ x.T, atol=1e-6)
    np.testing.assert_allclose((vp - vm) @ x.T / (2 * h), ba @ x.T, atol=1e-5)


@pytest.mark.parametrize("duration", [2.0, 3.3])
def test_trajectory_starts_and_ends_at_rest(duration):
    """Velocity and acceleration are zero at t = 0 and t = T for any coefficients."""
    basis = FourierBasis(4, 0.5, duration)
    x = _coefficients(basis, 3, seed=1)
    _, bv, ba = basis.matrices(np.array([0.0, duration]))
    np.testing.assert_allclose(bv @ x.T, 0.0, atol=1e-12)
    np.testing.assert_allclose(ba @ x.T, 0.0, atol=1e-10)


def test_correction_vanishes_for_periodic_rest_coefficients():
    """Over whole periods, coefficients meeting the rest constraints need no correction: q is
    the plain Fourier series."""
    basis = FourierBasis(3, 0.5, 4.0)
    x = _coefficients(basis, 1, seed=2)[0]
    r = basis.rest_constraints()
    x = x - r.T @ np.linalg.solve(r @ r.T, r @ x)
    t = np.linspace(0.0, 4.0, 9)
    w = 2 * np.pi * 0.5 * np.arange(1, 4)
    plain = x[0] + np.sin(np.outer(t, w)) @ (x[1:4] / w) - np.cos(np.outer(t, w)) @ (x[4:] / w)
    np.testing.assert_allclose(basis.matrices(t)[0] @ x, plain, atol=1e-12)


def test_regressor_times_parameters_is_rnea_plus_drives():
    """Y(q, v, a) theta equals pin.rnea (armature in the model) plus b v + mu tanh(v / v_s)."""
    model = Robot.from_urdf("ur5").model
    rng = np.random.default_rng(3)
    armature, damping, friction = rng.uniform(0.05, 0.5, (3, model.nv))
    model.armature[:] = armature
    layout = Layout.of(model, tuple(model.names[1:]))
    q, v, a = rng.normal(size=(3, 5, model.nv))
    y = regressor(layout, q, v, a)
    theta = layout.parameters(model, armature, damping, friction)
    data = model.createData()
    rnea = np.array([pin.rnea(model, data, q[i], v[i], a[i]) for i in range(5)])
    expected = rnea + damping * v + friction * np.tanh(v / FRICTION_SMOOTHING)
    np.testing.assert_allclose(y @ theta, expected, atol=1e-9)


def test_base_parameters_reproduce_the_full_regressor():
    """At fresh random states, Y theta = Y_base beta(theta) for random theta, and the base
    columns are independent (full column rank)."""
    model = Robot.from_urdf("ur5").model
    layout = Layout.of(model, tuple(model.names[1:]))
    limits = limits_of(layout)
    base = experiment_base(layout, limits, seed=0)
    q, v, a = random_states(layout, limits.lower, limits.upper, limits.velocity, 40, seed=9)
    y = regressor(layout, q, v, a).reshape(-1, layout.n_columns)
    theta = np.random.default_rng(4).normal(size=layout.n_columns)
    yb = y[:, list(base.independent)]
    np.testing.assert_allclose(yb @ base.of(theta), y @ theta, atol=1e-8)
    assert np.linalg.matrix_rank(yb) == base.rank < layout.n_columns


@pytest.mark.parametrize("criterion", list(Criterion))
def test_criterion_gradient_matches_finite_differences(pendulum, criterion):
    """The design problem's analytic gradient equals central differences of its criterion."""
    layout, limits = pendulum
    base = experiment_base(layout, limits, seed=0)
    problem = Problem(layout, SMALL.basis(), limits, base, criterion, SMALL.design_times())
    x = _coefficients(SMALL.basis(), 2, seed=5).ravel() * 0.5
    _, grad = problem.objective(x)
    h = 1e-5
    fd = [
        (problem.objective(x + h * e)[0] - problem.objective(x - h * e)[0]) / (2 * h)
        for e in np.eye(len(x))
    ]
    np.testing.assert_allclose(grad, fd, rtol=1e-3, atol=1e-4)


def test_design_beats_the_random_median_within_limits(designed):
    """On a 2-link arm, the designed condition number is below the random trajectories'
    median, and the trajectory keeps every limit on the output grid."""
    assert designed.condition_number < designed.random_median
    assert max(designed.usage.values()) <= 1.0 + 1e-9
    traj = designed.trajectory
    np.testing.assert_allclose(traj.v[[0, -1]], 0.0, atol=1e-10)


def test_feedforward_is_rnea_of_the_trajectory(designed):
    """The trajectory's u is pin.rnea of its (q, v, a)."""
    model = Robot.from_urdf("double_pendulum").model
    data, t = model.createData(), designed.trajectory
    for i in (0, len(t.t) // 2, len(t.t) - 1):
        np.testing.assert_allclose(pin.rnea(model, data, t.q[i], t.v[i], t.a[i]), t.u[i])


def test_limits_without_override_are_refused(pendulum):
    """A joint whose URDF has no limits, without an override, raises LimitError naming it."""
    layout, _ = pendulum
    with pytest.raises(LimitError, match="joint1"):
        limits_of(layout)


def test_a_continuous_joints_angle_enters_pinocchio_as_cos_sin():
    """A continuous joint's position is its angle: Y theta equals pin.rnea at Pinocchio's
    (cos, sin) configuration, plus the drives."""
    model = Robot.from_urdf("double_pendulum_continuous").model
    layout = Layout.of(model, PENDULUM)
    assert layout.circular == (True, True)
    rng = np.random.default_rng(2)
    angle, v, a = rng.normal(size=(3, 4, 2)) * 2.0
    damping, friction = rng.uniform(0.1, 0.5, (2, 2))
    theta = layout.parameters(model, None, damping, friction)
    data = model.createData()
    rnea = []
    for i in range(4):
        q = np.array(
            [np.cos(angle[i, 0]), np.sin(angle[i, 0]), np.cos(angle[i, 1]), np.sin(angle[i, 1])]
        )
        rnea.append(pin.rnea(model, data, q, v[i], a[i]))
    expected = np.array(rnea) + damping * v + friction * np.tanh(v / FRICTION_SMOOTHING)
    np.testing.assert_allclose(regressor(layout, angle, v, a) @ theta, expected, atol=1e-9)


def test_a_continuous_joint_about_a_negative_axis_is_excited_too(tmp_path):
    """Pinocchio makes a continuous joint about -x an unaligned unbounded joint (nq = 2)."""
    source = Robot.from_urdf("double_pendulum_continuous").urdf_path.read_text()
    flipped = source.replace('xyz="1 0 0"', 'xyz="-1 0 0"')
    assert flipped != source
    (tmp_path / "flipped.urdf").write_text(flipped)
    model = Robot.from_urdf(tmp_path / "flipped.urdf").model
    assert model.joints[1].nq == 2 and not model.joints[1].shortname().startswith("JointModelRUB")
    layout = Layout.of(model, PENDULUM)
    assert layout.circular == (True, True)
    angle = np.array([[0.4, -1.1]])
    q = np.array([np.cos(0.4), np.sin(0.4), np.cos(-1.1), np.sin(-1.1)])
    np.testing.assert_allclose(layout.configuration(angle)[0], q)


def test_a_continuous_joint_keeps_one_turn_unless_overridden():
    layout = Layout.of(Robot.from_urdf("double_pendulum_continuous").model, PENDULUM)
    kept = dict(velocities=dict.fromkeys(PENDULUM, 6.0), efforts=dict.fromkeys(PENDULUM, 1.0))
    limits = limits_of(layout, **kept)
    np.testing.assert_array_equal(limits.lower, [-np.pi, -np.pi])
    np.testing.assert_array_equal(limits.upper, [np.pi, np.pi])
    narrowed = limits_of(layout, positions={"joint2": (-1.0, 0.5)}, **kept)
    np.testing.assert_array_equal(narrowed.lower, [-np.pi, -1.0])
    np.testing.assert_array_equal(narrowed.upper, [np.pi, 0.5])


def test_a_design_of_continuous_joints_keeps_its_limits_and_beats_random():
    layout = Layout.of(Robot.from_urdf("double_pendulum_continuous").model, PENDULUM)
    limits = limits_of(
        layout, velocities=dict.fromkeys(PENDULUM, 6.0), efforts=dict.fromkeys(PENDULUM, 1.0)
    )
    design = design_excitation(layout, limits, SMALL)
    assert design.condition_number < design.random_median
    assert max(design.usage.values()) <= 1.0 + 1e-9
    np.testing.assert_allclose(design.trajectory.v[[0, -1]], 0.0, atol=1e-10)


def test_a_floating_base_cannot_be_excited():
    model = Robot.from_urdf("solo12").model
    with pytest.raises(GrayboxError, match="revolute, prismatic, continuous"):
        Layout.of(model, (model.names[1],))


def _excite(tmp_path, *extra):
    return main(
        [
            "excite", "--urdf", "double_pendulum", "--actuated", "joint1,joint2",
            "--duration", "1", "--base-frequency", "1", "--harmonics", "2",
            "--q-limits=-2.5:2.5", "--v-limits", "6", "--effort-limits", "1",
            "--starts", "1", "--iterations", "5", "--random", "3",
            "--out", str(tmp_path / "traj.csv"), *extra,
        ]
    )  # fmt: skip


def test_cli_writes_the_trajectory_csv(tmp_path, capsys):
    """graybox excite exits 0, prints the comparison and writes t, q:, v:, a:, u: columns
    that start at rest."""
    assert _excite(tmp_path) == 0
    assert "random median (3)" in capsys.readouterr().out
    joints, table = read_csv(tmp_path / "traj.csv")
    assert joints == list(PENDULUM)
    assert table["q"].shape == (101, 2)
    np.testing.assert_allclose(table["v"][0], 0.0, atol=1e-9)


@pytest.mark.parametrize(
    ("extra", "flag"),
    [
        (["--harmonics", "0"], "--harmonics"),
        (["--duration", "0.5"], "--duration"),
        (["--dt", "0.3"], "--dt"),
        (["--q-limits", "joint1=1:0"], "joint1"),
        (["--q-limits=1.4:1.7", "--effort-limits", "0.01"], "no feasible trajectory"),
    ],
)
def test_cli_bad_input_is_one_line_and_exit_2(tmp_path, capsys, extra, flag):
    """Too short a duration, no harmonics, too coarse a dt, empty limits and infeasible
    limits: exit 2, one line naming the problem."""
    assert _excite(tmp_path, *extra) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0]


def test_cli_joint_without_limits_is_exit_2(tmp_path, capsys):
    """A joint with no URDF limits and no override: exit 2, one line naming --q-limits."""
    code = main(
        ["excite", "--urdf", "double_pendulum", "--actuated", "joint1", "--duration", "10"]
        + ["--out", str(tmp_path / "t.csv")]
    )
    assert code == 2
    assert "--q-limits joint1" in capsys.readouterr().err
