"""Mixtures of experts, each itself an Expert: cooperative (paper eq. 1), competitive (eq. 2).

Both compute the same prediction ``sum_k w_k(x, u) f_k(x, u)``; they differ in how they are
trained (``graybox.nn.losses``): a cooperative mixture is fitted on the mixed output, so its
experts correct each other's residuals; a competitive one on the responsibility-weighted
errors of each expert, so each expert produces the whole output for its share of the data.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from graybox.errors import GrayboxError
from graybox.nn.expert import Expert
from graybox.nn.gate import Gate


class Mixture(Expert):
    """Abstract gated mixture of experts sharing (nx, nu).

    Args:
        experts: the K experts (any Expert, mixtures included).
        gate: a Gate with K outputs over the same [x; u].
    """

    def __init__(self, experts: Sequence[Expert], gate: Gate):
        super().__init__()
        if not experts:
            raise GrayboxError(f"{type(self).__name__} needs at least one expert")
        sizes = {(e.nx, e.nu) for e in experts}
        if len(sizes) != 1:
            raise GrayboxError(f"{type(self).__name__}: experts disagree on (nx, nu): {sizes}")
        if gate.n_experts != len(experts):
            raise GrayboxError(f"{type(self).__name__}: gate has {gate.n_experts} outputs for "
                               f"{len(experts)} experts")
        (self.nx, self.nu), = sizes
        self.experts = nn.ModuleList(experts)
        self.gate = gate

    def expert_outputs(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return every expert's prediction, shape (B, K, nx)."""
        return torch.stack([e(x, u) for e in self.experts], dim=1)

    def responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the gate's weights, shape (B, K), rows summing to 1."""
        return self.gate(x, u)

    def mix(self, x: torch.Tensor, u: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Return (expert outputs (B, K, nx), responsibilities (B, K))."""
        self.check_inputs(x, u)
        return self.expert_outputs(x, u), self.responsibilities(x, u)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return sum_k w_k f_k, shape (B, nx)."""
        outputs, weights = self.mix(x, u)
        return (weights.unsqueeze(-1).to(outputs.dtype) * outputs).sum(dim=1)


class CooperativeMixture(Mixture):
    """o(x) = sum_j g_j(x) f_j(x) (paper eq. 1), trained on o's error.

    In an NMOE the experts are [black-box MLP, white-box] in that order: g_1 is the
    black-box share, g_2 the white-box share.
    """


class CompetitiveMixture(Mixture):
    """y = sum_i h_i(x) o_i(x) (paper eq. 2), trained with the competitive loss.

    Each o_i is tied to one contact mode (through its white-box); with one mode, h == 1.
    """
