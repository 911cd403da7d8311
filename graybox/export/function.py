"""A fitted model as one ``casadi.Function`` ``(x, u) -> x_next``, and its check against the
torch model it came from."""

from __future__ import annotations

import re

import casadi as cs
import numpy as np
import torch

# the exporters register themselves on import
from graybox.export import experts, force, gates, layers, mixtures, residuals  # noqa: F401
from graybox.export.context import ExportContext, Symbolic
from graybox.export.registry import export
from graybox.nn.expert import Expert


def to_casadi(model: Expert, symbolic: Symbolic = "sx", name: str = "gray_box") -> cs.Function:
    """Return ``name(x, u) -> x_next``: ``model``'s forward pass on one sample in CasADi.

    Everything the torch model computes is in it: the white boxes' steps at their identified
    theta, the networks, gates, features, normalization and the unit-block projection, with
    the fitted values as constants. Its derivatives are CasADi's (``jacobian``, ``forward``,
    ``reverse``), so an NLP solver can use it as it is.

    Args:
        model: a graybox model (an Expert whose parts all have exporters).
        symbolic: "sx" or "mx" (see :class:`~graybox.export.context.ExportContext`).
        name: the Function's name (made a valid identifier).

    Raises:
        NoCasadiForm: a part of ``model`` has no exporter (the error names its class and path).
    """
    ctx = ExportContext(model, symbolic)
    x, u = ctx.sym("x", model.nx), ctx.sym("u", model.nu)
    x_next = export(model, ctx, x, u)
    return cs.Function(identifier(name), [x, u], [x_next], ["x", "u"], ["x_next"])


def identifier(text: str) -> str:
    """Return ``text`` as a valid casadi Function name (letters, digits, underscores)."""
    out = re.sub(r"\W", "_", text)
    return out if out[:1].isalpha() else f"f_{out}"


def evaluate(fn: cs.Function, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Return ``fn`` at every row of x (N, nx) and u (N, nu): x_next, shape (N, nx)."""
    x, u = np.atleast_2d(np.asarray(x, dtype=float)), np.atleast_2d(np.asarray(u, dtype=float))
    if len(x) == 0:
        return np.zeros((0, fn.size1_out(0)))
    return np.array(fn.map(len(x))(x.T, u.T)).T


def max_deviation(fn: cs.Function, model: Expert, x: np.ndarray, u: np.ndarray) -> float:
    """Return max |fn(x, u) - model(x, u)| over the rows of x (N, nx), u (N, nu), in float64."""
    with torch.no_grad():
        ref = model(
            torch.as_tensor(x, dtype=torch.float64), torch.as_tensor(u, dtype=torch.float64)
        )
    out = evaluate(fn, x, u)
    return float(np.max(np.abs(out - ref.numpy()))) if len(out) else 0.0
