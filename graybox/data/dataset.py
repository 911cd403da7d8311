"""Transition datasets and their NPZ files.

A dataset holds N transitions ``(x, u) -> x_next`` of one system and, for collected data,
the contact mode of each. File format (NumPy ``.npz``, no pickles):

- ``x``: states ``[q; v]``, shape (N, nx), float64;
- ``u``: inputs [N·m or N], shape (N, nu), float64;
- ``x_next``: states one ``dt`` later, shape (N, nx), float64;
- ``mode``: int64 index into the spec's mode list, -1 where no mode matches, shape (N,)
  (optional: a user's file may hold only x, u, x_next);
- ``meta``: a JSON string (system, dt, state_names, input_names, mode_names, mode_contacts
  (each mode's contact frames), spec_hash, seed, sampler, graybox_version) (optional).
"""

from __future__ import annotations

import json
import os
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from graybox.atomic import atomic_write
from graybox.errors import DataError, ShapeError


@dataclass(frozen=True)
class Dataset:
    """N transitions; arrays are copied on construction.

    Attributes:
        x: states, shape (N, nx).
        u: inputs, shape (N, nu).
        x_next: next states, shape (N, nx).
        mode: contact-mode indices, shape (N,), or None when unknown.
        meta: JSON-serialisable description (see the module docstring).
    """

    x: np.ndarray
    u: np.ndarray
    x_next: np.ndarray
    mode: np.ndarray | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        x = np.array(self.x, dtype=np.float64)
        u = np.array(self.u, dtype=np.float64)
        x_next = np.array(self.x_next, dtype=np.float64)
        if x.ndim != 2:
            raise ShapeError("x", "(N, nx)", str(x.shape))
        n, nx = x.shape
        if u.ndim != 2 or u.shape[0] != n:
            raise ShapeError("u", f"({n}, nu)", str(u.shape))
        if x_next.shape != x.shape:
            raise ShapeError("x_next", str(x.shape), str(x_next.shape))
        mode = None
        if self.mode is not None:
            mode = np.array(self.mode, dtype=np.int64)
            if mode.shape != (n,):
                raise ShapeError("mode", f"({n},)", str(mode.shape))
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "u", u)
        object.__setattr__(self, "x_next", x_next)
        object.__setattr__(self, "mode", mode)
        object.__setattr__(self, "meta", dict(self.meta))

    def __len__(self) -> int:
        return self.x.shape[0]

    def mode_fractions(self) -> dict[str, float]:
        """Fraction of samples in each mode, keyed by mode name ("unlabelled" for -1)."""
        if self.mode is None:
            return {}
        names = list(self.meta.get("mode_names", []))
        out = {}
        for i, name in enumerate(names):
            out[name] = float(np.mean(self.mode == i))
        out["unlabelled"] = float(np.mean(self.mode < 0))
        return out


def save_npz(path: str | os.PathLike, dataset: Dataset) -> None:
    """Write ``dataset`` to ``path`` atomically (a temporary file, then ``os.replace``).

    An interrupted write leaves no file at ``path`` (and removes its temporary file).

    Raises:
        DataError: the folder does not exist or is not writable.
    """
    path = os.path.abspath(os.fspath(path))
    folder = os.path.dirname(path)
    arrays = {"x": dataset.x, "u": dataset.u, "x_next": dataset.x_next}
    if dataset.mode is not None:
        arrays["mode"] = dataset.mode
    arrays["meta"] = np.array(json.dumps(dict(dataset.meta), sort_keys=True))
    if not os.path.isdir(folder):
        raise DataError(f"cannot write {path!r}: no such folder")
    try:
        atomic_write(path, lambda fh: np.savez(fh, **arrays))
    except OSError as exc:
        raise DataError(f"cannot write {path!r}: {exc.strerror}") from exc


def load_npz(path: str | os.PathLike) -> Dataset:
    """Read a dataset; ``mode`` and ``meta`` are optional in the file.

    Raises:
        DataError: missing file, missing x/u/x_next, or inconsistent shapes.
    """
    path = os.fspath(path)
    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as npz:
            missing = [k for k in ("x", "u", "x_next") if k not in npz.files]
            if missing:
                raise DataError(f"{path}: missing arrays {missing} (has {npz.files})")
            mode = npz["mode"] if "mode" in npz.files else None
            meta = json.loads(str(npz["meta"])) if "meta" in npz.files else {}
            x, u, x_next = npz["x"], npz["u"], npz["x_next"]
    except (OSError, ValueError, TypeError, AttributeError, zipfile.BadZipFile) as exc:
        raise DataError(f"cannot read dataset {path!r} (an .npz archive): {exc}") from exc
    if not isinstance(meta, dict):
        raise DataError(f"{path}: meta must be a JSON object, got {type(meta).__name__}")
    try:
        return Dataset(x, u, x_next, mode, meta)
    except ShapeError as exc:
        raise DataError(f"{path}: {exc}") from exc
