"""casadi.Function -> torch: values equal CasADi, gradients pass gradcheck, bad input is caught.

Every test runs in a temporary graybox cache (``tmp_cache_with_extension``, autouse below): the
kernels these tests compile never touch the user's cache. The damaged-cache tests live in
``test_cache.py``.
"""

from __future__ import annotations

from functools import cache

import casadi as cs
import numpy as np
import pytest
import torch
from conftest import load_robot

from graybox.errors import CompilerError, DeviceError, GrayboxError, ShapeError
from graybox.robot import Contact
from graybox.torchop import c_backend, to_torch

HOPPER_ACTUATED = ("thigh_joint", "leg_joint", "foot_joint")


@pytest.fixture(autouse=True)
def _temporary_cache(tmp_cache_with_extension):
    """Compile into a temporary cache (see conftest.tmp_cache_with_extension)."""
    return tmp_cache_with_extension


@cache
def hopper_toe_step():
    """The hopper's toe-contact step with trainable masses: (x[12], u[3], theta[4]) -> x_next."""
    robot = load_robot("hopper")
    ps = robot.parameters(masses=True)
    return robot.step(0.008, HOPPER_ACTUATED, ps, Contact(frames=("toe",))), ps


@cache
def free_flyer_robot(source: str):
    """Return a session-cached Robot with a free-flyer root joint."""
    from graybox.robot import Robot

    return Robot.from_urdf(source, root_joint="free_flyer")


@cache
def op(backend: str):
    return to_torch(hopper_toe_step()[0], backend)


def _inputs(batch, gen, dtype=torch.float64, requires_grad=False):
    fn, ps = hopper_toe_step()
    x = torch.randn(batch, 12, generator=gen, dtype=dtype) * 0.3
    x[:, 1] += 1.2
    u = torch.randn(batch, 3, generator=gen, dtype=dtype)
    theta = torch.tensor(ps.theta_nominal, dtype=dtype) + 0.1 * torch.randn(
        4, generator=gen, dtype=dtype
    )
    return [t.requires_grad_(requires_grad) for t in (x, u, theta)]


def _casadi(fn, x, u, theta):
    return np.stack([np.array(fn(x[i], u[i], theta)).ravel() for i in range(x.shape[0])])


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_values_equal_casadi(backend):
    """Both backends equal CasADi's own evaluation to 1e-12 in float64."""
    gen = torch.Generator().manual_seed(0)
    x, u, theta = _inputs(64, gen)
    got = op(backend)(x, u, theta).numpy()
    ref = _casadi(hopper_toe_step()[0], x.numpy(), u.numpy(), theta.numpy())
    assert np.abs(got - ref).max() <= 1e-12 * max(1.0, np.abs(ref).max())


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_gradcheck_x_u_theta(backend):
    """torch.autograd.gradcheck passes in float64 for x, u and theta."""
    gen = torch.Generator().manual_seed(1)
    inputs = _inputs(3, gen, requires_grad=True)
    assert torch.autograd.gradcheck(op(backend), inputs, eps=1e-6, atol=1e-6, rtol=1e-5)


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_per_sample_theta_and_float32(backend):
    """theta may be per sample (B, n); float32 inputs give float32 outputs close to float64."""
    gen = torch.Generator().manual_seed(2)
    x, u, theta = _inputs(8, gen)
    shared = op(backend)(x, u, theta)
    per_sample = op(backend)(x, u, theta.expand(8, -1).clone())
    torch.testing.assert_close(per_sample, shared, rtol=1e-12, atol=1e-12)
    single = op(backend)(x.float(), u.float(), theta.float())
    assert single.dtype == torch.float32
    torch.testing.assert_close(single.double(), shared, rtol=1e-3, atol=1e-3)


def test_unbatched_call_returns_a_vector():
    """All-vector inputs give a vector output."""
    gen = torch.Generator().manual_seed(3)
    x, u, theta = _inputs(1, gen)
    assert op("c")(x[0], u[0], theta).shape == (12,)


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_bad_shapes_and_dtypes_are_refused(backend):
    """Wrong widths, batch sizes, dtypes and counts raise ShapeError naming the input."""
    gen = torch.Generator().manual_seed(4)
    x, u, theta = _inputs(4, gen)
    with pytest.raises(ShapeError, match=r"'x' shape: expected \(B, 12\)"):
        op(backend)(x[:, :11], u, theta)
    with pytest.raises(ShapeError, match="'u' shape"):
        op(backend)(x, u[:3], theta)
    with pytest.raises(ShapeError, match="dtype"):
        op(backend)(x, u.to(torch.int64), theta)
    with pytest.raises(ShapeError, match="float64"):
        op(backend)(x, u.float(), theta)
    with pytest.raises(ShapeError, match="3 tensors"):
        op(backend)(x, u)


def test_c_backend_rejects_non_cpu_devices():
    """The C backend refuses tensors off the CPU with a DeviceError (a ShapeError), before
    touching their buffers, and points to the torch backend."""
    gen = torch.Generator().manual_seed(5)
    x, u, theta = _inputs(2, gen)
    with pytest.raises(DeviceError, match=r"input device: expected the CPU.*backend=\"torch\""):
        op("c")(x.to("meta"), u.to("meta"), theta.to("meta"))
    assert issubclass(DeviceError, ShapeError) and not issubclass(DeviceError, CompilerError)


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_inputs_on_different_devices_are_a_device_error(backend):
    """Inputs on two devices raise DeviceError naming the input and both devices."""
    gen = torch.Generator().manual_seed(5)
    x, u, theta = _inputs(2, gen)
    with pytest.raises(DeviceError, match=r"'u' device: expected cpu, got meta"):
        op(backend)(x, u.to("meta"), theta)


@cache
def hopper_two_contact_step():
    """The hopper's toe+heel step (dt 0.01): its near-singular contact inertia broke float32."""
    robot = load_robot("hopper")
    ps = robot.parameters(masses=True)
    return robot.step(0.01, HOPPER_ACTUATED, ps, Contact(frames=("toe", "heel")))


@pytest.mark.parametrize("backend", ["c", "torch"])
def test_float32_is_computed_in_float64_inside(backend):
    """float32 inputs give finite float32 outputs equal to the float64 evaluation of the same
    (float32-rounded) inputs to 1e-6 relative, and float32 gradients reach every input."""
    step = to_torch(hopper_two_contact_step(), backend)
    gen = torch.Generator().manual_seed(10)
    x, u, theta = (t.float().requires_grad_() for t in _inputs(8, gen))
    y = step(x, u, theta)
    ref = step(x.detach().double(), u.detach().double(), theta.detach().double())
    assert y.dtype == torch.float32 and torch.isfinite(y).all()
    scale = ref.abs().max().item()
    assert (y.detach().double() - ref).abs().max().item() <= 1e-6 * scale
    y.square().sum().backward()
    for t in (x, u, theta):
        assert t.grad.dtype == torch.float32 and torch.isfinite(t.grad).all()
        assert t.grad.abs().max() > 0


def test_missing_compiler_suggests_torch_backend(monkeypatch):
    """Without a C compiler the error says to use backend="torch"."""
    monkeypatch.setenv("CC", "")
    monkeypatch.setattr(c_backend.shutil, "which", lambda name: None)
    with pytest.raises(CompilerError, match='backend="torch"'):
        to_torch(hopper_toe_step()[0], "c")


def test_unknown_backend():
    """An unknown backend name lists the backends."""
    with pytest.raises(GrayboxError, match="c, torch"):
        to_torch(hopper_toe_step()[0], "cuda")


def test_free_flyer_step_matches_casadi():
    """A free-flyer step (integration on the manifold) through C equals CasADi and keeps the
    quaternion unit. (A floating double pendulum: solo12's step takes 12 s to compile.)"""
    robot = free_flyer_robot("double_pendulum")
    ps = robot.parameters(masses=True)
    fn = robot.step(0.005, robot.joint_names[1:], params=ps)
    gen = torch.Generator().manual_seed(7)
    q = torch.randn(4, robot.nq, generator=gen, dtype=torch.float64)
    q[:, 3:7] /= q[:, 3:7].norm(dim=1, keepdim=True)
    x = torch.cat([q, torch.randn(4, robot.nv, generator=gen, dtype=torch.float64)], dim=1)
    u = torch.randn(4, 2, generator=gen, dtype=torch.float64)
    theta = torch.tensor(ps.theta_nominal)
    got = to_torch(fn, "c")(x, u, theta).numpy()
    ref = _casadi(fn, x.numpy(), u.numpy(), theta.numpy())
    assert np.abs(got - ref).max() <= 1e-12 * max(1.0, np.abs(ref).max())
    quat = got[:, 3:7]
    np.testing.assert_allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-12)


def test_no_grad_path_equals_autograd_path():
    """Under no_grad the C op skips autograd's bookkeeping and returns the same values."""
    gen = torch.Generator().manual_seed(8)
    x, u, theta = _inputs(16, gen, requires_grad=True)
    with_graph = op("c")(x, u, theta)
    with torch.no_grad():
        without = op("c")(x, u, theta)
    assert with_graph.requires_grad and not without.requires_grad
    torch.testing.assert_close(without, with_graph.detach(), rtol=0, atol=0)


def test_torch_backend_covers_casadi_operations():
    """Unary, binary and comparison SX operations translate to torch with CasADi's values."""
    import casadi as cs

    x = cs.SX.sym("x", 2)
    a, b = x[0], x[1]
    exprs = [
        cs.fmin(a, b),
        cs.fmax(a, 2.0),
        cs.atan2(a, b),
        a**b,
        cs.hypot(a, b),
        cs.fmod(a, 0.3),
        cs.sqrt(a),
        cs.exp(-a),
        cs.log(b),
        cs.tanh(a),
        cs.fabs(a - b),
        cs.sign(a - b),
        cs.if_else(a < b, a, b),
        cs.floor(3 * a),
        cs.erf(a),
        1 / a,
        cs.asin(a / 2),
        cs.acos(b / 2),
        cs.atan(a),
        cs.sinh(a),
        cs.cosh(b),
        a >= b,
    ]
    fn = cs.Function("ops", [x], [cs.vertcat(*exprs)])
    t = torch.rand(7, 2, generator=torch.Generator().manual_seed(9), dtype=torch.float64) + 0.1
    ref = np.stack([np.array(fn(row)).ravel() for row in t.numpy()])
    np.testing.assert_allclose(to_torch(fn, "torch")(t).numpy(), ref, rtol=1e-12, atol=1e-12)


def test_torch_backend_places_sparse_outputs_by_row():
    """A structurally sparse output lands in its rows, as CasADi and the C backend put it."""
    x = cs.SX.sym("x", 2)
    y = cs.SX(3, 1)
    y[2] = 2 * x[1]
    fn = cs.Function("sparse", [x], [y])
    t = torch.tensor([[1.0, 2.0]], dtype=torch.float64)
    expected = torch.tensor([[0.0, 0.0, 4.0]], dtype=torch.float64)
    for backend in ("torch", "c"):
        torch.testing.assert_close(to_torch(fn, backend)(t), expected)
