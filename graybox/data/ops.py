"""Operations on datasets: checks against a spec, non-finite rows, subsets, splits, tensors."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import torch

from graybox.data.chain import TRAJECTORY_SHARE, WINDOW, linked_share, window_ids
from graybox.data.dataset import Dataset
from graybox.errors import DataError
from graybox.spec.schema import SystemSpec


def check_widths(data: Dataset, spec: SystemSpec, robot_nx: int, what: str) -> None:
    """Raise DataError unless x/x_next have the robot's nx and u the spec's nu."""
    nu = len(spec.actuators)
    if data.x.shape[1] != robot_nx or data.u.shape[1] != nu:
        raise DataError(
            f"{what}: x has width {data.x.shape[1]} and u {data.u.shape[1]}, but "
            f"{spec.name} has nx = {robot_nx} ([q; v]) and nu = {nu} "
            f"({', '.join(spec.actuated_joints)})"
        )
    if data.mode is not None and ((data.mode < -1) | (data.mode >= len(spec.modes))).any():
        raise DataError(
            f"{what}: mode labels must lie in [-1, {len(spec.modes) - 1}] "
            f"({', '.join(spec.mode_names)}); got {sorted(set(data.mode.tolist()))}"
        )
    dt = data.meta.get("dt")
    if dt is not None and not math.isclose(float(dt), spec.simulation.dt, rel_tol=1e-9):
        raise DataError(
            f"{what}: the data's dt is {dt} s but {spec.name}'s is {spec.simulation.dt} s"
        )


UNIT_TOLERANCE = 1e-6  # |norm - 1| of a quaternion block beyond which a row is normalized


def normalize_units(
    data: Dataset, blocks, what: str, log: Callable[[str], None] = lambda s: None
) -> tuple[Dataset, int]:
    """Return ``data`` with every unit block of q (a quaternion, see
    :attr:`graybox.robot.Robot.unit_blocks`) in x and x_next at unit norm, and the number of
    rows that were not (beyond :data:`UNIT_TOLERANCE`; reported through ``log``).

    graybox normalizes such rows rather than refusing them: logged quaternions drift from
    unit norm by integration and rounding, and the direction is what the data mean.

    Raises:
        DataError: a block of (near) zero norm, which has no direction.
    """
    if not blocks:
        return data, 0
    x, x_next, bad = data.x.copy(), data.x_next.copy(), np.zeros(len(data), dtype=bool)
    worst = 0.0
    for arr in (x, x_next):
        for start, n in blocks:
            norm = np.linalg.norm(arr[:, start : start + n], axis=1)
            if np.any(norm < 1e-9):
                raise DataError(
                    f"{what}: {int((norm < 1e-9).sum())} row(s) hold a quaternion of zero norm "
                    f"(state columns {start}..{start + n - 1})"
                )
            off = np.abs(norm - 1.0) > UNIT_TOLERANCE
            worst = max(worst, float(np.abs(norm - 1.0).max()))
            bad |= off
            arr[off, start : start + n] /= norm[off, None]
    count = int(bad.sum())
    if count:
        log(
            f"{what}: {count} row(s) hold a quaternion whose norm is off 1 by more than "
            f"{UNIT_TOLERANCE:g} (at most {worst:.3g}); normalized"
        )
    return Dataset(x, data.u, x_next, data.mode, data.meta), count


def align_modes(data: Dataset, spec: SystemSpec, what: str) -> Dataset:
    """Return ``data`` with its mode labels as indices into ``spec.modes``, matched by contact
    set (not by name): graybox's own data names its modes as its spec does (``heel_toe``),
    a URDF-only spec names them by frames (``toe+heel``).

    The data's ``meta["mode_contacts"]`` gives each label's contact frames; a label whose set
    is none of the spec's becomes -1 (unknown). Without ``mode_contacts``, the data's mode
    names must be the spec's.

    Raises:
        DataError: labels outside the data's own modes, or names that cannot be matched.
    """
    if data.mode is None:
        return data
    contacts = data.meta.get("mode_contacts")
    names = data.meta.get("mode_names")
    if contacts is None:
        if names is not None and list(names) != list(spec.mode_names):
            raise DataError(
                f"{what}: the data's modes {list(names)} are not {spec.name}'s "
                f"{list(spec.mode_names)}, and the data does not say which "
                "contact frames each holds (meta mode_contacts)"
            )
        return data
    if ((data.mode < -1) | (data.mode >= len(contacts))).any():
        raise DataError(
            f"{what}: mode labels must lie in [-1, {len(contacts) - 1}] (the "
            f"data's {len(contacts)} modes)"
        )
    index = np.array([spec.mode_index(set(c)) for c in contacts] + [-1], dtype=np.int64)
    meta = dict(
        data.meta,
        mode_names=list(spec.mode_names),
        mode_contacts=[list(m.contacts) for m in spec.modes],
    )
    return Dataset(data.x, data.u, data.x_next, index[data.mode], meta)


def nonfinite_rows(data: Dataset) -> np.ndarray:
    """Return the indices of rows with NaN or inf in x, u or x_next."""
    bad = ~(
        np.isfinite(data.x).all(1) & np.isfinite(data.u).all(1) & np.isfinite(data.x_next).all(1)
    )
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
        raise DataError(
            f"{what}: {bad.size} row(s) hold NaN or inf (first: {first}); "
            "pass --drop-nonfinite to drop them"
        )
    return subset(data, np.setdiff1d(np.arange(len(data)), bad)), int(bad.size)


def concat(a: Dataset, b: Dataset) -> Dataset:
    """Return the transitions of ``a`` followed by those of ``b`` (``a``'s meta)."""
    mode = np.concatenate([a.mode, b.mode]) if a.mode is not None and b.mode is not None else None
    return Dataset(
        np.concatenate([a.x, b.x]),
        np.concatenate([a.u, b.u]),
        np.concatenate([a.x_next, b.x_next]),
        mode,
        a.meta,
    )


def subset(data: Dataset, idx: np.ndarray) -> Dataset:
    """Return the rows ``idx`` of ``data``."""
    mode = data.mode[idx] if data.mode is not None else None
    return Dataset(data.x[idx], data.u[idx], data.x_next[idx], mode, data.meta)


def take(
    data: Dataset, n: int | None, seed: int, log: Callable[[str], None] = lambda s: None
) -> Dataset:
    """Return ``n`` rows drawn without replacement with ``seed`` (all rows if n is None);
    ``log`` is told when the data hold fewer than ``n`` rows (all are then used).

    Independent samples give random rows. Trajectories (:mod:`graybox.data.chain`) give whole
    windows of WINDOW consecutive transitions in a random order, the last one cut to make
    ``n``: random rows of a log would each be a near copy of a neighbour left out, and the
    validation and test splits, which hold out windows of trajectories, would find none."""
    if n is not None and n < 1:
        raise DataError(f"--n-train must be positive, got {n}")
    if n is not None and n > len(data):
        log(f"--n-train {n}: the data hold only {len(data)} transitions; using all of them")
    if n is None or n >= len(data):
        return data
    rng = np.random.default_rng(seed)
    x, x_next = torch.as_tensor(data.x), torch.as_tensor(data.x_next)
    if linked_share(x, x_next) < TRAJECTORY_SHARE:
        return subset(data, np.sort(rng.choice(len(data), size=n, replace=False)))
    ids = window_ids(x, x_next).numpy()
    rank = np.argsort(rng.permutation(ids.max() + 1))[ids]  # each row's window's turn
    chosen = np.sort(np.lexsort((np.arange(len(ids)), rank))[:n])
    log(
        f"--n-train {n}: {len(np.unique(ids[chosen]))} windows of up to {WINDOW} consecutive "
        f"transitions of the data's {len(data)}"
    )
    return subset(data, chosen)


def tensors(data: Dataset) -> tuple[torch.Tensor, ...]:
    """Return (x, u, x_next[, mode]) as float64 / int64 tensors."""
    out = [torch.tensor(data.x), torch.tensor(data.u), torch.tensor(data.x_next)]
    if data.mode is not None:
        out.append(torch.tensor(data.mode))
    return tuple(out)


def effort_excess(
    u: np.ndarray, joints: Sequence[str], limits: Sequence[float]
) -> list[tuple[str, float, float, float]]:
    """Return (joint, limit, fraction of rows with |u| above it, largest |u|) for each joint
    whose logged effort u (N, len(joints)) exceeds its finite, positive limit somewhere."""
    out = []
    for j, (joint, limit) in enumerate(zip(joints, limits, strict=True)):
        if not (np.isfinite(limit) and limit > 0) or u.shape[0] == 0:
            continue
        size = np.abs(u[:, j])
        above = size > limit * (1 + 1e-9)
        if above.any():
            out.append((joint, float(limit), float(above.mean()), float(size.max())))
    return out


def angles_to_unit(data: Dataset, angles: Sequence[int]) -> Dataset:
    """Return ``data`` (read from a log: ``meta["state_names"]`` are its q, then v) whose x
    and x_next hold each continuous joint's (cos, sin) where the log holds its angle;
    ``angles`` index the log's q."""
    if not angles:
        return data

    def expand(x: np.ndarray) -> np.ndarray:
        parts, start = [], 0
        for k in angles:
            parts += [x[:, start:k], np.cos(x[:, k : k + 1]), np.sin(x[:, k : k + 1])]
            start = k + 1
        return np.concatenate([*parts, x[:, start:]], axis=1)

    names = list(data.meta["state_names"])  # the log's: q (angles) then v
    for k in sorted(angles, reverse=True):
        names[k : k + 1] = [f"{names[k]}:cos", f"{names[k]}:sin"]
    meta = {**data.meta, "state_names": names}
    return Dataset(expand(data.x), data.u, expand(data.x_next), data.mode, meta)
