"""MPPI's rollout of a network-only model too large for the lane code, with torch.compile.

BB's 256 x 256 layers on the Hopper are a 220k-instruction step: the lane code
(:mod:`~graybox.control.compiled.lanes`) compiled it for a minute and ran it no faster than
torch's matrix products. Such a model keeps torch's loop over T, but each step, the model and
the running cost together, is one ``torch.compile`` graph: inductor fuses the elementwise work
(normalization, ELU, the cost's terms) around the matrix products and replaces about 30 eager
operations per step by one call. The costs are the torch loop's to rounding (the same matrix
products, summed over T in the same order); docs/realtime.md has the timings.

Only models without a white box or compiled gate features take this path (their steps are
C calls, which ``torch.compile`` cannot enter). Where inductor cannot compile (no C++
compiler), the first call logs one warning line and the rollout runs the same step eagerly.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import torch

from graybox.nn.expert import Expert
from graybox.nn.features import ContactForceFeatures, GeometricFeatures
from graybox.nn.white_box import WhiteBoxExpert

log = logging.getLogger("graybox.control")

Step = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


def network_only(module: Expert) -> bool:
    """Whether every part of ``module``'s step is torch (BB, MBB): no white box, and no gate
    features computed by a compiled geometry op."""
    compiled = (WhiteBoxExpert, GeometricFeatures, ContactForceFeatures)
    return not any(isinstance(m, compiled) for m in module.modules())


class InductorRollout:
    """``rollout(x0, u) -> cost (K,)``: the summed running cost of K rollouts, each step one
    compiled graph.

    Args:
        dynamics: the model's planning step ``(x, u) -> x_next`` (its ``planner()``).
        cost: MPPI's running cost ``(x_next, u) -> c``
            (:func:`graybox.control.running_cost.running_cost`).
    """

    def __init__(self, dynamics: Step, cost: Step):
        def step(s: torch.Tensor, u: torch.Tensor):
            s = dynamics(s, u)
            return s, cost(s, u).reshape(-1)

        self._eager = step
        self._step = torch.compile(step, dynamic=False)

    def __call__(self, x0: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the summed cost (K,) of the rollouts from x0 (nx,) under u (K, T, nu)."""
        K, T, _ = u.shape
        s = x0.view(1, -1).expand(K, -1)
        total = torch.zeros(K, dtype=x0.dtype, device=x0.device)
        with torch.no_grad():
            for t in range(T):
                s, c = self._call(s, u[:, t])
                total = total + c  # pytorch_mppi's order: step by step
        return total

    def _call(self, s: torch.Tensor, u: torch.Tensor):
        if self._step is self._eager:
            return self._eager(s, u)
        try:
            return self._step(s, u)
        except Exception as err:  # inductor's failures have no common type (compiler, C++)
            reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
            log.warning("MPPI plans without torch.compile: it failed (%s)", reason)
            self._step = self._eager
            return self._eager(s, u)
