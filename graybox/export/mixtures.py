"""graybox's mixtures as CasADi, ``(x, u) -> x_next``: sum_k w_k(x, u) f_k(x, u), the unit
blocks projected (cooperative and competitive mixtures predict alike; they differ only in
training)."""

from __future__ import annotations

from graybox.export import ops
from graybox.export.context import ExportContext
from graybox.export.registry import export, exporter
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture


@exporter(CooperativeMixture, CompetitiveMixture)
def mixture(module, ctx: ExportContext, x, u):
    """Return the gate-weighted sum of the experts' predictions, unit blocks projected."""
    outputs = [export(e, ctx, x, u) for e in module.experts]
    weights = export(module.gate, ctx, x, u)
    return ops.project_units(ops.mix(weights, outputs), module.unit_blocks)
