"""The paper's rewards (appendix C): products of dm_control-style ``tolerance`` terms.

``tolerance(s, (lb, ub), margin)`` is 1 for ``lb <= s <= ub`` and falls *linearly* to 0 over
``margin`` outside the interval (dm_control's ``sigmoid="linear"``); ``margin = 0`` makes it the
interval's indicator. A spec's ``[reward]`` table lists the terms; the reward is their product.

Signals a term may name:

- ``q:<joint>``, ``v:<joint>``: a coordinate of the state ``x = [q; v]``;
- ``xy_distance_sq:<frame>``: squared distance [m²] in the horizontal plane between a frame
  and the target ``reward.target = [x, y]`` [m] (the Reacher's fingertip), for a frame on a
  planar chain of z-axis revolute joints (:class:`PlanarChain`);
- ``base_up``: for a floating base, the vertical component of the base's z axis,
  ``1 - 2 (qx² + qy²)`` from its quaternion (1 level, 0 on its side, -1 upside down).

Every reward exists twice, with the same signals: numpy for the environments
(:meth:`Reward.__call__`) and torch, batched, for the MPPI running cost (:meth:`Reward.torch`).
A non-finite state earns 0.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pinocchio as pin
import torch

from graybox.errors import GrayboxError, SpecError
from graybox.sim.floating import ROOT, base_up
from graybox.spec.schema import SystemSpec

XY_DISTANCE = "xy_distance_sq:"
BASE_UP = "base_up"


def tolerance(s: np.ndarray, bounds: tuple[float, float], margin: float) -> np.ndarray:
    """Return dm_control's tolerance with a linear sigmoid, elementwise (NaN gives 0).

    Args:
        s: signal values, any shape.
        bounds: (lb, ub), either may be infinite.
        margin: distance [signal units] over which the value falls from 1 to 0 (0: indicator).
    """
    s = np.asarray(s, dtype=float)
    lb, ub = bounds
    inside = (s >= lb) & (s <= ub)
    if margin == 0:
        return inside.astype(float)
    with np.errstate(invalid="ignore"):
        distance = np.where(s < lb, lb - s, s - ub) / margin
        value = np.where(inside, 1.0, np.clip(1.0 - distance, 0.0, 1.0))
    return np.nan_to_num(value, nan=0.0)


def tolerance_torch(s: torch.Tensor, bounds: tuple[float, float], margin: float) -> torch.Tensor:
    """Return :func:`tolerance` for a tensor (same dtype and device).

    Written for MPPI, which calls it K x T times per control step: one-sided bounds take the
    few-op forms ``clamp(1 + (s - lb) / margin, 0, 1)`` and ``clamp(1 - (s - ub) / margin, 0,
    1)``; NaN gives 0 as in :func:`tolerance`.
    """
    lb, ub = bounds
    lower, upper = math.isfinite(lb), math.isfinite(ub)
    if margin == 0:
        if lower and upper:
            return ((s >= lb) & (s <= ub)).to(s.dtype)
        if lower or upper:
            return (s >= lb).to(s.dtype) if lower else (s <= ub).to(s.dtype)
        return (s == s).to(s.dtype)  # 1, and 0 for NaN
    if lower and upper:
        value = (1.0 - torch.maximum(lb - s, s - ub) / margin).clamp_(0.0, 1.0)
    elif lower:
        value = (s * (1.0 / margin) + (1.0 - lb / margin)).clamp_(0.0, 1.0)
    elif upper:
        value = (s * (-1.0 / margin) + (1.0 + ub / margin)).clamp_(0.0, 1.0)
    else:
        value = torch.ones_like(s) + 0.0 * s
    return value.nan_to_num_(nan=0.0)


class PlanarChain:
    """Planar forward kinematics of one frame on a serial chain of z-axis revolute joints.

    Read from a Pinocchio model: every joint placement and the frame placement must have an
    identity rotation, every joint on the path must be a revolute joint about z. Then
    ``p = sum_i R(sum_{j<=i} q_j) t_{i+1}``, with ``t`` the placements' (x, y) translations.

    Args:
        model: the nominal pinocchio.Model (its link lengths are the URDF's).
        frame: the frame's name.
    """

    def __init__(self, model: pin.Model, frame: str):
        if not model.existFrame(frame):
            raise GrayboxError(f"the robot has no frame {frame!r} for the reward")
        f = model.frames[model.getFrameId(frame)]
        chain, joint = [], f.parentJoint
        while joint > 0:
            chain.append(joint)
            joint = model.parents[joint]
        chain.reverse()
        placements = [model.jointPlacements[j] for j in chain] + [f.placement]
        for j in chain:
            if model.joints[j].shortname() != "JointModelRZ":
                raise GrayboxError(f"{frame!r}: joint {model.names[j]!r} is not revolute about z")
        if any(not np.allclose(p.rotation, np.eye(3)) for p in placements):
            raise GrayboxError(f"{frame!r}: a placement on its chain is rotated")
        self.q_index = tuple(model.joints[j].idx_q for j in chain)
        self.offsets = tuple((float(p.translation[0]), float(p.translation[1])) for p in placements)

    def position(self, q, xp=np):
        """Return the frame's (x, y) [m] for joint positions q (..., nq), numpy or torch."""
        px, py = self.offsets[0]
        angle = 0.0
        for i, (tx, ty) in zip(self.q_index, self.offsets[1:]):
            angle = angle + q[..., i]
            c, s = xp.cos(angle), xp.sin(angle)
            px, py = px + c * tx - s * ty, py + s * tx + c * ty
        return px, py


class Reward:
    """A spec's reward ``r(x, u)``: the product of its tolerance terms.

    Args:
        spec: the system spec.
        state_names: "q:<joint>"/"v:<joint>" in state order (``Simulator.state_names``).
        model: the nominal pinocchio.Model (needed by the fingertip signal).
    """

    def __init__(
        self, spec: SystemSpec, state_names: tuple[str, ...], model: pin.Model | None = None
    ):
        self.terms = spec.reward.terms
        self.nq = sum(n.startswith("q:") for n in state_names)
        self.target = None
        signals: list[Callable] = []
        for i, term in enumerate(self.terms):
            if term.signal in state_names:
                index = state_names.index(term.signal)
                signals.append(lambda x, xp, k=index: x[..., k])
            elif term.signal.startswith(XY_DISTANCE):
                if model is None:
                    raise GrayboxError(f"{term.signal} needs the robot's model")
                target = spec.reward.target
                if len(target) != 2:
                    raise SpecError(
                        spec.path, "reward.target", f"{term.signal} needs the target [x, y] [m]"
                    )
                self.target = tuple(float(t) for t in target)
                frame = term.signal[len(XY_DISTANCE) :]
                signals.append(self._distance_signal(PlanarChain(model, frame)))
            elif term.signal == BASE_UP and f"q:{ROOT}:qx" in state_names:
                k = state_names.index(f"q:{ROOT}:qx")
                signals.append(lambda x, xp, k=k: base_up(x, k))
            else:
                raise SpecError(
                    spec.path,
                    f"reward.terms[{i}].signal",
                    f"unknown signal {term.signal!r}; use one of "
                    f"{', '.join(state_names)}, {XY_DISTANCE}<frame> or (a floating base) "
                    f"{BASE_UP}",
                )
        self._signals = tuple(signals)

    def _distance_signal(self, chain: PlanarChain) -> Callable:
        tx, ty = self.target

        def signal(x, xp):
            px, py = chain.position(x[..., : self.nq], xp)
            return (px - tx) ** 2 + (py - ty) ** 2

        return signal

    def __call__(self, x: np.ndarray, u: np.ndarray | None = None) -> np.ndarray:
        """Return the reward in [0, 1] for states x (..., nx); u is unused by these tasks."""
        x = np.asarray(x, dtype=float)
        r = np.ones(x.shape[:-1])
        for term, signal in zip(self.terms, self._signals):
            r = r * tolerance(signal(x, np), term.bounds, term.margin)
        return r

    def torch(self, x: torch.Tensor, u: torch.Tensor | None = None) -> torch.Tensor:
        """Return the reward for states x (K, nx) as a tensor (K,); u (K, nu) is unused."""
        r = None
        for term, signal in zip(self.terms, self._signals):
            t = tolerance_torch(signal(x, torch), term.bounds, term.margin)
            r = t if r is None else r.mul_(t)
        return torch.ones(x.shape[:-1], dtype=x.dtype, device=x.device) if r is None else r
