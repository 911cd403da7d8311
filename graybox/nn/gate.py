"""The gating network: responsibilities of K experts for each (x, u)."""

from __future__ import annotations

import torch
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.normalizer import Normalizer


class Gate(nn.Module):
    """Softmax gate over K experts, the paper's FC(16, softmax).

    We read the paper's FC(16, softmax) as a hidden layer of 16 units followed by a softmax
    over the K experts: ``softmax(Linear(16, K)(elu(Linear(n_in, 16)(z))))`` with z the
    normalised [x; u]. (A single 16-unit softmax layer cannot output K != 16 weights, and the
    paper's eq. 1, softmax(W x), is the hidden-free special case, ``hidden=0`` here.)
    The output row h(x) is a probability vector: h_k(x) >= 0, sum_k h_k(x) = 1, read as the
    responsibility of expert k for the sample. With K = 1 it is exactly 1.

    Args:
        n_in: input size, nx + nu.
        n_experts: K.
        hidden: hidden width; 0 for a linear softmax gate.
        normalizer: statistics to normalise [x; u] with (identity if None; shared).
        prior: initial responsibilities (K,), positive, summing to 1: the output layer starts
            with bias log(prior) and weights scaled by 0.1, so h(x) ~ prior everywhere at first.
        features: a module ``x -> (B, n_out)`` whose outputs the gate sees beside [x; u] (the
            contact geometry, ``graybox.nn.features``); ``n_in`` counts [x; u] only. Shared
            with the other gates of a model, not copied.
    """

    def __init__(
        self,
        n_in: int,
        n_experts: int,
        hidden: int = 16,
        normalizer: Normalizer | None = None,
        prior=None,
        features: nn.Module | None = None,
    ):
        super().__init__()
        if normalizer is not None and normalizer.nx + normalizer.nu != n_in:
            raise ShapeError(
                "Gate: normalizer nx + nu", str(n_in), str(normalizer.nx + normalizer.nu)
            )
        self.n_in, self.n_experts = n_in, n_experts
        self.normalizer = normalizer
        self.features = features
        width = n_in + (features.n_out if features is not None else 0)
        if hidden:
            self.net = nn.Sequential(
                nn.Linear(width, hidden), nn.ELU(), nn.Linear(hidden, n_experts)
            )
        else:
            self.net = nn.Sequential(nn.Linear(width, n_experts))
        if prior is not None:
            prior = torch.as_tensor(prior, dtype=torch.float32)
            if prior.shape != (n_experts,) or bool((prior <= 0).any()):
                raise ShapeError("Gate: prior", f"({n_experts},) positive", str(list(prior)))
            out = self.net[-1]
            with torch.no_grad():
                out.weight.mul_(0.1)
                out.bias.copy_(torch.log(prior / prior.sum()))

    def logits(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the pre-softmax scores, shape (B, K)."""
        z = self.normalizer.inputs(x, u) if self.normalizer is not None else torch.cat([x, u], -1)
        if z.shape[-1] != self.n_in:
            raise ShapeError("Gate: [x; u] width", str(self.n_in), str(z.shape[-1]))
        return self.scores(self.inputs(z, x, u))

    def scores(self, inputs: torch.Tensor) -> torch.Tensor:
        """Return the pre-softmax scores (B, K) of the network's inputs [z; features]."""
        return self.net(inputs)

    def inputs(self, z: torch.Tensor, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the network's input: the normalized [x; u] ``z`` and the features."""
        if self.features is None:
            return z
        return torch.cat([z, self.features(x, u).to(z.dtype)], -1)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the responsibilities, shape (B, K), rows summing to 1."""
        return torch.softmax(self.logits(x, u), dim=-1)
