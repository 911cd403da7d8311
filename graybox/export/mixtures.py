"""graybox's mixtures as CasADi, ``(x, u) -> x_next``: sum_k w_k(x, u) f_k(x, u), the unit
blocks projected (cooperative and competitive mixtures predict alike; they differ only in
training)."""

from __future__ import annotations

import casadi as cs

from graybox.export import ops
from graybox.export.context import ExportContext
from graybox.export.registry import export, exporter
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture


def weights(module, ctx: ExportContext, x, u):
    """Return the mixture's responsibilities: its gate's, or, with its residual switched off
    (``residual_on()`` False: the fall-back to the white boxes), equal weights on the white
    boxes alone."""
    residual_on = getattr(module, "residual_on", None)
    if residual_on is None or residual_on():
        return export(module.gate, ctx, x, u)
    white = [1.0 if e.is_white_box() else 0.0 for e in module.experts]
    return cs.DM(white) / max(sum(white), 1.0)


@exporter(CooperativeMixture, CompetitiveMixture)
def mixture(module, ctx: ExportContext, x, u):
    """Return the weighted sum of the experts' predictions, unit blocks projected."""
    outputs = [export(e, ctx, x, u) for e in module.experts]
    return ops.project_units(ops.mix(weights(module, ctx, x, u), outputs), module.unit_blocks)
