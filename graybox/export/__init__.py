"""Fitted models as CasADi: ``to_casadi(model) -> casadi.Function (x, u) -> x_next``.

Data path: registry (one exporter per torch module class, dispatched on the exact class) ->
layers (Linear, activations) -> experts (MLP, white box) -> gates (softmax, contact gate,
features) -> mixtures -> function (the whole model, its check against torch) -> run (a sysid
run folder to a file, the I/O edge). A new module type is one :func:`exporter` function.
"""

from graybox.export.context import SYMBOLICS, ExportContext, Symbolic
from graybox.export.function import evaluate, max_deviation, to_casadi
from graybox.export.registry import NoCasadiForm, export, exporter, registered_names, unregister
from graybox.export.run import TOLERANCE, ExportMismatch, ExportReport, export_run

__all__ = [
    "SYMBOLICS",
    "TOLERANCE",
    "ExportContext",
    "ExportMismatch",
    "ExportReport",
    "NoCasadiForm",
    "Symbolic",
    "evaluate",
    "export",
    "export_run",
    "exporter",
    "max_deviation",
    "registered_names",
    "to_casadi",
    "unregister",
]
