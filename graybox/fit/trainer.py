"""The trainer: one epoch of Adam on minibatches, validation, best-weights bookkeeping, and the
checkpoint of its typed state.

:class:`Trainer` holds what does not change during a fit (the model, the data split, the
optimizer, the schedule, the RNG); :class:`TrainState` holds what does (epoch, history, best
weights, early-stopping counter, parameter trajectories) and is what a checkpoint stores.
The loop that drives it (progress, throttled checkpoints, Ctrl-C) is :func:`graybox.fit.fit`.

Determinism: given ``FitConfig.seed`` the validation split and every minibatch order come
from one torch.Generator (its state is checkpointed, so a resumed run replays the same
batches).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from graybox.fit.checkpoint import load, save_atomic
from graybox.fit.config import EpochRecord, FitConfig
from graybox.fit.evaluate import model_device, model_dtype, predict
from graybox.fit.rollout import rollout_loss, window_starts
from graybox.fit.split import fit_split
from graybox.nn.expert import Expert
from graybox.nn.manifold import state_errors, state_rmse

CHECKPOINT_FORMAT = 1


@dataclass
class TrainState:
    """The changing state of a fit (what ``last.pt`` stores besides the optimizer's).

    Attributes:
        epoch: completed epochs.
        history: one record per completed epoch.
        best_val: the lowest monitored loss so far (the initial loss before any epoch).
        best_epoch: the epoch that reached it (0: the initial weights).
        bad_epochs: epochs since the last improvement (early stopping).
        initial_val: the monitored loss before training.
        trajectory: per white-box module path, its physical parameters before training and
            after each epoch.
        best_weights: the model state_dict of ``best_epoch``.
        seconds: wall time spent in earlier calls of a resumed fit [s].
        start_weights: the model state_dict before any epoch (the warm start: the white-box
            fall-back may go back to it, :mod:`graybox.fit.fallback`).
    """

    best_val: float
    initial_val: float
    trajectory: dict[str, list[list[float]]]
    best_weights: dict[str, torch.Tensor]
    epoch: int = 0
    history: list[EpochRecord] = field(default_factory=list)
    best_epoch: int = 0
    bad_epochs: int = 0
    seconds: float = 0.0
    start_weights: dict[str, torch.Tensor] | None = None


def _snapshot(model: Expert) -> dict[str, torch.Tensor]:
    return {k: v.detach().clone() for k, v in model.state_dict().items()}


def _optimizer(model: Expert, config: FitConfig) -> torch.optim.Adam:
    """Adam with the white boxes' theta in its own group (own lr, never weight-decayed)."""
    thetas = {id(m.theta) for m in model.white_boxes().values()}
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


class Trainer:
    """Trains ``model`` in place on (x, u, x_next[, mode]) tensors, one epoch at a time.

    Args:
        model: any Expert; its objective is its own ``loss`` method.
        tensors: checked (x, u, x_next[, mode]) (see ``graybox.fit.dataset_tensors``); moved
            to the model's device and dtype.
        config: the fit settings.
    """

    def __init__(self, model: Expert, tensors: tuple[torch.Tensor, ...], config: FitConfig):
        self.model, self.config = model, config
        dtype, device = model_dtype(model), model_device(model)
        self.x, self.u, self.x_next = (t.to(device, dtype) for t in tensors[:3])
        self.mode = tensors[3].to(device).long() if len(tensors) == 4 else None
        n = self.x.shape[0]
        self.generator = torch.Generator().manual_seed(config.seed)
        train_idx, val_idx = fit_split(self.x, self.x_next, config.val_fraction, self.generator)
        self.train_idx, self.monitor_idx = train_idx.to(device), val_idx.to(device)
        self.optimizer = _optimizer(model, config)
        plateau = config.lr_schedule
        self.scheduler = (
            torch.optim.lr_scheduler.ReduceLROnPlateau(
                self.optimizer,
                factor=plateau.factor,
                patience=plateau.patience,
                min_lr=plateau.min_lr,
            )
            if plateau is not None
            else None
        )
        self.white_boxes = model.white_boxes()
        self.windows = torch.zeros(0, dtype=torch.long)
        if config.rollout_horizon > 1 and config.rollout_weight > 0:
            in_train = torch.zeros(n, dtype=torch.bool, device=device)
            in_train[self.train_idx] = True
            self.windows = window_starts(self.x, self.x_next, config.rollout_horizon, in_train)

    def _batch(self, idx: torch.Tensor) -> tuple:
        mode = self.mode[idx] if self.mode is not None else None
        return self.x[idx], self.u[idx], self.x_next[idx], mode

    @torch.no_grad()
    def _loss(self, idx: torch.Tensor) -> float:
        """Return the model's loss on the rows ``idx``, in eval mode (chunks of 4096)."""
        self.model.eval()
        value = 0.0
        for chunk in idx.split(4096):
            loss = self.model.loss(*self._batch(chunk), self.config.label_weight)
            value += float(loss) * len(chunk)
        return value / len(idx)

    @torch.no_grad()
    def monitor(self) -> tuple[float, float]:
        """Return (loss, RMSE in physical units) on the monitored split, in eval mode."""
        value = self._loss(self.monitor_idx)
        x, u, x_next, _ = self._batch(self.monitor_idx)
        rmse = state_rmse(predict(self.model, x, u), x_next, self.model.unit_blocks)
        return value, rmse

    def train_loss(self) -> float:
        """Return the model's loss on the whole training split, in eval mode."""
        return self._loss(self.train_idx)

    @torch.no_grad()
    def monitor_errors(self) -> torch.Tensor:
        """Return each monitored sample's squared next-state error (N_val,), in eval mode
        (:func:`graybox.nn.manifold.state_errors`)."""
        x, u, x_next, _ = self._batch(self.monitor_idx)
        return state_errors(predict(self.model, x, u), x_next, self.model.unit_blocks).cpu()

    def start(self) -> TrainState:
        """Return the state before any epoch (the initial monitored loss and weights)."""
        initial, _ = self.monitor()
        weights = _snapshot(self.model)
        return TrainState(
            best_val=initial,
            initial_val=initial,
            trajectory={k: [wb.physical().tolist()] for k, wb in self.white_boxes.items()},
            best_weights=weights,
            start_weights=weights,
        )

    def train_epoch(self) -> float | None:
        """Run one pass of minibatch updates; return the mean training loss, None if a loss or
        gradient was not finite (the epoch then stops where it was)."""
        self.model.train()
        order = self.train_idx[
            torch.randperm(len(self.train_idx), generator=self.generator).to(self.train_idx.device)
        ]
        total = 0.0
        for idx in order.split(self.config.batch_size):
            self.optimizer.zero_grad(set_to_none=True)
            value = self.model.loss(*self._batch(idx), self.config.label_weight)
            if len(self.windows):
                value = value + self.config.rollout_weight * self._rollout(len(idx))
            if not torch.isfinite(value):
                return None
            value.backward()
            if self.config.grad_clip is not None:
                norm = torch.nn.utils.clip_grad_norm_(
                    self.model.parameters(), self.config.grad_clip
                )
                if not torch.isfinite(norm):
                    return None
            self.optimizer.step()
            total += float(value.detach()) * len(idx)
        return total / len(self.train_idx)

    def _rollout(self, n: int) -> torch.Tensor:
        """The multi-step loss on ``n`` windows drawn from the training split."""
        pick = torch.randint(len(self.windows), (n,), generator=self.generator)
        starts = self.windows[pick.to(self.windows.device)]
        return rollout_loss(
            self.model, self.x, self.u, self.x_next, starts, self.config.rollout_horizon
        )

    def epoch(self, state: TrainState) -> EpochRecord | None:
        """Train one epoch, monitor it and update ``state``; None (state unchanged) if it was
        not finite."""
        t0 = time.perf_counter()
        train_loss = self.train_epoch()
        val_loss, val_rmse = self.monitor() if train_loss is not None else (np.nan, np.nan)
        if not np.isfinite(val_loss):
            return None
        state.epoch += 1
        record = EpochRecord(
            state.epoch,
            train_loss,
            val_loss,
            val_rmse,
            self.optimizer.param_groups[0]["lr"],
            time.perf_counter() - t0,
        )
        state.history.append(record)
        for k, wb in self.white_boxes.items():
            state.trajectory[k].append(wb.physical().tolist())
        if val_loss < state.best_val:
            state.best_val, state.best_epoch, state.bad_epochs = val_loss, state.epoch, 0
            state.best_weights = _snapshot(self.model)
        else:
            state.bad_epochs += 1
        if self.scheduler is not None:
            self.scheduler.step(val_loss)
        return record

    def converged(self, state: TrainState) -> bool:
        """Return whether early stopping ends the fit (``patience`` epochs without progress)."""
        return self.config.patience is not None and state.bad_epochs >= self.config.patience

    def save(self, state: TrainState, path: Path, seconds: float) -> None:
        """Write the resume point (model, optimizer, schedule, RNG and ``state``) atomically;
        ``seconds`` is the fit's wall time so far, all calls included."""
        payload = {
            "format": CHECKPOINT_FORMAT,
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "scheduler": self.scheduler.state_dict() if self.scheduler is not None else None,
            "generator": self.generator.get_state(),
            "config": dataclasses.asdict(self.config),
            "epoch": state.epoch,
            "history": [dataclasses.asdict(r) for r in state.history],
            "trajectory": state.trajectory,
            "best_val": state.best_val,
            "best_epoch": state.best_epoch,
            "bad_epochs": state.bad_epochs,
            "initial_val": state.initial_val,
            "best_state": state.best_weights,
            "start_state": state.start_weights,
            "seconds": seconds,
        }
        save_atomic(payload, path)

    def restore(self, path: Path) -> TrainState:
        """Load a resume point written by :meth:`save`; return its state."""
        saved = load(path)
        self.model.load_state_dict(saved["model"])
        self.optimizer.load_state_dict(saved["optimizer"])
        if self.scheduler is not None and saved["scheduler"] is not None:
            self.scheduler.load_state_dict(saved["scheduler"])
        self.generator.set_state(saved["generator"])
        return TrainState(
            best_val=saved["best_val"],
            initial_val=saved["initial_val"],
            trajectory=saved["trajectory"],
            best_weights=saved["best_state"],
            epoch=saved["epoch"],
            history=[EpochRecord(**r) for r in saved["history"]],
            best_epoch=saved["best_epoch"],
            bad_epochs=saved["bad_epochs"],
            seconds=float(saved.get("seconds", 0.0)),
            start_weights=saved.get("start_state"),
        )
