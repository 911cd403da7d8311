"""Training objectives, separate from the networks: competitive loss, MSE, gate supervision.

The models' ``loss`` methods (:meth:`graybox.nn.expert.Expert.loss`) call these functions.
They see a model only through the two small protocols below (what it predicts, what its
experts and gate say), so this module imports no model class: the models depend on their
objectives, not the other way round.

Errors are measured in normalised units: each state dimension's error is divided by the
standard deviation of its one-step change dx (the model's Normalizer), so that positions and
velocities weigh alike. ``||.||^2`` is the squared norm over the nx dimensions (summed, as in
the paper, not averaged); losses are averaged over the batch.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Protocol

import torch
import torch.nn.functional as F
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.normalizer import Normalizer


class Predictor(Protocol):
    """A model as the objectives see it: ``model(x, u) -> x_next`` and its modules."""

    def __call__(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor: ...

    def modules(self) -> Iterator[nn.Module]: ...


class Mixture(Predictor, Protocol):
    """A competitive mixture as its loss sees it: its experts' outputs and its gate."""

    def expert_outputs(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor: ...

    def responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor: ...


def target_scale(model: Predictor) -> torch.Tensor | None:
    """Return dx_std of the model's (first) Normalizer, shape (nx,), or None if it has none."""
    for module in model.modules():
        if isinstance(module, Normalizer):
            return module.dx_std
    return None


def _unit_error(pred: torch.Tensor, x_next: torch.Tensor, scale: torch.Tensor | None):
    err = x_next - pred
    return err if scale is None else err / scale.to(err.dtype)


def mse_loss(
    model: Predictor,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    scale: torch.Tensor | None = None,
) -> torch.Tensor:
    """Return mean_b ||(y_b - f(x_b, u_b)) / scale||^2 (the BB objective; cooperative too).

    Args:
        scale: per-dimension divisor, shape (nx,); defaults to :func:`target_scale`.
    """
    scale = target_scale(model) if scale is None else scale
    return _unit_error(model(x, u), x_next, scale).pow(2).sum(-1).mean()


def competitive_loss(
    model: Mixture,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    scale: torch.Tensor | None = None,
    h: torch.Tensor | None = None,
) -> torch.Tensor:
    """Return mean_b (1/M) sum_i h_i(x_b) ||(y_b - o_i(x_b)) / scale||^2 (paper's loss).

    Each o_i is the i-th expert's whole prediction (the cooperative sum inside it for an NMOE).

    Args:
        scale: per-dimension divisor, shape (nx,); defaults to :func:`target_scale`.
        h: precomputed responsibilities (B, M); computed by the model if None.
    """
    scale = target_scale(model) if scale is None else scale
    outputs = model.expert_outputs(x, u)  # (B, M, nx)
    h = model.responsibilities(x, u) if h is None else h
    per_expert = _unit_error(outputs, x_next.unsqueeze(1), scale).pow(2).sum(-1)  # (B, M)
    return (h.to(per_expert.dtype) * per_expert).sum(-1).mean() / outputs.shape[1]


def gate_label_loss(h: torch.Tensor, mode: torch.Tensor) -> torch.Tensor:
    """Return the cross-entropy of responsibilities h (B, M) against labels over mode >= 0.

    Samples labelled -1 (unknown mode) are ignored; 0 if none is labelled.
    """
    if mode.shape != h.shape[:1]:
        raise ShapeError("gate_label_loss: mode", f"({h.shape[0]},)", str(tuple(mode.shape)))
    known = mode >= 0
    if not bool(known.any()):
        return h.new_zeros(())
    log_h = h[known].clamp_min(torch.finfo(h.dtype).tiny).log()
    return F.nll_loss(log_h, mode[known].long())
