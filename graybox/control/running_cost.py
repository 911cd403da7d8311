"""MPPI's running cost of a planned state: minus the task reward, plus graybox's speed and
fall terms (:func:`running_cost`), shared by the torch loop (:mod:`graybox.control.mppi`) and
the compiled rollout (:mod:`graybox.control.compiled.cost`)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch

from graybox.envs.rewards import Reward
from graybox.envs.system_env import Limit, velocity_span
from graybox.sim.floating import base_up
from graybox.spec.schema import SystemSpec

SPEED_PENALTY = 10.0  # cost per step of a velocity at twice its bound (see running_cost)
NONFINITE_COST = 1e3  # cost per step of a non-finite planned state (a blown-up rollout)
FALL_COST = 1.0  # cost per step of a planned state the environment ends as fallen (see below)


def speed_limits(spec: SystemSpec, state_names) -> np.ndarray:
    """Return the planning speed bound per velocity coordinate: ``spec.mppi.speed_bound`` times
    the largest magnitude of the joint's sampling velocity range (inf where it has none)."""
    span = velocity_span(spec, state_names)
    return np.where(span > 0, spec.mppi.speed_bound * span, np.inf)


def running_cost(
    reward: Reward,
    v_max: np.ndarray | None = None,
    fall: tuple[Limit, Limit, Limit] = (None, None, None),
) -> Callable[[torch.Tensor, torch.Tensor], torch.Tensor]:
    """Return MPPI's running cost of a planned state ``x`` (the state after the step).

    The cost is ``-reward(x) + SPEED_PENALTY · Σ_j relu(|v_j| / v_max_j - 1)²`` over the
    velocity coordinates ``v = x[-len(v_max):]``, plus :data:`FALL_COST` for each fallen
    condition the state meets (``fall = ((i, h), (j, p), (k, t))``: ``x[i] < h``,
    ``|x[j]| > p``, a floating base's tilt beyond t, i.e. ``1 - 2 (x[k]² + x[k+1]²) < cos t``;
    the environment's termination; see :func:`graybox.envs.system_env.fall_limits`). A finite
    state's cost is capped at half :data:`NONFINITE_COST`, what a non-finite state costs, so
    that a blown-up rollout is always the worst.

    Both extra terms are graybox's, not the paper's. The speed term: a learned model is only
    trusted near its data, and without it MPPI exploited model errors at speeds far outside it
    (the Reacher planned 32 rad/s against data of ±5 rad/s, and its return collapsed to 0). The
    fall term: the paper's Hopper reward is 0 both standing still and fallen, so MPPI, even on
    the truth, lunged forward for a few steps of reward and fell.
    """
    v_max = np.zeros(0) if v_max is None else np.asarray(v_max, dtype=float)
    nv = len(v_max)
    # 1 / v_max, 0 where unbounded (relu(0 - 1) = 0); cached per dtype and device
    inverse = np.where(np.isfinite(v_max), 1.0 / np.where(np.isfinite(v_max), v_max, 1.0), 0.0)
    cache: dict = {}
    height, pitch, tilted = fall
    up_min = None if tilted is None else float(np.cos(tilted[1]))

    def cost(x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        # in-place ops on a fresh tensor: this runs K x T times per control step
        c = reward.torch(x, u).neg_()
        if height is not None:
            c.add_(x[..., height[0]] < height[1], alpha=FALL_COST)
        if pitch is not None:
            c.add_(x[..., pitch[0]].abs() > pitch[1], alpha=FALL_COST)
        if tilted is not None:
            c.add_(base_up(x, tilted[0]) < up_min, alpha=FALL_COST)
        if nv:
            key = (x.dtype, x.device)
            if key not in cache:
                cache[key] = torch.as_tensor(inverse, dtype=x.dtype, device=x.device)
            excess = (x[..., -nv:].abs() * cache[key]).sub_(1.0).clamp_(min=0.0)
            c.add_(excess.square_().sum(-1), alpha=SPEED_PENALTY)
        # x's sum is NaN or inf for a non-finite state: 0 * it makes the cost NaN there, and
        # NaN becomes NONFINITE_COST after the cap that keeps every finite cost below it
        c.add_(x.sum(-1), alpha=0.0).clamp_(max=0.5 * NONFINITE_COST)
        return c.nan_to_num_(nan=NONFINITE_COST)

    return cost
