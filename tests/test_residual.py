"""The residual structures, the validation split and the white-box fall-back."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch
from torch import nn

from graybox.data.chain import window_ids
from graybox.errors import ShapeError
from graybox.fit.fallback import choose_residual, residual_modules
from graybox.fit.split import TEST_WINDOW, holdout_split, validation_split
from graybox.nn import CooperativeMixture, Gate, MLPExpert, Normalizer
from graybox.nn.actuator import ActuatorNetwork, ActuatorResidual
from graybox.nn.expert import Expert


class LinearPhysics(Expert):
    """A stand-in white box: x_next = A x + B u (exact, differentiable)."""

    def __init__(self, nx: int, nu: int, seed: int = 0):
        super().__init__()
        g = torch.Generator().manual_seed(seed)
        self.nx, self.nu = nx, nu
        self.a = nn.Parameter(
            torch.eye(nx, dtype=torch.float64)
            + 0.01 * torch.randn(nx, nx, generator=g, dtype=torch.float64)
        )
        self.b = nn.Parameter(0.1 * torch.randn(nx, nu, generator=g, dtype=torch.float64))

    def forward(self, x, u):
        return x @ self.a.T + u.to(x.dtype) @ self.b.T

    def is_white_box(self) -> bool:
        return True


def _normalizer(nx: int, nu: int) -> Normalizer:
    g = torch.Generator().manual_seed(1)
    x = torch.randn(64, nx, generator=g, dtype=torch.float64)
    u = torch.randn(64, nu, generator=g, dtype=torch.float64)
    return Normalizer.fit(x, u, x + 0.1 * torch.randn(64, nx, generator=g, dtype=torch.float64))


def _actuator(nx=4, nu=2) -> ActuatorResidual:
    net = ActuatorNetwork([0, 1], [2, 3], _normalizer(nx, nu)).double()
    return ActuatorResidual(LinearPhysics(nx, nu), net)


def test_untrained_actuator_residual_is_its_white_box():
    """The actuator network's last layer starts at zero: the model equals its physics."""
    model = _actuator()
    x, u = torch.randn(8, 4, dtype=torch.float64), torch.randn(8, 2, dtype=torch.float64)
    assert torch.equal(model(x, u), model.inner(x, u))


def test_actuator_residual_adds_the_network_torque_to_the_input():
    """x_next = f_WB(x, u + du(x, u)) with du_j from joint j's own signals."""
    model = _actuator()
    with torch.no_grad():
        for p in model.net.parameters():
            p.copy_(torch.randn_like(p))
    x, u = torch.randn(8, 4, dtype=torch.float64), torch.randn(8, 2, dtype=torch.float64)
    with torch.no_grad():
        du = model.net(x, u)
        assert torch.allclose(model(x, u), model.inner(x, u + du), atol=1e-14)
    assert float(du.abs().max()) > 0


def test_actuator_network_sees_only_its_joint():
    """Joint j's torque depends on (q_j, v_j, u_j) and not on another joint's signals."""
    model = _actuator()
    with torch.no_grad():
        for p in model.net.parameters():
            p.copy_(torch.randn_like(p))
    x, u = torch.randn(1, 4, dtype=torch.float64), torch.randn(1, 2, dtype=torch.float64)
    jac_x, jac_u = torch.autograd.functional.jacobian(model.net, (x, u))
    jac_x, jac_u = jac_x[0, :, 0].detach(), jac_u[0, :, 0].detach()  # (nu, nx), (nu, nu)
    assert float(jac_x[0, 1].abs()) == 0 and float(jac_x[0, 3].abs()) == 0
    assert float(jac_x[1, 0].abs()) == 0 and float(jac_u[1, 0].abs()) == 0
    assert float(jac_x[0, 0].abs()) > 0 and float(jac_u[0, 0].abs()) > 0


def test_actuator_features_are_the_position_harmonics_then_q_v_u():
    """Joint j's features: sin(k q_j), cos(k q_j) for k = 1..H, normalized q_j, v_j, u_j,
    then the one-hot joint (H = 1 is the original sin q, cos q layout)."""
    norm = _normalizer(4, 2)
    x, u = torch.randn(5, 4, dtype=torch.float64), torch.randn(5, 2, dtype=torch.float64)
    for h in (1, 3):
        net = ActuatorNetwork([0, 1], [2, 3], norm, harmonics=h).double()
        f = net.features(x, u)
        assert f.shape == (5, 2, 2 * h + 3 + 2)
        q = x[:, 1]
        for k in range(1, h + 1):
            torch.testing.assert_close(f[:, 1, k - 1], torch.sin(k * q), rtol=0, atol=1e-15)
            torch.testing.assert_close(f[:, 1, h + k - 1], torch.cos(k * q), rtol=0, atol=1e-15)
        vn = (x[:, 3] - norm.x_mean[3]) / norm.x_std[3]
        torch.testing.assert_close(f[:, 1, 2 * h + 1], vn, rtol=0, atol=1e-15)
        assert torch.equal(f[:, 1, -2:], torch.tensor([0.0, 1.0], dtype=torch.float64).expand(5, 2))


@pytest.mark.parametrize("bad", [0, -2, 1.5])
def test_actuator_harmonics_must_be_a_positive_integer(bad):
    with pytest.raises(ShapeError, match="harmonics"):
        ActuatorNetwork([0, 1], [2, 3], _normalizer(4, 2), harmonics=bad)


def test_actuator_residual_gradcheck():
    """The composed model passes torch.autograd.gradcheck in float64 (inputs and weights)."""
    model = _actuator()
    with torch.no_grad():
        for p in model.net.parameters():
            p.copy_(0.3 * torch.randn_like(p))
    x = torch.randn(3, 4, dtype=torch.float64, requires_grad=True)
    u = torch.randn(3, 2, dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(model, (x, u))


def test_gain_zero_switches_the_actuator_network_off():
    """set_residual(False) leaves the white box alone, and the switch is in the state_dict."""
    model = _actuator()
    with torch.no_grad():
        model.net.mlp[-1].bias.fill_(1.0)
    x, u = torch.randn(5, 4, dtype=torch.float64), torch.randn(5, 2, dtype=torch.float64)
    with torch.no_grad():
        assert not torch.equal(model(x, u), model.inner(x, u))
    model.set_residual(False)
    assert torch.equal(model(x, u), model.inner(x, u))
    restored = _actuator()
    restored.load_state_dict(model.state_dict())
    assert not restored.residual_on()


def _cooperative(nx=4, nu=2) -> CooperativeMixture:
    norm = _normalizer(nx, nu)
    return CooperativeMixture(
        [MLPExpert(nx, nu, normalizer=norm).double(), LinearPhysics(nx, nu)],
        Gate(nx + nu, 2, 8, norm).double(),
    )


def test_cooperative_fallback_pins_g_to_the_white_box():
    """With its residual off, a cooperative mixture outputs its white box exactly."""
    mix = _cooperative()
    x, u = torch.randn(5, 4, dtype=torch.float64), torch.randn(5, 2, dtype=torch.float64)
    mix.set_residual(False)
    assert torch.allclose(mix(x, u), mix.experts[1](x, u), atol=1e-15)
    assert torch.equal(mix.white_box_share(x, u), torch.ones(5, dtype=torch.float64))
    assert mix.fusion_parts() is None  # the fused planner would ignore the switch


def test_old_state_dicts_without_the_switch_load():
    """A state_dict saved before the switch existed loads, with the residual on."""
    mix = _cooperative()
    state = {k: v for k, v in mix.state_dict().items() if k != "gain"}
    fresh = _cooperative()
    fresh.set_residual(False)
    fresh.load_state_dict(state)
    assert fresh.residual_on()


@pytest.mark.parametrize(("with_net", "expected"), [(0.5, "kept"), (2.0, "off")])
def test_choose_residual_keeps_the_better_on_validation(with_net, expected):
    """The residual stays only where it lowers the validation score; else it is off."""
    model = _actuator()

    def score():
        return torch.full((10,), with_net if model.residual_on() else 1.0)

    assert choose_residual(model, score) == expected
    assert model.residual_on() == (expected == "kept")


def test_models_without_a_residual_are_left_alone():
    """A model with nothing to switch gets None."""
    model = LinearPhysics(4, 2)
    assert residual_modules(model) == []
    assert choose_residual(model, lambda: torch.zeros(3)) is None


def _trajectories(n_traj: int, length: int, nx: int = 3) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    xs, nexts = [], []
    for _ in range(n_traj):
        states = torch.randn(length + 1, nx, generator=g, dtype=torch.float64).cumsum(0)
        xs.append(states[:-1]), nexts.append(states[1:])
    return torch.cat(xs), torch.cat(nexts)


def test_independent_samples_keep_the_random_row_split():
    """For unlinked transitions the split is the generator's randperm, as before."""
    g = torch.Generator().manual_seed(0)
    x, x_next = torch.randn(100, 3, generator=g), torch.randn(100, 3, generator=g)
    train, val = validation_split(x, x_next, 20, torch.Generator().manual_seed(7))
    perm = torch.randperm(100, generator=torch.Generator().manual_seed(7))
    assert torch.equal(train, perm[20:]) and torch.equal(val, perm[:20])


def test_trajectories_hold_out_whole_windows():
    """Linked transitions are held out as whole windows: no validation row's neighbour
    inside its window is a training row, and the split covers every row once."""
    x, x_next = _trajectories(6, 100)
    train, val = validation_split(x, x_next, 120, torch.Generator().manual_seed(3))
    assert sorted(torch.cat([train, val]).tolist()) == list(range(600))
    ids = window_ids(x, x_next)
    held = set(val.tolist())
    for w in set(ids[val].tolist()):
        assert set(torch.nonzero(ids == w).flatten().tolist()) <= held
    assert 100 <= len(val) <= 160


def test_a_held_out_test_set_of_independent_samples_is_random_rows():
    """holdout_split of unlinked transitions: the one permutation graybox has always drawn."""
    rng = np.random.default_rng(0)
    x, x_next = rng.normal(size=(50, 3)), rng.normal(size=(50, 3))
    train, test, windows = holdout_split(x, x_next, 0.2, seed=4)
    perm = np.random.default_rng(4).permutation(50)
    assert windows == 0
    assert np.array_equal(test, np.sort(perm[:10])) and np.array_equal(train, np.sort(perm[10:]))


def test_a_held_out_test_set_of_trajectories_is_whole_windows():
    """holdout_split of linked transitions holds out whole windows of TEST_WINDOW, so the
    training rows touch the test rows only at window ends; it covers every row once, about
    the fraction asked, by the seed."""
    x, x_next = (t.numpy() for t in _trajectories(4, 300))
    train, test, windows = holdout_split(x, x_next, 0.2, seed=1)
    assert sorted(np.r_[train, test].tolist()) == list(range(1200))
    assert abs(len(test) - 240) <= TEST_WINDOW / 2
    ids = window_ids(torch.as_tensor(x), torch.as_tensor(x_next), TEST_WINDOW).numpy()
    held_ids = set(ids[test].tolist())
    assert len(held_ids) == windows and windows >= len(test) // TEST_WINDOW
    assert np.array_equal(np.flatnonzero(np.isin(ids, list(held_ids))), test)  # whole windows
    again = holdout_split(x, x_next, 0.2, seed=1)
    assert np.array_equal(again[1], test)
    assert not np.array_equal(holdout_split(x, x_next, 0.2, seed=2)[1], test)


def test_a_short_log_is_held_out_in_shorter_windows():
    """A log too short for TEST_WINDOWS windows of TEST_WINDOW gets shorter ones, so its
    training rows remain (40 rows: 8 held out in windows of 2)."""
    x, x_next = (t.numpy() for t in _trajectories(1, 40))
    train, test, windows = holdout_split(x, x_next, 0.2, seed=0)
    assert len(test) == 8 and windows == 4 and len(train) == 32


def test_window_ids_count_windows_from_each_piece_start():
    """window_ids against the sequential count it replaced: a new window at every break of
    the chain and after ``window`` rows of one piece, on random chains with breaks."""

    def sequential(x, x_next, window):
        chain, ids = np.all(x_next[:-1] == x[1:], axis=1), [0]
        length = 1
        for i in range(1, len(x)):
            if not chain[i - 1] or length >= window:
                ids.append(ids[-1] + 1)
                length = 0
            else:
                ids.append(ids[-1])
            length += 1
        return ids[: len(x)]

    rng = np.random.default_rng(0)
    for n in (0, 1, 2, 57, 300):
        states = rng.normal(size=(n + 1, 2)).cumsum(0)
        x, x_next = states[:-1].copy(), states[1:].copy()
        x_next[rng.random(n) < 0.05] += 1.0  # breaks
        for window in (1, 3, 32):
            got = window_ids(torch.as_tensor(x), torch.as_tensor(x_next), window).tolist()
            assert got == sequential(x, x_next, window), (n, window)


def test_windows_break_at_trajectory_ends():
    """A window never spans two trajectories."""
    x, x_next = _trajectories(3, 10)
    ids = window_ids(x, x_next, window=32)
    assert ids.tolist() == [0] * 10 + [1] * 10 + [2] * 10


def test_generalized_force_step_matches_pinocchio_aba():
    """Robot.step(generalized_force=True) integrates v' = v + dt ABA(q, v, S^T u + F)."""
    import numpy as np
    import pinocchio as pin
    from conftest import load_robot

    robot = load_robot("double_pendulum")
    actuated = [robot.joint_names[0]]
    step = robot.step(0.01, actuated, generalized_force=True)
    model, data = robot.model, robot.model.createData()
    rng = np.random.default_rng(0)
    for _ in range(3):
        q, v = pin.randomConfiguration(model), rng.normal(size=model.nv)
        u, force = rng.normal(size=1), rng.normal(size=model.nv)
        tau = force.copy()
        tau[model.joints[model.getJointId(actuated[0])].idx_v] += u[0]
        v_next = v + 0.01 * pin.aba(model, data, q, v, tau)
        x_next = np.asarray(step(np.r_[q, v], np.r_[u, force], np.zeros(0))).ravel()
        assert np.allclose(x_next[model.nq :], v_next, atol=1e-10)
        assert np.allclose(x_next[: model.nq], pin.integrate(model, q, 0.01 * v), atol=1e-10)


def _force_model(nx=4, nu=2, nv=2):
    from graybox.nn.force import ForceWhiteBox, GeneralizedForce

    force = GeneralizedForce(_normalizer(nx, nu), torch.ones(nv, dtype=torch.float64)).double()
    return ForceWhiteBox(LinearPhysics(nx, nu + nv), force)


def test_untrained_force_residual_is_its_white_box():
    """The force network starts at zero: the model is its white box with F = 0."""
    model = _force_model()
    x, u = torch.randn(6, 4, dtype=torch.float64), torch.randn(6, 2, dtype=torch.float64)
    with torch.no_grad():
        expected = model.white(x, torch.cat([u, torch.zeros(6, 2, dtype=torch.float64)], 1))
        assert torch.equal(model(x, u), expected)


def test_force_is_computed_once_per_forward():
    """Inside one scope every mode gets the same u_ext tensor; outside, each call its own."""
    model = _force_model()
    x, u = torch.randn(6, 4, dtype=torch.float64), torch.randn(6, 2, dtype=torch.float64)
    with model.force.scope(x, u):
        first = model.force.extended(x, u)
        assert model.force.extended(x, u) is first
    assert model.force.extended(x, u) is not first
    with torch.no_grad():
        model.force.mlp[-1].bias.add_(1.0)
        assert not torch.equal(model.force.extended(x, u), first)
    model.force.set_residual(False)
    assert torch.equal(model.force.extended(x, u)[:, 2:], torch.zeros(6, 2, dtype=torch.float64))


def test_force_pretraining_recovers_a_known_force():
    """Pretraining the force network on data whose truth adds a known generalized force
    F(x) to the white box leaves under a tenth of the white box's held-out error, and the
    regression's float32 copy's weights end up in the model's own network."""
    from graybox.nn.force import ForceResidual
    from graybox.nn.pretrain import held_rows

    white = _force_model()
    model = ForceResidual(white, white.force)
    g = torch.Generator().manual_seed(5)
    x = torch.randn(400, 4, generator=g, dtype=torch.float64)
    u = torch.randn(400, 2, generator=g, dtype=torch.float64)
    force = 0.5 * torch.tanh(x[:, :2])
    with torch.no_grad():
        x_next = white.white(x, torch.cat([u, force], dim=1))
        alone = white.white(x, torch.cat([u, torch.zeros_like(force)], dim=1))
    dx_std = torch.ones(4, dtype=torch.float64)
    held = held_rows(400)
    before = float((x_next - alone)[held].pow(2).mean())
    after = model.pretrain(x, u, x_next, dx_std)
    with torch.no_grad():
        assert after == pytest.approx(float((x_next - model(x, u))[held].pow(2).mean()))
    assert after < 0.1 * before  # measured: 0.049
    assert next(white.force.mlp.parameters()).dtype == torch.float64


def test_force_residual_gradcheck():
    """The force residual's model passes gradcheck in float64."""
    model = _force_model()
    with torch.no_grad():
        for p in model.force.parameters():
            p.copy_(0.3 * torch.randn_like(p))
    x = torch.randn(3, 4, dtype=torch.float64, requires_grad=True)
    u = torch.randn(3, 2, dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(model, (x, u))


def test_the_fallback_can_revert_to_the_warm_start():
    """When the warm start (residual off) scores best, the model goes back to it exactly."""
    model = _actuator()
    start = {k: v.clone() for k, v in model.state_dict().items()}
    with torch.no_grad():
        model.inner.a.add_(0.5)  # the "fit" moved the physics away
        model.net.mlp[-1].bias.fill_(1.0)

    def score():
        moved = float((model.inner.a.detach() - start["inner.a"]).abs().max()) > 0
        return torch.full((10,), 2.0 if moved else 1.0)  # the warm start's physics is better

    assert choose_residual(model, score, start) == "reverted"
    assert torch.equal(model.inner.a, start["inner.a"]) and not model.residual_on()


def test_input_targets_recover_a_known_input():
    """For a linear white box x_next = x + B e, e* recovers the e that made the data."""
    from graybox.nn.pretrain import input_jacobian, solve_inputs

    g = torch.Generator().manual_seed(0)
    b = torch.randn(4, 2, generator=g, dtype=torch.float64)
    e_true = torch.randn(50, 2, generator=g, dtype=torch.float64)
    x = torch.randn(50, 4, generator=g, dtype=torch.float64)
    x_next = x + e_true @ b.T
    ones = torch.ones(4, dtype=torch.float64)
    jac, resid = input_jacobian(lambda e: x + e @ b.T, 2, x_next, ones, torch.ones(2))
    e = solve_inputs(jac, resid, torch.ones(2), ridge=1e-9)
    assert torch.allclose(e, e_true, atol=1e-6)


def test_regression_reports_the_held_out_rows():
    """The regression fits the training rows and returns the held-out rows' error."""
    from graybox.nn.pretrain import HOLDOUT, regress

    g = torch.Generator().manual_seed(1)
    w = nn.Parameter(torch.zeros(1, dtype=torch.float64))
    x = torch.linspace(-1, 1, 100, dtype=torch.float64)[:, None]
    target = 3.0 * x + 0.01 * torch.randn(100, 1, generator=g, dtype=torch.float64)
    held_error = regress(lambda: w * x, target, torch.ones(1), [w], steps=3000)
    held = torch.arange(100) % HOLDOUT == 0
    assert abs(float(w.detach()) - 3.0) < 0.02
    assert held_error == pytest.approx(float(((w.detach() * x - target)[held] ** 2).mean()))


def test_stacked_regression_equals_one_regression_per_target():
    """stacked_regress fits one copy per target as regress fits each alone (float64)."""
    from graybox.nn.mlp import perceptron
    from graybox.nn.pretrain import regress, stacked_regress

    g = torch.Generator().manual_seed(3)
    features = torch.randn(40, 2, 5, generator=g, dtype=torch.float64)
    targets = [torch.randn(40, 2, generator=g, dtype=torch.float64) for _ in range(3)]
    scale, out_scale = torch.tensor([1.0, 2.0], dtype=torch.float64), torch.tensor([0.5, 3.0])
    torch.manual_seed(0)
    mlp = perceptron(5, 1, (8, 8), nn.Tanh).double()
    start = [p.detach().clone() for p in mlp.parameters()]
    stacked = stacked_regress(mlp, features, out_scale, targets, scale, steps=50)
    assert all(torch.equal(p, v) for p, v in zip(mlp.parameters(), start, strict=True))
    for target, values in zip(targets, stacked, strict=True):
        alone = copy.deepcopy(mlp)
        regress(
            lambda m=alone: m(features).squeeze(-1) * out_scale.double(),
            target,
            scale,
            list(alone.parameters()),
            steps=50,
        )
        for p, v in zip(alone.parameters(), values, strict=True):
            torch.testing.assert_close(v, p.detach(), rtol=1e-9, atol=1e-10)
    assert not torch.allclose(stacked[0][0], stacked[1][0])


def test_stacked_regression_bounds_network_rows_not_samples():
    """A network shared over k joints runs k rows per sample: the regression stays full
    batch (equal to regress) while samples x k fit in ``max_rows``, and draws fewer
    samples once they do not, although the samples alone would fit in ``batch``."""
    from graybox.nn.mlp import perceptron
    from graybox.nn.pretrain import HOLDOUT, regress, stacked_regress

    g = torch.Generator().manual_seed(5)
    features = torch.randn(40, 2, 5, generator=g, dtype=torch.float64)  # k = 2 joints
    target = torch.randn(40, 2, generator=g, dtype=torch.float64)
    scale = out_scale = torch.ones(2, dtype=torch.float64)
    torch.manual_seed(0)
    mlp = perceptron(5, 1, (8,), nn.Tanh).double()
    alone = copy.deepcopy(mlp)
    predict = lambda m=alone: m(features).squeeze(-1)  # noqa: E731
    regress(predict, target, scale, list(alone.parameters()), steps=30)
    rows = 2 * (40 - 40 // HOLDOUT)  # the training samples' network rows: 64
    for max_rows, full in ((rows, True), (rows - 1, False)):
        (values,) = stacked_regress(
            mlp, features, out_scale, [target], scale, 30, batch=512, max_rows=max_rows
        )
        same = all(
            torch.allclose(v, p.detach(), rtol=1e-9, atol=1e-10)
            for p, v in zip(alone.parameters(), values, strict=True)
        )
        assert same == full, max_rows


@pytest.mark.parametrize("k", [1, 3])
def test_stacked_regression_of_one_output_vector_per_sample(k):
    """With features (B, n_in) (the force network's: one output vector of k entries per
    sample, k = 1 included) each copy equals regress fitting the perceptron alone."""
    from graybox.nn.mlp import perceptron
    from graybox.nn.pretrain import regress, stacked_regress

    g = torch.Generator().manual_seed(4)
    features = torch.randn(30, 4, generator=g, dtype=torch.float64)
    targets = [torch.randn(30, k, generator=g, dtype=torch.float64) for _ in range(2)]
    scale = torch.linspace(1.0, 2.0, k, dtype=torch.float64)
    out_scale = torch.linspace(0.5, 3.0, k, dtype=torch.float64)
    torch.manual_seed(1)
    mlp = perceptron(4, k, (8,), nn.Tanh).double()
    stacked = stacked_regress(mlp, features, out_scale, targets, scale, steps=40)
    for target, values in zip(targets, stacked, strict=True):
        alone = copy.deepcopy(mlp)
        predict = lambda m=alone: m(features) * out_scale  # noqa: E731
        regress(predict, target, scale, list(alone.parameters()), steps=40)
        for p, v in zip(alone.parameters(), values, strict=True):
            torch.testing.assert_close(v, p.detach(), rtol=1e-9, atol=1e-10)


def test_pretraining_never_worsens_the_held_out_rows():
    """fit_inputs keeps the white box (e = 0) when no ridge's network beats it held out."""
    from graybox.nn.pretrain import fit_inputs

    g = torch.Generator().manual_seed(2)
    x = torch.randn(60, 4, generator=g, dtype=torch.float64)
    x_next = x + 0.1 * torch.randn(60, 4, generator=g, dtype=torch.float64)  # pure noise
    net = nn.Linear(4, 2).double()
    nn.init.zeros_(net.weight), nn.init.zeros_(net.bias)  # starts as the white box, as graybox's
    b = torch.randn(4, 2, generator=g, dtype=torch.float64)
    ones = torch.ones(4, dtype=torch.float64)
    score = fit_inputs(
        lambda e: x + e @ b.T,
        lambda: net(x),
        list(net.parameters()),
        x_next,
        ones,
        torch.ones(2, dtype=torch.float64),
    )
    held = torch.arange(60) % 5 == 0
    with torch.no_grad():  # the network kept is the one scored
        assert score == pytest.approx(float((x_next - x - net(x) @ b.T)[held].pow(2).mean()))
    assert score <= float((x_next - x)[held].pow(2).mean())


def test_a_gain_within_the_noise_does_not_keep_the_residual():
    """A residual whose validation gain is below two standard errors is switched off, one
    well above them is kept."""
    from graybox.fit.fallback import better

    g = torch.Generator().manual_seed(3)
    base = torch.rand(50, generator=g, dtype=torch.float64)
    noise = 0.2 * torch.randn(50, generator=g, dtype=torch.float64)
    assert not better(base - 0.01 + noise, base)  # 1 % better on average, noisy
    assert better(0.5 * base, base)  # halved everywhere
    model = _actuator()

    def errors():
        return base - 0.01 + noise if model.residual_on() else base

    assert choose_residual(model, errors) == "off" and not model.residual_on()


def test_the_warm_start_stays_unless_the_fitted_white_box_is_clearly_better():
    """Without a significant gain the fall-back prefers the warm start over the fitted
    theta alone ("reverted" over "off")."""
    model = _actuator()
    start = {k: v.clone() for k, v in model.state_dict().items()}
    g = torch.Generator().manual_seed(4)
    base = torch.rand(50, generator=g, dtype=torch.float64)
    noise = 0.2 * torch.randn(50, generator=g, dtype=torch.float64)
    with torch.no_grad():
        model.inner.a.add_(0.1)

    def errors():
        moved = float((model.inner.a.detach() - start["inner.a"]).abs().max()) > 0
        return base - 0.01 + noise if moved else base  # the fit's theta: 1 % better, noisy

    assert choose_residual(model, errors, start) == "reverted"


def test_the_refinement_trains_a_quarter_of_the_epochs_mwb_ran():
    """NMOE's refinement: a quarter of MWB's epochs (rounded up, at least 10), never more
    than a quarter of the budget, and a quarter of the patience."""
    from graybox.fit import FitConfig
    from graybox.kinds.nmoe import refinement

    config = FitConfig(epochs=800, patience=60)
    assert refinement(config, 96).epochs == 24
    assert refinement(config, 97).epochs == 25
    assert refinement(config, 8).epochs == 10
    assert refinement(config, 5000).epochs == 200
    assert refinement(config).epochs == 200 and refinement(config).patience == 15


def test_nmoe_is_refined_for_a_quarter_of_its_runs_mwb(monkeypatch):
    """identify hands NMOE's warm start the epochs the run's MWB took, and a refit MWB's
    (NMOE alone, as MBRL's) counts the same way."""
    import graybox.kinds.nmoe as nmoe_kind
    from graybox.data import collect
    from graybox.fit import FitConfig
    from graybox.spec import load_spec, spec_path
    from graybox.sysid.pipeline import identify

    seen = []
    real = nmoe_kind.refinement
    monkeypatch.setattr(nmoe_kind, "refinement", lambda c, e=None: seen.append(e) or real(c, e))
    spec = load_spec(spec_path("reacher"))
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=80, patience=1, lr=0.3, seed=0, polish_iterations=0)
    result = identify(spec, train, test, ["mwb", "nmoe"], config=config, progress=False)
    ran = len(result.fits["mwb"].history)
    assert seen == [ran] and ran < 40  # MWB stopped early: the budget's quarter would be 20
    assert result.report.models["nmoe"].epochs == 10  # max(10, ran / 4)
    identify(spec, train, test, ["nmoe"], config=config, progress=False)
    assert seen[1] == ran


def test_the_papers_configuration_trains_nmoe_with_the_whole_budget(monkeypatch):
    """With the paper's white box NMOE trains as the paper's: after its MWB warm start it keeps
    the fit's budget and patience and has no fall-back (the report has no residual verdict)."""
    import graybox.kinds.nmoe as nmoe_kind
    from graybox.data import collect
    from graybox.fit import FitConfig
    from graybox.spec import load_spec, spec_path
    from graybox.spec.variants import with_whitebox
    from graybox.sysid.pipeline import identify

    seen = []
    monkeypatch.setattr(nmoe_kind, "refinement", lambda c, e=None: seen.append(e) or c)
    spec = with_whitebox(load_spec(spec_path("reacher")), "paper")
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=30, patience=None, lr=0.3, seed=0, polish_iterations=0)
    result = identify(spec, train, test, ["mwb", "nmoe"], config=config, progress=False)
    assert seen == []
    assert result.report.models["nmoe"].epochs == 30  # the whole budget, no early stop
    assert result.fits["nmoe"].residual is None  # the fall-back did not run
    assert result.fits["mwb"].residual is None  # (MWB has no residual to judge)
