"""The limits an excitation trajectory keeps: joint position, velocity and effort.

They come from the URDF (Pinocchio's ``lowerPositionLimit``, ``upperPositionLimit``,
``velocityLimit``, ``effortLimit``), each overridable per joint. A limit the URDF leaves out
(no ``<limit>``, ``lower = upper``, a zero velocity or effort) must be given by an override.
A continuous joint has no position limits: its angle is kept within one turn,
:data:`CONTINUOUS_RANGE`, which covers every configuration, unless ``--q-limits`` says otherwise.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import scipy.optimize

from graybox.errors import GrayboxError
from graybox.excite.regressor import Layout

UNBOUNDED = 1e10  # a URDF limit at or beyond this is no limit (Pinocchio's default is huge)
CONTINUOUS_RANGE = (-np.pi, np.pi)  # a continuous joint's angle range without --q-limits


class LimitError(GrayboxError):
    """Limits that are missing, malformed, or leave no feasible trajectory."""


@dataclass(frozen=True)
class Limits:
    """Per actuated joint: position range [rad or m], speed [rad/s or m/s] and effort [N m or N].

    Attributes:
        lower, upper, velocity, effort: shape (n,), in the layout's joint order.
    """

    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray

    @property
    def middle(self) -> np.ndarray:
        return 0.5 * (self.lower + self.upper)

    def shrunk(self, margin: float) -> Limits:
        """Return the limits tightened by the fraction ``margin`` of each range and bound."""
        half = 0.5 * (self.upper - self.lower) * margin
        keep = 1.0 - margin
        return Limits(
            self.lower + half, self.upper - half, self.velocity * keep, self.effort * keep
        )

    def usage(self, q: np.ndarray, v: np.ndarray, u: np.ndarray) -> dict[str, float]:
        """Return the largest fraction of each limit a trajectory uses (1 = at the limit):
        position as the distance from the middle over the half range."""
        half = 0.5 * (self.upper - self.lower)
        return {
            "position": float(np.max(np.abs(q - self.middle) / half)),
            "velocity": float(np.max(np.abs(v) / self.velocity)),
            "effort": float(np.max(np.abs(u) / self.effort)),
        }


def limits_of(
    layout: Layout,
    positions: Mapping[str, tuple[float, float]] | None = None,
    velocities: Mapping[str, float] | None = None,
    efforts: Mapping[str, float] | None = None,
    effort_scale: float = 1.0,
) -> Limits:
    """Return the URDF's limits of the layout's joints with the overrides applied.

    Args:
        positions, velocities, efforts: overrides by joint name.
        effort_scale: the fraction of each effort limit the trajectory may use.

    Raises:
        LimitError: an override names a joint that is not actuated, is empty or negative; or
            a joint has a limit neither the URDF nor an override gives.
    """
    model = layout.model
    positions, velocities, efforts = (
        dict(positions or {}),
        dict(velocities or {}),
        dict(efforts or {}),
    )
    for flag, given in (
        ("--q-limits", positions),
        ("--v-limits", velocities),
        ("--effort-limits", efforts),
    ):
        for name in given:
            if name not in layout.joints:
                raise LimitError(
                    f"{flag}: {name!r} is not an actuated joint ({', '.join(layout.joints)})"
                )
    if not effort_scale > 0:
        raise LimitError(f"--effort-scale must be positive, got {effort_scale}")
    lower, upper, speed, effort = [], [], [], []
    for name, iq, iv, round_ in zip(layout.joints, layout.idx_q, layout.idx_v, layout.circular):
        urdf = (model.lowerPositionLimit[iq], model.upperPositionLimit[iq])
        lo, hi = positions.get(name, CONTINUOUS_RANGE if round_ else urdf)
        if not (np.isfinite(lo) and np.isfinite(hi) and -UNBOUNDED < lo < hi < UNBOUNDED):
            what = "is empty" if name in positions else "has no position limits in the URDF"
            raise LimitError(f"joint {name!r} {what} ({lo:g}:{hi:g}); give --q-limits {name}=LO:HI")
        lower.append(lo)
        upper.append(hi)
        speed.append(_bound(name, velocities, model.velocityLimit[iv], "--v-limits", "velocity"))
        effort.append(_bound(name, efforts, model.effortLimit[iv], "--effort-limits", "effort"))
    return Limits(
        np.array(lower), np.array(upper), np.array(speed), np.array(effort) * effort_scale
    )


def _bound(name: str, given: Mapping[str, float], urdf: float, flag: str, what: str) -> float:
    """Return the override or the URDF's bound; raise LimitError if neither is positive."""
    value = float(given.get(name, urdf))
    if not 0 < value < UNBOUNDED:
        source = f"{flag} gives {value:g}" if name in given else f"the URDF has no {what} limit"
        raise LimitError(f"joint {name!r}: {source}; give {flag} {name}=VALUE (> 0)")
    return value


def holding_torque(layout: Layout, q: np.ndarray) -> np.ndarray:
    """Return the torque (N, n) that holds the actuated joints still at positions q (N, n)."""
    model, data = layout.model, layout.model.createData()
    full = layout.configuration(q)
    rows = list(layout.idx_v)
    return np.array([pin.computeGeneralizedGravity(model, data, x)[rows] for x in full])


def rest_position(layout: Layout, limits: Limits, *, seed: int) -> np.ndarray:
    """Return a position within the limits where holding still needs at most half the effort
    limits (or as little as possible), shape (n,).

    Raises:
        LimitError: no position within the position limits can be held within the effort
            limits: no trajectory is feasible.
    """

    def load(q):
        return float(np.max(np.abs(holding_torque(layout, q[None])[0]) / limits.effort))

    best = limits.middle
    if load(best) <= 0.5:
        return best
    rng = np.random.default_rng(seed)
    bounds = list(zip(limits.lower, limits.upper))
    for start in [limits.middle, *rng.uniform(limits.lower, limits.upper, (4, len(best)))]:
        res = scipy.optimize.minimize(load, start, method="Powell", bounds=bounds)
        if res.fun < load(best):
            best = np.clip(res.x, limits.lower, limits.upper)
    ratio = load(best)
    if ratio > 1.0:
        worst = layout.joints[
            int(np.argmax(np.abs(holding_torque(layout, best[None])[0]) / limits.effort))
        ]
        raise LimitError(
            f"the limits leave no feasible trajectory: holding still anywhere within the "
            f"position limits needs at least {ratio:.2f} x the effort limit (joint {worst!r}); "
            "raise --effort-limits/--effort-scale or narrow --q-limits"
        )
    return best
