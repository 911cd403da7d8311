"""Open-loop rollout error along logged trajectories, with MuJoCo (graybox's simulator) as
the model that must score zero."""

from __future__ import annotations

import numpy as np
import torch

from graybox.data.log_prepare import transitions
from graybox.data.log_simulate import simulate_log
from graybox.fit.rollout_metrics import model_rollout_rmse, rollout_rmse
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
