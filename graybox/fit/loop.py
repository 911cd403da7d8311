"""The training loop: Adam on minibatches, validation, early stopping, checkpoints, resume.

Determinism: given ``FitConfig.seed`` the validation split and every minibatch order come
from one torch.Generator (its state is checkpointed, so a resumed run replays the same
batches); the model's initial weights come from the builders' ``seed``. With the same model
initialisation and seed, two fits on the CPU have identical histories.
"""

from __future__ import annotations

import copy
import dataclasses
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch
from tqdm.std import tqdm  # tqdm.auto warns in kernels without ipywidgets

from graybox.errors import DataError, GrayboxError
from graybox.fit.checkpoint import BEST, LAST, load, save_atomic
from graybox.fit.config import FitConfig, FitResult
from graybox.fit.evaluate import model_device, model_dtype, predict
from graybox.nn.expert import Expert
from graybox.nn.losses import loss
from graybox.nn.white_box import WhiteBoxExpert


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


def _white_boxes(model: Expert) -> dict[str, WhiteBoxExpert]:
    return {
        name or "white_box": m for name, m in model.named_modules() if isinstance(m, WhiteBoxExpert)
    }


def _optimizer(model: Expert, config: FitConfig) -> torch.optim.Adam:
    thetas = {id(m.theta) for m in _white_boxes(model).values()}
    params = [p for p in model.parameters() if p.requires_grad]
    groups = [
        {"params": [p for p in params if id(p) not in thetas], "weight_decay": config.weight_decay},
        {
            "params": [p for p in params if id(p) in thetas],
            "weight_decay": 0.0,
            "lr": config.theta_lr if config.theta_lr is not None else config.lr,
        },
    ]
    return torch.optim.Adam([g for g in groups if g["params"]], lr=config.lr)


def _snapshot(model: Expert) -> dict[str, torch.Tensor]:
    return {k: v.detach().clone() for k, v in model.state_dict().items()}


@torch.no_grad()
def _monitor(model, x, u, x_next, mode, config) -> tuple[float, float]:
    """Return (loss, RMSE in physical units) on a held-out set, in eval mode."""
    model.eval()
    value, n = 0.0, x.shape[0]
    for idx in torch.arange(n, device=x.device).split(4096):
        m = mode[idx] if mode is not None else None
        value += float(loss(model, x[idx], u[idx], x_next[idx], m, config.label_weight)) * len(idx)
    rmse = float((predict(model, x, u) - x_next).pow(2).mean().sqrt())
    return value / n, rmse


def fit(
    model: Expert,
    train,
    config: FitConfig | None = None,
    progress: bool = True,
    checkpoint_dir: str | Path | None = None,
    resume: bool = False,
    callback: Callable[[int, dict], None] | None = None,
) -> FitResult:
    """Train ``model`` in place on (x, u, x_next[, mode]) and return the run's record.

    Args:
        model: any Expert; its loss is chosen by ``graybox.nn.loss``.
        train: a TensorDataset (or tuple) of x (N, nx), u (N, nu), x_next (N, nx) and optional
            integer contact-mode labels (N,) (-1 = unknown). Moved to the model's device and
            dtype (that of its network weights; see ``model_dtype``).
        config: settings (FitConfig() if None).
        progress: show a tqdm bar with the training loss and validation RMSE.
        checkpoint_dir: if given, ``last.pt`` (resume point: model, optimizer, scheduler, RNG,
            epoch, history) is written atomically after every epoch and ``best.pt`` (the best
            model state_dict) on return.
        resume: continue from ``checkpoint_dir/last.pt`` if it exists.
        callback: called as ``callback(epoch, record)`` after each epoch (and its checkpoint).

    Returns:
        FitResult; the model holds the best weights (lowest monitored loss). A non-finite loss
        stops the fit ("nan", with a FitWarning); Ctrl-C stops it ("interrupted") without
        re-raising.
    """
    config = config if config is not None else FitConfig()
    start = time.perf_counter()
    dtype, device = model_dtype(model), model_device(model)
    tensors = dataset_tensors(train)
    x, u, x_next = (t.to(device, dtype) for t in tensors[:3])
    mode = tensors[3].to(device).long() if len(tensors) == 4 else None
    n = x.shape[0]
    gen = torch.Generator().manual_seed(config.seed)
    perm = torch.randperm(n, generator=gen)
    n_val = int(round(config.val_fraction * n)) if config.val_fraction > 0 else 0
    if n - n_val < 1 or (config.val_fraction > 0 and n_val < 1):
        raise DataError(f"{n} samples cannot be split with val_fraction={config.val_fraction}")
    val_idx, train_idx = perm[:n_val].to(device), perm[n_val:].to(device)
    mon_idx = val_idx if n_val else train_idx
    mon = (x[mon_idx], u[mon_idx], x_next[mon_idx], mode[mon_idx] if mode is not None else None)

    optimizer = _optimizer(model, config)
    plateau = config.lr_schedule
    scheduler = (
        torch.optim.lr_scheduler.ReduceLROnPlateau(
            optimizer, factor=plateau.factor, patience=plateau.patience, min_lr=plateau.min_lr
        )
        if plateau is not None
        else None
    )
    white_boxes = _white_boxes(model)
    last_path = Path(checkpoint_dir) / LAST if checkpoint_dir is not None else None

    if resume and last_path is not None and last_path.is_file():
        state = load(last_path)
        model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        if scheduler is not None and state["scheduler"] is not None:
            scheduler.load_state_dict(state["scheduler"])
        gen.set_state(state["generator"])
        run = {
            k: state[k]
            for k in (
                "epoch",
                "history",
                "trajectory",
                "best_val",
                "best_epoch",
                "bad_epochs",
                "initial_val",
            )
        }
        best_state = state["best_state"]
    else:
        initial_val, _ = _monitor(model, *mon, config)
        run = {
            "epoch": 0,
            "history": [],
            "best_val": initial_val,
            "best_epoch": 0,
            "bad_epochs": 0,
            "initial_val": initial_val,
            "trajectory": {k: [wb.physical().tolist()] for k, wb in white_boxes.items()},
        }
        best_state = _snapshot(model)

    def payload() -> dict:
        return {
            "format": 1,
            "model": model.state_dict(),
            "optimizer": optimizer.state_dict(),
            "scheduler": scheduler.state_dict() if scheduler is not None else None,
            "generator": gen.get_state(),
            "best_state": best_state,
            "config": dataclasses.asdict(config),
            **run,
        }

    reason = "max_epochs"
    last_saved, saved_epoch = -float("inf"), run["epoch"]  # the first epoch is always written
    # disable=None: a bar on a terminal, none in logs (a bar per epoch would flood them)
    bar = tqdm(
        total=config.epochs,
        initial=run["epoch"],
        disable=None if progress else True,
        desc="fit",
        unit="epoch",
        leave=False,
    )
    already = config.patience is not None and run["bad_epochs"] >= config.patience
    if already:  # resumed from a fit that had converged: nothing left to train
        reason = "converged"
    try:
        while not already and run["epoch"] < config.epochs:
            t0 = time.perf_counter()
            model.train()
            order = train_idx[torch.randperm(len(train_idx), generator=gen).to(device)]
            total, finite = 0.0, True
            for idx in order.split(config.batch_size):
                optimizer.zero_grad(set_to_none=True)
                value = loss(
                    model,
                    x[idx],
                    u[idx],
                    x_next[idx],
                    mode[idx] if mode is not None else None,
                    config.label_weight,
                )
                if not torch.isfinite(value):
                    finite = False
                    break
                value.backward()
                if config.grad_clip is not None:
                    norm = torch.nn.utils.clip_grad_norm_(model.parameters(), config.grad_clip)
                    if not torch.isfinite(norm):
                        finite = False
                        break
                optimizer.step()
                total += float(value.detach()) * len(idx)
            val_loss, val_rmse = _monitor(model, *mon, config) if finite else (np.nan, np.nan)
            if not np.isfinite(val_loss):
                reason = "nan"
                break
            run["epoch"] += 1
            lr = optimizer.param_groups[0]["lr"]
            record = {
                "epoch": run["epoch"],
                "train_loss": total / len(train_idx),
                "val_loss": val_loss,
                "val_rmse": val_rmse,
                "lr": lr,
                "time": time.perf_counter() - t0,
            }
            run["history"].append(record)
            for k, wb in white_boxes.items():
                run["trajectory"][k].append(wb.physical().tolist())
            if val_loss < run["best_val"]:
                run["best_val"], run["best_epoch"], run["bad_epochs"] = val_loss, run["epoch"], 0
                best_state = _snapshot(model)
            else:
                run["bad_epochs"] += 1
            if scheduler is not None:
                scheduler.step(val_loss)
            bar.update(1)
            bar.set_postfix(loss=f"{record['train_loss']:.3g}", val_rmse=f"{val_rmse:.3g}")
            if last_path is not None and (
                time.perf_counter() - last_saved >= config.checkpoint_seconds
            ):
                save_atomic(payload(), last_path)
                last_saved, saved_epoch = time.perf_counter(), run["epoch"]
            if callback is not None:
                callback(run["epoch"], record)
            if config.patience is not None and run["bad_epochs"] >= config.patience:
                reason = "converged"
                break
    except KeyboardInterrupt:
        reason = "interrupted"
    finally:
        bar.close()

    # last.pt holds a completed epoch (an interrupted epoch's partial updates are discarded);
    # a fit that ended normally writes its final state if the throttle skipped it.
    if last_path is not None and reason != "interrupted" and saved_epoch != run["epoch"]:
        save_atomic(payload(), last_path)
    model.load_state_dict(best_state)
    if checkpoint_dir is not None:
        save_atomic(copy.copy(best_state), Path(checkpoint_dir) / BEST)
    message = _message(reason, run)
    if reason == "nan":
        warnings.warn(message, FitWarning, stacklevel=2)
    elif progress and reason == "interrupted":
        tqdm.write(message)
    return FitResult(
        history=list(run["history"]),
        best_epoch=run["best_epoch"],
        best_val_loss=run["best_val"],
        initial_val_loss=run["initial_val"],
        stopped_reason=reason,
        seconds=time.perf_counter() - start,
        theta_trajectory={k: np.array(v) for k, v in run["trajectory"].items()},
        message=message,
    )


def _message(reason: str, run: dict) -> str:
    done, best = run["epoch"], run["best_epoch"]
    if reason == "nan":
        return (
            f"fit stopped: non-finite loss or gradient in epoch {done + 1}; restored the "
            f"weights of epoch {best}. Lower the learning rate or enable grad_clip."
        )
    if reason == "interrupted":
        return f"fit interrupted after {done} epochs; restored the weights of epoch {best}."
    if reason not in ("converged", "max_epochs"):
        raise GrayboxError(f"unknown stop reason {reason!r}")
    return f"fit {reason} after {done} epochs; best epoch {best} (loss {run['best_val']:.4g})."
