"""Trajectory logs of a robot: timestamped positions, inputs and optional velocities.

A log is what a robot records while it runs, one row per sample. Its columns (CSV with a
header line, or NPZ with one 1-D array per column, no pickles):

- ``t``: the sample time [s], increasing within an episode;
- ``q:<coord>``: one per position coordinate, in graybox's state names (``q:<joint>``; a
  floating base adds ``q:root_joint:x`` ... ``q:root_joint:qw``, as ``meta.state_names``);
- ``v:<coord>``: velocities, optional (all of them or none), estimated when absent;
- ``u:<joint>``: the commanded input of each actuated joint [N·m or N];
- ``episode``: an integer per row, optional; without it each file is one episode.

Empty cells and ``nan`` read as NaN; rows holding one are refused, or dropped on request.
:func:`read_log` returns the episodes as :class:`Trajectory` objects; the preparation into
transitions (resampling, velocities, input delay) is in :mod:`graybox.data.log_prepare`.
"""

from __future__ import annotations

import os
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from graybox.atomic import atomic_write
from graybox.errors import DataError, ShapeError

TIME = "t"
EPISODE = "episode"


@dataclass(frozen=True)
class LogColumns:
    """The columns a log of one system may hold, in state and input order.

    Attributes:
        q: position columns ``q:<coord>``, in state order.
        v: velocity columns ``v:<coord>``, in state order.
        u: input columns ``u:<joint>``, in input order.
    """

    q: tuple[str, ...]
    v: tuple[str, ...]
    u: tuple[str, ...]

    @classmethod
    def of(cls, state_names: Sequence[str], input_names: Sequence[str]) -> LogColumns:
        """Return the columns of a system whose states are ``state_names`` (``q:``/``v:``,
        as ``Simulator.state_names``) and whose actuated joints are ``input_names``."""
        q = tuple(n for n in state_names if n.startswith("q:"))
        v = tuple(n for n in state_names if n.startswith("v:"))
        return cls(q, v, tuple(f"u:{n}" for n in input_names))

    @property
    def known(self) -> tuple[str, ...]:
        """Every column a log may hold."""
        return (TIME, *self.q, *self.v, *self.u, EPISODE)

    @property
    def floating(self) -> bool:
        """Whether the positions start with a floating base's pose (x, y, z, qx, qy, qz, qw)."""
        return bool(self.q) and self.q[0].endswith(":x") and len(self.q) >= 7


@dataclass(frozen=True)
class Trajectory:
    """One episode of a log, sampled at increasing times; arrays are copied.

    Attributes:
        t: sample times [s], shape (N,).
        q: positions, shape (N, nq), columns as ``LogColumns.q``.
        u: commanded inputs, shape (N, nu).
        v: velocities, shape (N, nv), or None when the log has none.
        rows: each sample's data-row number in its file (1: the first row under the
            header), shape (N,), for messages.
        source: the file (and episode) the samples come from.
    """

    t: np.ndarray
    q: np.ndarray
    u: np.ndarray
    v: np.ndarray | None
    rows: np.ndarray
    source: str

    def __post_init__(self):
        t = np.array(self.t, dtype=np.float64)
        n = t.shape[0] if t.ndim == 1 else -1
        if n < 0:
            raise ShapeError(f"{self.source}: t", "(N,)", str(t.shape))
        fields = {"q": self.q, "u": self.u, "v": self.v}
        for name, value in fields.items():
            if value is None:
                continue
            arr = np.array(value, dtype=np.float64)
            if arr.ndim != 2 or arr.shape[0] != n:
                raise ShapeError(f"{self.source}: {name}", f"({n}, ·)", str(arr.shape))
            object.__setattr__(self, name, arr)
        rows = np.array(self.rows, dtype=np.int64)
        if rows.shape != (n,):
            raise ShapeError(f"{self.source}: rows", f"({n},)", str(rows.shape))
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "rows", rows)

    def __len__(self) -> int:
        return self.t.shape[0]

    def part(self, idx) -> Trajectory:
        """Return the samples ``idx`` (a slice or index array)."""
        v = None if self.v is None else self.v[idx]
        return Trajectory(self.t[idx], self.q[idx], self.u[idx], v, self.rows[idx], self.source)


def is_log(path: str | os.PathLike) -> bool:
    """Return whether ``path`` is a trajectory log (a CSV, or an NPZ with a ``t`` array)
    rather than an NPZ of transitions (:mod:`graybox.data.dataset`)."""
    path = os.fspath(path)
    if path.lower().endswith(".csv"):
        return True
    try:
        with zipfile.ZipFile(path) as archive:
            return f"{TIME}.npy" in archive.namelist()
    except (OSError, zipfile.BadZipFile):
        return False


def read_log(
    path: str | os.PathLike,
    columns: LogColumns,
    *,
    drop_nonfinite: bool = False,
    ignored: list[str] | None = None,
) -> tuple[list[Trajectory], int]:
    """Read a log file (CSV or NPZ) into its episodes.

    A column that is none of the system's and does not look like one (``q:``, ``v:``, ``u:``
    prefixes, ``t``, ``episode``) is ignored, whatever it holds: a robot's logs carry
    currents, temperatures, status words. One with such a prefix that the system lacks is an
    error (a typo, or a log of another robot).

    Args:
        path: the file.
        columns: the columns of the system the log is of.
        drop_nonfinite: drop rows that hold NaN or inf (else refuse them).
        ignored: receives the names of the ignored columns.

    Returns:
        (the episodes in order of first appearance, how many rows were dropped).

    Raises:
        DataError: an unreadable file, an unknown or missing column, a non-numeric cell,
            a non-finite row (without ``drop_nonfinite``), a non-integer episode, a time
            that does not increase, or an episode of one row; each names the column or row.
    """
    path = os.fspath(path)
    names, table = read_table(path, skip=lambda n: _foreign(n, columns))
    used = [i for i, n in enumerate(names) if not _foreign(n, columns)]
    if ignored is not None:
        ignored.extend(n for i, n in enumerate(names) if i not in used)
    names, table = [names[i] for i in used], table[:, used]
    _check_columns(path, names, columns)
    rows = np.arange(1, table.shape[0] + 1)
    bad = ~np.isfinite(table).all(axis=1)
    if bad.any() and not drop_nonfinite:
        first = ", ".join(str(r) for r in rows[bad][:5])
        raise DataError(
            f"{path}: {int(bad.sum())} row(s) hold NaN or inf (first rows: {first}); "
            "pass --drop-nonfinite to drop them"
        )
    table, rows = table[~bad], rows[~bad]
    col = {name: i for i, name in enumerate(names)}
    episodes = _episodes(path, table[:, col[EPISODE]], rows) if EPISODE in col else None
    out = []
    for label, idx in episodes if episodes is not None else [(None, slice(None))]:
        source = path if label is None else f"{path} episode {label}"
        traj = Trajectory(
            table[idx, col[TIME]],
            table[idx][:, [col[c] for c in columns.q]],
            table[idx][:, [col[c] for c in columns.u]],
            table[idx][:, [col[c] for c in columns.v]] if columns.v[0] in col else None,
            rows[idx],
            source,
        )
        _check_times(traj)
        out.append(traj)
    return out, int(bad.sum())


def _foreign(name: str, columns: LogColumns) -> bool:
    """A column that is none of the system's and does not look like one: ignored."""
    return name not in columns.known and not name.startswith(("q:", "v:", "u:"))


def read_table(path: str | os.PathLike, skip=None) -> tuple[list[str], np.ndarray]:
    """Return (column names, float table (rows, columns)) of a CSV or NPZ log, unchecked;
    the columns whose name ``skip(name)`` is true are not parsed (NaN)."""
    path = os.fspath(path)
    skip = skip or (lambda name: False)
    return _read_csv(path, skip) if path.lower().endswith(".csv") else _read_npz(path, skip)


def _read_csv(path: str, skip) -> tuple[list[str], np.ndarray]:
    """Return (header names, float table) of a CSV file; empty cells are NaN."""
    try:
        with open(path, encoding="utf-8") as fh:
            header = fh.readline()
            lines = fh.read().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"cannot read log {path!r}: {exc}") from exc
    names = [c.strip() for c in header.strip().split(",")]
    lines = [line for line in lines if line.strip()]
    if not lines:
        raise DataError(f"{path}: the log has a header but no rows")
    try:
        table = np.loadtxt(lines, delimiter=",", dtype=np.float64, ndmin=2)
    except ValueError:
        table = _parse_slowly(path, names, lines, skip)
    if table.shape[1] != len(names):
        raise DataError(f"{path}: rows have {table.shape[1]} cells, the header {len(names)}")
    return names, table


def _parse_slowly(path: str, names: list[str], lines: list[str], skip) -> np.ndarray:
    """Parse cell by cell (empty: NaN), naming the first cell that is not a number; the
    columns ``skip`` names are left NaN."""
    parsed = [not skip(n) for n in names]
    table = np.full((len(lines), len(names)), np.nan)
    for r, line in enumerate(lines):
        cells = line.split(",")
        if len(cells) != len(names):
            raise DataError(f"{path}: row {r + 1} has {len(cells)} cells, the header {len(names)}")
        for c, cell in enumerate(cells):
            if not parsed[c]:
                continue
            cell = cell.strip()
            try:
                table[r, c] = float(cell) if cell else np.nan
            except ValueError:
                raise DataError(
                    f"{path}: row {r + 1}, column {names[c]!r}: {cell!r} is not a number"
                ) from None
    return table


def _read_npz(path: str, skip) -> tuple[list[str], np.ndarray]:
    """Return (array names, float table) of an NPZ log: one 1-D array per column."""
    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise DataError(f"cannot read log {path!r} (an .npz archive): {exc}") from exc
    arrays = {k: np.full(a.shape, np.nan) if skip(k) else a for k, a in arrays.items()}
    lengths = {k: a.shape for k, a in arrays.items()}
    if any(len(s) != 1 for s in lengths.values()) or len(set(lengths.values())) != 1:
        raise DataError(f"{path}: a log's arrays must be 1-D of one length, got {lengths}")
    names = list(arrays)
    for k, a in arrays.items():
        if not np.issubdtype(a.dtype, np.number):
            raise DataError(f"{path}: column {k!r} holds {a.dtype}, not numbers")
    return names, np.stack([arrays[k].astype(np.float64) for k in names], axis=1)


def _check_columns(path: str, names: list[str], columns: LogColumns) -> None:
    """Raise DataError for duplicate, unknown or missing columns."""
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise DataError(f"{path}: duplicate columns: {', '.join(dup)}")
    unknown = [n for n in names if n not in columns.known]
    if unknown:
        raise DataError(
            f"{path}: unknown columns: {', '.join(unknown)} (a log holds "
            f"{', '.join(columns.known)}; v: and episode are optional)"
        )
    missing = [n for n in (TIME, *columns.q, *columns.u) if n not in names]
    if missing:
        joints = [n.split(":", 1)[1] for n in missing if n in columns.q]
        held = [j for j in joints if ":" not in j and f"u:{j}" not in columns.u]  # not a base
        hint = (
            f" (a joint the log does not hold can be fixed: graybox sysid --urdf ... --lock "
            f"{','.join(held)})"
            if held
            else ""
        )
        raise DataError(f"{path}: missing columns: {', '.join(missing)}{hint}")
    v_given = [n for n in columns.v if n in names]
    if v_given and len(v_given) != len(columns.v):
        absent = [n for n in columns.v if n not in names]
        raise DataError(
            f"{path}: missing columns: {', '.join(absent)} (give every v: column or none)"
        )


def _episodes(path: str, labels: np.ndarray, rows: np.ndarray):
    """Return [(label, row indices)] in order of first appearance."""
    whole = np.round(labels)
    off = np.flatnonzero(whole != labels)
    if off.size:
        raise DataError(
            f"{path}: row {rows[off[0]]}, column 'episode': {float(labels[off[0]])!r} is not an "
            "integer"
        )
    values, first = np.unique(whole.astype(np.int64), return_index=True)
    return [(int(v), np.flatnonzero(whole == v)) for v in values[np.argsort(first)]]


def _check_times(traj: Trajectory) -> None:
    """Raise DataError for an episode of one row or a time that does not increase."""
    if len(traj) < 2:
        raise DataError(
            f"{traj.source}: an episode of one row (row {traj.rows[0]}) holds no transition"
        )
    back = np.flatnonzero(np.diff(traj.t) <= 0)
    if back.size:
        i = back[0] + 1
        raise DataError(
            f"{traj.source}: row {traj.rows[i]}: t = {float(traj.t[i])!r} s does not increase "
            f"(the row before has t = {float(traj.t[i - 1])!r} s)"
        )


def write_log(
    path: str | os.PathLike, trajectories: Sequence[Trajectory], columns: LogColumns
) -> None:
    """Write episodes as one log file (``.csv``, else NPZ) with an ``episode`` column;
    velocities are written when every episode has them."""
    path = os.fspath(path)
    with_v = all(tr.v is not None for tr in trajectories)
    names = [TIME, *columns.q, *(columns.v if with_v else ()), *columns.u, EPISODE]
    blocks = []
    for e, tr in enumerate(trajectories):
        parts = [tr.t[:, None], tr.q, *([tr.v] if with_v else []), tr.u]
        blocks.append(np.concatenate([*parts, np.full((len(tr), 1), float(e))], axis=1))
    table = np.concatenate(blocks)
    if path.lower().endswith(".csv"):

        def write(fh):
            fh.write(",".join(names) + "\n")
            np.savetxt(fh, table, delimiter=",", fmt="%.17g")

        atomic_write(path, write, text=True)
    else:
        arrays = {n: table[:, i] for i, n in enumerate(names)}
        atomic_write(path, lambda fh: np.savez(fh, **arrays))
