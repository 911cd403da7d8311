"""Atomic file writes: a path holds either its old content or the whole new one, never a part.

Every writer in graybox (checkpoints, reports, datasets, CSVs) goes through
:func:`atomic_write`: a temporary file in the destination folder, flushed and fsynced, then
``os.replace``. An interrupted write removes its temporary file. The result gets the ordinary
permissions of a new file (``0666 & ~umask``), not ``mkstemp``'s private 0600.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(
    path: str | os.PathLike, write: Callable[[IO], None], *, text: bool = False
) -> Path:
    """Write ``path`` atomically with ``write(file)``; return the path.

    Args:
        path: destination; its folder must exist.
        write: called once with the open temporary file.
        text: open the temporary file in text mode (newline="") instead of binary.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "w" if text else "wb", **({"newline": ""} if text else {})) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
