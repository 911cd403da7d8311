"""The validation split: random rows for independent samples, whole windows for trajectories.

Neighbouring transitions of a trajectory are nearly copies of each other. Held out row by
row, every validation sample has its twin in the training split, and a network that
memorises the training data looks as good on validation as on training: the epoch chosen,
and the white-box fall-back (:mod:`graybox.fit.fallback`), would then both be blind to
overfitting. Where the data are trajectories (consecutive transitions linked by
``x_next[i] == x[i+1]``, as a log or an MBRL buffer is), the split therefore holds out whole
windows of consecutive transitions instead.

Windows are :data:`graybox.data.chain.WINDOW` transitions long (shorter only at a
trajectory's end), and a random selection of them, drawn with the fit's generator, makes up
``fraction`` of the data.
Independently drawn transitions keep the random-row split, bit for bit as before.

The same holds for the test set that ``graybox sysid`` holds out of a log given without
``--test`` (:func:`holdout_split`): random rows of a trajectory would each have a neighbour 1
period away in the training data, so the test RMSE would be the training one. It holds out
windows of :data:`TEST_WINDOW` transitions, long enough for the report's 50-step rollouts.
"""

from __future__ import annotations

import numpy as np
import torch

from graybox.data.chain import TRAJECTORY_SHARE, linked_share, window_ids
from graybox.errors import DataError

TEST_WINDOW = 64  # transitions per held-out test window (a 50-step rollout fits in one)
TEST_WINDOWS = 3  # at least this many test windows: a short log's are shorter


def validation_split(
    x: torch.Tensor, x_next: torch.Tensor, n_val: int, generator: torch.Generator
) -> tuple[torch.Tensor, torch.Tensor]:
    """Return (train rows, validation rows) with about ``n_val`` validation rows.

    Random rows (one ``randperm`` of the generator, as before) unless the data are
    trajectories; then whole windows (see the module docstring). The generator is advanced
    by the same draw either way, so the minibatches that follow do not depend on the choice.
    """
    n = x.shape[0]
    perm = torch.randperm(n, generator=generator)
    if n_val == 0 or linked_share(x, x_next) < TRAJECTORY_SHARE:
        return perm[n_val:], perm[:n_val]
    ids = window_ids(x, x_next)
    order = torch.randperm(
        int(ids.max()) + 1, generator=torch.Generator().manual_seed(int(perm[0]))
    )
    held = _held_windows(ids, order, n_val)
    rows = torch.arange(n)
    return rows[~held], rows[held]


def _held_windows(
    ids: torch.Tensor, order: torch.Tensor, n_held: int, nearest: bool = False
) -> torch.Tensor:
    """Return which rows (N,) lie in the first windows of ``order`` that hold ``n_held`` rows:
    the last of them completes the count, or (``nearest``) the count of windows whose rows
    come nearest to it, at least one. The last row stays out if all would be held."""
    held_by = torch.bincount(ids)[order].cumsum(0)
    k = int(torch.searchsorted(held_by, n_held)) + 1
    if nearest:
        k = int(torch.argmin((held_by - n_held).abs())) + 1
    taken = order[:k]
    held = torch.isin(ids, taken)
    if bool(held.all()):  # one window holds everything: keep the last row for training
        held[-1] = False
    return held


def holdout_window(n: int, fraction: float) -> int:
    """Return the length of the test windows that hold out ``fraction`` of ``n`` transitions:
    :data:`TEST_WINDOW`, shorter where fewer than :data:`TEST_WINDOWS` would fit."""
    return min(TEST_WINDOW, max(1, _n_held(n, fraction) // TEST_WINDOWS))


def _n_held(n: int, fraction: float) -> int:
    """The test rows that ``fraction`` of ``n`` asks for (at least one)."""
    return max(1, int(round(fraction * n)))


def holdout_split(
    x: np.ndarray, x_next: np.ndarray, fraction: float, seed: int
) -> tuple[np.ndarray, np.ndarray, int]:
    """Return (train rows, test rows, test windows) with about ``fraction`` of the rows held
    out, drawn with ``seed``: random rows of independent transitions (one permutation, the
    draw graybox made for every kind of data before; windows 0), or, for trajectories, the
    count of whole windows of :data:`TEST_WINDOW` consecutive transitions nearest to it (see
    the module docstring; shorter windows where the test set would hold fewer than
    :data:`TEST_WINDOWS`). Rows are sorted."""
    n = x.shape[0]
    n_test = _n_held(n, fraction)
    rng = np.random.default_rng(seed)
    xt, xnt = torch.as_tensor(x), torch.as_tensor(x_next)
    if linked_share(xt, xnt) < TRAJECTORY_SHARE:
        perm = rng.permutation(n)
        return np.sort(perm[n_test:]), np.sort(perm[:n_test]), 0
    ids = window_ids(xt, xnt, holdout_window(n, fraction))
    order = torch.as_tensor(rng.permutation(int(ids.max()) + 1))
    held = _held_windows(ids, order, n_test, nearest=True).numpy()
    rows = np.arange(n)
    return rows[~held], rows[held], len(np.unique(ids.numpy()[held]))


def fit_split(
    x: torch.Tensor, x_next: torch.Tensor, val_fraction: float, generator: torch.Generator
) -> tuple[torch.Tensor, torch.Tensor]:
    """Return a fit's (train rows, monitored rows): ``val_fraction`` of the rows held out by
    :func:`validation_split` with ``generator`` (the fit's own, seeded with its
    ``FitConfig.seed``), the training rows themselves when ``val_fraction`` is 0. Work done
    before a fit (a warm start's pretraining) passes a generator seeded alike to get the
    same split."""
    n = x.shape[0]
    n_val = int(round(val_fraction * n)) if val_fraction > 0 else 0
    if n - n_val < 1 or (val_fraction > 0 and n_val < 1):
        raise DataError(f"{n} samples cannot be split with val_fraction={val_fraction}")
    train, val = validation_split(x, x_next, n_val, generator)
    return (train, val) if n_val else (train, train)
