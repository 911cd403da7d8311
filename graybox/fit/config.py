"""Typed settings and results of a fit."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

STOP_REASONS = ("converged", "max_epochs", "nan", "interrupted")


@dataclass(frozen=True)
class Plateau:
    """ReduceLROnPlateau on the monitored (validation) loss: lr *= factor after ``patience``
    epochs without improvement, never below ``min_lr``."""

    factor: float = 0.5
    patience: int = 10
    min_lr: float = 1e-6


@dataclass(frozen=True)
class FitConfig:
    """Settings of :func:`graybox.fit.fit`.

    Attributes:
        epochs: maximum number of passes over the training split.
        batch_size: minibatch size.
        lr: Adam's initial learning rate.
        theta_lr: learning rate of white-box theta (log-masses etc.); None: ``lr``.
        weight_decay: L2 decay of network weights (white-box theta is never decayed: it
            would pull log-parameters towards 0, i.e. masses towards 1 kg).
        val_fraction: share of the data held out for validation, drawn with ``seed``; 0 monitors
            the training loss instead.
        patience: epochs without validation improvement before stopping ("converged");
            None never stops early.
        lr_schedule: plateau schedule, None for a constant lr.
        grad_clip: max global gradient norm, None for no clipping.
        label_weight: weight of the cross-entropy of h against contact-mode labels (0 = off).
        checkpoint_seconds: write ``last.pt`` after an epoch only if this long has passed since
            the last write (0: after every epoch); it is always written when the fit ends.
        seed: seeds the validation split and the minibatch shuffling (a torch.Generator).
            Weight initialisation is the builders' ``seed``, not this one.
    """

    epochs: int = 200
    batch_size: int = 64
    lr: float = 1e-3
    theta_lr: float | None = None
    weight_decay: float = 0.0
    val_fraction: float = 0.2
    patience: int | None = 20
    lr_schedule: Plateau | None = field(default_factory=Plateau)
    grad_clip: float | None = 10.0
    label_weight: float = 0.0
    checkpoint_seconds: float = 0.0
    seed: int = 0


@dataclass
class FitResult:
    """What :func:`graybox.fit.fit` returns.

    Attributes:
        history: one dict per epoch: epoch, train_loss, val_loss, val_rmse (physical units),
            lr, time [s] (that epoch's wall time).
        best_epoch: epoch whose weights the model holds on return (0: the initial weights).
        best_val_loss: its monitored loss.
        initial_val_loss: the monitored loss before training.
        stopped_reason: "converged" | "max_epochs" | "nan" | "interrupted".
        seconds: wall time of this call [s].
        theta_trajectory: per WhiteBoxExpert (module path), physical parameter values before
            training and after each epoch, shape (epochs + 1, n_theta).
        message: a human-readable line on how the fit ended.
    """

    history: list[dict]
    best_epoch: int
    best_val_loss: float
    initial_val_loss: float
    stopped_reason: str
    seconds: float
    theta_trajectory: dict[str, np.ndarray]
    message: str = ""
