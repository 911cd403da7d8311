"""Preparing datasets for identification: checks, non-finite rows, training subsets."""

from __future__ import annotations

import math

import numpy as np
import torch

from graybox.data.dataset import Dataset
from graybox.errors import DataError
from graybox.spec.schema import SystemSpec


def check_widths(data: Dataset, spec: SystemSpec, robot_nx: int, what: str) -> None:
    """Raise DataError unless x/x_next have the robot's nx and u the spec's nu."""
    nu = len(spec.actuators)
    if data.x.shape[1] != robot_nx or data.u.shape[1] != nu:
        raise DataError(f"{what}: x has width {data.x.shape[1]} and u {data.u.shape[1]}, but "
                        f"{spec.name} has nx = {robot_nx} ([q; v]) and nu = {nu} "
                        f"({', '.join(spec.actuated_joints)})")
    if data.mode is not None and ((data.mode < -1) | (data.mode >= len(spec.modes))).any():
        raise DataError(f"{what}: mode labels must lie in [-1, {len(spec.modes) - 1}] "
                        f"({', '.join(spec.mode_names)}); got {sorted(set(data.mode.tolist()))}")
    dt = data.meta.get("dt")
    if dt is not None and not math.isclose(float(dt), spec.simulation.dt, rel_tol=1e-9):
        raise DataError(f"{what}: the data's dt is {dt} s but {spec.name}'s is "
                        f"{spec.simulation.dt} s")
    names = data.meta.get("mode_names")
    if names is not None and data.mode is not None and list(names) != list(spec.mode_names):
        raise DataError(f"{what}: the data's modes {list(names)} are not {spec.name}'s "
                        f"{list(spec.mode_names)}")


def nonfinite_rows(data: Dataset) -> np.ndarray:
    """Return the indices of rows with NaN or inf in x, u or x_next."""
    bad = ~(np.isfinite(data.x).all(1) & np.isfinite(data.u).all(1)
            & np.isfinite(data.x_next).all(1))
    return np.flatnonzero(bad)


def finite(data: Dataset, what: str, drop: bool) -> tuple[Dataset, int]:
    """Return (data without non-finite rows, how many were dropped).

    Raises:
        DataError: non-finite rows exist and ``drop`` is False (count and first indices).
    """
    bad = nonfinite_rows(data)
    if bad.size == 0:
        return data, 0
    if not drop:
        first = ", ".join(map(str, bad[:5]))
        raise DataError(f"{what}: {bad.size} row(s) hold NaN or inf (first: {first}); "
                        "pass --drop-nonfinite to drop them")
    return subset(data, np.setdiff1d(np.arange(len(data)), bad)), int(bad.size)


def subset(data: Dataset, idx: np.ndarray) -> Dataset:
    """Return the rows ``idx`` of ``data``."""
    mode = data.mode[idx] if data.mode is not None else None
    return Dataset(data.x[idx], data.u[idx], data.x_next[idx], mode, data.meta)


def take(data: Dataset, n: int | None, seed: int) -> Dataset:
    """Return ``n`` rows drawn without replacement with ``seed`` (all rows if n is None)."""
    if n is None or n >= len(data):
        return data
    if n < 1:
        raise DataError(f"--n-train must be positive, got {n}")
    idx = np.sort(np.random.default_rng(seed).choice(len(data), size=n, replace=False))
    return subset(data, idx)


def split(data: Dataset, test_fraction: float, seed: int) -> tuple[Dataset, Dataset]:
    """Return (train, test) with ``test_fraction`` of the rows held out, drawn with ``seed``."""
    perm = np.random.default_rng(seed).permutation(len(data))
    n_test = max(1, int(round(test_fraction * len(data))))
    return subset(data, np.sort(perm[n_test:])), subset(data, np.sort(perm[:n_test]))


def tensors(data: Dataset) -> tuple[torch.Tensor, ...]:
    """Return (x, u, x_next[, mode]) as float64 / int64 tensors."""
    out = [torch.tensor(data.x), torch.tensor(data.u), torch.tensor(data.x_next)]
    if data.mode is not None:
        out.append(torch.tensor(data.mode))
    return tuple(out)
