"""Random Fourier trajectories within the limits: the reference a design is measured against,
and the optimizer's feasible starts.

Each has normal coefficients with the rest constraints projected out (so the Fourier part
starts at rest and the closed-form correction has little to fix), an offset near the rest
position, each joint's oscillation scaled to fill its position and velocity limits, then all
oscillations scaled down together until the nominal effort keeps its limit.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from graybox.excite.limits import Limits, holding_torque
from graybox.excite.problem import Problem
from graybox.excite.regressor import Layout

OFFSET_SPREAD = 0.25  # the offset's spread about the rest position, as a fraction of the range
STATIC_LOAD = 0.8  # an offset needing more of the effort limit to hold still is not used
BISECTIONS = 30


def random_coefficients(problem: Problem, rest: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Return the flat coefficients (n (2H + 1),) of a random trajectory within the problem's
    limits on its design grid; ``rest`` (n,) is a position that can be held still."""
    lim, n, m = problem.limits, problem.n, problem.m
    c = np.zeros((n, m))
    c[:, 1:] = rng.normal(size=(n, m - 1))
    r = problem.basis.rest_constraints()
    c -= (c @ r.T) @ np.linalg.solve(r @ r.T, r)
    q0 = np.clip(
        rest + rng.uniform(-1, 1, n) * OFFSET_SPREAD * (lim.upper - lim.lower), lim.lower, lim.upper
    )
    if _static_load(problem.layout, lim, q0) > STATIC_LOAD:
        q0 = rest.copy()
    c *= _joint_scales(problem.bq @ c.T, problem.bv @ c.T, q0, lim)[:, None]
    c[:, 0] = q0

    def fits(x: np.ndarray) -> bool:
        return bool(np.all(np.abs(problem.effort(x)) <= lim.effort))

    return shrink_to_fit(c, fits).ravel()


def _static_load(layout: Layout, limits: Limits, q: np.ndarray) -> float:
    return float(np.max(np.abs(holding_torque(layout, q[None])[0]) / limits.effort))


def _joint_scales(dq: np.ndarray, dv: np.ndarray, q0: np.ndarray, lim: Limits) -> np.ndarray:
    """Return each joint's largest scale of its oscillation (dq, dv: (N, n)) about q0 within
    its position and velocity limits."""
    with np.errstate(divide="ignore"):
        up = (lim.upper - q0) / np.max(dq, axis=0).clip(min=0)
        down = (q0 - lim.lower) / np.max(-dq, axis=0).clip(min=0)
        speed = lim.velocity / np.max(np.abs(dv), axis=0)
    return np.nan_to_num(np.minimum(np.minimum(up, down), speed), posinf=0.0)


def shrink_to_fit(coefficients: np.ndarray, fits: Callable[[np.ndarray], bool]) -> np.ndarray:
    """Return the coefficients (n, 2H + 1) with the oscillation (all but the offset column)
    scaled by the largest factor in [0, 1] for which ``fits(flat coefficients)`` holds (by
    bisection; the offset alone, factor 0, is assumed to fit)."""

    def scaled(g: float) -> np.ndarray:
        out = coefficients.copy()
        out[:, 1:] *= g
        return out

    if fits(scaled(1.0).ravel()):
        return scaled(1.0)
    lo, hi = 0.0, 1.0
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if fits(scaled(mid).ravel()) else (lo, mid)
    return scaled(lo)
