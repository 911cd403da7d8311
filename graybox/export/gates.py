"""graybox's gates and their features as CasADi, ``(x, u) -> weights`` and
``(x, u) -> features``: the softmax Gate, the factorized ContactGate, the white box's contact
forces and the contact frames' geometry."""

from __future__ import annotations

import casadi as cs

from graybox.export import ops
from graybox.export.context import ExportContext, constant
from graybox.export.experts import normalized_inputs, step_function
from graybox.export.registry import export, exporter
from graybox.nn.contact_gate import ContactGate
from graybox.nn.features import SCALE, ContactForceFeatures, GeometricFeatures
from graybox.nn.gate import Gate
from graybox.nn.step_bank import StepBank


@exporter(Gate)
def gate(module: Gate, ctx: ExportContext, x, u):
    """Return softmax(net([normalized x; u; features]))."""
    norm = module.normalizer
    z = normalized_inputs(norm, x, u) if norm is not None else cs.vertcat(x, u)
    if module.features is not None:
        z = cs.vertcat(z, export(module.features, ctx, x, u))
    return ops.softmax(export(module.net, ctx, z))


@exporter(ContactGate)
def contact_gate(module: ContactGate, ctx: ExportContext, x, u):
    """Return softmax over the modes of sum_c log p_c (in the mode) or log(1 - p_c) (not),
    p_c = sigmoid(w_c f_c + b_c)."""
    f = export(module.features, ctx, x, u)[: module.n_frames]
    logit = constant(module.weight) * f + constant(module.bias)
    mask = constant(module.mask)
    scores = cs.mtimes(mask, ops.log_sigmoid(logit)) + cs.mtimes(1 - mask, ops.log_sigmoid(-logit))
    return ops.softmax(scores)


@exporter(GeometricFeatures)
def geometric_features(module: GeometricFeatures, ctx: ExportContext, x, u=None):
    """Return tanh([phi; phi + dt vn] / SCALE) from the geometry at the white box's theta."""
    g = ctx.call(step_function(module._op.op, module, ctx), x, module._theta[0])
    phi, vn = g[: module.n_frames], g[module.n_frames : 2 * module.n_frames]
    return cs.tanh(cs.vertcat(phi, phi + module.dt * vn) / SCALE)


@exporter(ContactForceFeatures)
def contact_force_features(module: ContactForceFeatures, ctx: ExportContext, x, u):
    """Return tanh(F / F0) of the contact forces the (first mode's) step reports after
    x_next."""
    source = module._bank.op
    op = source.op if isinstance(source, StepBank) else source
    out = ctx.call(step_function(op, module, ctx), x, u, module._theta[0])
    return cs.tanh(out[module.nx : module.nx + module.n_frames] / module.scale)
