"""One writer per run folder: an exclusive, non-blocking ``flock`` on a file inside it.

Two runs writing the same folder (two ``graybox sysid --overwrite --out DIR`` started
together) would delete and interleave each other's files. A run holds :func:`folder_lock`
from the moment it first changes the folder until it has written its last file; a second run
on the folder is refused at once, naming it, instead of waiting.

The lock file stays in the folder after the run: deleting it on release would let a third
run lock a new file of the same name while a second still holds the old one. Clearing the
folder for ``--overwrite`` therefore keeps it (:func:`clear_folder`). The lock is the
kernel's: it ends with the process, so a killed run never leaves the folder locked.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import shutil
from collections.abc import Iterator
from pathlib import Path

from graybox.errors import GrayboxError

LOCK_NAME = ".graybox.lock"


class FolderBusy(GrayboxError):
    """Another run holds the folder's lock."""

    def __init__(self, folder: Path, what: str):
        self.folder = folder
        super().__init__(
            f"{what} {folder} is in use by another graybox run (it holds {LOCK_NAME}); wait "
            f"for it to finish or choose another {what}"
        )


@contextlib.contextmanager
def folder_lock(folder: str | os.PathLike, what: str = "--out") -> Iterator[Path]:
    """Hold ``folder``'s lock (creating the folder) while the block runs; yield the folder.

    Args:
        folder: the run folder.
        what: how the error names the folder (the CLI flag that chose it).

    Raises:
        FolderBusy: another process (or another open of it in this one) holds the lock.
        GrayboxError: the folder or its lock file cannot be created.
    """
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o666)
    except OSError as exc:
        raise GrayboxError(f"cannot create {what} {folder}: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise FolderBusy(folder, what) from None
        yield folder
    finally:
        os.close(fd)  # closing the only descriptor releases the lock


def clear_folder(folder: str | os.PathLike) -> None:
    """Delete everything in ``folder`` but its lock file (``--overwrite`` under the lock)."""
    for entry in Path(folder).iterdir():
        if entry.name == LOCK_NAME:
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry)
        else:
            entry.unlink()
