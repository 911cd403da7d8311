"""A network-only model above the lane code's size (graybox.control.compiled.inductor): MPPI
plans with torch.compile'd steps, and gets the torch loop's costs and commands."""

import logging

import numpy as np
import pytest
import torch

from graybox.control import make_controller
from graybox.control.compiled import rollout as compiled_rollout
from graybox.control.compiled.inductor import InductorRollout
from graybox.control.mppi import NONFINITE_COST, running_cost, speed_limits
from graybox.data import collect
from graybox.data import ops as D
from graybox.envs import SystemEnv
from graybox.envs.system_env import fall_limits
from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.spec import load_spec, spec_path


@pytest.fixture
def small_limit(monkeypatch):
    """Every step counts as too large for the lane code."""
    monkeypatch.setattr(compiled_rollout, "MAX_INSTRUCTIONS", 10)


def reacher(kinds, seed=0):
    spec = load_spec(spec_path("reacher"))
    normalizer = Normalizer.fit(*D.tensors(collect(spec, 64, seed=0))[:3])
    build = assemble(spec, "c", seed).build
    return spec, SystemEnv(spec), [build(k, normalizer).eval() for k in kinds]


def commands(spec, env, model, compiled: bool, steps: int = 3):
    controller = make_controller(
        spec, model, reward=env.reward_fn, seed=7, horizon=6, samples=10, compiled=compiled
    )
    x, _ = env.reset(seed=0)
    out = []
    for _ in range(steps):
        out.append(controller.act(x))
        x, *_ = env.step(out[-1])
    return controller, np.array(out)


def eager_costs(model, cost, x0, u):
    """pytorch_mppi's loop: the model's step, then the running cost, summed step by step."""
    x, total = x0.expand(u.shape[0], -1), torch.zeros(u.shape[0], dtype=torch.float64)
    with torch.no_grad():
        for t in range(u.shape[1]):
            x = model(x, u[:, t])
            total = total + cost(x, u[:, t]).reshape(-1)
    return total


def test_a_large_network_model_plans_with_compiled_steps_and_the_same_commands(small_limit, caplog):
    """BB above the size limit: torch.compile'd steps, the torch loop's commands (1e-9)."""
    spec, env, (model,) = reacher(["bb"])
    with caplog.at_level(logging.WARNING, logger="graybox.control"):
        controller, compiled = commands(spec, env, model, compiled=True)
    assert isinstance(controller.mppi.rollout, InductorRollout)
    assert not caplog.records  # compiled, not the eager fall-back
    _, torch_path = commands(spec, env, model, compiled=False)
    assert np.all(np.isfinite(torch_path))
    np.testing.assert_allclose(compiled, torch_path, rtol=0, atol=1e-9)


def test_compiled_steps_read_each_models_own_weights():
    """Two models of one structure (compiled once): each gets its own costs, as eagerly."""
    spec, env, models = reacher(["bb", "bb"])
    models[1] = assemble(spec, "c", 1).build("bb", models[0].normalizer).eval()
    names = env.sim.state_names
    cost = running_cost(env.reward_fn, speed_limits(spec, names), fall_limits(spec, names))
    x0 = torch.as_tensor(env.reset(seed=0)[0])
    u = torch.randn(5, 4, models[0].nu, generator=torch.Generator().manual_seed(0)).double()
    got = [InductorRollout(m.planner(), cost)(x0, u) for m in models]
    want = [eager_costs(m, cost, x0, u) for m in models]
    assert (got[0] - got[1]).abs().max() > 1e-3  # the two models differ
    for g, w in zip(got, want, strict=True):
        np.testing.assert_allclose(g.numpy(), w.numpy(), rtol=1e-12, atol=1e-12)


def test_a_nonfinite_start_costs_the_nonfinite_cost_every_step():
    spec, env, (model,) = reacher(["bb"])
    names = env.sim.state_names
    cost = running_cost(env.reward_fn, speed_limits(spec, names), fall_limits(spec, names))
    x0 = torch.full((model.nx,), float("nan"), dtype=torch.float64)
    u = torch.zeros(3, 4, model.nu, dtype=torch.float64)
    got = InductorRollout(model.planner(), cost)(x0, u)
    np.testing.assert_array_equal(got.numpy(), eager_costs(model, cost, x0, u).numpy())
    np.testing.assert_array_equal(got.numpy(), np.full(3, 4 * NONFINITE_COST))


def test_a_large_model_with_a_white_box_keeps_the_torch_loop(small_limit, caplog):
    """A white box's step is a C call torch.compile cannot enter: the plain torch loop."""
    spec, env, (model,) = reacher(["mwb"])
    with caplog.at_level(logging.INFO, logger="graybox.control"):
        controller = make_controller(spec, model, seed=0, horizon=3, samples=4)
    assert controller.mppi.rollout is None
    assert "torch.compile" not in caplog.records[0].getMessage()
    assert np.all(np.isfinite(controller.act(env.nominal_state())))


def test_when_compiling_fails_the_steps_run_eagerly_after_one_line(caplog):
    spec, env, (model,) = reacher(["bb"])
    names = env.sim.state_names
    cost = running_cost(env.reward_fn, speed_limits(spec, names), fall_limits(spec, names))
    rollout = InductorRollout(model.planner(), cost)

    def broken(s, u):
        raise RuntimeError("no C++ compiler\nsecond line")

    rollout._step = broken
    x0 = torch.as_tensor(env.reset(seed=0)[0])
    u = torch.zeros(3, 4, model.nu, dtype=torch.float64)
    with caplog.at_level(logging.WARNING, logger="graybox.control"):
        got = rollout(x0, u)
    assert [r.getMessage() for r in caplog.records] == [
        "MPPI plans without torch.compile: it failed (no C++ compiler)"
    ]
    np.testing.assert_array_equal(got.numpy(), eager_costs(model, cost, x0, u).numpy())
