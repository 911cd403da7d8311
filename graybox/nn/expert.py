"""The interface every expert and every mixture implements: (x, u) -> x_next, its objective,
and its planning view.

Following equinox's abstract/final pattern, :class:`Expert` is abstract (``forward`` must be
implemented) and every concrete expert class is final (nothing subclasses it). Two methods
have defaults that a class may override with a specialised version computing the same thing,
as diffrax's ``AbstractTerm.vf_prod``:

- :meth:`Expert.loss`, the training objective (mbrl-lib's ``Model.loss``): the squared
  next-state error in normalised units; a competitive mixture overrides it with the paper's
  competitive loss;
- :meth:`Expert.planner`, the callable a planner (MPPI) calls K x T times per control step:
  the module itself under ``no_grad``; an NMOE overrides it with a fused snapshot.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from typing import TYPE_CHECKING

import torch
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.losses import mse_loss

if TYPE_CHECKING:
    from graybox.nn.fused import FusionParts

Dynamics = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


class Expert(nn.Module, metaclass=abc.ABCMeta):
    """Abstract one-step dynamics model: ``forward(x, u) -> x_next``.

    Subclasses set ``nx`` and ``nu`` and implement ``forward``. A mixture of experts is itself
    an Expert (``graybox.nn.mixtures``), so mixtures nest without special cases.

    Shapes: x (B, nx) state [q; v], u (B, nu) actuated efforts, x_next (B, nx).
    """

    nx: int
    nu: int
    # the state's unit-norm blocks (start, length), e.g. a floating base's quaternion, set on
    # every module by graybox.nn.manifold.set_unit_blocks: MLPs and mixtures project their
    # outputs onto them, the metrics align the quaternions' signs on them
    unit_blocks: tuple[tuple[int, int], ...] = ()

    @abc.abstractmethod
    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx)."""

    def loss(
        self,
        x: torch.Tensor,
        u: torch.Tensor,
        x_next: torch.Tensor,
        mode: torch.Tensor | None = None,
        label_weight: float = 0.0,
        scale: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """Return the training objective on a batch: mean_b ||(y_b - f(x_b, u_b)) / scale||^2.

        Args:
            x, u, x_next: a batch, shapes (B, nx), (B, nu), (B, nx).
            mode: contact-mode labels (B,), -1 for unknown (used by mixtures with a top gate).
            label_weight: weight of the supervision of a top gate by the labels (off: 0).
            scale: per-dimension error divisor (nx,); defaults to the model's dx_std.
        """
        return mse_loss(self, x, u, x_next, scale)

    def planner(self) -> Dynamics:
        """Return ``(x, u) -> x_next`` for planning: this module in eval mode, no gradients.

        The result reads the module's current weights; overrides may return a snapshot
        (rebuild it after a refit).
        """
        self.eval()

        def dynamics(x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
            with torch.no_grad():
                return self(x, u)

        return dynamics

    def fusion_parts(self) -> FusionParts | None:
        """Return what a fused planner needs of this expert (None: it cannot be fused)."""
        return None

    def is_white_box(self) -> bool:
        """Return whether this expert is first-principles physics (a white box)."""
        return False

    def mode_responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor | None:
        """Return a top gate's h (B, M) over contact-mode experts, None without one."""
        return None

    def white_box_share(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor | None:
        """Return the responsibility (B,) its gate gives white boxes, None without such a gate."""
        return None

    def white_boxes(self) -> dict[str, Expert]:
        """Return the white-box experts inside this model by module path ("white_box" for
        the model itself)."""
        return {
            name or "white_box": m
            for name, m in self.named_modules()
            if isinstance(m, Expert) and m.is_white_box()
        }

    def check_inputs(self, x: torch.Tensor, u: torch.Tensor) -> None:
        """Raise ShapeError unless x is (B, nx) and u is (B, nu)."""
        if x.ndim != 2 or x.shape[1] != self.nx or u.ndim != 2 or u.shape != (x.shape[0], self.nu):
            raise ShapeError(
                f"{type(self).__name__}: (x, u)",
                f"(B, {self.nx}), (B, {self.nu})",
                f"{tuple(x.shape)}, {tuple(u.shape)}",
            )
