"""A white-box expert: a compiled rigid-body step with trainable physical parameters."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from torch import nn

from graybox.errors import GrayboxError, ShapeError
from graybox.nn.expert import Expert
from graybox.nn.fused import FusionParts, WhiteStep
from graybox.robot.parameters import GEOMETRIC_KINDS, ParameterSet


class WhiteBoxExpert(Expert):
    """First-principles expert (final) ``x_next = step(x, u, theta)`` with ``theta`` trainable.

    Args:
        op: a torch op of ``step(x, u, theta) -> x_next`` (``graybox.torchop.to_torch``); its
            output may carry extra entries after x_next (the contact forces), left out here.
        theta_init: initial theta, shape (n_theta,) (copied; see :func:`perturbed_theta`).
        param_names: a name per theta entry; defaults to ``params.names`` or "theta:<i>".
        params: the ParameterSet theta belongs to, used to report physical values.

    theta is stored in float64 and cast to the input's dtype in ``forward``; the output has
    the input's dtype.
    """

    def __init__(
        self,
        op,
        theta_init: torch.Tensor | np.ndarray,
        param_names: Sequence[str] | None = None,
        params: ParameterSet | None = None,
    ):
        super().__init__()
        dims = op.signature.in_dims
        if len(dims) != 3:
            raise GrayboxError(
                f"white-box op must take (x, u, theta), got inputs {op.signature.in_names}"
            )
        self.nx, self.nu, n_theta = dims
        theta = (
            theta_init.detach().to("cpu", torch.float64).clone()
            if isinstance(theta_init, torch.Tensor)
            else torch.as_tensor(np.array(theta_init, dtype=float))
        )
        if theta.shape != (n_theta,):
            raise ShapeError("WhiteBoxExpert: theta_init", f"({n_theta},)", str(tuple(theta.shape)))
        if params is not None and params.size != n_theta:
            raise ShapeError("WhiteBoxExpert: params", f"{n_theta} entries", f"{params.size}")
        if param_names is None:
            param_names = (
                params.names if params is not None else [f"theta:{i}" for i in range(n_theta)]
            )
        if len(param_names) != n_theta:
            raise ShapeError(
                "WhiteBoxExpert: param_names", f"{n_theta} names", f"{len(param_names)}"
            )
        self.op = op
        self.params = params
        self.param_names = tuple(param_names)
        self.theta = nn.Parameter(theta)
        self.register_buffer("theta_init", theta.clone(), persistent=False)  # where it began
        # the directions (p, k) its fit's data left undetermined, for a model warm-started
        # from it (graybox.fit.undetermined); None until a fit finds some
        self.undetermined: np.ndarray | None = None
        self.bank, self.index = None, 0  # see share()

    def share(self, bank, index: int) -> None:
        """Evaluate through ``bank`` (all modes in one op), taking its mode ``index``.

        The experts sharing a bank must share ``theta`` (one robot); the bank's op computes
        the same function as ``op`` for this mode (see graybox.nn.step_bank).
        """
        self.bank, self.index = bank, index

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx), in x's dtype."""
        self.check_inputs(x, u)
        if self.bank is not None:
            return self.bank(x, u, self.theta)[..., self.index, : self.nx]
        return self.op(x, u.to(x.dtype), self.theta.to(x.dtype))[..., : self.nx]

    def fusion_parts(self) -> FusionParts:
        """Return its step (op, theta and shared bank) for a fused planner."""
        return FusionParts(white=WhiteStep(self.op, self.theta, self.bank))

    def is_white_box(self) -> bool:
        """Return True: this expert is the robot's rigid-body physics."""
        return True

    def physical(self) -> np.ndarray:
        """Return the current physical parameter values (theta itself without a ParameterSet)."""
        theta = self.theta.detach().cpu().to(torch.float64).numpy()
        return self.params.physical(theta) if self.params is not None else theta.copy()

    def extra_repr(self) -> str:
        return f"nx={self.nx}, nu={self.nu}, params={list(self.param_names)}"


def perturbed_theta(
    params: ParameterSet, initial_error: float, generator: torch.Generator
) -> torch.Tensor:
    """Return theta of physical values drawn uniformly within ±initial_error of nominal.

    Each URDF value (mass, length, inertia, gravity tilt, extra scalar) becomes
    v_k = nominal_k * (1 + e_k), e_k ~ U(-initial_error, initial_error)
    (e.g. 0.5 for the paper's 50 % margin), then mapped with ``params.to_theta``. An entry
    whose nominal is 0 (a gravity tilt) is drawn as U(-initial_error, initial_error) itself.

    Args:
        params: the parameter set to perturb.
        initial_error: relative half-width, in [0, 1) so that positive parameters stay positive.
        generator: the explicit torch RNG the draw consumes.

    Returns:
        theta, shape (n_theta,), float64.
    """
    if not 0 <= initial_error < 1:
        raise GrayboxError(f"initial_error must be in [0, 1), got {initial_error}")
    e = (2 * torch.rand(params.size, generator=generator, dtype=torch.float64) - 1) * initial_error
    nominal = np.asarray(params.nominal, dtype=float)
    values = np.where(nominal != 0, nominal * (1 + e.numpy()), e.numpy())
    # only the URDF's own values are perturbed: drive, contact and limit coefficients start
    # where the spec says (their priors' documented start)
    geometric = np.array([k in GEOMETRIC_KINDS for k in params.kinds], dtype=bool)
    values = np.where(geometric, values, nominal)
    return torch.as_tensor(params.to_theta(values))
