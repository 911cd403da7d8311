"""Put what the data do not determine back where the fit began.

Some combinations of a white box's parameters never act on the dynamics. A fixed-base arm's
first link turns about a fixed axis, so its mass enters only through its inertia about that
axis, which adds to the joint's armature: only their sum acts. Adam normalizes each
parameter's step on its own, so it moves both of a tied pair, and where it stops along the
tie is an accident of the optimizer. On example-robot-data's Kinova it took the first link's
mass from 0.75 kg to 23.5 kg at an unchanged fit. Such a mass goes into identified.urdf and
identified.xml as if the data had said so.

After the fit, with the Jacobian of the scaled one-step residuals in theta (the polish's, or
its own), the physical parameters p are moved along the directions the data do not act on at
all (column-scaled singular values below :data:`NULL_RCOND` x the largest, and parameters
with a zero column) to the point of that subspace nearest the initial values p0, measured
relative to them:

    p = p_hat + N (N^T W^2 N)^-1 N^T W^2 (p0 - p_hat),   W_i = w_i / max(|p0_i|, 1e-9),

N being the null directions in physical units (the Jacobian in theta over dp/dtheta). The
URDF's own values (masses, lengths, inertias: ``GEOMETRIC_KINDS``) weigh w = 1; the drive,
contact and limit terms, whose initial values are placeholders (an armature of 0.001 where
the URDF has none), weigh :data:`PLACEHOLDER_WEIGHT`. So a tie of a mass and an armature puts
the mass back at the URDF's value and leaves the armature the whole sum, as the classical
base-parameter practice fixes the link and identifies the drive. A tie
that is linear in the physical values (a mass, which scales its link's inertia, and an
armature) leaves every prediction unchanged along the whole line. The move is shortened to
keep log-parameterized values positive, and it is kept only if the training and the
validation loss stay within :data:`TOLERANCE` (relative) of their values before it. A tie
that is not linear (a length's) fails that check and is left where the fit put it.
:class:`RestoreRecord` says what happened.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np
import torch

from graybox.fit.identifiability import scaled_svd
from graybox.fit.uncertainty import physical_gradient, white_box_at
from graybox.robot.parameters import GEOMETRIC_KINDS, LOG_KINDS

NULL_RCOND = 1e-8  # directions below this x s_max carry no information (structural, not weak)
TOLERANCE = 1e-6  # the losses may change by this much (relative): rounding, not a new fit
FLOOR = 1e-3  # a log-parameterized value keeps at least this fraction of its initial value
PLACEHOLDER_WEIGHT = 1e-3  # relative weight of a non-URDF value's distance from its start


@dataclass(frozen=True)
class RestoreRecord:
    """What the restore did: the parameters it moved (name -> (before, after) physical
    values), the null directions it found, the losses before and after, whether it was kept."""

    moved: dict[str, tuple[float, float]]
    directions: int
    train_before: float
    train_after: float
    val_before: float
    val_after: float
    kept: bool

    def to_dict(self) -> dict:
        return asdict(self)


def restore_undetermined(
    model,
    path: str,
    jac: np.ndarray,
    train_loss: Callable[[], float],
    val_loss: Callable[[], float],
    jac_theta: np.ndarray | None = None,
    before: tuple[float, float] | None = None,
) -> RestoreRecord | None:
    """Move the white box at ``path`` of ``model`` (in place) along its undetermined
    directions to the initial values (module docstring); None when there are none to move.
    The directions are left on the white box (``undetermined``) for a model warm-started
    from this one (NMOE from MWB), which moves along them with :func:`move_to_initial`.

    Args:
        jac: the Jacobian of the scaled one-step residuals w.r.t. theta, shape (rows, p).
        train_loss, val_loss: the model's losses as it stands (eval mode).
        jac_theta: the theta ``jac`` was taken at (default: the current one); it converts
            the Jacobian to physical units at the same point.
        before: the two losses at the current theta, where the caller has them (the polish).
    """
    white = white_box_at(model, path)
    if getattr(white, "theta_init", None) is None:  # no record of where the fit began
        return None
    null = undetermined_directions(white, jac, jac_theta)
    white.undetermined = null
    if null is None:
        return None
    return move_to_initial(model, path, null, train_loss, val_loss, before)


def undetermined_directions(white, jac: np.ndarray, jac_theta=None) -> np.ndarray | None:
    """Return the directions (p, k) in physical units along which ``jac`` (rows, p; taken at
    ``jac_theta``, default the white box's theta) does not act at all; None if there are none."""
    params = getattr(white, "params", None)
    at = white.theta.detach().double().cpu().numpy() if jac_theta is None else jac_theta
    jac = np.asarray(jac, float)
    grad = physical_gradient(params, np.asarray(at, float))  # dp/dtheta where jac was taken
    # a log-parameterized value that underflowed to 0 has no physical Jacobian: it stays
    free = np.isfinite(grad) & (grad > 1e-300) & np.all(np.isfinite(jac), axis=0)
    if not free.any():
        return None
    svd = scaled_svd(jac[:, free] / grad[None, free], NULL_RCOND)
    null = np.zeros((len(grad), int((~svd.kept).sum())))
    null[free] = svd.v[:, ~svd.kept] / svd.scale[:, None]
    return null if null.shape[1] else None


def move_to_initial(
    model, path: str, null: np.ndarray, train_loss, val_loss, before=None
) -> RestoreRecord | None:
    """Move the white box's theta (in place) within the span of ``null`` (p, k; physical
    units) to the point nearest its initial values; keep it only if neither loss rises by
    more than TOLERANCE (module docstring). None when nothing would move. ``before``: the
    (training, validation) losses at the current theta if known, else computed."""
    white = white_box_at(model, path)
    params = getattr(white, "params", None)
    theta = white.theta
    t_hat = theta.detach().double().cpu().numpy().copy()  # not a view of theta
    p_hat = params.physical(t_hat) if params is not None else t_hat.copy()
    t0 = white.theta_init.double().cpu().numpy()
    p0 = params.physical(t0) if params is not None else t0
    kinds = params.kinds if params is not None else ("",) * len(p0)
    positive = np.array([k in LOG_KINDS for k in kinds], dtype=bool)
    weight = np.array([1.0 if k in GEOMETRIC_KINDS else PLACEHOLDER_WEIGHT for k in kinds])
    w = weight / np.maximum(np.abs(p0), 1e-9)
    # the weighted least squares itself (its normal equations would square W's spread)
    step = null @ np.linalg.lstsq(w[:, None] * null, w * (p0 - p_hat), rcond=None)[0]
    moved = np.abs(step) > 1e-9 * np.maximum(np.abs(p_hat), np.abs(p0)) + 1e-12
    if not moved.any():
        return None
    step = np.where(moved, step, 0.0)  # rounding-level entries neither move nor block
    step = step * _feasible(positive, p_hat, p0, step)
    log = positive & moved
    p_new = p_hat + step
    # the floor again after the sum (a step from a huge value can cancel it to 0 in
    # rounding), never above where a value already below its floor was
    lower = np.minimum(FLOOR * np.abs(p0), p_hat)
    p_new[log] = np.maximum(p_new[log], lower[log])
    t_new = t_hat.copy()  # only the moved entries: an untouched one may have underflowed to 0
    t_new[log], t_new[moved & ~log] = np.log(p_new[log]), p_new[moved & ~log]
    train_before, val_before = before if before is not None else (train_loss(), val_loss())
    with torch.no_grad():
        theta.copy_(torch.as_tensor(t_new, dtype=theta.dtype, device=theta.device))
    train_after, val_after = train_loss(), val_loss()
    kept = bool(
        np.isfinite(train_after)
        and train_after <= train_before * (1 + TOLERANCE)
        and val_after <= val_before * (1 + TOLERANCE)
    )
    if not kept:
        with torch.no_grad():
            theta.copy_(torch.as_tensor(t_hat, dtype=theta.dtype, device=theta.device))
    names = white.param_names
    return RestoreRecord(
        moved={names[i]: (float(p_hat[i]), float(p_new[i])) for i in np.flatnonzero(moved)},
        directions=int(null.shape[1]),
        train_before=train_before,
        train_after=train_after,
        val_before=val_before,
        val_after=val_after,
        kept=kept,
    )


def _feasible(positive: np.ndarray, p_hat: np.ndarray, p0: np.ndarray, step: np.ndarray) -> float:
    """Return the largest fraction (<= 1) of ``step`` that keeps every ``positive``
    (log-parameterized) value at or above FLOOR x its initial value."""
    floor = FLOOR * np.abs(p0)
    shrinking = positive & (step < 0) & (p_hat + step < floor)
    if not shrinking.any():
        return 1.0
    room = np.maximum(p_hat[shrinking] - floor[shrinking], 0.0) / -step[shrinking]
    return float(np.clip(room.min(), 0.0, 1.0))
