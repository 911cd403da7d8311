"""A black-box expert: a multi-layer perceptron predicting the normalised state change."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.expert import Expert
from graybox.nn.fused import FusionParts
from graybox.nn.manifold import project_units
from graybox.nn.normalizer import Normalizer


def perceptron(
    n_in: int, n_out: int, hidden: Sequence[int], activation: type[nn.Module] = nn.ELU
) -> nn.Sequential:
    """Return Linear -> activation -> ... -> Linear (no activation on the output layer)."""
    layers: list[nn.Module] = []
    for width in hidden:
        layers += [nn.Linear(n_in, width), activation()]
        n_in = width
    layers.append(nn.Linear(n_in, n_out))
    return nn.Sequential(*layers)


class MLPExpert(Expert):
    """Black-box expert (final), the paper's FC(32, elu) -> FC(nx, ·).

    It predicts the state *change* in normalised units::

        x_next = x + dx_std * mlp((x - x_mean) / x_std, (u - u_mean) / u_std) + dx_mean

    Predicting the delta rather than x_next makes the zero-knowledge network start near the
    identity map (the dominant part of a small time step), and normalising it makes every
    output dimension O(1), so positions and velocities are learnt alike.

    Args:
        nx, nu: state and input sizes.
        hidden: hidden layer widths.
        activation: hidden activation class.
        normalizer: statistics of the training data (identity if None; shared, not copied,
            so one Normalizer can serve every expert and gate of a model).
    """

    def __init__(
        self,
        nx: int,
        nu: int,
        hidden: Sequence[int] = (32,),
        activation: type[nn.Module] = nn.ELU,
        normalizer: Normalizer | None = None,
    ):
        super().__init__()
        normalizer = normalizer if normalizer is not None else Normalizer(nx, nu)
        if (normalizer.nx, normalizer.nu) != (nx, nu):
            raise ShapeError(
                "MLPExpert: normalizer (nx, nu)",
                f"({nx}, {nu})",
                f"({normalizer.nx}, {normalizer.nu})",
            )
        self.nx, self.nu = nx, nu
        self.normalizer = normalizer
        self.mlp = perceptron(nx + nu, nx, tuple(hidden), activation)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx) (unit blocks, e.g. a quaternion, at unit norm)."""
        self.check_inputs(x, u)
        x_next = self.normalizer.step_from_unit(x, self.mlp(self.normalizer.inputs(x, u)))
        return project_units(x_next, self.unit_blocks)

    def fusion_parts(self) -> FusionParts:
        """Return its perceptron and Normalizer for a fused planner."""
        return FusionParts(normalizer=self.normalizer, mlp=self.mlp)
