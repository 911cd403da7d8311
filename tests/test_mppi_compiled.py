"""The compiled MPPI rollout (graybox.control.compiled) against pytorch_mppi's torch loop."""

import logging

import casadi as cs
import numpy as np
import pytest
import torch
from torch import nn

from graybox.control import make_controller
from graybox.control.compiled import lanes
from graybox.control.compiled.cost import planning_step
from graybox.control.compiled.library import RolloutLibrary
from graybox.control.compiled.rollout import CompiledRollout
from graybox.control.mppi import NONFINITE_COST, running_cost, speed_limits
from graybox.data import collect
from graybox.data import ops as D
from graybox.envs import SystemEnv
from graybox.envs.system_env import fall_limits
from graybox.errors import UsageError
from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.nn.mlp import MLPExpert
from graybox.spec import load_spec, spec_path


def untrained(system: str, kind: str):
    """Return the spec, the environment and an untrained model of ``kind`` (white box "c")."""
    spec = load_spec(spec_path(system))
    normalizer = Normalizer.fit(*D.tensors(collect(spec, 64, seed=0))[:3])
    return spec, SystemEnv(spec), assemble(spec, "c", 0).build(kind, normalizer).eval()


def commands(spec, env, model, compiled: bool, steps: int = 3) -> np.ndarray:
    """Return ``steps`` MPPI commands from the start state, the model's true next states."""
    controller = make_controller(
        spec, model, reward=env.reward_fn, seed=7, horizon=6, samples=10, compiled=compiled
    )
    assert (controller.mppi.rollout is not None) == compiled
    x, _ = env.reset(seed=0)
    out = []
    for _ in range(steps):
        u = controller.act(x)
        out.append(u)
        x, *_ = env.step(u)
    return np.array(out)


@pytest.mark.parametrize("kind", ["nmoe", "bb"])
def test_compiled_rollout_gives_the_torch_loops_commands(kind):
    """The same seed gives the same MPPI commands on the compiled and the torch path (1e-9)."""
    spec, env, model = untrained("reacher", kind)
    torch_path = commands(spec, env, model, compiled=False)
    compiled = commands(spec, env, model, compiled=True)
    assert np.all(np.isfinite(torch_path))
    np.testing.assert_allclose(compiled, torch_path, rtol=0, atol=1e-9)


def test_compiled_costs_equal_the_torch_loops_costs_on_the_hopper():
    """Every sample's summed cost equals the torch loop's (a floor, joint limits, fall terms)."""
    spec, env, model = untrained("hopper", "mwb")
    names = env.sim.state_names
    v_max, fall = speed_limits(spec, names), fall_limits(spec, names)
    rollout = CompiledRollout(model, env.reward_fn, v_max, fall)
    cost = running_cost(env.reward_fn, v_max, fall)
    g = torch.Generator().manual_seed(0)
    u = 40.0 * torch.randn(9, 5, model.nu, generator=g, dtype=torch.float64)
    x0 = torch.as_tensor(env.reset(seed=0)[0])
    x, ref = x0.expand(9, -1), torch.zeros(9, dtype=torch.float64)
    with torch.no_grad():
        for t in range(u.shape[1]):
            x = model(x, u[:, t])
            ref = ref + cost(x, u[:, t])
    np.testing.assert_allclose(rollout(x0, u).numpy(), ref.numpy(), rtol=1e-12, atol=1e-12)


def test_a_nonfinite_state_costs_the_nonfinite_cost_to_the_end():
    """From the first non-finite state on, every step costs NONFINITE_COST (torch's NaN rule)."""
    s, u = cs.SX.sym("s", 2), cs.SX.sym("u", 1)
    step = cs.Function("step", [s, u], [s + cs.if_else(u > 0, np.inf, u)])  # u > 0 blows up
    reward = type("Flat", (), {"terms": (), "_signals": ()})()
    plan = planning_step(step, reward, np.zeros(0), (None, None, None))
    source, constants = lanes.generate(plan)
    library = RolloutLibrary(source, 3, 1)
    u = torch.tensor([[[-1.0], [-1.0], [1.0], [-1.0]], [[-1.0]] * 4], dtype=torch.float64)
    cost = library.costs(torch.zeros(2, dtype=torch.float64), u, constants)
    np.testing.assert_array_equal(cost.numpy(), [-2.0 + 2 * NONFINITE_COST, -4.0])


class Scaled(MLPExpert):
    """A subclass without an exporter: it has no CasADi form."""


def test_a_model_without_a_compiled_form_plans_with_the_torch_loop(caplog):
    """A model part without a CasADi form falls back to the torch loop with a one-line notice."""
    spec = load_spec(spec_path("reacher"))
    env = SystemEnv(spec)
    normalizer = Normalizer.fit(*D.tensors(collect(spec, 16, seed=0))[:3])
    model = Scaled(normalizer.nx, normalizer.nu, (4,), nn.ELU, normalizer).double()
    with caplog.at_level(logging.WARNING, logger="graybox.control"):
        controller = make_controller(spec, model, seed=0, horizon=3, samples=4)
    assert controller.mppi.rollout is None
    assert [r.getMessage().count("\n") for r in caplog.records] == [0]
    assert "torch loop" in caplog.records[0].getMessage()
    assert np.all(np.isfinite(controller.act(env.nominal_state())))


def test_without_a_c_compiler_mppi_plans_with_the_torch_loop(tmp_path, monkeypatch, caplog):
    """No usable C compiler: a one-line notice, and the torch loop's commands."""
    spec, env, model = untrained("reacher", "mwb")
    monkeypatch.setenv("GRAYBOX_CACHE", str(tmp_path))  # nothing compiled yet
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    with caplog.at_level(logging.WARNING, logger="graybox.control"):
        controller = make_controller(spec, model, seed=0, horizon=3, samples=4)
    assert controller.mppi.rollout is None
    assert len(caplog.records) == 1 and "C compiler" in caplog.records[0].getMessage()


def test_threads_give_the_same_costs_bit_for_bit():
    """K samples split over threads (K not a multiple of the lanes) cost exactly as one
    thread's."""
    spec, env, model = untrained("hopper", "mwb")
    names = env.sim.state_names
    v_max, fall = speed_limits(spec, names), fall_limits(spec, names)
    costs = []
    g = torch.Generator().manual_seed(1)
    u = 40.0 * torch.randn(13, 4, model.nu, generator=g, dtype=torch.float64)
    x0 = torch.as_tensor(env.reset(seed=0)[0])
    for threads in (1, 2, 3, 8):
        rollout = CompiledRollout(model, env.reward_fn, v_max, fall, threads=threads)
        costs.append(rollout(x0, u).numpy())
    for other in costs[1:]:
        np.testing.assert_array_equal(other, costs[0])


@pytest.mark.parametrize("threads", [0, -1, 1.5, True])
def test_a_thread_count_below_one_is_refused(threads):
    """A thread count that is no integer >= 1 is a UsageError, not a silent fall-back."""
    spec, env, model = untrained("reacher", "mwb")
    for compiled in (True, False):
        with pytest.raises(UsageError, match="threads"):
            make_controller(
                spec, model, seed=0, horizon=3, samples=4, threads=threads, compiled=compiled
            )
