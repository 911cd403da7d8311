"""The force residual: a network's generalized force, integrated by the white box itself.

The paper's residual mixes whole next states, g f_MLP + (1 - g) f_WB: the network's share of
q and v need not agree with each other, and the physics never sees the correction. Here the
network predicts a generalized force F(x, u) (one entry per velocity coordinate, the floating
base's included) that enters the white box's dynamics beside S^T u. The white box's step
takes it as extra inputs (``Robot.step(..., generalized_force=True)``: u_ext = [u; F]), holds
it over the sample interval like u, and integrates it through every substep with its
contacts, limits and drives, so positions stay consistent with velocities:

    x_next = f_WB(x, [u; gain * F(x, u)]),   F = force_scale * MLP(normalised x, u)

``force_scale`` (per velocity coordinate) is the force that changes that coordinate's
velocity by one training standard deviation over one sample interval (the nominal mass
matrix's diagonal times dv_std / dt), so the network's outputs are O(1). Its last layer
starts at zero, so an untrained model is its white box; ``gain`` switches it off
(:mod:`graybox.fit.fallback`).

One network serves every mode's white box. :class:`ForceResidual` computes its output once
per forward (:meth:`GeneralizedForce.scope`), so the modes' white boxes receive one u_ext
tensor and their shared StepBank evaluates once.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence

import torch
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.expert import Expert
from graybox.nn.mlp import perceptron
from graybox.nn.normalizer import Normalizer
from graybox.nn.pretrain import pretrain_perceptron
from graybox.nn.wrapper import InnerMixture


class GeneralizedForce(nn.Module):
    """F(x, u) [N or N·m per velocity coordinate], and u_ext = [u; gain * F].

    Args:
        normalizer: training statistics (shared, not copied).
        force_scale: per velocity coordinate, the force scale (nv,).
        hidden: hidden widths of the perceptron.
        activation: its hidden activation class.
    """

    def __init__(
        self,
        normalizer: Normalizer,
        force_scale: torch.Tensor,
        hidden: Sequence[int] = (64, 64),
        activation: type[nn.Module] = nn.ELU,
    ):
        super().__init__()
        self.normalizer = normalizer
        self.nv = int(force_scale.numel())
        self.register_buffer("force_scale", torch.as_tensor(force_scale, dtype=torch.float64))
        self.register_buffer("gain", torch.ones((), dtype=torch.float64))
        self.mlp = perceptron(normalizer.nx + normalizer.nu, self.nv, tuple(hidden), activation)
        nn.init.zeros_(self.mlp[-1].weight)
        nn.init.zeros_(self.mlp[-1].bias)
        self._held: tuple | None = None

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return F, shape (B, nv)."""
        out = self.mlp(self.normalizer.inputs(x, u))
        return out * self.force_scale.to(out.dtype)

    def extended(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return u_ext = [u; gain * F(x, u)], shape (B, nu + nv): inside :meth:`scope` for
        these very (x, u), the scope's one tensor (every mode's white box gets the same)."""
        held = self._held
        if held is not None and held[0] is x and held[1] is u:
            return held[2]
        u = u.to(x.dtype)
        if float(self.gain) == 0.0:
            return torch.cat([u, x.new_zeros(x.shape[0], self.nv)], dim=-1)
        return torch.cat([u, self.gain.to(x.dtype) * self(x, u)], dim=-1)

    @contextlib.contextmanager
    def scope(self, x: torch.Tensor, u: torch.Tensor) -> Iterator[None]:
        """Compute u_ext once for (x, u) and serve it to every call of :meth:`extended` with
        them until the block ends (one forward of the model: nothing changes x, u or the
        weights meanwhile)."""
        self._held = None
        self._held = (x, u, self.extended(x, u))
        try:
            yield
        finally:
            self._held = None

    def set_residual(self, on: bool) -> None:
        """Switch the force on (gain 1) or off (gain 0: the white box alone)."""
        self.gain.fill_(1.0 if on else 0.0)

    def residual_on(self) -> bool:
        """Return whether the force acts."""
        return float(self.gain) != 0.0


class ForceWhiteBox(Expert):
    """One mode's white box driven by the shared generalized force (final).

    Args:
        white: the mode's white-box expert over u_ext = [u; F] (``generalized_force=True``).
        force: the shared :class:`GeneralizedForce`.
    """

    def __init__(self, white: Expert, force: GeneralizedForce):
        super().__init__()
        if white.nu - force.nv != force.normalizer.nu:
            raise ShapeError(
                "ForceWhiteBox: white box inputs",
                f"nu + nv = {force.normalizer.nu + force.nv}",
                str(white.nu),
            )
        self.nx, self.nu = white.nx, white.nu - force.nv
        self.white, self.force = white, force

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx)."""
        self.check_inputs(x, u)
        return self.white(x, self.force.extended(x, u))


class ForceResidual(InnerMixture):
    """The mixture of the modes' :class:`ForceWhiteBox` experts, with F computed once per
    forward (final). Its objective and gates are the inner mixture's.

    Args:
        inner: the competitive mixture of ForceWhiteBox experts (as MWB's).
        force: the :class:`GeneralizedForce` they share.
    """

    def __init__(self, inner: Expert, force: GeneralizedForce):
        super().__init__(inner)
        self.force = force

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx)."""
        self.check_inputs(x, u)
        with self.force.scope(x, u):
            return self.inner(x, u)

    def loss(self, x, u, x_next, mode=None, label_weight=0.0, scale=None) -> torch.Tensor:
        """Return the inner mixture's objective (the competitive loss)."""
        with self.force.scope(x, u):
            return self.inner.loss(x, u, x_next, mode, label_weight, scale)

    def mode_responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor | None:
        """Return the inner mixture's h."""
        return self.inner.mode_responsibilities(x, u)

    def pretrain(self, x, u, x_next, dx_std: torch.Tensor) -> float:
        """Fit the force to the generalized forces that would have closed the white box's
        error (:func:`graybox.nn.pretrain.pretrain_perceptron`, as the actuator network's:
        measured, 1600 rows, 64x64, 3 sequential float64 full-batch regressions took 8 x as
        long); return the held-out state error."""
        force, u = self.force, u.to(x.dtype)

        def step(e):
            force._held = (x, u, torch.cat([u, e], dim=-1))
            try:
                return self.inner(x, u)
            finally:
                force._held = None

        features = force.normalizer.inputs(x, u)
        return pretrain_perceptron(force.mlp, features, force.force_scale, step, x_next, dx_std)
