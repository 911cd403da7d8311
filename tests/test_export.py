"""graybox.export and `graybox export`: the casadi.Function equals the torch model it came from
(values on the run's test set, Jacobians against torch autograd or finite differences), every
kind exports, and bad input is one line with exit 2.

The runs are tiny (32 samples, 2 epochs): these tests check the export, not the fits.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
from pathlib import Path

import casadi as cs
import numpy as np
import pytest
import torch
from torch import nn

from graybox.cli import main
from graybox.data import collect, load_npz
from graybox.data import ops as D
from graybox.export import (
    TOLERANCE,
    NoCasadiForm,
    evaluate,
    exporter,
    max_deviation,
    to_casadi,
    unregister,
)
from graybox.export import registry as R
from graybox.export.layers import sequential
from graybox.kinds import assemble
from graybox.nn import Normalizer, builders
from graybox.nn.expert import Expert
from graybox.nn.manifold import set_unit_blocks
from graybox.nn.mlp import MLPExpert
from graybox.spec import load_spec
from graybox.spec.variants import with_residual
from graybox.sysid.load import load

MODELS = Path(__file__).resolve().parents[1] / "models"
TINY = ["--n-train", "32", "--n-test", "32", "--epochs", "2", "--no-plots", "--no-progress"]
REACHER_KINDS = ("nmoe", "bb", "mbb", "mwb", "ls")
CART_KINDS = ("nmoe", "mbb", "mwb")


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    """Return (exit code, stdout, stderr) of ``graybox <argv>`` run in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def sysid_run(tmp_path_factory, system: str, kinds) -> Path:
    out = tmp_path_factory.mktemp(system) / "run"
    code, _, err = run_cli(["sysid", system, "--models", ",".join(kinds), "--out", str(out), *TINY])
    assert code == 0, err
    return out


@pytest.fixture(scope="module")
def reacher_run(tmp_path_factory) -> Path:
    """A tiny run of every kind on the reacher (one mode, fixed base)."""
    return sysid_run(tmp_path_factory, "reacher", REACHER_KINDS)


@pytest.fixture(scope="module")
def cart_run(tmp_path_factory) -> Path:
    """A tiny run on the cart: two contact modes (a wall), one step per mode in a StepBank."""
    return sysid_run(tmp_path_factory, "cart_elastic_wall", CART_KINDS)


def exported(run: Path, kind: str, tmp_path: Path, symbolic: str = "sx") -> cs.Function:
    """Return the function `graybox export` writes for ``kind``, read back from its file."""
    path = tmp_path / f"{kind}.casadi"
    code, out, err = run_cli(
        ["export", str(run), "--kind", kind, "--casadi", str(path), "--symbolic", symbolic]
    )
    assert code == 0 and err == "" and out.startswith(f"wrote {path}"), (out, err)
    return cs.Function.load(str(path))


def check_test_set(run: Path, kind: str, fn: cs.Function) -> float:
    """Assert ``fn`` equals the run's torch model on the run's test set; return the error."""
    test = load_npz(run / "data" / "test.npz")
    error = max_deviation(fn, load(run, kind).module, test.x, test.u)
    assert error <= TOLERANCE, (kind, error)
    return error


def torch_jacobians(model: Expert, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Return d x_next / d [x; u] of the torch model at one sample, by autograd."""
    jx, ju = torch.autograd.functional.jacobian(
        lambda a, b: model(a[None], b[None])[0],
        (torch.as_tensor(x, dtype=torch.float64), torch.as_tensor(u, dtype=torch.float64)),
    )
    return np.hstack([jx.numpy(), ju.numpy()])


def casadi_jacobians(fn: cs.Function, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Return d x_next / d [x; u] of ``fn`` at one sample, by CasADi's AD."""
    xs, us = cs.MX.sym("x", fn.size1_in(0)), cs.MX.sym("u", fn.size1_in(1))
    jac = cs.Function("jacobian_xu", [xs, us], [cs.jacobian(fn(xs, us), cs.vertcat(xs, us))])
    return np.array(jac(x, u))


@pytest.mark.parametrize("kind", REACHER_KINDS)
def test_every_kind_equals_its_torch_model_on_the_test_set(reacher_run, kind, tmp_path):
    """Each kind's exported file equals its torch model to 1e-9 on the run's test set."""
    check_test_set(reacher_run, kind, exported(reacher_run, kind, tmp_path))


@pytest.mark.parametrize("kind", ["nmoe", "mwb"])
def test_matrix_expressions_equal_the_torch_model_too(reacher_run, kind, tmp_path):
    """--symbolic mx (one node per layer, calls to the white-box step) equals torch too."""
    fn = exported(reacher_run, kind, tmp_path, "mx")
    assert fn.is_a("MXFunction")
    check_test_set(reacher_run, kind, fn)


@pytest.mark.parametrize("kind", REACHER_KINDS)
def test_casadi_jacobians_equal_torch_autograd(reacher_run, kind, tmp_path):
    """CasADi's Jacobians of the export equal torch autograd's of the model at test points."""
    fn = exported(reacher_run, kind, tmp_path)
    model = load(reacher_run, kind).module
    test = load_npz(reacher_run / "data" / "test.npz")
    for i in range(3):
        ref = torch_jacobians(model, test.x[i], test.u[i])
        got = casadi_jacobians(fn, test.x[i], test.u[i])
        assert np.abs(ref).max() > 0
        np.testing.assert_allclose(got, ref, rtol=1e-7, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("kind", CART_KINDS)
def test_a_two_mode_system_exports(cart_run, kind, tmp_path):
    """On the cart (wall and free modes) each kind's export equals torch, values and
    Jacobians (every mode's step rows, the geometry features, both gates)."""
    fn = exported(cart_run, kind, tmp_path)
    check_test_set(cart_run, kind, fn)
    model = load(cart_run, kind).module
    test = load_npz(cart_run / "data" / "test.npz")
    for i in range(3):
        ref = torch_jacobians(model, test.x[i], test.u[i])
        np.testing.assert_allclose(
            casadi_jacobians(fn, test.x[i], test.u[i]), ref, rtol=1e-7, atol=1e-9
        )


def assembled(spec, kind: str, n: int = 16, backend: str = "c"):
    """Return an untrained ``kind`` of ``spec`` (a normalizer fitted on n simulated samples)
    and those samples: the exporters' oracle needs no fit."""
    data = collect(spec, n, seed=0)
    normalizer = Normalizer.fit(*D.tensors(data)[:3])
    return assemble(spec, backend, 0).build(kind, normalizer).eval(), data


def finite_differences(model: Expert, x: np.ndarray, u: np.ndarray, h: float = 1e-6):
    """Return d x_next / d [x; u] of the torch model by central differences."""
    z, nx = np.concatenate([x, u]), len(x)

    def f(z):
        with torch.no_grad():
            return model(torch.as_tensor(z[None, :nx]), torch.as_tensor(z[None, nx:]))[0].numpy()

    return np.stack([(f(z + h * e) - f(z - h * e)) / (2 * h) for e in np.eye(len(z))], 1)


def test_compliant_contact_with_contact_gate_exports():
    """The hopper's NMOE (one compliant step for every mode, its contact forces the gates'
    features, the factorized ContactGate) equals torch; its CasADi Jacobian equals finite
    differences of the torch model (torch's autograd stops at the gate features)."""
    model, data = assembled(load_spec(MODELS / "hopper.toml"), "nmoe")
    fn = to_casadi(model)
    assert max_deviation(fn, model, data.x, data.u) <= TOLERANCE
    for i in range(3):
        ref = finite_differences(model, data.x[i], data.u[i])
        got = casadi_jacobians(fn, data.x[i], data.u[i])
        np.testing.assert_allclose(got, ref, atol=1e-6 * np.abs(ref).max())


def test_a_floating_base_exports():
    """solo12's NMOE (a free-flyer's quaternion projected by every MLP and mixture, 16 contact
    modes on one compliant step) equals torch, and its quaternion is unit."""
    model, data = assembled(load_spec(MODELS / "solo12.toml"), "nmoe", backend="torch")
    ((start, n),) = model.unit_blocks
    assert n == 4
    fn = to_casadi(model)
    assert max_deviation(fn, model, data.x, data.u) <= TOLERANCE
    quaternions = evaluate(fn, data.x, data.u)[:, start : start + n]
    np.testing.assert_allclose(np.linalg.norm(quaternions, axis=1), 1.0, atol=1e-12)


def test_geometric_gate_features_export():
    """With the contact frames' geometry as gate features (the cart, ``gate_features``), the
    export equals torch, values and autograd Jacobians."""
    spec = load_spec(MODELS / "cart_elastic_wall.toml")
    spec = dataclasses.replace(
        spec, whitebox=dataclasses.replace(spec.whitebox, gate_features=True)
    )
    model, data = assembled(spec, "nmoe")
    assert type(model.gate.features).__name__ == "GeometricFeatures"
    fn = to_casadi(model)
    assert max_deviation(fn, model, data.x, data.u) <= TOLERANCE
    for i in range(3):
        ref = torch_jacobians(model, data.x[i], data.u[i])
        np.testing.assert_allclose(casadi_jacobians(fn, data.x[i], data.u[i]), ref, atol=1e-9)


def test_the_actuator_residual_exports():
    """NMOE with the actuator residual (a per-joint network's torque added to u before the
    white box) equals torch, values and autograd Jacobians, with the network trained-like
    (random weights) and switched off (gain 0)."""
    model, data = assembled(with_residual(load_spec(MODELS / "reacher.toml"), "actuator"), "nmoe")
    assert type(model).__name__ == "ActuatorResidual"
    g = torch.Generator().manual_seed(0)
    with torch.no_grad():
        for p in model.net.parameters():
            p.copy_(0.5 * torch.randn(p.shape, generator=g, dtype=p.dtype))
    for on in (True, False):
        model.set_residual(on)
        fn = to_casadi(model)
        assert max_deviation(fn, model, data.x, data.u) <= TOLERANCE
        ref = torch_jacobians(model, data.x[0], data.u[0])
        np.testing.assert_allclose(casadi_jacobians(fn, data.x[0], data.u[0]), ref, atol=1e-9)
    x, u = (torch.as_tensor(a, dtype=torch.float64) for a in (data.x, data.u))
    with torch.no_grad():
        assert model.net(x, u).abs().max() > 1e-3 * model.net.normalizer.u_std.min()


def test_the_force_residual_exports():
    """NMOE with the force residual (a network's generalized force integrated by every mode's
    white box) equals torch, values and autograd Jacobians, on and switched off."""
    model, data = assembled(with_residual(load_spec(MODELS / "reacher.toml"), "force"), "nmoe")
    (force,) = {
        id(m): m for m in model.modules() if type(m).__name__ == "GeneralizedForce"
    }.values()
    g = torch.Generator().manual_seed(0)
    with torch.no_grad():
        for p in force.parameters():
            p.copy_(0.5 * torch.randn(p.shape, generator=g, dtype=p.dtype))
    for on in (True, False):
        force.set_residual(on)
        fn = to_casadi(model)
        assert max_deviation(fn, model, data.x, data.u) <= TOLERANCE
        ref = torch_jacobians(model, data.x[0], data.u[0])
        np.testing.assert_allclose(casadi_jacobians(fn, data.x[0], data.u[0]), ref, atol=1e-9)
    x, u = (torch.as_tensor(a, dtype=torch.float64) for a in (data.x, data.u))
    with torch.no_grad():
        assert force(x, u).abs().max() > 1e-3 * force.force_scale.min()


def test_an_export_runs_in_an_optimizer(reacher_run, tmp_path):
    """IPOPT, through Opti, solves a two-step control problem on the exported NMOE, and its
    answer satisfies the dynamics as the torch model computes them."""
    fn = exported(reacher_run, "nmoe", tmp_path)
    model = load(reacher_run, "nmoe")
    x0 = load_npz(reacher_run / "data" / "test.npz").x[0]
    opti = cs.Opti()
    xs, us = opti.variable(4, 3), opti.variable(2, 2)
    opti.subject_to(xs[:, 0] == x0)
    for k in range(2):
        opti.subject_to(xs[:, k + 1] == fn(xs[:, k], us[:, k]))
    opti.subject_to(opti.bounded(-0.05, cs.vec(us), 0.05))
    opti.minimize(cs.sumsqr(xs[:2, -1] - x0[:2] - 0.01) + cs.sumsqr(us))
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    sol = opti.solve()
    x, u = np.array(sol.value(xs)), np.array(sol.value(us)).reshape(2, 2)
    for k in range(2):
        np.testing.assert_allclose(model(x[:, k], u[:, k]), x[:, k + 1], atol=1e-7)


# --- the registry: dispatch on the exact class, one function per new module type ---------


class Doubled(Expert):
    """A module type graybox has no exporter for: twice an inner expert's prediction."""

    def __init__(self, inner: Expert):
        super().__init__()
        self.inner, self.nx, self.nu = inner, inner.nx, inner.nu

    def forward(self, x, u):
        return 2 * self.inner(x, u)


class WiderMLP(MLPExpert):
    """A subclass of an exported class (the exporter of its parent must not be used)."""

    def forward(self, x, u):
        return super().forward(x, u) + 1.0


def tiny_bb(nx: int = 6, nu: int = 2, seed: int = 0) -> tuple[MLPExpert, np.ndarray, np.ndarray]:
    """Return a small random BB with a unit block over x[0:4], and 20 sample (x, u)."""
    g = torch.Generator().manual_seed(seed)
    x = torch.randn(20, nx, generator=g, dtype=torch.float64)
    u = torch.randn(20, nu, generator=g, dtype=torch.float64)
    norm = Normalizer.fit(x, u, x + 0.1 * torch.randn(20, nx, generator=g, dtype=torch.float64))
    model = builders.bb(nx, nu, norm, (8, 8), seed=seed).double()
    set_unit_blocks(model, ((0, 4),))
    return model, x.numpy(), u.numpy()


def test_an_unknown_module_type_is_refused_naming_its_class_and_place():
    """A model with a module type that has no exporter raises NoCasadiForm naming both."""
    bb, _, _ = tiny_bb()
    mixture = builders.mbb(2, 6, 2, Normalizer(6, 2), (4,), 4, seed=0).double()
    mixture.experts[1] = Doubled(bb)
    with pytest.raises(NoCasadiForm, match=r"Doubled at 'experts\.1' has no CasADi form"):
        to_casadi(mixture)


def test_a_subclass_is_not_exported_with_its_parents_formula():
    """Dispatch is on the exact class: a subclass of MLPExpert is refused."""
    model = WiderMLP(6, 2, (4,))
    with pytest.raises(NoCasadiForm, match="WiderMLP at 'model'"):
        to_casadi(model)


def test_a_new_module_type_is_one_exporter_away():
    """Registering one function for a new class makes models containing it export, equal to
    torch."""
    bb, x, u = tiny_bb()
    model = Doubled(bb)

    @exporter(Doubled)
    def doubled(module, ctx, xs, us):
        return 2 * R.export(module.inner, ctx, xs, us)

    try:
        fn = to_casadi(model)
        assert max_deviation(fn, model, x, u) < 1e-12
    finally:
        unregister(Doubled)
    with pytest.raises(NoCasadiForm):
        to_casadi(model)


def test_a_class_cannot_get_two_exporters():
    """A second, different exporter for an exported class is an error."""
    with pytest.raises(Exception, match="already registered"):
        exporter(nn.Sequential)(lambda module, ctx, z: z)
    assert R._EXPORTERS[nn.Sequential] is sequential


@pytest.mark.parametrize(
    "activation",
    [nn.ELU(alpha=0.7), nn.Tanh(), nn.Sigmoid(), nn.ReLU(), nn.Softplus(2.0, 3.0), nn.Identity()],
    ids=lambda a: type(a).__name__,
)
@pytest.mark.parametrize("symbolic", ["sx", "mx"])
def test_layers_equal_torch(activation, symbolic):
    """Linear layers and each activation equal torch's in float64 (both symbol types),
    across both branches of the piecewise ones."""
    model, x, u = tiny_bb()
    model.mlp = nn.Sequential(nn.Linear(8, 16), activation, nn.Linear(16, 6)).double()
    with torch.no_grad():
        model.mlp[0].weight.mul_(3.0)  # inputs of the activation well on both sides of 0
    fn = to_casadi(model, symbolic)
    assert max_deviation(fn, model, x, u) < 1e-12
    blocks = evaluate(fn, x, u)[:, :4]
    np.testing.assert_allclose(np.linalg.norm(blocks, axis=1), 1.0, atol=1e-12)


# --- bad input: one line, exit 2 --------------------------------------------------------


def one_line_error(argv: list[str], code: int = 2) -> str:
    got, out, err = run_cli(argv)
    lines = err.strip().splitlines()
    assert got == code and out == "" and len(lines) == 1, (got, out, err)
    return lines[0]


def test_a_kind_the_run_does_not_hold_is_one_line(tmp_path, reacher_run):
    """Exporting a kind the run did not fit names the kind and the kinds the run has."""
    line = one_line_error(["export", str(reacher_run), "--kind", "truth", "--casadi", "f"])
    assert "--kind truth" in line and "bb, ls, mbb, mwb, nmoe" in line


def test_a_missing_run_folder_is_one_line(tmp_path):
    """A RUN that is not a folder is named."""
    line = one_line_error(["export", str(tmp_path / "nope"), "--casadi", str(tmp_path / "f")])
    assert "no such run folder" in line


@pytest.mark.parametrize("where", ["no folder", "a folder"])
def test_an_unwritable_path_is_one_line(reacher_run, tmp_path, where):
    """A --casadi path in a missing folder, or that is a folder, is named; nothing is written."""
    path = tmp_path / "missing" / "f.casadi" if where == "no folder" else tmp_path
    line = one_line_error(["export", str(reacher_run), "--casadi", str(path)])
    assert f"--casadi {path}" in line
    assert not (tmp_path / "missing").exists()


def test_a_kind_without_a_casadi_form_is_one_line_naming_why(reacher_run, tmp_path, monkeypatch):
    """A model with a part that has no exporter is one line naming the kind and the class."""
    monkeypatch.delitem(R._EXPORTERS, MLPExpert)
    path = tmp_path / "bb.casadi"
    line = one_line_error(["export", str(reacher_run), "--kind", "bb", "--casadi", str(path)])
    assert "--kind bb" in line and "MLPExpert at 'model' has no CasADi form" in line
    assert not path.exists()


def test_an_exporter_that_disagrees_with_torch_is_an_internal_error(
    reacher_run, tmp_path, monkeypatch
):
    """A wrong exporter is caught on the test set before anything is written (exit 1)."""
    right = R._EXPORTERS[MLPExpert]
    monkeypatch.setitem(R._EXPORTERS, MLPExpert, lambda m, ctx, x, u: right(m, ctx, x, u) + 1e-6)
    path = tmp_path / "bb.casadi"
    line = one_line_error(
        ["export", str(reacher_run), "--kind", "bb", "--casadi", str(path)], code=1
    )
    assert "ExportMismatch" in line and not path.exists()
