"""Open-loop (multi-step) error along logged trajectories: the error a planner feels.

From every logged state ``x_i`` that starts ``h`` consecutive transitions (found as the
rollout loss finds them, :func:`graybox.fit.rollout.window_starts`: ``x_next[i] == x[i+1]``),
the model is fed its own predictions and the logged inputs for ``h`` steps,

    x^_0 = x_i,  x^_{k+1} = f(x^_k, u_{i+k}),

and ``rollout_rmse[h]`` is the RMSE of ``x^_h`` against ``x_{i+h}`` over all such starts
(:func:`graybox.nn.manifold.state_rmse`: quaternions sign-aligned), NaN when no episode has
``h`` transitions. ``h = 1`` is the one-step test RMSE.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import torch

from graybox.fit.evaluate import predict
from graybox.fit.rollout import window_starts
from graybox.nn.expert import Expert
from graybox.nn.manifold import state_rmse

ROLLOUT_HORIZONS = (1, 10, 50)  # steps; report.json's rollout_rmse keys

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
