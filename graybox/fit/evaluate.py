"""Evaluation metrics: next-state RMSE, per-mode RMSE, gate accuracy, white-box share,
identified parameters, as typed records (:class:`Metrics`).

Gate accuracy: in an NMOE (and MWB) expert i is tied to contact mode i by its white-box, so
the accuracy is that of argmax_i h_i against the labels as they are. An MBB's experts are
interchangeable, so for it the best one-to-one matching of experts to modes
(``scipy.optimize.linear_sum_assignment`` on the confusion matrix) is reported as well.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import torch
from scipy.optimize import linear_sum_assignment

from graybox.nn.expert import Expert
from graybox.nn.losses import target_scale
from graybox.nn.manifold import align_signs, state_rmse


@dataclass(frozen=True)
class ParameterEstimate:
    """The physical parameters of one white-box module.

    Attributes:
        names: entry names.
        identified: their values now.
        true: their true values (None when unknown; NaN for an entry without one).
        relative_error: |identified - true| / |true| per entry (None when unknown).
    """

    names: tuple[str, ...]
    identified: tuple[float, ...]
    true: tuple[float, ...] | None = None
    relative_error: tuple[float, ...] | None = None


@dataclass(frozen=True)
class GateMetrics:
    """What a model's top gate h does on a test set.

    Attributes:
        h_mean: mean responsibility per expert.
        accuracy: share of labelled samples where argmax h is the label (None: no labels).
        accuracy_permuted: the same under the best expert-to-mode matching (models without
            white boxes, whose experts are interchangeable); None otherwise.
        assignment: that matching, mode -> expert.
        white_box_share: per mode expert, the mean of its cooperative gate's white-box weight.
        white_box_share_per_mode: per mode, that mean over the samples labelled with it.
    """

    h_mean: tuple[float, ...]
    accuracy: float | None = None
    accuracy_permuted: float | None = None
    assignment: dict[int, int] | None = None
    white_box_share: dict[int, float] = field(default_factory=dict)
    white_box_share_per_mode: dict[int, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Metrics:
    """The test metrics of a model (see :func:`evaluate`)."""

    rmse: float
    rmse_normalized: float
    rmse_per_dim: tuple[float, ...]
    rmse_per_mode: dict[int, float] = field(default_factory=dict)
    count_per_mode: dict[int, int] = field(default_factory=dict)
    gate: GateMetrics | None = None
    parameters: dict[str, ParameterEstimate] = field(default_factory=dict)


def model_dtype(model: Expert) -> torch.dtype:
    """Return the dtype the model computes in: that of its network weights (white-box theta,
    cast on use, does not count), float64 for a pure white-box model."""
    thetas = {id(m.theta) for m in model.white_boxes().values()}
    for p in model.parameters():
        if id(p) not in thetas and p.is_floating_point():
            return p.dtype
    return torch.float64


def model_device(model: Expert) -> torch.device:
    """Return the device of the model's first parameter or buffer (the CPU if it has none)."""
    for t in (*model.parameters(), *model.buffers()):
        return t.device
    return torch.device("cpu")


@torch.no_grad()
def predict(model: Expert, x: torch.Tensor, u: torch.Tensor, batch_size: int = 4096):
    """Return model(x, u) evaluated in eval mode by chunks without gradients, shape (N, nx).

    The model's train/eval mode is restored afterwards.
    """
    was_training = model.training
    model.eval()
    dtype, device = model_dtype(model), model_device(model)
    x, u = x.to(device, dtype), u.to(device, dtype)
    try:
        return torch.cat(
            [
                model(x[i : i + batch_size], u[i : i + batch_size])
                for i in range(0, x.shape[0], batch_size)
            ]
        )
    finally:
        model.train(was_training)


def _rmse(err: torch.Tensor) -> float:
    return float(err.pow(2).mean().sqrt()) if err.numel() else float("nan")


@torch.no_grad()
def evaluate(
    model: Expert,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    mode: torch.Tensor | None = None,
    true_params: Mapping[str, float] | None = None,
) -> Metrics:
    """Return the test metrics of ``model`` on (x, u, x_next[, mode]).

    Args:
        x, u, x_next: test set, shapes (N, nx), (N, nu), (N, nx).
        mode: contact-mode labels (N,), -1 for unknown.
        true_params: true physical parameter values by name (e.g. {"mass:link1": 0.27}).

    Returns:
        Metrics: ``rmse`` is sqrt(mean over samples and dims of the squared next-state error)
        in physical units (the paper's metric; a predicted quaternion is first flipped to
        the target's sign, :func:`graybox.nn.manifold.align_signs`), ``rmse_normalized``
        the same on errors divided by dx_std; per-mode RMSEs with labels; ``gate`` for
        models with a top gate;
        ``parameters`` for every white-box module.
    """
    dtype, device = model_dtype(model), model_device(model)
    x, u, x_next = x.to(device, dtype), u.to(device, dtype), x_next.to(device, dtype)
    labels = mode.to(device).long() if mode is not None else None
    pred, blocks = predict(model, x, u), model.unit_blocks
    err = align_signs(pred, x_next, blocks) - x_next  # q ~ -q
    scale = target_scale(model)
    unit = err / scale.to(err.dtype) if scale is not None else err
    per_mode, counts = {}, {}
    if labels is not None:
        for m in sorted(int(m) for m in labels.unique() if m >= 0):
            at = labels == m
            per_mode[m], counts[m] = state_rmse(pred[at], x_next[at], blocks), int(at.sum())
    return Metrics(
        rmse=state_rmse(pred, x_next, blocks),
        rmse_normalized=_rmse(unit),
        rmse_per_dim=tuple(err.pow(2).mean(0).sqrt().tolist()),
        rmse_per_mode=per_mode,
        count_per_mode=counts,
        gate=gate_metrics(model, x, u, labels),
        parameters=_parameters(model, true_params),
    )


def gate_metrics(model: Expert, x, u, labels) -> GateMetrics | None:
    """Return the top gate's metrics, None for a model without one."""
    was_training = model.training
    model.eval()
    try:
        h = model.mode_responsibilities(x, u)
        if h is None:
            return None
        accuracy = permuted = assignment = None
        known = labels >= 0 if labels is not None else None
        if known is not None and bool(known.any()):
            pick, lab = h[known].argmax(1), labels[known]
            accuracy = float((pick == lab).double().mean())
            if not model.white_boxes():  # interchangeable experts: best matching too
                permuted, assignment = _matching(pick, lab, h.shape[1])
        shares, per_mode = {}, {}
        for i, expert in enumerate(model.experts):
            g_wb = expert.white_box_share(x, u)
            if g_wb is None:
                continue
            shares[i] = float(g_wb.mean())
            if known is not None and bool((labels == i).any()):
                per_mode[i] = float(g_wb[labels == i].mean())
        return GateMetrics(
            tuple(h.mean(0).tolist()), accuracy, permuted, assignment, shares, per_mode
        )
    finally:
        model.train(was_training)


def _matching(pick: torch.Tensor, lab: torch.Tensor, n_experts: int):
    confusion = np.zeros((int(lab.max()) + 1, n_experts))  # (modes, experts)
    np.add.at(confusion, (lab.cpu().numpy(), pick.cpu().numpy()), 1)
    rows, cols = linear_sum_assignment(-confusion)
    return (
        float(confusion[rows, cols].sum() / len(lab)),
        {int(r): int(c) for r, c in zip(rows, cols, strict=True)},
    )


def _parameters(model: Expert, true_params: Mapping[str, float] | None) -> dict:
    out = {}
    for name, wb in model.white_boxes().items():
        values = wb.physical()
        true = rel = None
        if true_params is not None:
            t = np.array([true_params.get(k, np.nan) for k in wb.param_names], dtype=float)
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = tuple((np.abs(values - t) / np.abs(t)).tolist())
            true = tuple(t.tolist())
        out[name] = ParameterEstimate(tuple(wb.param_names), tuple(values.tolist()), true, rel)
    return out
