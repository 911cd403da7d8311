"""Levenberg–Marquardt polish of a white box's theta, after gradient training.

Adam moves a white box's few physical parameters slowly along directions the data determine
only weakly: on the HalfCheetah an MWB fit stopped at its epoch budget with its drive friction
still far from the truth while the Gauss–Newton step from there was tens of standard errors
long (``ParameterUncertainty.distance_to_optimum``). theta has tens of entries, so the
second-order method a least-squares problem wants is cheap: with the networks and gates held
fixed, the one-step residuals r_b = (x_next_b - f(x_b, u_b; theta)) / s (s the Normalizer's
dx_std, the training loss's units) and their Jacobian J = dr/dtheta (nx VJPs of the model's
output, :func:`graybox.fit.uncertainty.output_jacobian`, on at most :data:`MAX_ROWS` training
rows, evenly spaced) give the Marquardt step

    (J^T J + lambda diag(J^T J)) delta = J^T r.

A step is taken when it lowers the training loss (the model's own ``loss`` on every training
row); lambda shrinks 3x after a taken step and grows 4x after a refused one. The polish stops
after ``iterations`` steps, when a step lowers the loss by less than :data:`TOLERANCE`
(relative), or after :data:`TRIES` refusals in a row. It is kept only if the validation loss
is not higher than before it (a polish can overfit a small training split as any fit can);
otherwise theta goes back to where Adam left it. :class:`PolishRecord` says what happened.

Then, with the last Jacobian at hand (taken at the theta kept, or one step before it),
:func:`graybox.fit.undetermined.restore_undetermined` puts the combinations the data do not
act on back at the initial values (the record's ``restored``).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np
import torch

from graybox.fit.uncertainty import output_jacobian, spaced_rows, white_box_at
from graybox.fit.undetermined import restore_undetermined
from graybox.nn.expert import Expert
from graybox.nn.losses import target_scale

MAX_ROWS = 1024  # training rows the Jacobian uses (evenly spaced; the acceptance uses all)
TOLERANCE = 1e-4  # a step lowering the training loss by less than this (relative) ends it
TRIES = 8  # refused steps in a row (lambda x4 each) that end it
LAMBDA0 = 1e-3


@dataclass(frozen=True)
class PolishRecord:
    """What a polish did: steps taken, the losses before and after (training and
    validation), whether it was kept, and its wall time [s]."""

    steps: int
    train_before: float
    train_after: float
    val_before: float
    val_after: float
    kept: bool
    seconds: float
    restored: dict | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def polish(
    model: Expert,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    train_loss: Callable[[], float],
    val_loss: Callable[[], float],
    iterations: int,
    max_rows: int = MAX_ROWS,
) -> PolishRecord | None:
    """Polish the white box's theta of ``model`` in place (module docstring).

    Args:
        model: a model with one white-box theta (shared by its experts); None is returned
            for one without a white box or with several independent thetas.
        x, u, x_next: the training rows (the Jacobian's, at most ``max_rows`` of them).
        train_loss, val_loss: the model's loss on the training and the validation split, as
            it stands (eval mode).
        iterations: the most steps to take.
    """
    path = theta_path(model)
    if path is None or iterations < 1:
        return None
    t0 = time.perf_counter()
    theta = white_box_at(model, path).theta
    start = theta.detach().clone()
    rows = torch.as_tensor(spaced_rows(x.shape[0], max_rows), device=x.device)
    x, u, x_next = x[rows], u[rows], x_next[rows]
    scale = target_scale(model)
    scale = torch.ones(x.shape[1], dtype=x.dtype) if scale is None else scale.to(x.dtype)
    train_before, val_before = train_loss(), val_loss()
    current, lam, steps = train_before, LAMBDA0, 0
    first = last = None  # the scaled Jacobians at the start and at the latest theta (and it)
    for _ in range(iterations):
        pred, jac = output_jacobian(model, path, x, u)
        r = ((x_next - pred) / scale).reshape(-1).double().cpu().numpy()
        j = (jac / scale[None, :, None]).reshape(r.size, -1).double().cpu().numpy()
        last = (j, theta.detach().double().cpu().numpy().copy())
        first = last if first is None else first
        found, lam = _marquardt(theta, j.T @ j, j.T @ r, lam, current, train_loss)
        if found is None:
            break
        steps += 1
        gain, current = (current - found) / max(current, 1e-300), found
        if gain < TOLERANCE:
            break
    val_after = val_loss() if steps else val_before
    kept = steps > 0 and val_after <= val_before
    if not kept:
        with torch.no_grad():
            theta.copy_(start)
    jac, at = last if kept else first
    losses = (current, val_after) if kept else (train_before, val_before)  # at the theta left
    restored = restore_undetermined(model, path, jac, train_loss, val_loss, at, losses)
    return PolishRecord(
        steps=steps,
        train_before=train_before,
        train_after=current if kept else train_before,
        val_before=val_before,
        val_after=val_after,
        kept=kept,
        seconds=time.perf_counter() - t0,
        restored=None if restored is None else restored.to_dict(),
    )


def _marquardt(theta, jtj, jtr, lam, current, train_loss) -> tuple[float | None, float]:
    """Take one Marquardt step from ``theta`` (in place) that lowers ``train_loss`` below
    ``current``; return (the new loss, lambda), or (None, lambda) with theta unchanged after
    :data:`TRIES` refusals."""
    base = theta.detach().clone()
    diag = np.maximum(np.diag(jtj), np.finfo(float).eps * max(float(np.diag(jtj).max()), 1.0))
    for _ in range(TRIES):
        try:
            delta = np.linalg.solve(jtj + lam * np.diag(diag), jtr)
        except np.linalg.LinAlgError:
            lam *= 4.0
            continue
        with torch.no_grad():
            theta.copy_(base + torch.as_tensor(delta, dtype=base.dtype, device=base.device))
        value = train_loss()
        if np.isfinite(value) and value < current:
            return value, max(lam / 3.0, 1e-12)
        lam *= 4.0
    with torch.no_grad():
        theta.copy_(base)
    return None, lam


def theta_path(model: Expert) -> str | None:
    """Return the module path of the model's one white-box theta ("white_box": the model
    itself), None without one or with several independent ones."""
    boxes = model.white_boxes()
    if len({id(wb.theta) for wb in boxes.values()}) != 1:
        return None
    return next(iter(boxes))
