"""A top gate that reads the contact mode off the white box: one contact probability per frame,
the modes' weights their products.

With a compliant white box every mode's expert has the same physics, so the competitive loss
alone gives h no reason to follow the contact modes. The white box does know them: its step
reports each frame's normal force (:class:`~graybox.nn.features.ContactForceFeatures`,
``f_c = tanh(F_c / F0)`` in [0, 1)). :class:`ContactGate` turns them into contact
probabilities ``p_c = sigmoid(w_c f_c + b_c)`` and gives mode m the weight

    h_m ∝ prod_{c in m} p_c  prod_{c not in m} (1 - p_c),

normalized over the spec's modes: a factorized gate, whose size grows with the frames, not
with the modes (2^n of them for n frames). ``w`` and ``b`` start at ``w = SHARPNESS``,
``b = -SHARPNESS / 2`` (a force feature of 0 gives p = 0.2 %, of 1 gives p = 99.8 %) and are
trained with the rest of the model.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from graybox.errors import ShapeError

SHARPNESS = 12.0


class ContactGate(nn.Module):
    """Factorized top gate over contact modes (see the module docstring).

    Args:
        n_in: nx + nu (the normalized [x; u], which this gate does not read).
        modes: each mode's contact frames, as indices into the features' frames.
        features: the per-frame contact features ``(x, u) -> (B, n_frames)`` in [0, 1).
        normalizer: the model's Normalizer (shared; kept for the model's bookkeeping).
    """

    def __init__(
        self,
        n_in: int,
        modes: Sequence[Sequence[int]],
        features: nn.Module,
        normalizer: nn.Module | None = None,
    ):
        super().__init__()
        n = features.n_out
        if any(i < 0 or i >= n for m in modes for i in m):
            raise ShapeError("ContactGate: mode frame indices", f"in [0, {n})", str(modes))
        self.n_in, self.n_experts, self.n_frames = n_in, len(modes), n
        self.normalizer, self.features = normalizer, features
        mask = torch.zeros(len(modes), n, dtype=torch.float64)
        for k, m in enumerate(modes):
            mask[k, list(m)] = 1.0
        self.register_buffer("mask", mask)
        self.weight = nn.Parameter(torch.full((n,), SHARPNESS, dtype=torch.float64))
        self.bias = nn.Parameter(torch.full((n,), -SHARPNESS / 2, dtype=torch.float64))

    def scores(self, inputs: torch.Tensor) -> torch.Tensor:
        """Return the log-weights (B, K) from the gate inputs [z; features] (B, n_in + n)."""
        f = inputs[..., self.n_in : self.n_in + self.n_frames]
        logit = f * self.weight.to(f.dtype) + self.bias.to(f.dtype)
        log_p, log_q = nn.functional.logsigmoid(logit), nn.functional.logsigmoid(-logit)
        mask = self.mask.to(f.dtype)
        return log_p @ mask.T + log_q @ (1 - mask).T

    def logits(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the log-weights (B, K)."""
        return self.scores(
            torch.cat([x.new_zeros(x.shape[0], self.n_in), self.features(x, u).to(x.dtype)], -1)
        )

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the responsibilities (B, K), rows summing to 1."""
        return torch.softmax(self.logits(x, u), dim=-1)
