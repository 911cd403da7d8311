"""The chain of a trajectory: which transitions follow one another, and windows along it.

Transitions i and i+1 are linked when x_next[i] == x[i+1] exactly, as in a log or an MBRL
buffer; independently drawn samples are not. Data count as trajectories when at least
:data:`TRAJECTORY_SHARE` of their rows are linked. Every test of "trajectory" in graybox
(the validation and test splits, the error bars, the rollout metrics, ``--n-train``) uses
these.
"""

from __future__ import annotations

import torch

WINDOW = 32  # transitions per window of a trajectory (validation windows, --n-train's draw)
TRAJECTORY_SHARE = 0.5  # data count as trajectories when this share of rows is linked


def linked(x: torch.Tensor, x_next: torch.Tensor) -> torch.Tensor:
    """Return whether transition i+1 starts where transition i ends, boolean (N-1,): the
    chain of a trajectory, broken between episodes (every test of "trajectory" uses it)."""
    return torch.all(x_next[:-1] == x[1:], dim=-1)


def linked_share(x: torch.Tensor, x_next: torch.Tensor) -> float:
    """Return the share of transitions i whose successor i+1 starts where i ends."""
    if x.shape[0] < 2:
        return 0.0
    return float(linked(x, x_next).double().mean())


def window_ids(x: torch.Tensor, x_next: torch.Tensor, window: int = WINDOW) -> torch.Tensor:
    """Return each transition's window number (N,): windows of ``window`` consecutive linked
    transitions, a new one at every break of the chain."""
    n = x.shape[0]
    chain = linked(x, x_next).cpu()
    ids = torch.zeros(n, dtype=torch.long)
    current, length = 0, 1
    for i in range(1, n):
        if not bool(chain[i - 1]) or length >= window:
            current, length = current + 1, 0
        ids[i] = current
        length += 1
    return ids
