"""Gate features from the white box: where the contact frames are, and whether they touch.

:class:`ContactForceFeatures` (a compliant white box) give the gates the white box's own
contact forces over the step; :class:`GeometricFeatures` (any white box, e.g. the paper's
projected one) each contact frame's distance to the ground, now and one step ahead, from the
forward kinematics.

The top gate h decides which contact mode a sample is in; whether a frame touches the ground
during a step is a question of geometry, which the URDF answers. :class:`GeometricFeatures`
evaluates the compiled ``geometry(x, theta) -> [phi; vn]`` (signed distances [m] and normal
velocities [m/s] of the contact frames) and gives the gate

    tanh(phi / s),  tanh((phi + dt vn) / s),   s = :data:`SCALE` [m],

the distance now and where the frame will be after one sample interval, squashed so that the
gate resolves the last centimetres before a touch and saturates far from it.
"""

from __future__ import annotations

import copy

import torch
from torch import nn

SCALE = 0.02  # [m] the distance over which the features saturate


class SharedOp:
    """A compiled op shared, not copied, by deep copies of the modules holding it."""

    def __init__(self, op):
        self.op = op

    def __deepcopy__(self, memo):
        return self


class GeometricFeatures(nn.Module):
    """``features(x) -> (B, 2 n_frames)``: the contact frames' squashed distances (see above).

    Args:
        op: the torch op of ``geometry(x, theta) -> [phi; vn]``.
        theta: the white box's parameters (its current lengths place the frames); read
            without gradients. A deep copy (a planning snapshot) keeps a copy of them.
        dt: the sample interval [s].
    """

    def __init__(self, op, theta: torch.Tensor, dt: float):
        super().__init__()
        self._op = SharedOp(op)
        self._theta = [theta]  # a reference, not a registered parameter of the gate
        self.dt = float(dt)
        self.n_frames = op.signature.out_dims[0] // 2
        self.n_out = 2 * self.n_frames

    def forward(self, x: torch.Tensor, u: torch.Tensor | None = None) -> torch.Tensor:
        g = self._op.op(x, self._theta[0].detach().to(x.dtype))
        phi, vn = g[..., : self.n_frames], g[..., self.n_frames :]
        return torch.tanh(torch.cat([phi, phi + self.dt * vn], -1) / SCALE)

    def __deepcopy__(self, memo):
        out = GeometricFeatures.__new__(GeometricFeatures)
        nn.Module.__init__(out)
        out._op, out.dt, out.n_frames, out.n_out = self._op, self.dt, self.n_frames, self.n_out
        out._theta = [copy.deepcopy(self._theta[0].detach(), memo)]
        return out

    def extra_repr(self) -> str:
        return f"frames={self.n_frames}, dt={self.dt}"


class ContactForceFeatures(nn.Module):
    """``features(x, u) -> (B, n_frames)``: the white box's own contact estimate for the gates.

    The compliant white box's step reports, after x_next, each ground frame's largest normal
    force over the step [N]; the gate sees ``tanh(F / F0)``, F0 = :data:`FORCE_SCALE` of the
    robot's weight: 0 without contact, near 1 with it. (Measured on the Hopper with the URDF's
    values, "F > 1 N" is MuJoCo's contact label 96 % of the time.) The step is evaluated
    through the model's StepBank, so the gates and the white-box experts share one evaluation
    per batch.

    Args:
        bank: the StepBank (or a bare op) of the white-box step with contact forces.
        theta: the white box's parameters (a snapshot keeps a copy).
        weight: the robot's weight [N].
    """

    per_frame_contact = True  # one contact indicator per frame, in [0, 1): a ContactGate's input

    def __init__(self, bank, theta: torch.Tensor, weight: float, nx: int, n_frames: int):
        super().__init__()
        self._bank = SharedOp(bank)
        self._theta = [theta]
        self.scale = FORCE_SCALE * float(weight)
        self.nx, self.n_frames, self.n_out = nx, n_frames, n_frames

    def raw(self, out: torch.Tensor) -> torch.Tensor:
        """Return the features from the step's output (..., nx + n_frames)."""
        return torch.tanh(out[..., self.nx : self.nx + self.n_frames] / self.scale)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        # the experts' own (x, u, theta) objects: the bank's cached evaluation is reused
        out = self._bank.op(x, u, self._theta[0])
        return self.raw(out[..., 0, :] if out.ndim == 3 else out).detach()

    def __deepcopy__(self, memo):
        out = ContactForceFeatures.__new__(ContactForceFeatures)
        nn.Module.__init__(out)
        out._bank, out.scale = self._bank, self.scale
        out.nx, out.n_frames, out.n_out = self.nx, self.n_frames, self.n_out
        out._theta = [copy.deepcopy(self._theta[0].detach(), memo)]
        return out

    def extra_repr(self) -> str:
        return f"frames={self.n_frames}, scale={self.scale:.3g} N"


FORCE_SCALE = 0.01  # F0 as a share of the robot's weight
