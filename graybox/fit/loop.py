"""The training loop: drive a :class:`~graybox.fit.trainer.Trainer` epoch by epoch, with a
progress bar, early stopping, throttled checkpoints, resume and Ctrl-C.

Determinism: given ``FitConfig.seed`` the validation split and every minibatch order come
from one torch.Generator (its state is checkpointed, so a resumed run replays the same
batches); the model's initial weights come from the builders' ``seed``. With the same model
initialisation and seed, two fits on the CPU have identical histories.
"""

from __future__ import annotations

import copy
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch
from tqdm.std import tqdm  # tqdm.auto warns in kernels without ipywidgets

from graybox.errors import DataError
from graybox.fit.checkpoint import BEST, LAST, save_atomic
from graybox.fit.config import EpochRecord, FitConfig, FitResult
from graybox.fit.fallback import choose_residual
from graybox.fit.polish import PolishRecord, polish, theta_path
from graybox.fit.trainer import Trainer, TrainState
from graybox.fit.uncertainty import WHITE_BOX_ONLY, scope_of, white_box_at
from graybox.fit.undetermined import move_to_initial
from graybox.nn.expert import Expert
from graybox.vocabulary import StopReason


class FitWarning(UserWarning):
    """A fit that ended abnormally (non-finite loss)."""


def dataset_tensors(train) -> tuple[torch.Tensor, ...]:
    """Return (x, u, x_next[, mode]) of a TensorDataset or a tuple of tensors, checked."""
    tensors = tuple(getattr(train, "tensors", train))
    if len(tensors) not in (3, 4):
        raise DataError(f"expected (x, u, x_next[, mode]), got {len(tensors)} tensors")
    x, u, x_next = tensors[:3]
    n = x.shape[0]
    if (
        x.ndim != 2
        or x_next.shape != x.shape
        or u.ndim != 2
        or any(t.shape[0] != n for t in tensors)
    ):
        raise DataError(
            "inconsistent shapes (x, u, x_next[, mode]): "
            + ", ".join(str(tuple(t.shape)) for t in tensors)
        )
    bad = ~(torch.isfinite(x).all(1) & torch.isfinite(u).all(1) & torch.isfinite(x_next).all(1))
    if bool(bad.any()):
        raise DataError(
            f"{int(bad.sum())} of {n} samples hold NaN or inf (first: row {int(bad.nonzero()[0])})"
        )
    return tensors


def fit(
    model: Expert,
    train,
    config: FitConfig | None = None,
    progress: bool = True,
    checkpoint_dir: str | Path | None = None,
    resume: bool = False,
    callback: Callable[[int, EpochRecord], None] | None = None,
    desc: str = "fit",
) -> FitResult:
    """Train ``model`` in place on (x, u, x_next[, mode]) and return the run's record.

    Args:
        model: any Expert; its objective is its ``loss`` method.
        train: a TensorDataset (or tuple) of x (N, nx), u (N, nu), x_next (N, nx) and optional
            integer contact-mode labels (N,) (-1 = unknown). Moved to the model's device and
            dtype (that of its network weights; see ``model_dtype``).
        config: settings (FitConfig() if None).
        progress: show a tqdm bar with the training loss and validation RMSE.
        checkpoint_dir: if given, ``last.pt`` (the resume point) is written atomically after
            epochs (throttled by ``config.checkpoint_seconds``) and ``best.pt`` (the best
            model state_dict) on return.
        resume: continue from ``checkpoint_dir/last.pt`` if it exists.
        callback: called as ``callback(epoch, record)`` after each epoch (and its checkpoint).
        desc: the progress bar's label (e.g. the model kind).

    Returns:
        FitResult; the model holds the best weights (lowest monitored loss). A non-finite loss
        stops the fit ("nan", with a FitWarning); Ctrl-C stops it ("interrupted") without
        re-raising.
    """
    config = config if config is not None else FitConfig()
    start = time.perf_counter()
    trainer = Trainer(model, dataset_tensors(train), config)
    last = Path(checkpoint_dir) / LAST if checkpoint_dir is not None else None
    resumed = resume and last is not None and last.is_file()
    state = trainer.restore(last) if resumed else trainer.start()
    before = state.seconds

    def elapsed() -> float:
        return before + time.perf_counter() - start

    reason, saved = _train(trainer, state, config, last, elapsed, progress, callback, desc)
    # a normal end saves what the throttle skipped (never an interrupted or non-finite epoch)
    ended = reason not in (StopReason.INTERRUPTED, StopReason.NAN)
    if last is not None and ended and state.epoch != saved[0]:
        saved = (state.epoch, elapsed())
        trainer.save(state, last, saved[1])
    # a checkpointed fit's time is the one its last.pt holds: resuming a finished fit (which
    # trains nothing) reports the same time, and counts neither the restore nor the writes
    seconds = saved[1] if last is not None and ended else elapsed()
    model.load_state_dict(state.best_weights)
    residual = None
    if config.white_box_fallback and config.val_fraction > 0 and reason != StopReason.INTERRUPTED:
        residual = choose_residual(model, trainer.monitor_errors, state.start_weights)
    details, extra, best_val = _after_fit(model, trainer, config, reason, residual, state)
    seconds += extra
    if checkpoint_dir is not None:
        save_atomic(copy.copy(model.state_dict()), Path(checkpoint_dir) / BEST)
    message = _message(reason, state)
    if reason == StopReason.NAN:
        warnings.warn(message, FitWarning, stacklevel=2)
    elif progress and reason == StopReason.INTERRUPTED:
        tqdm.write(message)
    trajectory = {k: np.array(v) for k, v in state.trajectory.items()}
    return FitResult(
        history=list(state.history),
        best_epoch=state.best_epoch,
        best_val_loss=best_val,
        initial_val_loss=state.initial_val,
        stopped_reason=reason,
        seconds=seconds,
        theta_trajectory=trajectory,
        message=message,
        residual=residual,
        details=details,
        val_error=_val_error(trainer, config, reason),
    )


def validation_error(model: Expert, train, config: FitConfig) -> float:
    """Return ``model``'s mean squared next-state error, as it is, on the validation split
    that a fit with ``config`` holds out of ``train`` (``FitResult.val_error``'s measure)."""
    return _mean_error(Trainer(model, dataset_tensors(train), config))


def _val_error(trainer: Trainer, config: FitConfig, reason: str) -> float | None:
    """The returned model's :func:`validation_error` (``FitResult.val_error``); None without
    a validation split or after Ctrl-C."""
    if config.val_fraction <= 0 or reason == StopReason.INTERRUPTED:
        return None
    return _mean_error(trainer)


def _mean_error(trainer: Trainer) -> float:
    return float(trainer.monitor_errors().double().mean())


def _polish(
    model: Expert, trainer: Trainer, config: FitConfig, reason: str, residual: str | None
) -> PolishRecord | None:
    """Polish the white-box theta (``config.polish_iterations`` steps) of a finished fit of a
    model of white boxes only, or of one whose residual the fall-back switched off with the
    fit's theta ("off": its white box alone, so polished as MWB is)."""
    finished = reason in (StopReason.CONVERGED, StopReason.MAX_EPOCHS)
    if not finished or config.polish_iterations < 1:
        return None
    if residual != "off" and scope_of(model) != WHITE_BOX_ONLY:
        return None
    idx = trainer.train_idx
    return polish(
        model,
        trainer.x[idx],
        trainer.u[idx],
        trainer.x_next[idx],
        trainer.train_loss,
        lambda: trainer.monitor()[0],
        config.polish_iterations,
    )


def _after_fit(model, trainer, config, reason, residual, state) -> tuple[dict, float, float]:
    """Polish the finished fit's theta (restoring its undetermined combinations), or restore
    an unpolished NMOE's along its warm start's directions; return (the fit's details, the
    seconds the polish or the restore took, the best validation loss after it)."""
    best_val, details = state.best_val, {}
    if (record := _polish(model, trainer, config, reason, residual)) is not None:
        details["polish"] = record.to_dict()
        best_val = min(best_val, record.val_after) if record.kept else best_val
        return details, record.seconds, best_val
    t0 = time.perf_counter()
    if (moved := _restore(model, trainer, config, reason)) is None:
        return details, 0.0, best_val  # nothing ran (a resumed finished fit adds no time)
    details["restored"] = moved.to_dict()
    return details, time.perf_counter() - t0, best_val


def _restore(model: Expert, trainer: Trainer, config: FitConfig, reason: str):
    """Move an unpolished model's white box (NMOE with its network kept) along the directions
    its warm start's data did not determine back to the initial values
    (:func:`graybox.fit.undetermined.move_to_initial`); None if it has none."""
    finished = reason in (StopReason.CONVERGED, StopReason.MAX_EPOCHS)
    path = theta_path(model)
    if not finished or config.polish_iterations < 1 or path is None:
        return None
    null = getattr(white_box_at(model, path), "undetermined", None)
    if null is None:
        return None
    return move_to_initial(model, path, null, trainer.train_loss, lambda: trainer.monitor()[0])


def _train(
    trainer: Trainer,
    state: TrainState,
    config: FitConfig,
    last: Path | None,
    elapsed,
    progress: bool,
    callback,
    desc: str,
) -> tuple[StopReason, tuple[int, float]]:
    """Run epochs until a stop; return the reason ("converged", "max_epochs", "nan",
    "interrupted") and (epoch, seconds) last written to ``last`` (at first: the state's)."""
    saved = state.epoch, state.seconds
    if trainer.converged(state):  # resumed from a fit that had converged: nothing left to do
        return StopReason.CONVERGED, saved
    last_saved = -float("inf")  # the first epoch is always written
    # disable=None: a bar on a terminal, none in logs (a bar per epoch would flood them)
    bar = tqdm(
        total=config.epochs,
        initial=state.epoch,
        disable=None if progress else True,
        desc=desc,
        unit="epoch",
        leave=False,
    )
    try:
        while state.epoch < config.epochs:
            record = trainer.epoch(state)
            if record is None:
                return StopReason.NAN, saved
            bar.update(1)
            bar.set_postfix(loss=f"{record.train_loss:.3g}", val_rmse=f"{record.val_rmse:.3g}")
            if last is not None and time.perf_counter() - last_saved >= config.checkpoint_seconds:
                saved = state.epoch, elapsed()
                trainer.save(state, last, saved[1])
                last_saved = time.perf_counter()
            if callback is not None:
                callback(state.epoch, record)
            if trainer.converged(state):
                return StopReason.CONVERGED, saved
        return StopReason.MAX_EPOCHS, saved
    except KeyboardInterrupt:
        return StopReason.INTERRUPTED, saved
    finally:
        bar.close()


def _message(reason: StopReason, state: TrainState) -> str:
    done, best = state.epoch, state.best_epoch
    if reason == StopReason.NAN:
        return (
            f"fit stopped: non-finite loss or gradient in epoch {done + 1}; restored the "
            f"weights of epoch {best}. Lower the learning rate or enable grad_clip."
        )
    if reason == StopReason.INTERRUPTED:
        return f"fit interrupted after {done} epochs; restored the weights of epoch {best}."
    return f"fit {reason} after {done} epochs; best epoch {best} (loss {state.best_val:.4g})."
