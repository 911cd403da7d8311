"""The results table of a sweep: one CSV row per run, appended atomically, checked on read.

A run is one model kind fitted on one training set: its key is (system, model, n_train, seed,
effects_scale, spec_hash), so that rows of an edited spec are never taken for the current
spec's. The file is rewritten whole through a temporary file and ``os.replace`` on
every append, so it is always either the old or the new table: a crash loses only the runs
in flight. A file that does not parse (wrong header, wrong column count, a number that is not
one) raises :class:`ResultsCorrupted` naming the line; it is never overwritten.

Columns (empty: not available for that model):

    system, model: names; n_train, seed: ints; n_test: test-set size;
    test_rmse, test_rmse_normalized: next-state RMSE on the fixed test set (physical,
        per-dimension normalized); fit_seconds: wall time of the fit (NMOE includes its MWB
        warm start); epochs, n_params: ints; stopped_reason: str;
    gate_accuracy: top-gate h accuracy against contact labels (mixtures);
    white_box_share: mean over the modes of E[g_wb], the white-box responsibility (NMOE);
    param_rel_error, param_rel_error_initial: median over the white-box parameters of the
        relative error after the fit and at its start (NMOE, MWB);
    effects_scale: factor on the spec's joint damping and friction (1: the spec as written);
    damping, frictionloss: the largest simulated joint value [N·m·s/rad or N·s/m; N·m or N];
    epoch_limit: the ``--epochs`` cap, empty for graybox's default budget;
    graybox_version: str; spec_hash: the spec's content hash (empty in files written before
    the column existed, which are read as such).
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError

_STR, _INT, _FLOAT = str, int, float
SCHEMA: dict[str, type] = {
    "system": _STR,
    "model": _STR,
    "n_train": _INT,
    "seed": _INT,
    "effects_scale": _FLOAT,
    "n_test": _INT,
    "test_rmse": _FLOAT,
    "test_rmse_normalized": _FLOAT,
    "fit_seconds": _FLOAT,
    "epochs": _INT,
    "stopped_reason": _STR,
    "n_params": _INT,
    "gate_accuracy": _FLOAT,
    "white_box_share": _FLOAT,
    "param_rel_error": _FLOAT,
    "param_rel_error_initial": _FLOAT,
    "damping": _FLOAT,
    "frictionloss": _FLOAT,
    "epoch_limit": _INT,
    "graybox_version": _STR,
    "spec_hash": _STR,
}
COLUMNS = tuple(SCHEMA)
KEY = ("system", "model", "n_train", "seed", "effects_scale")
OPTIONAL = ("spec_hash",)  # may be empty; absent from files of older graybox versions


class ResultsCorrupted(GrayboxError):
    """A results CSV that does not parse; names the file and the line (1-based)."""

    def __init__(self, path: Path, line: int, message: str):
        self.path, self.line = Path(path), line
        super().__init__(
            f"{path}: line {line}: {message}; the file is left as it is "
            "(fix or move it, then rerun)"
        )


def run_key(row: Mapping) -> tuple:
    """Return the key identifying a run: (system, model, n_train, seed, effects_scale,
    spec_hash or None)."""
    return (
        str(row["system"]),
        str(row["model"]),
        int(row["n_train"]),
        int(row["seed"]),
        float(row["effects_scale"]),
        row.get("spec_hash") or None,
    )


class ResultsStore:
    """A results CSV on disk and its rows in memory (typed: int, float, str or None).

    Args:
        path: the CSV; created on the first append, read now if it exists.

    Raises:
        ResultsCorrupted: the existing file does not parse.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self._text = ""
        self.rows: list[dict] = []
        if self.path.exists():
            self._text = self.path.read_text()
            self.rows = parse(self._text, self.path)
            if self._text.split("\n", 1)[0].strip() != ",".join(COLUMNS):
                self._text = _serialize(self.rows)  # a legacy file: rewritten on append

    def keys(self) -> set[tuple]:
        """Return the keys of the runs present."""
        return {run_key(r) for r in self.rows}

    def append(self, rows: Iterable[Mapping]) -> None:
        """Add ``rows`` (dicts with every column; missing values None) and rewrite the file."""
        rows = [{c: row.get(c) for c in COLUMNS} for row in rows]
        if not rows:
            return
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        if not self._text:
            writer.writerow(COLUMNS)
        for row in rows:
            writer.writerow([_format(row[c]) for c in COLUMNS])
        text = self._text + buf.getvalue()
        _write_atomic(self.path, text)
        self._text = text
        self.rows.extend(
            parse_row([_format(row[c]) for c in COLUMNS], self.path, 0) for row in rows
        )


def _serialize(rows: Iterable[Mapping]) -> str:
    """Return the CSV text (header and rows) of typed rows."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in rows:
        writer.writerow([_format(row.get(c)) for c in COLUMNS])
    return buf.getvalue()


def parse(text: str, path: Path) -> list[dict]:
    """Return the typed rows of a results CSV ``text``; blank lines are skipped.

    Raises:
        ResultsCorrupted: a missing or wrong header, a row with the wrong number of fields, or
            a value of the wrong type (line numbers are the file's, from 1).
    """
    reader = csv.reader(io.StringIO(text))
    try:
        header = next(reader, None)
        if header is None:
            raise ResultsCorrupted(path, 1, f"empty file, expected the header {','.join(COLUMNS)}")
        legacy = tuple(c for c in COLUMNS if c not in OPTIONAL)
        if tuple(header) not in (COLUMNS, legacy):
            raise ResultsCorrupted(
                path, 1, f"header {','.join(header)!r} is not {','.join(COLUMNS)!r}"
            )
        rows = []
        for fields in reader:
            if fields:
                if tuple(header) == legacy:
                    fields = (
                        [*fields, *[""] * len(OPTIONAL)] if len(fields) == len(legacy) else fields
                    )
                rows.append(parse_row(fields, path, reader.line_num))
        return rows
    except csv.Error as exc:
        raise ResultsCorrupted(path, reader.line_num, f"not CSV: {exc}") from exc


def parse_row(fields: list[str], path: Path, line: int) -> dict:
    """Return one typed row; raises ResultsCorrupted naming ``line``."""
    if len(fields) != len(COLUMNS):
        raise ResultsCorrupted(path, line, f"{len(fields)} fields, expected {len(COLUMNS)}")
    row = {}
    for (name, kind), value in zip(SCHEMA.items(), fields):
        if value == "" and (name not in KEY or name in OPTIONAL):
            row[name] = None
            continue
        try:
            row[name] = kind(value) if kind is not _STR else value
        except ValueError:
            raise ResultsCorrupted(
                path,
                line,
                f"column {name}: {value!r} is not {'an integer' if kind is _INT else 'a number'}",
            ) from None
        if kind is _STR and value == "" and name not in OPTIONAL:
            raise ResultsCorrupted(path, line, f"column {name} is empty")
    return row


def _format(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else str(value)
    return str(value)


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda fh: fh.write(text), text=True)
