"""A planning view of an NMOE: its per-mode experts evaluated together, for MPPI's many calls.

MPPI calls the model T times per control step on K rows. The NMOE module runs, per call, one
MLP, one gate and one white box per mode plus the top gate, each normalizing [x; u] again:
dozens of small torch calls whose Python overhead dominates at K = 128. :class:`FusedNMOE`
computes the same function (``y = sum_i h_i(x, u) o_i(x, u)``, ``o_i = g_i1 MLP_i + g_i2 WB_i``,
paper eqs. 1-2) with [x; u] normalized once, the mode MLPs and the mode gates as batched
matrix products over the modes (``torch.baddbmm``), and the white boxes and the top gate as
they are.

It is a snapshot for inference: weights and theta are copied when it is built (after a refit,
build it again), and it computes no gradients.
"""

from __future__ import annotations

import copy

import torch
from torch import nn

from graybox.errors import GrayboxError
from graybox.nn import CompetitiveMixture, CooperativeMixture, Expert, WhiteBoxExpert
from graybox.nn.mlp import MLPExpert


def _stacked_layers(nets: list[nn.Sequential]) -> list[tuple[torch.Tensor, torch.Tensor, bool]]:
    """Return [(W (M, in, out), b (M, 1, out), elu after?)] of M same-shaped Linear/ELU stacks."""
    kinds = {tuple(type(m).__name__ for m in net) for net in nets}
    if len(kinds) != 1 or not set(next(iter(kinds))) <= {"Linear", "ELU"}:
        raise GrayboxError(f"cannot fuse networks made of {sorted(kinds)}")
    layers = []
    for i, module in enumerate(nets[0]):
        if not isinstance(module, nn.Linear):
            if module.alpha != 1.0:
                raise GrayboxError("cannot fuse an ELU with alpha != 1")
            continue
        if len({net[i].weight.shape for net in nets}) != 1:
            raise GrayboxError("cannot fuse networks of different widths")
        w = torch.stack([net[i].weight.detach().transpose(0, 1) for net in nets]).clone()
        b = torch.stack([net[i].bias.detach() for net in nets]).unsqueeze(1).clone()
        elu = i + 1 < len(nets[0]) and isinstance(nets[0][i + 1], nn.ELU)
        layers.append((w, b, elu))
    return layers


def _apply(layers, z: torch.Tensor) -> torch.Tensor:
    for w, b, elu in layers:
        z = torch.baddbmm(b, z, w)
        if elu:
            z = torch.nn.functional.elu(z)
    return z


class FusedNMOE:
    """``model(x, u)`` of an NMOE, faster at inference (see the module docstring).

    Args:
        model: a CompetitiveMixture of CooperativeMixture([MLPExpert, WhiteBoxExpert]) whose
            MLPs and gates share one Normalizer (what ``graybox.nn.builders.nmoe`` builds).

    Raises:
        GrayboxError: ``model`` has another structure (use it unfused).
    """

    def __init__(self, model: Expert):
        if not isinstance(model, CompetitiveMixture) or not all(
                isinstance(e, CooperativeMixture) and len(e.experts) == 2
                and isinstance(e.experts[0], MLPExpert)
                and isinstance(e.experts[1], WhiteBoxExpert) for e in model.experts):
            raise GrayboxError(f"not an NMOE: {type(model).__name__}")
        modes = list(model.experts)
        norm = modes[0].experts[0].normalizer
        if any(m.experts[0].normalizer is not norm or m.gate.normalizer is not norm
               for m in modes):
            raise GrayboxError("cannot fuse an NMOE whose experts use different normalizers")
        self.nx, self.nu = model.nx, model.nu
        self.normalizer = copy.deepcopy(norm)
        self.mlp = _stacked_layers([m.experts[0].mlp for m in modes])
        self.gates = _stacked_layers([m.gate.net for m in modes])
        self.white = [(m.experts[1].op, m.experts[1].theta.detach().clone()) for m in modes]
        bank = getattr(modes[0].experts[1], "bank", None)
        shared = all(getattr(m.experts[1], "bank", None) is bank for m in modes)
        self.bank = bank if shared else None
        self.top = copy.deepcopy(model.gate)  # a snapshot, like the weights above
        self.n_modes = len(modes)

    @torch.no_grad()
    def __call__(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next (B, nx) for x (B, nx), u (B, nu)."""
        z = self.normalizer.inputs(x, u).unsqueeze(0).expand(self.n_modes, -1, -1)
        black = self.normalizer.step_from_unit(x.unsqueeze(0), _apply(self.mlp, z))
        g = torch.softmax(_apply(self.gates, z), dim=-1)  # (M, B, 2): [black, white]
        uu = u.to(x.dtype)
        if self.bank is not None:  # all modes in one op: (B, M, nx) -> (M, B, nx)
            white = self.bank.op(x, uu, self.white[0][1].to(x.dtype)).reshape(
                x.shape[0], self.n_modes, -1).transpose(0, 1)
        else:
            white = torch.stack([op(x, uu, theta.to(x.dtype)) for op, theta in self.white])
        o = g[..., :1] * black + g[..., 1:] * white
        h = self.top(x, u).transpose(0, 1).unsqueeze(-1).to(o.dtype)  # (M, B, 1)
        return (h * o).sum(0)
