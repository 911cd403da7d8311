"""A graybox model's whole MPPI rollout in one compiled call, and the MPPI that uses it.

:class:`CompiledRollout` exports the model (:func:`graybox.export.to_casadi`), joins it with
the running cost (:func:`~graybox.control.compiled.cost.planning_step`) and compiles the K x T
loop over that step (:mod:`~graybox.control.compiled.lanes`): one C call per control step
returns every sample's summed cost. :class:`RolloutMPPI` is ``pytorch_mppi.MPPI`` with that
one call in place of its Python loop over T; sampling, weights and the update are MPPI's own.
"""

from __future__ import annotations

import logging

import casadi as cs
import numpy as np
import torch
from pytorch_mppi import MPPI

from graybox.control.compiled import lanes
from graybox.control.compiled.cost import planning_step
from graybox.control.compiled.inductor import InductorRollout, network_only
from graybox.control.compiled.library import RolloutLibrary
from graybox.control.running_cost import running_cost
from graybox.envs.rewards import Reward
from graybox.errors import CompilerError
from graybox.export import NoCasadiForm, to_casadi
from graybox.nn.expert import Expert

log = logging.getLogger("graybox.control")

# Larger steps plan with the torch loop. Measured on the Hopper (one core): BB's 256 x 256
# layers are 220k SX instructions, which gcc compiled for 60 s of CPU and which ran no faster
# than torch's batched matrix products (378 ms against 383-396 ms per command). With the
# coupled constraint solver the NMOE's step is 72k instructions on the Hopper and 148k on the
# HalfCheetah, whose lane code (31 s to compile, once) took 227 ms per command against the
# torch loop's 942 ms (benchmarks/mppi.py, docs/realtime.md): the limit sits between them.
MAX_INSTRUCTIONS = 200_000


class CompiledRollout:
    """``rollout(x0, u) -> cost (K,)``: each sample's summed running cost, compiled.

    Args:
        model: the graybox model (every part with a CasADi form).
        reward, v_max, fall: the running cost's terms
            (:func:`graybox.control.running_cost.running_cost`).
        step: the model's exported step, if already at hand (:func:`graybox.export.to_casadi`).
        threads: threads that share the K samples of one rollout (the same costs, bit for bit,
            for every count; None: graybox's setting;
            :class:`~graybox.control.compiled.library.RolloutLibrary`).

    Raises:
        NoCasadiForm: a part of the model has no CasADi form.
        NoLaneForm: the step holds an operation the lane code cannot write.
        CompilerError: no C compiler, or compiling failed.
    """

    def __init__(
        self,
        model: Expert,
        reward: Reward,
        v_max: np.ndarray,
        fall,
        step: cs.Function = None,
        threads: int | None = None,
    ):
        model.eval()
        step = to_casadi(model, "sx") if step is None else step
        self.plan: cs.Function = planning_step(step, reward, v_max, fall)
        source, self.constants = lanes.generate(self.plan)
        self.library = RolloutLibrary(source, self.plan.size1_in(0), self.plan.size1_in(1), threads)

    def __call__(self, x0: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the summed cost (K,) of the rollouts from x0 (nx,) under u (K, T, nu)."""
        return self.library.costs(x0, u, self.constants).to(x0.device)


class RolloutMPPI(MPPI):
    """``pytorch_mppi.MPPI`` whose rollout costs come from one call of ``rollout``.

    Only the K x T loop of :meth:`MPPI._compute_rollout_costs` is replaced, and only where
    pytorch_mppi's own loop would compute exactly ``sum_t running_cost(F(x_t, u_t))`` from one
    start state (one rollout per sample, no terminal cost, no specific action sampler); other
    settings run pytorch_mppi's loop. Everything else is MPPI's.

    Args:
        *args, **kwargs: pytorch_mppi.MPPI's.
        rollout: ``(x0 (nx,), u (K, T, nu)) -> cost (K,)`` in physical inputs, or None (the
            Python loop).
    """

    def __init__(self, *args, rollout=None, **kwargs):
        super().__init__(*args, **kwargs)
        self.rollout = rollout

    def _compute_rollout_costs(self, perturbed_actions):
        simple = self.M == 1 and self.terminal_state_cost is None
        simple = simple and self.specific_action_sampler is None and self.state.ndim == 1
        if self.rollout is None or not simple:
            return super()._compute_rollout_costs(perturbed_actions)
        return self.rollout(self.state, self.u_scale * perturbed_actions), None, None


def rollout_of(
    dynamics, reward: Reward, v_max: np.ndarray, fall, threads: int | None = None
) -> CompiledRollout | InductorRollout | None:
    """Return the compiled rollout of a graybox model (an Expert or a FittedModel), or None.

    A model whose step exceeds :data:`MAX_INSTRUCTIONS` gets an
    :class:`~graybox.control.compiled.inductor.InductorRollout` if it holds no white box (BB,
    MBB), and None otherwise (an info line either way). None for dynamics that are no graybox
    model (the MuJoCo truth, a user's callable), and, after a one-line
    notice (a warning) on the ``graybox.control`` logger, for a model without a compiled form
    (a part without a CasADi form, no C compiler): MPPI then plans with its torch loop.
    ``threads``: :class:`CompiledRollout`'s.
    """
    from graybox.sysid.load import FittedModel

    module = dynamics.module if isinstance(dynamics, FittedModel) else dynamics
    if not isinstance(module, Expert):
        return None
    try:
        step = to_casadi(module, "sx")
        if step.n_instructions() > MAX_INSTRUCTIONS:
            fused = network_only(module)
            log.info(
                "MPPI plans %s with the torch loop%s: its step has %d instructions (compiled "
                "up to %d)",
                type(module).__name__,
                ", each step one torch.compile graph" if fused else "",
                step.n_instructions(),
                MAX_INSTRUCTIONS,
            )
            if fused:
                return InductorRollout(module.planner(), running_cost(reward, v_max, fall))
            return None
        return CompiledRollout(module, reward, v_max, fall, step, threads)
    except (NoCasadiForm, lanes.NoLaneForm, CompilerError) as err:
        reason = str(err).splitlines()[0]
        log.warning(
            "MPPI plans %s with the torch loop: no compiled rollout (%s)",
            type(module).__name__,
            reason,
        )
        return None
