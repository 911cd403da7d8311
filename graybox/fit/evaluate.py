"""Evaluation metrics: next-state RMSE, per-mode RMSE, gate accuracy, white-box share,
identified parameters.

Gate accuracy: in an NMOE (and MWB) expert i is tied to contact mode i by its white-box, so
the accuracy is that of argmax_i h_i against the labels as they are. An MBB's experts are
interchangeable, so for it the best one-to-one matching of experts to modes
(``scipy.optimize.linear_sum_assignment`` on the confusion matrix) is reported as well.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch
from scipy.optimize import linear_sum_assignment

from graybox.nn.expert import Expert
from graybox.nn.losses import target_scale
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture
from graybox.nn.white_box import WhiteBoxExpert


def model_dtype(model: Expert) -> torch.dtype:
    """Return the dtype the model computes in: that of its network weights (white-box theta,
    cast on use, does not count), float64 for a pure white-box model."""
    thetas = {id(m.theta) for m in model.modules() if isinstance(m, WhiteBoxExpert)}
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
        with torch.no_grad():
            return torch.cat([model(x[i:i + batch_size], u[i:i + batch_size])
                              for i in range(0, x.shape[0], batch_size)])
    finally:
        model.train(was_training)


def _rmse(err: torch.Tensor) -> float:
    return float(err.pow(2).mean().sqrt()) if err.numel() else float("nan")


@torch.no_grad()
@torch.no_grad()
def evaluate(model: Expert, x: torch.Tensor, u: torch.Tensor, x_next: torch.Tensor,
             mode: torch.Tensor | None = None,
             true_params: Mapping[str, float] | None = None) -> dict:
    """Return the test metrics of ``model`` on (x, u, x_next[, mode]).

    Args:
        x, u, x_next: test set, shapes (N, nx), (N, nu), (N, nx).
        mode: contact-mode labels (N,), -1 for unknown.
        true_params: true physical parameter values by name (e.g. {"mass:link1": 0.27}).

    Returns:
        A dict with
        - "rmse": sqrt(mean over samples and dims of the squared next-state error), physical
          units (the paper's metric); "rmse_normalized": the same on errors divided by dx_std;
          "rmse_per_dim": list (nx,).
        - "rmse_per_mode": {mode index: RMSE}, "count_per_mode": {mode index: samples}.
        - for a CompetitiveMixture: "gate_accuracy" (argmax h == label), and for experts
          without a white-box "gate_accuracy_permuted" with "gate_assignment" (expert of each
          mode under the best matching); "h_mean": mean h per expert.
        - for cooperative experts holding a white-box (NMOE): "white_box_share": {i: mean over
          all samples of the white-box weight g^(i)}, "white_box_share_per_mode": {m: mean of
          g^(m) over the samples labelled m}.
        - "parameters": {module path: {"names", "identified", "true", "relative_error"}} for
          every WhiteBoxExpert ("true"/"relative_error" entries are None when not given).
    """
    dtype, device = model_dtype(model), model_device(model)
    x, u, x_next = x.to(device, dtype), u.to(device, dtype), x_next.to(device, dtype)
    mode = mode.to(device) if mode is not None else None
    pred = predict(model, x, u)
    err = pred - x_next
    scale = target_scale(model)
    unit = err / scale.to(err.dtype) if scale is not None else err
    out: dict = {"rmse": _rmse(err), "rmse_normalized": _rmse(unit),
                 "rmse_per_dim": err.pow(2).mean(0).sqrt().tolist()}
    labels = mode.long() if mode is not None else None
    if labels is not None:
        modes = sorted(int(m) for m in labels.unique() if m >= 0)
        out["rmse_per_mode"] = {m: _rmse(err[labels == m]) for m in modes}
        out["count_per_mode"] = {m: int((labels == m).sum()) for m in modes}
    if isinstance(model, CompetitiveMixture):
        out.update(_gate_metrics(model, x, u, labels))
    out["parameters"] = _parameters(model, true_params)
    return out


def _gate_metrics(model: CompetitiveMixture, x, u, labels) -> dict:
    h = model.responsibilities(x, u)
    out: dict = {"h_mean": h.mean(0).tolist()}
    known = labels >= 0 if labels is not None else None
    if known is not None and bool(known.any()):
        pick, lab = h[known].argmax(1), labels[known]
        out["gate_accuracy"] = float((pick == lab).double().mean())
        tied = any(isinstance(m, WhiteBoxExpert) for m in model.modules())
        if not tied:
            confusion = np.zeros((int(lab.max()) + 1, h.shape[1]))  # (modes, experts)
            np.add.at(confusion, (lab.cpu().numpy(), pick.cpu().numpy()), 1)
            rows, cols = linear_sum_assignment(-confusion)
            out["gate_accuracy_permuted"] = float(confusion[rows, cols].sum() / len(lab))
            out["gate_assignment"] = {int(r): int(c) for r, c in zip(rows, cols, strict=True)}
    shares, per_mode = {}, {}
    for i, expert in enumerate(model.experts):
        if not isinstance(expert, CooperativeMixture):
            continue
        wb = [j for j, e in enumerate(expert.experts) if isinstance(e, WhiteBoxExpert)]
        if not wb:
            continue
        g_wb = expert.responsibilities(x, u)[:, wb].sum(1)
        shares[i] = float(g_wb.mean())
        if known is not None and bool((labels == i).any()):
            per_mode[i] = float(g_wb[labels == i].mean())
    if shares:
        out["white_box_share"] = shares
        out["white_box_share_per_mode"] = per_mode
    return out


def _parameters(model: Expert, true_params: Mapping[str, float] | None) -> dict:
    out = {}
    for name, wb in model.named_modules():
        if not isinstance(wb, WhiteBoxExpert):
            continue
        values = wb.physical()
        entry = {"names": list(wb.param_names), "identified": values.tolist(), "true": None,
                 "relative_error": None}
        if true_params is not None:
            true = np.array([true_params.get(k, np.nan) for k in wb.param_names], dtype=float)
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.abs(values - true) / np.abs(true)
            entry["true"], entry["relative_error"] = true.tolist(), rel.tolist()
        out[name or "white_box"] = entry
    return out
