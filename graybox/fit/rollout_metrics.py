"""Open-loop (multi-step) error along logged trajectories: the error a planner feels.

From every logged state ``x_i`` that starts ``h`` consecutive transitions (found as the
rollout loss finds them, :func:`graybox.fit.rollout.window_starts`: ``x_next[i] == x[i+1]``),
the model is fed its own predictions and the logged inputs for ``h`` steps,

    x^_0 = x_i,  x^_{k+1} = f(x^_k, u_{i+k}),

and ``rollout_rmse[h]`` is the RMSE of ``x^_h`` against ``x_{i+h}`` over all such starts
(:func:`graybox.nn.manifold.state_rmse`: quaternions sign-aligned), NaN when no episode has
``h`` transitions. ``h = 1`` is the one-step test RMSE.

:func:`episode_rollout` is the same open loop along one whole episode (the first of the
log), for the run folder's heldout_trajectory.png.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import torch

from graybox.data.chain import linked
from graybox.fit.evaluate import predict
from graybox.fit.rollout import window_starts
from graybox.nn.expert import Expert
from graybox.nn.manifold import state_rmse

ROLLOUT_HORIZONS = (1, 10, 50)  # steps; report.json's rollout_rmse keys
EPISODE_STEPS = 200  # at most this many steps of the held-out episode are rolled out

Step = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


@torch.no_grad()
def rollout_rmse(
    step: Step,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    horizons: Sequence[int] = ROLLOUT_HORIZONS,
    blocks: Sequence[tuple[int, int]] = (),
) -> dict[int, float]:
    """Return the open-loop RMSE after each horizon (see the module docstring).

    Args:
        step: the model, ``step(x (B, nx), u (B, nu)) -> x_next (B, nx)``.
        x, u, x_next: transitions in log order, shapes (N, nx), (N, nu), (N, nx).
        horizons: steps (>= 1).
        blocks: the state's unit blocks (start, length) (a floating base's quaternion).
    """
    out = {}
    for h in horizons:
        if h < 1:
            raise ValueError(f"a rollout horizon must be >= 1, got {h}")
        starts = torch.arange(x.shape[0]) if h == 1 else window_starts(x, x_next, h)
        if starts.numel() == 0:
            out[int(h)] = float("nan")
            continue
        state = x[starts]
        for k in range(h):
            state = step(state, u[starts + k]).to(x.dtype)
        out[int(h)] = state_rmse(state, x_next[starts + h - 1], blocks)
    return out


def model_rollout_rmse(
    model: Expert,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    horizons: Sequence[int] = ROLLOUT_HORIZONS,
) -> dict[int, float]:
    """Return :func:`rollout_rmse` of a graybox model (evaluated as ``evaluate.predict``)."""
    return rollout_rmse(
        lambda s, a: predict(model, s, a), x, u, x_next, horizons, model.unit_blocks
    )


def first_episode(x: torch.Tensor, x_next: torch.Tensor, max_steps: int) -> tuple[int, int]:
    """Return (start, T): the first run of T >= 2 consecutive transitions (``x_next[i] ==
    x[i+1]``), T capped at ``max_steps``; (0, 0) when there is none (independent samples)."""
    if x.shape[0] < 2 or max_steps < 2:
        return 0, 0
    chain = linked(x, x_next).cpu().numpy()  # (N-1,): i -> i+1
    if not chain.any():
        return 0, 0
    start = int(np.argmax(chain))
    breaks = np.flatnonzero(~chain[start:])
    run = int(breaks[0]) if breaks.size else chain.size - start  # links from start on
    return start, min(run + 1, max_steps)


@torch.no_grad()
def episode_rollout(
    step: Step,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    max_steps: int = EPISODE_STEPS,
) -> tuple[np.ndarray, np.ndarray] | None:
    """Return (logged, predicted), each (T+1, nx), along the first logged episode.

    ``logged`` are the episode's states x_0 .. x_T; ``predicted`` starts at x_0 and follows
    x^_{k+1} = f(x^_k, u_k) on the logged inputs (the open loop of :func:`rollout_rmse`).

    Args:
        step: the model, ``step(x (B, nx), u (B, nu)) -> x_next (B, nx)``.
        x, u, x_next: transitions in log order, shapes (N, nx), (N, nu), (N, nx).
        max_steps: at most this many transitions T (the episode may be shorter).

    Returns:
        None when no two consecutive transitions are linked (independent samples).
    """
    start, steps = first_episode(x, x_next, max_steps)
    if steps == 0:
        return None
    logged = torch.cat([x[start : start + steps], x_next[start + steps - 1 : start + steps]])
    states = [x[start : start + 1]]
    for k in range(steps):
        nxt = step(states[-1], u[start + k : start + k + 1])
        states.append(nxt.to(device=x.device, dtype=x.dtype))
    return logged.cpu().numpy(), torch.cat(states).cpu().numpy()


def model_episode_rollout(
    model: Expert,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    max_steps: int = EPISODE_STEPS,
) -> tuple[np.ndarray, np.ndarray] | None:
    """Return :func:`episode_rollout` of a graybox model (evaluated as ``evaluate.predict``)."""
    return episode_rollout(lambda s, a: predict(model, s, a), x, u, x_next, max_steps)
