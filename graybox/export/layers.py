"""Torch layers as CasADi: ``nn.Sequential``, ``nn.Linear`` and the activations, ``(z) -> z``."""

from __future__ import annotations

import casadi as cs
from torch import nn

from graybox.export import ops
from graybox.export.context import ExportContext, constant
from graybox.export.registry import NoCasadiForm, export, exporter


@exporter(nn.Sequential)
def sequential(module: nn.Sequential, ctx: ExportContext, z):
    """Return the layers applied in order."""
    for layer in module:
        z = export(layer, ctx, z)
    return z


@exporter(nn.Linear)
def linear(module: nn.Linear, ctx: ExportContext, z):
    """Return W z + b."""
    out = cs.mtimes(constant(module.weight), z)
    return out + constant(module.bias) if module.bias is not None else out


@exporter(nn.Identity)
def identity(module: nn.Identity, ctx: ExportContext, z):
    """Return z."""
    return z


@exporter(nn.ELU)
def elu(module: nn.ELU, ctx: ExportContext, z):
    """Return elu(z) with the module's alpha."""
    return ops.elu(z, float(module.alpha))


@exporter(nn.Tanh)
def tanh(module: nn.Tanh, ctx: ExportContext, z):
    """Return tanh(z)."""
    return cs.tanh(z)


@exporter(nn.Sigmoid)
def sigmoid(module: nn.Sigmoid, ctx: ExportContext, z):
    """Return 1 / (1 + exp(-z))."""
    return 1 / (1 + cs.exp(-z))


@exporter(nn.ReLU)
def relu(module: nn.ReLU, ctx: ExportContext, z):
    """Return max(z, 0)."""
    return cs.fmax(z, 0)


@exporter(nn.Softplus)
def softplus(module: nn.Softplus, ctx: ExportContext, z):
    """Return log(1 + exp(beta z)) / beta, linear above the module's threshold (as torch)."""
    beta, threshold = float(module.beta), float(module.threshold)
    if beta <= 0:
        raise NoCasadiForm(type(module), ctx.where(module), f"beta {beta} is not positive")
    smooth = (cs.fmax(beta * z, 0) + cs.log1p(cs.exp(-cs.fabs(beta * z)))) / beta
    return cs.if_else(beta * z > threshold, z, smooth)
