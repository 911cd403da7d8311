"""The actuator residual: a network's torque on each actuated joint, added before the physics.

Effects that no rigid-body-plus-drive model holds sit mostly in the actuators: torque ripple
sin(n q_j), Stribeck friction, torque-speed droop, gear losses, dead zones. Each is a
function of one joint's own signals. A network over the whole (x, u) must find that
one-dimensional structure in 18 or more dimensions; one over each joint's own signals,
shared across joints with a one-hot joint embedding, is handed it (as ANYmal's actuator
network is). Those signals are sin(k q_j), cos(k q_j) for k = 1..H (``harmonics``), the
normalized q_j, v_j and u_j: a position-periodic torque (ripple, cogging, a cable's pull
that repeats each turn) is then a sum of features instead of something the perceptron must
build from sin q_j and cos q_j. Measured (UR5 truth with ripple of harmonics 6 and 8, 256
samples, the true extra torques as targets, a (32, 32) tanh net): held-out relative error
0.37-0.53 with H = 1, 0.08-0.09 with H = 4, 0.14-0.15 with H = 8; with ripple of harmonic 11,
0.65-0.67 against 0.08 (H = 4); the end-to-end measurement is in docs/residual.md.

Its output is a torque, so the white box integrates it through every substep, with the
contacts, limits and drives it already has:

    x_next = f_WB(x, u + gain * du(x, u)),   du_j = u_std_j * net(features_j, onehot_j)

The net's last layer starts at zero, so an untrained model *is* its white box, and
``gain`` (a buffer, 1 or 0) switches the residual off when validation says it does not help
(:mod:`graybox.fit.fallback`).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from graybox.errors import ShapeError
from graybox.nn.expert import Expert
from graybox.nn.mlp import perceptron
from graybox.nn.normalizer import Normalizer
from graybox.nn.pretrain import pretrain_perceptron
from graybox.nn.wrapper import InnerMixture

HARMONICS = 4  # the default H: sin(k q_j), cos(k q_j) for k = 1..H


def n_features(harmonics: int) -> int:
    """Return the number of a joint's own features: 2 H harmonics, normalized q, v and u."""
    return 2 * harmonics + 3


class ActuatorNetwork(nn.Module):
    """du(x, u) of shape (B, nu): one perceptron shared by the actuated joints.

    Args:
        q_index, v_index: each actuated joint's position and velocity index in x = [q; v].
        normalizer: training statistics (shared, not copied); scales q, v, u and du.
        hidden: hidden widths of the perceptron.
        activation: its hidden activation class.
        harmonics: H, the position harmonics among the features (>= 1; 1 is sin q, cos q).
    """

    def __init__(
        self,
        q_index: Sequence[int],
        v_index: Sequence[int],
        normalizer: Normalizer,
        hidden: Sequence[int] = (32, 32),
        activation: type[nn.Module] = nn.Tanh,
        harmonics: int = HARMONICS,
    ):
        super().__init__()
        if int(harmonics) != harmonics or harmonics < 1:
            raise ShapeError("ActuatorNetwork: harmonics", "an integer >= 1", repr(harmonics))
        if len(q_index) != len(v_index) or len(q_index) != normalizer.nu:
            raise ShapeError(
                "ActuatorNetwork: joint indices",
                f"{normalizer.nu} position and velocity indices",
                f"{len(q_index)}, {len(v_index)}",
            )
        self.nu = normalizer.nu
        self.normalizer = normalizer
        self.register_buffer("q_index", torch.as_tensor(list(q_index), dtype=torch.long))
        self.register_buffer("v_index", torch.as_tensor(list(v_index), dtype=torch.long))
        self.register_buffer("embedding", torch.eye(self.nu))
        self.register_buffer("orders", torch.arange(1, int(harmonics) + 1, dtype=torch.float64))
        self.mlp = perceptron(n_features(int(harmonics)) + self.nu, 1, tuple(hidden), activation)
        nn.init.zeros_(self.mlp[-1].weight)  # starts as the white box itself
        nn.init.zeros_(self.mlp[-1].bias)

    def features(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return each joint's inputs, shape (B, nu, 2 H + 3 + nu): sin(k q) for k = 1..H,
        cos(k q) for k = 1..H, normalized q, v, u, then the one-hot joint."""
        n = self.normalizer
        q = x[:, self.q_index]
        qn = (q - n.x_mean[self.q_index]) / n.x_std[self.q_index]
        vn = (x[:, self.v_index] - n.x_mean[self.v_index]) / n.x_std[self.v_index]
        un = (u - n.u_mean) / n.u_std
        kq = q.unsqueeze(-1) * self.orders.to(q.dtype)
        own = torch.cat([torch.sin(kq), torch.cos(kq), torch.stack([qn, vn, un], dim=-1)], dim=-1)
        onehot = self.embedding.to(x.dtype).expand(x.shape[0], -1, -1)
        return torch.cat([own.to(x.dtype), onehot], dim=-1)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return du [input units], shape (B, nu)."""
        out = self.mlp(self.features(x, u)).squeeze(-1)
        return out * self.normalizer.u_std.to(out.dtype)


class ActuatorResidual(InnerMixture):
    """A model whose inputs pass through an actuator network first (final).

    ``forward(x, u) = inner(x, u + gain * net(x, u))``; its objective is the inner model's
    (the paper's competitive loss for a mixture of white boxes), on the corrected inputs.

    Args:
        inner: the physics, e.g. the competitive mixture of the modes' white boxes.
        net: the actuator network.
    """

    def __init__(self, inner: Expert, net: ActuatorNetwork):
        if net.nu != inner.nu:
            raise ShapeError("ActuatorResidual: net nu", str(inner.nu), str(net.nu))
        super().__init__(inner)
        self.net = net
        self.register_buffer("gain", torch.ones((), dtype=torch.float64))

    def corrected(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return u + gain * du, shape (B, nu)."""
        u = u.to(x.dtype)
        if float(self.gain) == 0.0:
            return u
        return u + self.gain.to(x.dtype) * self.net(x, u)

    def forward(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        """Return x_next, shape (B, nx)."""
        self.check_inputs(x, u)
        return self.inner(x, self.corrected(x, u))

    def loss(self, x, u, x_next, mode=None, label_weight=0.0, scale=None) -> torch.Tensor:
        """Return the inner model's objective on the corrected inputs."""
        return self.inner.loss(x, self.corrected(x, u), x_next, mode, label_weight, scale)

    def mode_responsibilities(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor | None:
        """Return the inner model's h on the corrected inputs."""
        return self.inner.mode_responsibilities(x, self.corrected(x, u))

    def pretrain(self, x, u, x_next, dx_std: torch.Tensor) -> float:
        """Fit the network to the torques that would have closed the white box's error
        (:func:`graybox.nn.pretrain.pretrain_perceptron`); return the held-out state error."""
        u, net = u.to(x.dtype), self.net
        return pretrain_perceptron(
            net.mlp,
            net.features(x, u),
            net.normalizer.u_std,
            lambda e: self.inner(x, u + e),
            x_next,
            dx_std,
        )

    def set_residual(self, on: bool) -> None:
        """Switch the actuator network on (gain 1) or off (gain 0: the white box alone)."""
        self.gain.fill_(1.0 if on else 0.0)

    def residual_on(self) -> bool:
        """Return whether the actuator network acts."""
        return float(self.gain) != 0.0
