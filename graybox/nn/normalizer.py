"""Per-dimension statistics of (x, u, dx) that experts, gates and losses normalise with."""

from __future__ import annotations

import torch
from torch import nn

from graybox.errors import DataError, ShapeError


class Normalizer(nn.Module):
    """Mean and standard deviation of the state x, the input u and the step dx = x_next - x.

    The statistics are buffers: they follow ``.to(device)`` / ``.double()`` and are saved in
    ``state_dict``, so a checkpoint restores them. A fresh ``Normalizer(nx, nu)`` is the
    identity (mean 0, std 1), the shape to load a saved state into; :meth:`fit` computes the
    statistics from training data.

    Attributes (buffers):
        x_mean, x_std: state statistics, shape (nx,).
        u_mean, u_std: input statistics, shape (nu,).
        dx_mean, dx_std: one-step state change statistics, shape (nx,).
    """

    def __init__(self, nx: int, nu: int):
        super().__init__()
        self.nx, self.nu = nx, nu
        for name, n in (("x", nx), ("u", nu), ("dx", nx)):
            self.register_buffer(f"{name}_mean", torch.zeros(n))
            self.register_buffer(f"{name}_std", torch.ones(n))

    @classmethod
    def fit(
        cls, x: torch.Tensor, u: torch.Tensor, x_next: torch.Tensor, min_std: float = 1e-6
    ) -> Normalizer:
        """Return a Normalizer with the statistics of a training set.

        Args:
            x: states, shape (N, nx).
            u: inputs, shape (N, nu).
            x_next: next states, shape (N, nx).
            min_std: floor of every standard deviation, so that a constant dimension (e.g. a
                joint that never moves) does not divide by zero.
        """
        if x.ndim != 2 or u.ndim != 2 or x_next.shape != x.shape or u.shape[0] != x.shape[0]:
            raise ShapeError(
                "Normalizer.fit: (x, u, x_next)",
                "(N, nx), (N, nu), (N, nx)",
                f"{tuple(x.shape)}, {tuple(u.shape)}, {tuple(x_next.shape)}",
            )
        if x.shape[0] < 2:
            raise DataError(f"Normalizer.fit needs at least 2 samples, got {x.shape[0]}")
        norm = cls(x.shape[1], u.shape[1])
        for name, t in (("x", x), ("u", u), ("dx", x_next - x)):
            t = t.detach().to(torch.float64)
            getattr(norm, f"{name}_mean").copy_(t.mean(0))
            getattr(norm, f"{name}_std").copy_(t.std(0).clamp_min(min_std))
        return norm

    def inputs(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return the normalised network input [x; u], shape (B, nx + nu), in x's dtype."""
        z = torch.cat([(x - self.x_mean) / self.x_std, (u - self.u_mean) / self.u_std], dim=-1)
        return z.to(x.dtype)

    def step_from_unit(self, x: torch.Tensor, unit_dx: torch.Tensor) -> torch.Tensor:
        """Return x_next = x + dx_std * unit_dx + dx_mean for a step in normalised units."""
        return (x + self.dx_std * unit_dx + self.dx_mean).to(x.dtype)

    def extra_repr(self) -> str:
        return f"nx={self.nx}, nu={self.nu}"
