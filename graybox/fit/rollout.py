"""A multi-step (rollout) loss: the model's open-loop predictions along logged trajectories.

A one-step loss trains ``f(x_t, u_t) ~ x_{t+1}``; a planner chains the model over its horizon,
where small one-step errors compound. The rollout loss follows windows of ``horizon``
consecutive transitions of the data, feeding the model its own predictions:

    x^_0 = x_i,  x^_{k+1} = f(x^_k, u_{i+k}),
    L_roll = mean over windows and k = 1..horizon-1 of || (x^_{k+1} - x_{i+k+1}) / ((k+1) s) ||^2

with ``s`` the model's one-step error scale (its ``dx_std``, as the one-step loss): the k-step
error is counted in units of k+1 one-step deviations, so late steps, whose errors grow with k,
do not swamp the early ones. Step k = 0 is the one-step loss itself and is not repeated.

Windows are found from the data alone: transitions i and i+1 are consecutive when
``x_next[i] == x[i+1]`` exactly (what a logged trajectory or an MBRL buffer is; independently
sampled transitions form no window, and the loss is then 0).
"""

from __future__ import annotations

import torch

from graybox.data.chain import linked
from graybox.nn.expert import Expert
from graybox.nn.losses import target_scale


def window_starts(
    x: torch.Tensor, x_next: torch.Tensor, horizon: int, allowed: torch.Tensor | None = None
) -> torch.Tensor:
    """Return the start indices i of every window of ``horizon`` consecutive transitions.

    Args:
        x, x_next: (N, nx) transitions in data order.
        horizon: transitions per window (>= 2).
        allowed: boolean (N,) mask; a window must lie wholly inside it (e.g. the training
            split). None: every transition.
    """
    n = x.shape[0]
    if horizon < 2 or n < horizon:
        return torch.zeros(0, dtype=torch.long, device=x.device)
    chain = linked(x, x_next)  # (N-1,): i -> i+1 consecutive
    ok = torch.ones(n, dtype=torch.bool, device=x.device) if allowed is None else allowed.clone()
    valid = ok[: n - horizon + 1].clone()
    for k in range(1, horizon):
        valid &= chain[k - 1 : n - horizon + k] & ok[k : n - horizon + 1 + k]
    return torch.nonzero(valid).flatten()


def rollout_loss(
    model: Expert,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    starts: torch.Tensor,
    horizon: int,
) -> torch.Tensor:
    """Return L_roll (see the module docstring) over the windows beginning at ``starts``."""
    scale = target_scale(model)
    scale = torch.ones_like(x[0]) if scale is None else scale
    state = x[starts]
    total = x.new_zeros(())
    for k in range(horizon):
        state = model(state, u[starts + k])
        if k > 0:
            err = (state - x_next[starts + k]) / ((k + 1) * scale)
            total = total + err.pow(2).sum(-1).mean()
    return total / (horizon - 1)
