"""From logged trajectories to transitions: period, gaps, resampling, velocities, delay.

Steps, per episode (:class:`graybox.data.log.Trajectory`):

1. **Period.** The log's period is the median of its time steps; ``dt`` (``--dt``, or the
   spec's) must agree with it within :data:`PERIOD_TOLERANCE` (relative). Without one, the
   median rounded to 4 significant digits is used.
2. **Gaps.** An episode is split where a time step exceeds :data:`MAX_GAP_PERIODS` periods:
   interpolating across a dropout would invent motion. Pieces of one sample are dropped.
   (A row dropped for NaN, ``--drop-nonfinite``, leaves a shorter gap that is interpolated.)
3. **Resampling** onto ``t0 + k dt``. Positions (and logged velocities) are interpolated,
   cubic by default (:class:`PositionInterpolation`; a floating base's quaternion is made
   sign-continuous, interpolated and renormalized). Inputs are held (zero-order hold): the
   transition from ``t_k`` to ``t_k + dt`` takes the command in force at its midpoint
   ``t_k + dt/2``, so a timestamp jitter below half a period never shifts a command by one.
   A log whose times already lie on the grid (within 1e-6 periods) is used as it is.
   Measured (``benchmarks/log_prepare.py``, the reacher at dt 0.01 s, timestamps off the
   grid by N(0, σ²)): position RMS error of 1.7e-4 rad cubic, 3.9e-4 linear, 3.1e-3 as
   logged for σ = 0.3 ms; 4.7e-4, 1.2e-3 and 9.6e-3 for σ = 1 ms. Cubic is the default.
4. **Velocities**, when the log has none: :func:`graybox.data.derivatives.velocities`.
5. **Transitions** ``(x_k, u_{k-d}) -> x_{k+1}`` for an input delay of ``d`` periods
   (:func:`transitions`); ``auto`` picks ``d`` by :func:`select_delay`.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import scipy.interpolate

from graybox.data.derivatives import continuous_quaternions
from graybox.data.log import Trajectory
from graybox.errors import DataError

PERIOD_TOLERANCE = 0.05  # relative disagreement of dt and the log's median period refused
MAX_GAP_PERIODS = 5.0  # a time step longer than this many periods splits an episode
MAX_AUTO_DELAY = 4  # `auto` tries input delays 0..MAX_AUTO_DELAY periods
DELAY_BLOCK = 50  # samples per block in select_delay's train/held-out split


class PositionInterpolation(StrEnum):
    """How positions are interpolated onto the resampling grid."""

    CUBIC = "cubic"  # not-a-knot cubic spline through the samples
    LINEAR = "linear"


def median_period(trajectories: list[Trajectory]) -> float:
    """Return the median time step [s] over all episodes."""
    steps = np.concatenate([np.diff(tr.t) for tr in trajectories])
    return float(np.median(steps))


def choose_dt(period: float, dt: float | None, what: str, dt_label: str = "--dt") -> float:
    """Return the resampling period: ``dt`` if it agrees with the log's ``period``, else
    (without one) the period rounded to 4 significant digits.

    Raises:
        DataError: ``dt`` differs from ``period`` by more than :data:`PERIOD_TOLERANCE`.
    """
    if dt is None:
        return float(f"{period:.4g}")
    if not dt > 0 or abs(period - dt) > PERIOD_TOLERANCE * dt:
        raise DataError(
            f"{what}: the log's period (median time step) is {period:.6g} s, but {dt_label} is "
            f"{dt:g} s (more than {PERIOD_TOLERANCE:.0%} apart)"
        )
    return float(dt)


def split_gaps(traj: Trajectory, dt: float, max_gap: float = MAX_GAP_PERIODS) -> list[Trajectory]:
    """Return the pieces of ``traj`` between time steps longer than ``max_gap`` periods;
    pieces of one sample are dropped."""
    cuts = np.flatnonzero(np.diff(traj.t) > max_gap * dt) + 1
    bounds = [0, *cuts.tolist(), len(traj)]
    return [traj.part(slice(a, b)) for a, b in zip(bounds[:-1], bounds[1:]) if b - a >= 2]


def resample(
    traj: Trajectory,
    dt: float,
    *,
    floating: bool = False,
    positions: PositionInterpolation | str = PositionInterpolation.CUBIC,
) -> Trajectory:
    """Return ``traj`` on the grid ``t0 + k dt`` (see the module docstring, step 3)."""
    positions = PositionInterpolation(positions)
    t = traj.t
    k = int(np.floor((t[-1] - t[0]) / dt + 1e-6))
    grid = t[0] + dt * np.arange(k + 1)
    if len(t) == len(grid) and np.all(np.abs(t - grid) <= 1e-6 * dt):
        return traj
    held = np.clip(np.searchsorted(t, grid + 0.5 * dt, side="right") - 1, 0, len(t) - 1)
    q = traj.q.copy()
    if floating:
        q[:, 3:7] = continuous_quaternions(q[:, 3:7])
    q = _interpolate(t, q, grid, positions)
    if floating:
        q[:, 3:7] /= np.linalg.norm(q[:, 3:7], axis=1, keepdims=True)
    v = None if traj.v is None else _interpolate(t, traj.v, grid, positions)
    return Trajectory(grid, q, traj.u[held], v, traj.rows[held], traj.source)


def _interpolate(t, y, grid, method: PositionInterpolation) -> np.ndarray:
    if method is PositionInterpolation.LINEAR or len(t) < 4:
        return np.stack([np.interp(grid, t, y[:, j]) for j in range(y.shape[1])], axis=1)
    return scipy.interpolate.CubicSpline(t, y, axis=0)(grid)


def transitions(
    trajectories: list[Trajectory], delay: int, first: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return (x, u, x_next): ``x_k = [q_k; v_k]``, ``u_{k-delay}``, ``x_{k+1}`` for every
    ``k >= first`` (default ``delay``) of every episode (velocities must be filled).

    Args:
        trajectories: episodes on a uniform grid, each with ``v``.
        delay: the input delay [periods], >= 0.
        first: the first ``k`` of each episode (>= delay), so that several delays can be
            scored on the same targets.
    """
    first = delay if first is None else first
    xs, us, nexts = [], [], []
    for tr in trajectories:
        if tr.v is None:
            raise DataError(f"{tr.source}: velocities are missing")
        x = np.concatenate([tr.q, tr.v], axis=1)
        k = np.arange(first, len(tr) - 1)
        xs.append(x[k])
        us.append(tr.u[k - delay])
        nexts.append(x[k + 1])
    if not xs or sum(len(a) for a in xs) == 0:
        raise DataError(
            f"{trajectories[0].source if trajectories else 'the log'}: no transitions left "
            f"with an input delay of {delay} period(s)"
        )
    return np.concatenate(xs), np.concatenate(us), np.concatenate(nexts)


@dataclass(frozen=True)
class DelayChoice:
    """The input delay :func:`select_delay` picked.

    Attributes:
        steps: the delay [periods].
        errors: each tried delay's held-out error (normalized MSE of the state change).
    """

    steps: int
    errors: tuple[float, ...]


def select_delay(trajectories: list[Trajectory], max_delay: int = MAX_AUTO_DELAY) -> DelayChoice:
    """Pick the input delay in 0..max_delay with the best held-out error of a fast proxy.

    The proxy (not a full model fit): a linear least-squares model of the state change
    ``x_{k+1} - x_k`` (each coordinate scaled by its standard deviation) on
    ``[x_k, u_{k-d}, 1]``. Every delay is scored on the same targets (``k >= max_delay``);
    blocks of :data:`DELAY_BLOCK` samples alternate three to train, one held out.
    """
    x, _, x_next = transitions(trajectories, 0, first=max_delay)
    y = _standard(x_next - x, centre=False)
    held = (np.arange(len(x)) // DELAY_BLOCK) % 4 == 3
    if held.all() or not held.any():
        held = np.arange(len(x)) % 4 == 3
    a = np.concatenate([_standard(x), np.ones((len(x), 1))], axis=1)
    # The state columns and targets are the same for every delay: their blocks of the
    # normal equations are computed once, the input's for each delay.
    a_train, y_train = a[~held], y[~held]
    gram_aa, rhs_a = a_train.T @ a_train, a_train.T @ y_train
    errors = []
    for d in range(max_delay + 1):
        b = _standard(
            np.concatenate([tr.u[np.arange(max_delay, len(tr) - 1) - d] for tr in trajectories])
        )
        b_train = b[~held]
        gram = np.block(
            [[gram_aa, a_train.T @ b_train], [b_train.T @ a_train, b_train.T @ b_train]]
        )
        rhs = np.concatenate([rhs_a, b_train.T @ y_train])
        ridge = 1e-9 * np.trace(gram) / len(gram)
        coef = np.linalg.solve(gram + ridge * np.eye(len(gram)), rhs)
        pred = np.concatenate([a[held], b[held]], axis=1) @ coef
        errors.append(float(np.mean((pred - y[held]) ** 2)))
    return DelayChoice(int(np.argmin(errors)), tuple(errors))


def _standard(z: np.ndarray, centre: bool = True) -> np.ndarray:
    """Return the columns of ``z`` scaled to unit standard deviation (and centred)."""
    z = z - z.mean(axis=0) if centre else z
    return z / np.maximum(z.std(axis=0), 1e-12)
