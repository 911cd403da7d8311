"""The one mixing rule of every gated mixture: ``y = sum_k w_k f_k``, unit blocks projected.

:class:`graybox.nn.mixtures.Mixture` (cooperative and competitive, paper eqs. 1-2) and the
fused planner :class:`graybox.nn.fused.FusedNMOE` both mix through :func:`mix`, so the
planner cannot drift from the module it snapshots.
"""

from __future__ import annotations

import torch

from graybox.nn.manifold import Blocks, project_units


def mix(weights: torch.Tensor, outputs: torch.Tensor, blocks: Blocks, dim: int) -> torch.Tensor:
    """Return ``sum_k weights_k outputs_k`` over the experts' axis ``dim`` of ``outputs``,
    each unit block (a floating base's quaternion) divided by its norm afterwards.

    Args:
        weights: the responsibilities, ``outputs``' shape without its last axis (e.g. (B, K)).
        outputs: the experts' predictions, e.g. (B, K, nx).
        blocks: the state's unit-norm blocks (``Expert.unit_blocks``).
        dim: the experts' axis of ``outputs``.
    """
    mixed = (weights.unsqueeze(-1).to(outputs.dtype) * outputs).sum(dim=dim)
    return project_units(mixed, blocks)
