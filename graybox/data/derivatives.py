"""Velocities and accelerations of sampled positions, for logs that hold positions only.

Encoder positions are quantized and noisy; differentiating them amplifies the noise by
about 1/dt per derivative. Two estimators, on a uniform grid of period ``dt``:

- ``savgol`` (the default): a Savitzky–Golay filter (as ``scipy.signal.savgol_filter``
  with ``deriv=1`` or 2, ``mode="interp"``): a least-squares polynomial of order
  :data:`SAVGOL_ORDER` over a centred window, differentiated at the window's centre; the
  ends use the polynomial of the first or last window. The window (samples) is chosen per
  log by :func:`choose_window`, leave-one-out cross validation of the same filter as a
  smoother of the positions, among :data:`SAVGOL_WINDOWS`.
- ``central``: central differences (``numpy.gradient``, second order at the ends).

The default was chosen by measurement (``python benchmarks/log_prepare.py``): the reacher
(``models/reacher.toml``) on random-input episodes, positions plus N(0, σ²) noise,
quantized to 16-bit encoder counts (2π/65536 rad); velocity RMS error [rad/s]:

=======  =======  =========  =======  =====  =====  =====  ======  ======
dt [s]   σ [rad]  cv window  central  sg5    sg9    sg15   sg-cv   spline
=======  =======  =========  =======  =====  =====  =====  ======  ======
0.01     2e-4     5          0.870    0.738  1.288  1.800  0.738   1.569
0.01     1e-3     5          0.873    0.744  1.289  1.800  0.744   1.569
0.005    2e-4     5          0.483    0.421  0.695  0.912  0.421   1.061
0.005    1e-3     5          0.504    0.461  0.699  0.913  0.461   1.061
0.001    2e-4     7          0.225    0.260  0.212  0.250  0.212   1.035
0.001    1e-3     15         0.747    0.977  0.400  0.293  0.293   1.091
=======  =======  =========  =======  =====  =====  =====  ======  ======

No fixed window is best everywhere (5 at 100 Hz, 15 at 1 kHz with 1e-3 rad noise); the
cross-validated window (sg-cv) matched the best of these fixed ones in every row and beat
central differences in every row. A smoothing spline with its smoothing chosen by generalized
cross validation (``scipy.interpolate.make_smoothing_spline``) was worse in every row and
about 100 times slower (23 s for 10,000 samples of 2 joints), so it is not offered.

A floating base's twist (graybox's convention, :mod:`graybox.sim.floating`: linear and
angular velocity in the base frame) comes from the derivatives of its position and of its
quaternion: ``v = Rᵀ ṗ`` and ``ω = 2 vec(q̄ ⊗ q̇)``.
"""

from __future__ import annotations

import functools
from enum import StrEnum

import numpy as np
import scipy.ndimage
import scipy.signal

from graybox.errors import UsageError


class VelocityEstimator(StrEnum):
    """How velocities are estimated from positions."""

    SAVGOL = "savgol"  # Savitzky–Golay, a window chosen by choose_window, order SAVGOL_ORDER
    CENTRAL = "central"  # central differences


SAVGOL_ORDER = 3  # polynomial order
SAVGOL_WINDOWS = (5, 7, 9, 11, 15, 21, 31)  # samples: the windows choose_window tries


def choose_window(
    series: list[np.ndarray], windows: tuple[int, ...] = SAVGOL_WINDOWS, order: int = SAVGOL_ORDER
) -> int:
    """Return the Savitzky–Golay window [samples] with the least leave-one-out error of the
    filter as a smoother of the positions ``series`` (each (N, n), one per episode).

    The filter is linear with centre weight ``c0``, so the leave-one-out residual of an
    interior sample is ``(q - q_smoothed) / (1 - c0)``: no refit is needed. Interior samples
    only (the ends use other weights); episodes too short for a window are left out of it.
    """
    best, best_err = windows[0], np.inf
    for w in windows:
        centre = _end_weights(w, 0, order)[w // 2]
        total, count = 0.0, 0
        for q in series:
            if len(q) < 3 * w:
                continue
            smooth = scipy.ndimage.correlate1d(q, centre, axis=0, mode="nearest")
            r = (q - smooth)[w:-w] / (1.0 - centre[w // 2])
            total, count = total + float(np.sum(r * r)), count + r.size
        if count and total / count < best_err:
            best, best_err = w, total / count
    return best


def derivative(
    y: np.ndarray,
    dt: float,
    *,
    order: int = 1,
    method: VelocityEstimator | str = VelocityEstimator.SAVGOL,
    window: int = SAVGOL_WINDOWS[0],
) -> np.ndarray:
    """Return the ``order``-th time derivative (1 or 2) of samples ``y``.

    Args:
        y: samples on a uniform grid, shape (N, n).
        dt: the grid's period [s].
        order: 1 (velocity) or 2 (acceleration).
        method: a :class:`VelocityEstimator`.
        window: the Savitzky–Golay window [samples], odd; shortened to fit short series.

    Returns:
        The derivative, shape (N, n), per second (or per second squared).
    """
    y = np.asarray(y, dtype=np.float64)
    method = _method(method)
    if order not in (1, 2):
        raise UsageError(f"derivative order must be 1 or 2, got {order}")
    n = y.shape[0]
    if method is VelocityEstimator.SAVGOL:
        w = min(window, n if n % 2 else n - 1)
        if w > SAVGOL_ORDER:
            return _savgol(y, w, order, dt)
        method = VelocityEstimator.CENTRAL  # too short for the polynomial
    edge = 2 if n >= 3 else 1
    out = np.gradient(y, dt, axis=0, edge_order=edge)
    return out if order == 1 else np.gradient(out, dt, axis=0, edge_order=edge)


def _savgol(y: np.ndarray, w: int, deriv: int, dt: float) -> np.ndarray:
    """``savgol_filter(..., mode="interp")``, its ends from cached weights: scipy refits the
    end polynomials on every call, which dominates for many short episodes."""
    weights = _end_weights(w, deriv) / dt**deriv
    out = scipy.ndimage.correlate1d(y, weights[w // 2], axis=0, mode="nearest")
    h = w // 2
    out[:h] = weights[:h] @ y[:w]
    out[-h:] = weights[-h:] @ y[-w:]
    return out


@functools.cache
def _end_weights(w: int, deriv: int, order: int = SAVGOL_ORDER) -> np.ndarray:
    """Row i: the weights of a window's w samples for the derivative (unit spacing) at its
    position i; the middle row is the filter's."""
    rows = [scipy.signal.savgol_coeffs(w, order, deriv=deriv, pos=i, use="dot") for i in range(w)]
    return np.stack(rows)


def _method(method) -> VelocityEstimator:
    try:
        return VelocityEstimator(method)
    except ValueError:
        choices = ", ".join(m.value for m in VelocityEstimator)
        raise UsageError(
            f"unknown velocity estimator {method!r}; choose one of {choices}"
        ) from None


def continuous_quaternions(quat: np.ndarray) -> np.ndarray:
    """Return unit quaternions (N, 4) with signs flipped so that neighbours agree (q and -q
    are one rotation; interpolation and differences need the nearer one)."""
    quat = np.array(quat, dtype=np.float64)
    dots = np.einsum("ij,ij->i", quat[1:], quat[:-1])
    flips = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
    return quat * flips[:, None]


def velocities(
    q: np.ndarray,
    dt: float,
    *,
    floating: bool = False,
    method: VelocityEstimator | str = VelocityEstimator.SAVGOL,
    window: int = SAVGOL_WINDOWS[0],
) -> np.ndarray:
    """Return the velocities ``v`` (N, nv) of positions ``q`` (N, nq) on a uniform grid.

    With ``floating``, ``q`` starts with a base pose (x, y, z, qx, qy, qz, qw) and ``v`` with
    its twist in the base frame (vx, vy, vz, wx, wy, wz); the rest are joint coordinates.
    """
    q = np.asarray(q, dtype=np.float64)
    if not floating:
        return derivative(q, dt, method=method, window=window)
    quat = continuous_quaternions(q[:, 3:7])
    rates = derivative(
        np.concatenate([q[:, :3], quat, q[:, 7:]], axis=1), dt, method=method, window=window
    )
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    p_dot, quat_dot, joints = rates[:, :3], rates[:, 3:7], rates[:, 7:]
    u, w = quat[:, :3], quat[:, 3:4]
    u_dot, w_dot = quat_dot[:, :3], quat_dot[:, 3:4]
    omega = 2.0 * (w * u_dot - w_dot * u - np.cross(u, u_dot))
    t = 2.0 * np.cross(-u, p_dot)  # rotate p_dot by the conjugate: R^T p_dot
    linear = p_dot + w * t + np.cross(-u, t)
    return np.concatenate([linear, omega, joints], axis=1)


def accelerations(
    q: np.ndarray,
    dt: float,
    *,
    v: np.ndarray | None = None,
    floating: bool = False,
    method: VelocityEstimator | str = VelocityEstimator.SAVGOL,
    window: int = SAVGOL_WINDOWS[0],
) -> np.ndarray:
    """Return accelerations (N, nv): the second derivative of joint positions ``q``, or the
    first of velocities ``v`` when given (or for a floating base, whose twist is estimated
    first), with the same estimator."""
    if v is None and not floating:
        return derivative(q, dt, order=2, method=method, window=window)
    if v is None:
        v = velocities(q, dt, floating=True, method=method, window=window)
    return derivative(v, dt, method=method, window=window)
