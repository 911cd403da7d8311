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


def piece_ids(x: torch.Tensor, x_next: torch.Tensor) -> torch.Tensor:
    """Return each transition's unbroken piece of trajectory (N,): 0 for the first, one more
    after every break of the chain."""
    breaks = (~linked(x, x_next)).long().cpu()
    return torch.cat([torch.zeros(min(x.shape[0], 1), dtype=torch.long), breaks.cumsum(0)])


def window_ids(x: torch.Tensor, x_next: torch.Tensor, window: int = WINDOW) -> torch.Tensor:
    """Return each transition's window number (N,): windows of ``window`` consecutive linked
    transitions, counted from each piece's start, a new one at every break of the chain."""
    piece = piece_ids(x, x_next)
    if piece.numel() == 0:
        return piece
    new_piece = torch.cat([torch.ones(1, dtype=torch.bool), piece[1:] != piece[:-1]])
    idx = torch.arange(piece.numel())
    local = (idx - idx[new_piece][piece]) // window  # the window within its piece
    new_window = new_piece.clone()
    new_window[1:] |= local[1:] != local[:-1]
    return new_window.long().cumsum(0) - 1
