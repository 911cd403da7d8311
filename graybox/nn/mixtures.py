"""Mixtures of experts, each itself an Expert: cooperative (paper eq. 1), competitive (eq. 2).

Both compute the same prediction ``sum_k w_k(x, u) f_k(x, u)``; they differ in how they are
trained, which is their :meth:`~graybox.nn.expert.Expert.loss`: a cooperative mixture is
fitted on the mixed output (the default objective), so its experts correct each other's
residuals; a competitive one on the responsibility-weighted errors of each expert, so each
expert produces the whole output for its share of the data. :class:`Mixture` is abstract;
the two mixtures are final.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from graybox.errors import GrayboxError
from graybox.nn.expert import Dynamics, Expert
from graybox.nn.fused import FusedNMOE, FusionParts
from graybox.nn.gate import Gate
from graybox.nn.losses import competitive_loss, gate_label_loss
from graybox.nn.mixing import mix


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
            raise GrayboxError(
                f"{type(self).__name__}: gate has {gate.n_experts} outputs for "
                f"{len(experts)} experts"
            )
        ((self.nx, self.nu),) = sizes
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
        """Return sum_k w_k f_k, shape (B, nx) (unit blocks projected back to unit norm)."""
        outputs, weights = self.mix(x, u)
        return mix(weights, outputs, self.unit_blocks, dim=1)


class CooperativeMixture(Mixture):
    """o(x) = sum_j g_j(x) f_j(x) (paper eq. 1), trained on o's error (the default objective).

    In an NMOE the experts are [black-box MLP, white-box] in that order: g_1 is the
    black-box share, g_2 the white-box share. :meth:`set_residual` (False) pins g to the
    white boxes, the fall-back when validation says the network does not help; the switch
    is the buffer ``gain`` (1: g as trained, 0: the white boxes alone), saved with the model.
    """

    def __init__(self, experts: Sequence[Expert], gate: Gate):
        super().__init__(experts, gate)
        self.register_buffer("gain", torch.ones((), dtype=torch.float64))

    def _load_from_state_dict(self, state_dict, prefix, *args, **kwargs):
        state_dict.setdefault(prefix + "gain", torch.ones((), dtype=torch.float64))  # old runs
        super()._load_from_state_dict(state_dict, prefix, *args, **kwargs)

    def responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return g (B, K); with the residual off, all weight on the white boxes."""
        g = self.gate(x, u)
        if self.residual_on():
            return g
        white = torch.tensor([e.is_white_box() for e in self.experts], dtype=g.dtype)
        return (white / white.sum().clamp_min(1)).to(g.device).expand_as(g)

    def set_residual(self, on: bool) -> None:
        """Let g mix the experts as trained (True) or pin it to the white boxes (False)."""
        self.gain.fill_(1.0 if on else 0.0)

    def residual_on(self) -> bool:
        """Return whether the black-box experts take part."""
        return float(self.gain) != 0.0

    def fusion_parts(self) -> FusionParts | None:
        """Return [MLP, white box] and the gate's network for a fused planner, else None."""
        if len(self.experts) != 2 or not self.residual_on():
            return None
        black, white = (e.fusion_parts() for e in self.experts)
        if black is None or white is None or black.mlp is None or white.white is None:
            return None
        return FusionParts(
            normalizer=black.normalizer, mlp=black.mlp, gate=self.gate, white=white.white
        )

    def white_box_share(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor | None:
        """Return the summed responsibility of the white-box experts (B,), None if it has none."""
        idx = [j for j, e in enumerate(self.experts) if e.is_white_box()]
        return self.responsibilities(x, u)[:, idx].sum(1) if idx else None


class CompetitiveMixture(Mixture):
    """y = sum_i h_i(x) o_i(x) (paper eq. 2), trained with the competitive loss.

    Each o_i is tied to one contact mode (through its white-box); with one mode, h == 1.
    """

    def mode_responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return h (B, M): expert i is contact mode i's."""
        return self.responsibilities(x, u)

    def loss(self, x, u, x_next, mode=None, label_weight=0.0, scale=None) -> torch.Tensor:
        """Return the paper's competitive loss, plus ``label_weight`` times the cross-entropy
        of h against the contact labels (off by default, as in the paper)."""
        h = self.responsibilities(x, u)
        value = competitive_loss(self, x, u, x_next, scale, h=h)
        if label_weight > 0 and mode is not None:
            value = value + label_weight * gate_label_loss(h, mode)
        return value

    def planner(self) -> Dynamics:
        """Return a :class:`~graybox.nn.fused.FusedNMOE` snapshot when every expert is a
        cooperative [MLP, white box] mixture over one shared Normalizer (an NMOE); otherwise
        the module itself (the default)."""
        parts = [e.fusion_parts() for e in self.experts]
        if all(p is not None and p.complete for p in parts):
            try:
                fused = FusedNMOE(parts, self.gate, self.nx, self.nu, self.unit_blocks)
            except GrayboxError:  # e.g. experts over different normalizers
                return super().planner()
            self.eval()
            return fused
        return super().planner()
