"""Typed settings and results of a fit."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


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
        rollout_horizon: transitions per window of the multi-step loss
            (:mod:`graybox.fit.rollout`); 1: the one-step loss only (the paper's).
        rollout_weight: weight of the multi-step loss beside the one-step loss.
        checkpoint_seconds: write ``last.pt`` after an epoch only if this long has passed since
            the last write (0: after every epoch); it is always written when the fit ends.
        seed: seeds the validation split and the minibatch shuffling (a torch.Generator).
            Weight initialisation is the builders' ``seed``, not this one.
        white_box_fallback: after the fit, switch the model's residual off (its white boxes
            alone) unless it lowers the validation RMSE (:mod:`graybox.fit.fallback`; needs
            ``val_fraction`` > 0).
        polish_iterations: after the fit of a model made of white boxes only (MWB), or of
            one whose fall-back switched its residual off keeping the fitted theta, at most
            this many Levenberg–Marquardt steps on theta (:mod:`graybox.fit.polish`), kept
            only if the validation loss does not rise; 0: none.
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
    rollout_horizon: int = 1
    rollout_weight: float = 1.0
    checkpoint_seconds: float = 0.0
    seed: int = 0
    white_box_fallback: bool = True
    polish_iterations: int = 0

    def __post_init__(self):
        if self.rollout_horizon < 1 or self.rollout_weight < 0:
            raise ValueError(
                f"rollout_horizon must be >= 1 and rollout_weight >= 0, got "
                f"{self.rollout_horizon}, {self.rollout_weight}"
            )


@dataclass(frozen=True)
class EpochRecord:
    """One completed epoch of a fit.

    Attributes:
        epoch: its number (from 1).
        train_loss: mean training loss over its minibatches.
        val_loss: the monitored (validation) loss after it.
        val_rmse: the monitored next-state RMSE after it, physical units.
        lr: the learning rate it ran with.
        time: its wall time [s].
    """

    epoch: int
    train_loss: float
    val_loss: float
    val_rmse: float
    lr: float
    time: float


@dataclass
class FitResult:
    """What :func:`graybox.fit.fit` returns.

    Attributes:
        history: one EpochRecord per epoch.
        best_epoch: epoch whose weights the model holds on return (0: the initial weights).
        best_val_loss: its monitored loss.
        initial_val_loss: the monitored loss before training.
        stopped_reason: a :class:`~graybox.vocabulary.StopReason` (a string): "converged"
            (no validation improvement for ``patience`` epochs), "max_epochs", "nan" (a
            non-finite loss), "interrupted" (Ctrl-C), or "least_squares" (the LS kind: one
            linear least-squares solve, no epochs).
        seconds: wall time of the fit [s], over all its calls when it was resumed.
        theta_trajectory: per WhiteBoxExpert (module path), physical parameter values before
            training and after each epoch, shape (epochs + 1, n_theta).
        message: a human-readable line on how the fit ended.
        residual: "kept", "off" or "reverted" (:func:`graybox.fit.fallback.choose_residual`),
            None for a model without a residual or a fit without a validation split.
        details: a kind's own records of the fit for its report (LS: ``base_parameters``;
            a polished fit: ``polish``, :meth:`graybox.fit.polish.PolishRecord.to_dict`).
        val_error: the mean squared next-state error on the validation split of the model
            as returned (after the fall-back and the polish), the measure that compares fits
            of different structures on the same split (``residual = "auto"``); None without
            a validation split.
    """

    history: list[EpochRecord]
    best_epoch: int
    best_val_loss: float
    initial_val_loss: float
    stopped_reason: str
    seconds: float
    theta_trajectory: dict[str, np.ndarray]
    message: str = ""
    residual: str | None = None
    details: dict = field(default_factory=dict)
    val_error: float | None = None


POLISH_ITERATIONS = 20  # default_fit_config's Levenberg–Marquardt steps after an MWB fit


def default_fit_config(n_train: int, seed: int, max_steps: int | None = None) -> FitConfig:
    """Return graybox's default fit settings for ``n_train`` samples.

    Budgets are set in optimizer steps, not epochs, so that small datasets (a few minibatches
    per epoch) still train: at most ~20k steps, early stopping after ~1500 steps without
    validation improvement (at least 30 epochs), and the learning rate halved after a third of
    that. A 20 % validation split is held out. ``max_steps`` caps the budget (online refits).
    A model of white boxes only (MWB) then takes up to :data:`POLISH_ITERATIONS`
    Levenberg–Marquardt steps on theta (not in online refits: their budget is capped).
    """
    batch = 64
    steps_per_epoch = max(1, -(-int(0.8 * n_train) // batch))
    patience = max(30, 1500 // steps_per_epoch)
    epochs = int(np.clip(20_000 // steps_per_epoch, 200, 2000))
    if max_steps is not None:
        epochs = max(1, max_steps // steps_per_epoch)
    return FitConfig(
        epochs=epochs,
        batch_size=batch,
        lr=3e-3,
        theta_lr=1e-2,
        patience=patience,
        lr_schedule=Plateau(0.5, max(10, patience // 3), 1e-5),
        grad_clip=10.0,
        checkpoint_seconds=2.0,
        seed=seed,
        polish_iterations=POLISH_ITERATIONS if max_steps is None else 0,
    )
