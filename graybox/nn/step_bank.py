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

    The last :data:`KEEP` inputs are held (not just their ids) and compared by identity and
    version, so a cached result is never served for other or modified tensors. Two, because
    the gates' contact features and the experts can ask with different theta objects in
    turn: the uncertainty's Jacobian hands the experts a per-row copy of theta while the
    features keep the fitted one, and NMOE asks for features and an expert once per mode
    (measured: with one entry, NMOE's Jacobian on the Hopper's 4 modes cost 4x MWB's, on
    go1's 16 modes 20x: 2200 s against 110 s).
    """

    def __init__(self, op, n_modes: int):
        self.op, self.n_modes = op, n_modes
        self.nx = op.signature.in_dims[0]
        self.width = op.signature.out_dims[0] // n_modes  # nx, plus any extra outputs
        self._cache: list[tuple[tuple, torch.Tensor]] = []  # (key, output), newest last

    def _key(self, x, u, theta) -> tuple:
        return (x, x._version, u, u._version, theta, theta._version, torch.is_grad_enabled())

    def __call__(self, x: torch.Tensor, u: torch.Tensor, theta: torch.Tensor) -> torch.Tensor:
        """Return every mode's output, shape (B, M, width): x_next in [..., :nx], then any
        extra outputs of the step (the white box's contact forces)."""
        key = self._key(x, u, theta)
        for cached, out in self._cache:
            if len(cached) == len(key) and all(
                a is b if isinstance(a, torch.Tensor) else a == b for a, b in zip(cached, key)
            ):
                return out
        out = self.op(x, u.to(x.dtype), theta.to(x.dtype))
        out = out.reshape(*out.shape[:-1], self.n_modes, self.width)
        self._cache = [*self._cache[-(KEEP - 1) :], (key, out)]
        return out


KEEP = 2  # cached evaluations
