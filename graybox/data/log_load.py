"""Training or test data from files: NPZ transitions, or trajectory logs made into them.

:func:`load_transitions` is the one entry point that ``graybox sysid --data/--test`` uses.
Each file is a trajectory log (a ``.csv``, or an ``.npz`` with a ``t`` array;
:mod:`graybox.data.log`) or an NPZ of transitions (:mod:`graybox.data.dataset`); which one
is detected per file. Logs become transitions as :mod:`graybox.data.log_prepare` describes.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from graybox._version import __version__
from graybox.data import log_prepare as P
from graybox.data import ops as D
from graybox.data.dataset import Dataset, load_npz
from graybox.data.derivatives import VelocityEstimator, choose_window, velocities
from graybox.data.log import LogColumns, Trajectory, is_log, read_log, read_table
from graybox.errors import DataError, UsageError

AUTO = "auto"


@dataclass(frozen=True)
class LogOptions:
    """How logs become transitions.

    Attributes:
        dt: the resampling period [s]; None: the log's own (see ``log_prepare.choose_dt``).
        dt_label: how messages name ``dt`` (``--dt``, or the spec's dt).
        input_delay: the input delay [periods], or ``"auto"`` (picked in 0..max_delay).
        max_delay: the largest delay ``auto`` tries.
        velocity: the estimator for logs without ``v:`` columns.
        window: the Savitzky–Golay window [samples]; None: chosen per log by
            :func:`graybox.data.derivatives.choose_window`.
        positions: how positions are interpolated when resampling.
        drop_nonfinite: drop log rows holding NaN or inf (else refuse them).
        angles: the q columns that are continuous joints' angles: unwrapped per episode
            before resampling, and each given to the transitions as (cos, sin), Pinocchio's
            coordinates (``Robot.angle_coordinates``).
    """

    dt: float | None = None
    dt_label: str = "--dt"
    input_delay: int | Literal["auto"] = 0
    max_delay: int = P.MAX_AUTO_DELAY
    velocity: VelocityEstimator = VelocityEstimator.SAVGOL
    window: int | None = None
    positions: P.PositionInterpolation = P.PositionInterpolation.CUBIC
    drop_nonfinite: bool = False
    angles: tuple[int, ...] = ()


def parse_input_delay(text: str | int) -> int | Literal["auto"]:
    """Return ``--input-delay``'s value: a count of periods >= 0, or ``"auto"``."""
    if str(text).strip().lower() == AUTO:
        return AUTO
    try:
        steps = int(str(text))
    except ValueError:
        steps = -1
    if steps < 0:
        raise UsageError(f"--input-delay must be a whole number of periods >= 0 or auto: {text!r}")
    return steps


def split_paths(paths: str | os.PathLike | Sequence[str | os.PathLike]) -> list[str]:
    """Return the files of ``--data a.csv,b.csv`` (a string) or of a sequence of paths."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [p for p in os.fspath(paths).split(",") if p.strip()]
    out = [os.fspath(p).strip() for p in paths]
    missing = [p for p in out if not os.path.isfile(p)]
    if missing:
        raise DataError(f"no such data file: {', '.join(missing)}")
    return out


def data_dt(paths) -> float | None:
    """Return the sample period the files state: a transition file's ``meta.dt``, else the
    first log's median time step (rounded as ``log_prepare.choose_dt`` does)."""
    for path in split_paths(paths):
        if not is_log(path):
            dt = load_npz(path).meta.get("dt")
            if dt:
                return float(dt)
            continue
        names, t = _times(path)
        if t.size > 1:
            return P.choose_dt(float(np.median(np.diff(t))), None, path)
    return None


def _times(path: str):
    names, table = read_table(path, skip=lambda name: name != "t")
    if "t" not in names:
        raise DataError(f"{path}: missing columns: t")
    return names, table[:, names.index("t")]


def load_transitions(
    paths,
    state_names: Sequence[str],
    input_names: Sequence[str],
    options: LogOptions | None = None,
) -> Dataset:
    """Read ``paths`` (files, or one comma-separated string) into one transition dataset.

    Args:
        paths: the files: logs and NPZ transition files, detected per file.
        state_names: the system's state names (``Simulator.state_names``).
        input_names: its actuated joints, in input order.
        options: how logs become transitions.

    Returns:
        The transitions; ``meta`` holds dt, state_names, input_names and, for logs,
        ``input_delay_steps`` and ``log`` (how they were prepared).

    Raises:
        DataError: a file that cannot be used (names the file and its column or row).
        UsageError: an input delay for transition files, which have no time axis.
    """
    options = options or LogOptions()
    files = split_paths(paths)
    logs = [p for p in files if is_log(p)]
    sets = [load_npz(p) for p in files if p not in logs]
    if sets and logs:
        raise DataError(f"give logs or transition files, not both: {', '.join(files)}")
    if sets:
        if options.input_delay not in (0, AUTO):
            raise UsageError("--input-delay applies to trajectory logs, not to NPZ transitions")
        return _concat(sets, files)
    return _from_logs(logs, LogColumns.of(state_names, input_names), options)


def _concat(sets: list[Dataset], files: list[str]) -> Dataset:
    first = sets[0]
    for other, path in zip(sets[1:], files[1:]):
        if other.x.shape[1] != first.x.shape[1] or other.u.shape[1] != first.u.shape[1]:
            raise DataError(
                f"{path}: x/u widths {other.x.shape[1]}/{other.u.shape[1]} differ from "
                f"{files[0]}'s {first.x.shape[1]}/{first.u.shape[1]}"
            )
    modes = [s.mode for s in sets]
    mode = np.concatenate(modes) if all(m is not None for m in modes) else None
    return Dataset(
        np.concatenate([s.x for s in sets]),
        np.concatenate([s.u for s in sets]),
        np.concatenate([s.x_next for s in sets]),
        mode,
        first.meta,
    )


def _from_logs(files: list[str], columns: LogColumns, options: LogOptions) -> Dataset:
    episodes: list[Trajectory] = []
    dropped, ignored = 0, []
    for path in files:
        more, n_bad = read_log(
            path, columns, drop_nonfinite=options.drop_nonfinite, ignored=ignored
        )
        episodes += [_unwrapped(tr, options.angles) for tr in more]
        dropped += n_bad
    what = ", ".join(files)
    period = P.median_period(episodes)
    dt = P.choose_dt(period, options.dt, what, options.dt_label)
    pieces = [piece for tr in episodes for piece in P.split_gaps(tr, dt)]
    if not pieces:
        raise DataError(f"{what}: no episode has two samples within {P.MAX_GAP_PERIODS} periods")
    floating = columns.floating
    grid = [P.resample(tr, dt, floating=floating, positions=options.positions) for tr in pieces]
    window = options.window
    if window is None and options.velocity == VelocityEstimator.SAVGOL:
        window = choose_window([tr.q for tr in grid if tr.v is None])
    ready = [_with_velocities(tr, dt, floating, options.velocity, window) for tr in grid]
    delay = options.input_delay
    errors = None
    if delay == AUTO:
        choice = P.select_delay(ready, options.max_delay)
        delay, errors = choice.steps, list(choice.errors)
    x, u, x_next = P.transitions(ready, int(delay))
    logged_v = all(tr.v is not None for tr in episodes)
    meta = {
        "dt": dt,
        "state_names": [*columns.q, *columns.v],
        "input_names": [c.removeprefix("u:") for c in columns.u],
        "input_delay_steps": int(delay),
        "graybox_version": __version__,
        "log": {
            "files": files,
            "rows": int(sum(len(tr) for tr in episodes)),
            "episodes": len(episodes),
            "pieces": len(pieces),
            "period": period,
            "dropped_nonfinite_rows": dropped,
            "positions": str(options.positions),
            "velocities": "logged" if logged_v else str(options.velocity),
            "savgol_window": None if logged_v else window,
            "delay_errors": errors,
            "ignored_columns": sorted(set(ignored)),
        },
    }
    return D.angles_to_unit(Dataset(x, u, x_next, None, meta), options.angles)


def _unwrapped(tr: Trajectory, angles: tuple[int, ...]) -> Trajectory:
    """``tr`` with its continuous joints' angles unwrapped (a log that wraps them at +-pi)."""
    if not angles:
        return tr
    q = tr.q.copy()
    q[:, list(angles)] = np.unwrap(q[:, list(angles)], axis=0)
    return dataclasses.replace(tr, q=q)


def _with_velocities(
    tr: Trajectory, dt: float, floating: bool, method: VelocityEstimator, window: int | None
) -> Trajectory:
    """Return ``tr`` with velocities: its own, or estimated from its positions."""
    if tr.v is not None:
        return tr
    kw = {} if window is None else {"window": window}
    v = velocities(tr.q, dt, floating=floating, method=method, **kw)
    return Trajectory(tr.t, tr.q, tr.u, v, tr.rows, tr.source)
