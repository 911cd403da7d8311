"""graybox's experts as CasADi, ``(x, u) -> x_next``: the MLP and the white box.

The MLP's Normalizer statistics and weights, and the white box's identified theta, become
numeric constants of the exported function.
"""

from __future__ import annotations

import casadi as cs

from graybox.export import ops
from graybox.export.context import ExportContext, constant
from graybox.export.registry import NoCasadiForm, export, exporter
from graybox.nn.mlp import MLPExpert
from graybox.nn.normalizer import Normalizer
from graybox.nn.white_box import WhiteBoxExpert


def normalized_inputs(norm: Normalizer, x, u):
    """Return [(x - x_mean) / x_std; (u - u_mean) / u_std] (``Normalizer.inputs``)."""
    return cs.vertcat(
        (x - constant(norm.x_mean)) / constant(norm.x_std),
        (u - constant(norm.u_mean)) / constant(norm.u_std),
    )


def step_from_unit(norm: Normalizer, x, unit_dx):
    """Return x + dx_std * unit_dx + dx_mean (``Normalizer.step_from_unit``)."""
    return x + constant(norm.dx_std) * unit_dx + constant(norm.dx_mean)


@exporter(MLPExpert)
def mlp_expert(module: MLPExpert, ctx: ExportContext, x, u):
    """Return the normalized step of the perceptron, unit blocks projected."""
    unit_dx = export(module.mlp, ctx, normalized_inputs(module.normalizer, x, u))
    return ops.project_units(step_from_unit(module.normalizer, x, unit_dx), module.unit_blocks)


def step_function(op, module, ctx: ExportContext) -> cs.Function:
    """Return the casadi Function a torch op of graybox.torchop evaluates."""
    fn = getattr(op, "fn", None)
    if not isinstance(fn, cs.Function):
        raise NoCasadiForm(
            type(module), ctx.where(module), f"its op {type(op).__name__} holds no casadi Function"
        )
    return fn


@exporter(WhiteBoxExpert)
def white_box_expert(module: WhiteBoxExpert, ctx: ExportContext, x, u):
    """Return the step at the identified theta: its mode's rows of the bank's merged step
    when it shares one (as in torch), else its own step; extra outputs (contact forces)
    left out."""
    nx = module.nx
    if module.bank is not None:
        bank = module.bank
        out = ctx.call(step_function(bank.op, module, ctx), x, u, module.theta)
        start = module.index * bank.width
        return out[start : start + nx]
    return ctx.call(step_function(module.op, module, ctx), x, u, module.theta)[:nx]
