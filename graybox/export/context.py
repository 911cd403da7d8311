"""What every exporter receives: the symbol type, numeric constants, names of the model's
parts for error messages, and one evaluation per white-box step."""

from __future__ import annotations

import casadi as cs
import numpy as np
import torch

from graybox.errors import GrayboxError, UsageError
from graybox.vocabulary import Symbolic, choices

SYMBOLICS: tuple[str, ...] = choices(Symbolic)


def check_symbolic(symbolic: str) -> str:
    """Return ``symbolic`` if it is one of :data:`SYMBOLICS`, else raise a UsageError."""
    if symbolic not in SYMBOLICS:
        raise UsageError(f"unknown symbolic type {symbolic!r}; choose from {', '.join(SYMBOLICS)}")
    return symbolic


def constant(value: torch.Tensor | np.ndarray | float) -> cs.DM:
    """Return a tensor's values as a float64 casadi.DM (a vector becomes a column)."""
    if isinstance(value, torch.Tensor):
        value = value.detach().cpu().to(torch.float64).numpy()
    array = np.array(value, dtype=float)
    if array.ndim > 2:
        raise GrayboxError(f"cannot write a {array.ndim}-d tensor as a CasADi constant")
    return cs.DM(array.reshape(-1, 1) if array.ndim == 1 else array)


class ExportContext:
    """The state of one export of ``root`` (see :func:`graybox.export.to_casadi`).

    Args:
        root: the model being exported (its module names label errors).
        symbolic: "sx" (scalar expressions: inlined, fastest to evaluate for small networks)
            or "mx" (matrix expressions: one node per layer, calls to the white-box steps).
    """

    def __init__(self, root: torch.nn.Module, symbolic: Symbolic = "sx"):
        self.symbolic = check_symbolic(symbolic)
        self.sym = cs.SX.sym if symbolic == "sx" else cs.MX.sym
        self._names = {id(m): name or "model" for name, m in root.named_modules()}
        self._steps: dict[tuple, tuple] = {}
        self._shared: dict[tuple, tuple] = {}

    def where(self, module) -> str:
        """Return ``module``'s path in the model ("model" for the root, "?" if not in it)."""
        return self._names.get(id(module), f"? ({type(module).__name__} outside the model)")

    def call(self, fn: cs.Function, *args):
        """Return ``fn``'s first output at ``args`` (symbols, or tensors baked in as
        constants), evaluated once per distinct arguments.

        A white-box step shared by several experts, gates and features (one robot) is one
        evaluation in the exported function, as the StepBank makes it one in torch. Symbolic
        arguments are held with the result, so their ids cannot be reused while cached.
        """
        key = (id(fn), *(_key(a) for a in args))
        if key not in self._steps:
            values = [constant(a) if isinstance(a, torch.Tensor) else a for a in args]
            self._steps[key] = (fn.call(values)[0], fn, args)
        return self._steps[key][0]

    def shared(self, module, build, *args):
        """Return ``build()``, built once per ``module`` and symbolic ``args``: a part that
        several experts share (one network's output fed to every mode's white box)."""
        key = (id(module), *(id(a) for a in args))
        if key not in self._shared:
            self._shared[key] = (build(), module, args)
        return self._shared[key][0]


def _key(arg) -> tuple:
    if isinstance(arg, torch.Tensor):
        return ("tensor", tuple(arg.shape), tuple(constant(arg).nonzeros()))
    return ("symbol", id(arg))
