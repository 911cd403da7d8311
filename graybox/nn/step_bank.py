"""All contact modes' white-box steps in one op, so that their common terms are computed once.

The modes of one robot share their rigid-body terms (mass matrix, nonlinear effects, Jacobians):
one casadi Function with every mode's next state, after common-subexpression elimination, has
about a third of the operations of the separate steps (Hopper: 1,321 against 3,980 SX ops).
A :class:`StepBank` evaluates it once per batch and hands each mode's WhiteBoxExpert its slice.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as cs
import torch

from graybox.errors import GrayboxError


def combined_step(steps: Sequence[cs.Function]) -> cs.Function:
    """Return ``all_modes(x, u, theta) -> [x_next of mode 0; ...; mode M-1]`` (M nx rows)."""
    first = steps[0]
    dims = [(s.size1_in(0), s.size1_in(1), s.size1_in(2)) for s in steps]
    if len(set(dims)) != 1:
        raise GrayboxError(f"mode steps have different input sizes: {dims}")
    x, u, theta = (cs.SX.sym(n, d) for n, d in zip(("x", "u", "theta"), dims[0]))
    out = cs.cse(cs.vertcat(*[s(x, u, theta) for s in steps]))
    return cs.Function(
        f"{first.name()}_all_modes", [x, u, theta], [out], ["x", "u", "theta"], ["x_next_all"]
    )


class StepBank:
    """Evaluates a combined step once per (x, u, theta) and serves every mode's slice.

    The last inputs are held (not just their ids) and compared by identity and version, so a
    cached result is never served for other or modified tensors.
    """

    def __init__(self, op, n_modes: int):
        self.op, self.n_modes = op, n_modes
        self.nx = op.signature.in_dims[0]
        self.width = op.signature.out_dims[0] // n_modes  # nx, plus any extra outputs
        self._inputs: tuple | None = None
        self._out: torch.Tensor | None = None

    def _key(self, x, u, theta) -> tuple:
        return (x, x._version, u, u._version, theta, theta._version, torch.is_grad_enabled())

    def __call__(self, x: torch.Tensor, u: torch.Tensor, theta: torch.Tensor) -> torch.Tensor:
        """Return every mode's output, shape (B, M, width): x_next in [..., :nx], then any
        extra outputs of the step (the white box's contact forces)."""
        key = self._key(x, u, theta)
        cached = self._inputs
        if (
            cached is None
            or len(cached) != len(key)
            or not all(
                a is b if isinstance(a, torch.Tensor) else a == b for a, b in zip(cached, key)
            )
        ):
            out = self.op(x, u.to(x.dtype), theta.to(x.dtype))
            self._out = out.reshape(*out.shape[:-1], self.n_modes, self.width)
            self._inputs = key
        return self._out
