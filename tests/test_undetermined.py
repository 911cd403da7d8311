"""graybox.fit.undetermined: a tie the data cannot split goes back to the initial values, at
an unchanged fit; anything else stays where the fit put it. The oracle is the Kinova's own
structural tie: its first link turns about a vertical axis, so scaling that link (mass and
inertia) by s and adding (1 - s) x its inertia about the axis to the first joint's armature
changes no prediction (checked here to 1e-12 relative)."""

import numpy as np
import pytest
import torch

from graybox.fit.polish import polish
from graybox.fit.uncertainty import output_jacobian
from graybox.fit.undetermined import (
    FLOOR,
    _feasible,
    move_to_initial,
    restore_undetermined,
)
from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.robot.sources import example_robot_data_dir
from graybox.spec.from_urdf import spec_from_urdf

JOINTS = [f"j2s6s200_joint_{i}" for i in range(1, 7)]
MASS, ARMATURE = 0, 6  # mass:j2s6s200_link_1, armature:j2s6s200_joint_1 in theta


@pytest.fixture(scope="module")
def kinova():
    """An MWB of the Kinova (URDF nominal), random states and inputs, and the nominal's
    predictions with noise as targets."""
    urdf = example_robot_data_dir() / "kinova_description" / "robots" / "kinova.urdf"
    assembly = assemble(spec_from_urdf(str(urdf), [], actuated=JOINTS, dt=0.01), "c", 0)
    rng = np.random.default_rng(0)
    angle, v = rng.uniform(-3, 3, (64, 6)), rng.normal(0, 1, (64, 6))
    c, s = np.cos(angle), np.sin(angle)
    q = [c[:, :1], s[:, :1], angle[:, 1:3], c[:, 3:4], s[:, 3:4], angle[:, 4:5], c[:, 5:], s[:, 5:]]
    x = torch.tensor(np.concatenate([*q, v], 1))
    u = torch.tensor(rng.normal(0, 2, (64, 6)))
    model = assembly.build("mwb", Normalizer.fit(x, u, x + 0.01)).double().eval()
    path, white = next(iter(model.white_boxes().items()))
    white.theta_init.copy_(white.theta.detach())  # the initial values: the nominal
    with torch.no_grad():
        nominal = model(x, u)
    inertia = assembly.robot.model.inertias[1]
    about_axis = inertia.inertia[2, 2] + inertia.mass * (inertia.lever[:2] ** 2).sum()
    target = nominal + 1e-3 * torch.tensor(rng.normal(size=nominal.shape))
    return model, path, white, assembly.white.params, x, u, nominal, target, about_axis


def tied(params, white, scale: float, about_axis: float) -> np.ndarray:
    """Theta with the first link scaled by ``scale`` and the armature making up for it."""
    p = params.physical(white.theta_init.numpy())
    p[MASS] *= scale
    p[ARMATURE] += (1.0 - scale) * about_axis
    return params.to_theta(p)


def set_theta(white, theta):
    with torch.no_grad():
        white.theta.copy_(torch.as_tensor(theta))


def losses(model, x, u, target):
    def loss():
        with torch.no_grad():
            return float(((model(x, u) - target) ** 2).mean())

    return loss


def jacobian(model, path, x, u) -> np.ndarray:
    _, jac = output_jacobian(model, path, x, u)
    return jac.reshape(-1, jac.shape[-1]).double().numpy()


def test_a_tied_pair_goes_back_to_the_initial_values_at_the_same_predictions(kinova):
    model, path, white, params, x, u, nominal, target, about_axis = kinova
    set_theta(white, tied(params, white, 0.2, about_axis))
    with torch.no_grad():
        np.testing.assert_allclose(model(x, u).numpy(), nominal.numpy(), rtol=0, atol=1e-11)
    loss = losses(model, x, u, target)
    record = restore_undetermined(model, path, jacobian(model, path, x, u), loss, loss)
    assert record.kept and record.directions >= 1
    assert set(record.moved) == {params.names[MASS], params.names[ARMATURE]}
    p, p0 = params.physical(white.theta.detach().numpy()), params.physical(white.theta_init)
    np.testing.assert_allclose(p, p0, rtol=1e-9)
    with torch.no_grad():
        np.testing.assert_allclose(model(x, u).numpy(), nominal.numpy(), rtol=0, atol=1e-11)


def test_a_drifted_mass_goes_back_to_the_urdf_and_the_armature_takes_the_sum(kinova):
    """As Adam left the Kinova's fit: the first link at 20 x its URDF mass and an armature
    far from its placeholder. The mass goes back to the URDF's value, the armature takes the
    whole sum, and no prediction changes."""
    model, path, white, params, x, u, _, target, about_axis = kinova
    p = params.physical(white.theta_init.numpy())
    p[MASS] *= 20.0
    p[ARMATURE] = 0.03
    set_theta(white, params.to_theta(p))
    with torch.no_grad():
        drifted = model(x, u)
    loss = losses(model, x, u, target)
    record = restore_undetermined(model, path, jacobian(model, path, x, u), loss, loss)
    assert record.kept
    restored, p0 = params.physical(white.theta.detach().numpy()), params.physical(white.theta_init)
    np.testing.assert_allclose(restored[MASS], p0[MASS], rtol=1e-3)
    np.testing.assert_allclose(restored[ARMATURE], 0.03 + 19.0 * about_axis, rtol=1e-4)
    with torch.no_grad():
        np.testing.assert_allclose(model(x, u).numpy(), drifted.numpy(), rtol=0, atol=1e-9)


def test_directions_found_once_serve_a_model_warm_started_from_it(kinova):
    """restore_undetermined leaves its directions on the white box; move_to_initial along
    them (what an NMOE warm-started from this MWB does after its fit) restores the tie with no
    Jacobian of its own."""
    model, path, white, params, x, u, nominal, target, about_axis = kinova
    loss = losses(model, x, u, target)
    restore_undetermined(model, path, jacobian(model, path, x, u), loss, loss)
    null = white.undetermined
    assert null is not None and null.shape[0] == len(params.names)
    set_theta(white, tied(params, white, 0.2, about_axis))
    record = move_to_initial(model, path, null, loss, loss)
    assert record.kept
    p, p0 = params.physical(white.theta.detach().numpy()), params.physical(white.theta_init)
    np.testing.assert_allclose(p, p0, rtol=1e-9)


def test_a_move_that_changes_the_fit_is_refused(kinova):
    """A Jacobian that claims the second link's mass does nothing, and initial values 30 %
    off in it: moving it there raises the losses, so theta stays where it was."""
    model, path, white, params, x, u, _, target, _ = kinova
    start = white.theta_init.clone()
    try:
        p = params.physical(start.numpy())
        p[1] *= 1.3  # mass:j2s6s200_link_2, which the data do determine
        white.theta_init.copy_(torch.as_tensor(params.to_theta(p)))
        set_theta(white, start)
        jac = jacobian(model, path, x, u)
        jac[:, 1] = 0.0
        loss = losses(model, x, u, target)
        record = restore_undetermined(model, path, jac, loss, loss)
        assert not record.kept and params.names[1] in record.moved
        assert record.val_after > record.val_before
        torch.testing.assert_close(white.theta.detach(), start, rtol=0, atol=0)
    finally:
        white.theta_init.copy_(start)
        set_theta(white, start)


def test_the_move_stops_before_a_log_parameterized_value_reaches_its_floor():
    """A step that would take a positive value below FLOOR x its initial value is shortened
    to end there; steps that keep every value above it are taken whole."""
    positive = np.array([True, True])  # a mass and an armature: both log-parameterized
    p_hat, p0 = np.array([1.0, 1e-3]), np.array([1.0, 1e-3])
    step = np.array([2.0, -2e-3])
    fraction = _feasible(positive, p_hat, p0, step)
    np.testing.assert_allclose(p_hat[1] + fraction * step[1], FLOOR * p0[1], rtol=1e-12)
    assert _feasible(positive, p_hat, p0, step / 4) == 1.0


def test_the_polish_restores_the_tie_and_records_it(kinova):
    model, path, white, params, x, u, nominal, target, about_axis = kinova
    set_theta(white, tied(params, white, 0.2, about_axis))
    loss = losses(model, x, u, target)
    record = polish(model, x, u, nominal, loss, loss, iterations=1)
    assert record.restored is not None and record.restored["kept"]
    p, p0 = params.physical(white.theta.detach().numpy()), params.physical(white.theta_init)
    np.testing.assert_allclose(p[[MASS, ARMATURE]], p0[[MASS, ARMATURE]], rtol=1e-6)


class Toy(torch.nn.Module):
    """A white box of three parameters whose data see only a + b; c has no effect at all."""

    param_names = ("a", "b", "c")
    params = None

    def __init__(self, theta, theta_init):
        super().__init__()
        self.theta = torch.nn.Parameter(torch.tensor(theta, dtype=torch.float64))
        self.register_buffer("theta_init", torch.tensor(theta_init, dtype=torch.float64))

    def loss(self) -> float:
        t = self.theta.detach()
        return float((t[0] + t[1] - 2.0) ** 2)


def test_a_parameter_initially_at_zero_does_not_block_the_others():
    """A zero column whose initial value is 0 (a gravity tilt's) next to a tie: both move."""
    toy = Toy([2.0, 0.0, 0.3], [1.0, 1.0, 0.0])
    jac = np.array([[1.0, 1.0, 0.0]])
    record = restore_undetermined(toy, "white_box", jac, toy.loss, toy.loss)
    assert record.kept and set(record.moved) == {"a", "b", "c"}
    np.testing.assert_allclose(toy.theta.detach().numpy(), [1.0, 1.0, 0.0], atol=1e-12)
