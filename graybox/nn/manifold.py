"""States on a manifold: unit-norm blocks of q (a free-flyer's or a spherical joint's
quaternion, a continuous joint's (cos, sin)), kept unit and compared without their sign.

A floating base's configuration is Pinocchio's [position; quaternion (x, y, z, w)]. The white
box integrates it on the manifold (``pinocchio.integrate``), so its quaternion stays unit. The
networks predict a state change additively (``x + dx_std * MLP + dx_mean``) and the mixtures
average their experts' states; both would leave the unit sphere. graybox therefore projects
every model's prediction back: each unit block is divided by its norm (:func:`project_units`),
for MLPs, mixtures and the fused planner alike. A quaternion q and -q are the same rotation,
so test errors are taken after flipping each predicted quaternion to the target's hemisphere
(:func:`align_signs`): the RMSE neither rewards nor punishes the sign.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
import torch.nn.functional as F

Blocks = tuple[tuple[int, int], ...]  # (start, length) of each unit block in the state


def project_units(x: torch.Tensor, blocks: Sequence[tuple[int, int]]) -> torch.Tensor:
    """Return ``x`` with each unit block divided by its norm (autograd-safe; no copy if none)."""
    if not blocks:
        return x
    parts, last = [], 0
    for start, n in blocks:
        parts += [x[..., last:start], F.normalize(x[..., start : start + n], dim=-1, eps=1e-12)]
        last = start + n
    parts.append(x[..., last:])
    return torch.cat(parts, dim=-1)


def align_signs(
    pred: torch.Tensor, target: torch.Tensor, blocks: Sequence[tuple[int, int]]
) -> torch.Tensor:
    """Return ``pred`` with each quaternion block (length 4) negated where it points away from
    the target's (q and -q are one rotation)."""
    quats = [(s, n) for s, n in blocks if n == 4]
    if not quats:
        return pred
    pred = pred.clone()
    for start, n in quats:
        seg = pred[..., start : start + n]
        flip = (seg * target[..., start : start + n]).sum(-1, keepdim=True) < 0
        pred[..., start : start + n] = torch.where(flip, -seg, seg)
    return pred


def state_rmse(
    pred: torch.Tensor, target: torch.Tensor, blocks: Sequence[tuple[int, int]] = ()
) -> float:
    """Return sqrt(mean squared next-state error) over samples and dims, each predicted
    quaternion first flipped to the target's sign (:func:`align_signs`); NaN if empty.

    The one RMSE of graybox: test metrics, validation (epoch selection) and MBRL's model
    error all use it, so a floating base is scored the same way everywhere.

    Args:
        pred, target: states, shape (N, nx) (any leading shape works).
        blocks: the state's unit blocks, (start, length) each.
    """
    if pred.numel() == 0:
        return float("nan")
    return float(state_errors(pred, target, blocks).mean().sqrt())


def state_errors(
    pred: torch.Tensor, target: torch.Tensor, blocks: Sequence[tuple[int, int]] = ()
) -> torch.Tensor:
    """Return each sample's mean squared next-state error over its dims, shape (N,), the
    quaternions sign-aligned (:func:`state_rmse` is the root of their mean)."""
    err = align_signs(pred, target.to(pred.dtype), blocks) - target.to(pred.dtype)
    return err.pow(2).mean(-1)


def set_unit_blocks(model: torch.nn.Module, blocks: Sequence[tuple[int, int]]) -> None:
    """Give ``model`` and every module inside it that projects its output the state's unit
    blocks (modules with a ``unit_blocks`` attribute)."""
    for module in model.modules():
        if hasattr(module, "unit_blocks"):
            module.unit_blocks = tuple(tuple(b) for b in blocks)
