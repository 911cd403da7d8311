"""A planning view of an NMOE: its per-mode experts evaluated together, for MPPI's many calls.

MPPI calls the model T times per control step on K rows. The NMOE module runs, per call, one
MLP, one gate and one white box per mode plus the top gate, each normalizing [x; u] again:
dozens of small torch calls whose Python overhead dominates at K = 128. :class:`FusedNMOE`
computes the same function (``y = sum_i h_i(x, u) o_i(x, u)``, ``o_i = g_i1 MLP_i + g_i2 WB_i``,
paper eqs. 1-2) with [x; u] normalized once, the mode MLPs and the mode gates as batched
matrix products over the modes (``torch.baddbmm``), and the white boxes and the top gate as
they are.

It is a snapshot for inference: weights and theta are copied when it is built (after a refit,
build it again), and it computes no gradients. Models build it themselves
(:meth:`graybox.nn.mixtures.CompetitiveMixture.planner`) from the :class:`FusionParts` their
experts report, so nothing here inspects model types.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from graybox.errors import GrayboxError
from graybox.nn.manifold import Blocks, project_units
from graybox.nn.mixing import mix


@dataclass(frozen=True)
class WhiteStep:
    """A white box's step: its op, its theta, and the bank evaluating all modes at once."""

    op: Any
    theta: torch.Tensor
    bank: Any = None


@dataclass(frozen=True)
class FusionParts:
    """What an expert offers a fused planner (None where it has no such part).

    Attributes:
        normalizer: the Normalizer its networks read [x; u] through.
        mlp: a black-box network (Linear/ELU layers) predicting the normalized step.
        gate: a cooperative gate over [black box, white box].
        white: a white-box step.
    """

    normalizer: nn.Module | None = None
    mlp: nn.Sequential | None = None
    gate: nn.Module | None = None
    white: WhiteStep | None = None

    @property
    def complete(self) -> bool:
        """Whether these are a whole cooperative mode expert: [MLP, white box] and a gate."""
        return None not in (self.normalizer, self.mlp, self.gate, self.white)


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
        modes: one complete FusionParts per mode (mlp, gate, white), sharing one normalizer.
        top: the top gate h (copied).
        nx, nu: state and input sizes.
        blocks: the state's unit-norm blocks (a floating base's quaternion), projected where
            the module projects them: each MLP's step, each mode's mixture and the sum.

    Raises:
        GrayboxError: the parts cannot be fused (use the model unfused).
    """

    def __init__(
        self, modes: Sequence[FusionParts], top: nn.Module, nx: int, nu: int, blocks: Blocks = ()
    ):
        norm = modes[0].normalizer
        if any(m.normalizer is not norm or m.gate.normalizer is not norm for m in modes):
            raise GrayboxError("cannot fuse an NMOE whose experts use different normalizers")
        self.nx, self.nu = nx, nu
        self.normalizer = copy.deepcopy(norm)
        self.mlp = _stacked_layers([m.mlp for m in modes])
        self.gates = _stacked_layers([m.gate.net for m in modes])
        features = {id(m.gate.features) for m in modes} | {id(getattr(top, "features", None))}
        if len(features) != 1 or top.normalizer is not norm:
            raise GrayboxError("cannot fuse an NMOE whose gates see different inputs")
        self.features = copy.deepcopy(modes[0].gate.features)
        self.white = [(m.white.op, m.white.theta.detach().clone()) for m in modes]
        bank = modes[0].white.bank
        self.bank = bank if all(m.white.bank is bank for m in modes) else None
        self.top = copy.deepcopy(top)  # a snapshot, like the weights above
        self.n_modes = len(modes)
        self.blocks = tuple(blocks)

    @torch.no_grad()
    def __call__(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next (B, nx) for x (B, nx), u (B, nu)."""
        flat = self.normalizer.inputs(x, u)
        z = flat.unsqueeze(0).expand(self.n_modes, -1, -1)
        black = self._unit(self.normalizer.step_from_unit(x.unsqueeze(0), _apply(self.mlp, z)))
        uu = u.to(x.dtype)
        if self.bank is not None:  # all modes in one op: (B, S, w) -> (S, B, w), S = M or 1
            out = (
                self.bank.op(x, uu, self.white[0][1].to(x.dtype))
                .reshape(x.shape[0], self.bank.n_modes, -1)
                .transpose(0, 1)
            )
        else:
            out = torch.stack([op(x, uu, theta.to(x.dtype)) for op, theta in self.white])
        white = out[..., : self.nx]
        if self.features is not None:  # the white box's own contact forces, or geometry
            raw = getattr(self.features, "raw", None)
            feats = raw(out[0]) if raw is not None else self.features(x, u)
            flat = torch.cat([flat, feats.to(flat.dtype)], -1)
        zg = flat.unsqueeze(0).expand(self.n_modes, -1, -1)
        g = torch.softmax(_apply(self.gates, zg), dim=-1)  # (M, B, 2): [black, white]
        experts = torch.stack(torch.broadcast_tensors(black, white), dim=2)  # (M, B, 2, nx)
        o = mix(g, experts, self.blocks, dim=2)  # (M, B, nx)
        h = torch.softmax(self.top.scores(flat), dim=-1)  # the top gate on the same inputs
        return mix(h.transpose(0, 1), o, self.blocks, dim=0)

    def _unit(self, x: torch.Tensor) -> torch.Tensor:
        return project_units(x, self.blocks) if self.blocks else x
