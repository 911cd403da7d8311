"""The interface every expert and every mixture implements: (x, u) -> x_next."""

from __future__ import annotations

import torch
from torch import nn

from graybox.errors import ShapeError


class Expert(nn.Module):
    """Abstract one-step dynamics model: ``forward(x, u) -> x_next``.

    Subclasses set ``nx`` and ``nu`` and implement ``forward``. A mixture of experts is itself
    an Expert (``graybox.nn.mixtures``), so mixtures nest without special cases.

    Shapes: x (B, nx) state [q; v], u (B, nu) actuated efforts, x_next (B, nx).
    """

    nx: int
    nu: int

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:  # pragma: no cover
        raise NotImplementedError

    def check_inputs(self, x: torch.Tensor, u: torch.Tensor) -> None:
        """Raise ShapeError unless x is (B, nx) and u is (B, nu)."""
        if x.ndim != 2 or x.shape[1] != self.nx or u.ndim != 2 or u.shape != (x.shape[0], self.nu):
            raise ShapeError(f"{type(self).__name__}: (x, u)", f"(B, {self.nx}), (B, {self.nu})",
                             f"{tuple(x.shape)}, {tuple(u.shape)}")
