"""graybox's force residual as CasADi: a network's generalized force, integrated by the white
box (``ForceResidual``, ``ForceWhiteBox``, ``GeneralizedForce``)."""

from __future__ import annotations

import casadi as cs

from graybox.export.context import ExportContext, constant
from graybox.export.experts import normalized_inputs
from graybox.export.registry import export, exporter
from graybox.nn.force import ForceResidual, ForceWhiteBox, GeneralizedForce


@exporter(GeneralizedForce)
def generalized_force(module: GeneralizedForce, ctx: ExportContext, x, u):
    """Return u_ext = [u; gain * F(x, u)], F = force_scale * MLP(normalized [x; u]), built
    once per (x, u): every mode's white box gets the same u_ext, so their shared step is one
    evaluation."""

    def build():
        if float(module.gain) == 0.0:
            return cs.vertcat(u, cs.DM.zeros(module.nv))
        force = export(module.mlp, ctx, normalized_inputs(module.normalizer, x, u))
        return cs.vertcat(u, float(module.gain) * constant(module.force_scale) * force)

    return ctx.shared(module, build, x, u)


@exporter(ForceWhiteBox)
def force_white_box(module: ForceWhiteBox, ctx: ExportContext, x, u):
    """Return the mode's white box at u_ext = [u; gain * F(x, u)]."""
    return export(module.white, ctx, x, export(module.force, ctx, x, u))


@exporter(ForceResidual)
def force_residual(module: ForceResidual, ctx: ExportContext, x, u):
    """Return the inner mixture of the modes' force-driven white boxes (F built once)."""
    return export(module.inner, ctx, x, u)
