"""Open-loop rollout error along logged trajectories, with MuJoCo (graybox's simulator) as
the model that must score zero."""

from __future__ import annotations

import numpy as np
import torch

from graybox.data.log_prepare import transitions
from graybox.data.log_simulate import simulate_log
from graybox.fit.rollout_metrics import (
    episode_rollout,
    model_episode_rollout,
    model_rollout_rmse,
    rollout_rmse,
)
from graybox.nn.expert import Expert
from graybox.sim import Simulator
from graybox.spec import resolve_spec

REACHER = resolve_spec("reacher")


def simulator_step(sim: Simulator, gain: float = 1.0):
    """Return step(x, u) of the simulator (inputs scaled by ``gain``) on torch batches."""

    def step(x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        out = []
        for xi, ui in zip(x.numpy(), u.numpy()):
            sim.set_state(xi)
            out.append(sim.step(gain * ui))
        return torch.tensor(np.array(out))

    return step


def log_tensors(episodes: int, steps: int, seed: int):
    """Return (x, u, x_next) tensors of simulated episodes, in log order."""
    x, u, x_next = transitions(simulate_log(REACHER, episodes, steps, seed=seed), 0)
    return torch.tensor(x), torch.tensor(u), torch.tensor(x_next)


def test_the_true_simulator_has_zero_rollout_error():
    """Rolled out from logged states, the simulator that made the log is exact at every
    horizon, and no window crosses from one episode into the next."""
    x, u, x_next = log_tensors(3, 30, seed=0)
    errors = rollout_rmse(simulator_step(Simulator(REACHER)), x, u, x_next, (1, 10, 25))
    assert all(e < 1e-12 for e in errors.values()), errors


def test_a_wrong_model_drifts_and_h1_is_the_one_step_error():
    """A model with 20 % too little input gain: its rollout error grows with the horizon,
    and h = 1 equals its one-step RMSE."""
    x, u, x_next = log_tensors(2, 60, seed=1)
    step = simulator_step(Simulator(REACHER), gain=0.8)
    errors = rollout_rmse(step, x, u, x_next, (1, 10, 50))
    one_step = float(torch.sqrt(torch.mean((step(x, u) - x_next) ** 2)))
    assert abs(errors[1] - one_step) < 1e-12
    assert 0 < errors[1] < errors[10] < errors[50]


def test_a_horizon_longer_than_every_episode_is_nan():
    """No episode holds 31 transitions: the 31-step error is NaN."""
    x, u, x_next = log_tensors(2, 30, seed=2)
    errors = rollout_rmse(simulator_step(Simulator(REACHER)), x, u, x_next, (30, 31))
    assert errors[30] < 1e-12 and np.isnan(errors[31])


class _Linear(Expert):
    """x_next = x + A [x; u]: a stand-in graybox model."""

    def __init__(self, nx: int, nu: int):
        super().__init__()
        torch.manual_seed(0)
        self.lin = torch.nn.Linear(nx + nu, nx, dtype=torch.float64)

    def forward(self, x, u):
        return x + 1e-2 * self.lin(torch.cat([x, u], dim=-1))


def test_model_rollout_rmse_is_rollout_rmse_of_the_model():
    """model_rollout_rmse scores a graybox model as rollout_rmse scores its forward."""
    x, u, x_next = log_tensors(1, 20, seed=3)
    model = _Linear(x.shape[1], u.shape[1])
    with torch.no_grad():
        expected = rollout_rmse(lambda s, a: model(s, a), x, u, x_next, (1, 5))
    assert model_rollout_rmse(model, x, u, x_next, (1, 5)) == expected


def linear_log(steps: int, *, linked: bool = True):
    """Return (A, B, x, u, x_next) of x_next = A x + B u along one seeded episode of
    ``steps`` transitions followed by a break; ``linked`` False: independent samples."""
    gen = torch.Generator().manual_seed(4)

    def randn(*shape):
        return torch.randn(*shape, generator=gen, dtype=torch.float64)

    a = torch.eye(3, dtype=torch.float64) + 0.1 * randn(3, 3)
    b, u = randn(3, 2), randn(steps + 3, 2)
    xs = [randn(3)]
    for k in range(steps + 3):
        xs.append(a @ xs[-1] + b @ u[k])
    x, x_next = torch.stack(xs[:-1]), torch.stack(xs[1:])
    x[steps] += 1.0  # a break: the log's next episode begins at transition `steps`
    x_next[steps:] = x[steps:] @ a.T + u[steps:] @ b.T
    if not linked:
        x = x + randn(*x.shape)
        x_next = x @ a.T + u @ b.T
    return a, b, x, u, x_next


def test_episode_rollout_is_the_hand_rolled_open_loop():
    """episode_rollout follows the first episode (up to its break) from its first state on
    the logged inputs, exactly as a hand-rolled loop does; the log is x_0 .. x_T."""
    a, b, x, u, x_next = linear_log(7)
    wrong = 0.9 * a  # a model that drifts, so prediction and log differ
    logged, predicted = episode_rollout(lambda s, v: s @ wrong.T + v @ b.T, x, u, x_next)
    expected = [x[:1]]
    for k in range(7):
        expected.append(expected[-1] @ wrong.T + u[k : k + 1] @ b.T)
    assert logged.shape == predicted.shape == (8, 3)
    np.testing.assert_array_equal(logged, torch.cat([x[:7], x_next[6:7]]).numpy())
    np.testing.assert_array_equal(predicted, torch.cat(expected).numpy())
    assert np.abs(predicted - logged).max() > 1e-3
    exact, _ = episode_rollout(lambda s, v: s @ a.T + v @ b.T, x, u, x_next, max_steps=4)
    assert exact.shape == (5, 3)  # capped at max_steps


def test_episode_rollout_of_independent_samples_is_none():
    """Independent samples hold no episode: None."""
    _, _, x, u, x_next = linear_log(7, linked=False)
    assert episode_rollout(lambda s, v: s, x, u, x_next) is None


def test_model_episode_rollout_is_episode_rollout_of_the_model():
    """model_episode_rollout rolls a graybox model out as episode_rollout rolls its forward."""
    x, u, x_next = log_tensors(1, 20, seed=3)
    model = _Linear(x.shape[1], u.shape[1])
    expected = episode_rollout(lambda s, a: model(s, a), x, u, x_next, 10)
    got = model_episode_rollout(model, x, u, x_next, 10)
    for e, g in zip(expected, got):
        np.testing.assert_array_equal(e, g)
