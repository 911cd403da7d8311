"""Where graybox keeps compiled artefacts, and how a cached library is trusted before loading.

The root is ``$GRAYBOX_CACHE``, else ``~/.cache/graybox``. A compiled library lives in its own
folder next to a manifest (``manifest.json``: the build key, the library's file name, size and
sha256), written atomically *after* the library. A library is only ever loaded once its
manifest checks out: a truncated, emptied or swapped file, or one without a manifest (a crash
mid-build, an older graybox), is rebuilt instead of being mapped into the process, where it
would crash it (SIGBUS) or run foreign code.

Library files are content-addressed (``<stem>-<sha16>.so``): a rebuild that changes the bytes
gets a new path. ``dlopen`` of a path that a process already loaded returns the loaded copy,
so a reused path with new bytes would leave the process running the stale library; with
content-addressed names, one path only ever holds one content.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from pathlib import Path

from graybox.atomic import atomic_write
from graybox.errors import CompilerError

MANIFEST = "manifest.json"
_ELF_MAGIC = b"\x7fELF"


def cache_root() -> Path:
    """Return graybox's cache root (not created): ``$GRAYBOX_CACHE`` or ``~/.cache/graybox``."""
    return Path(os.environ.get("GRAYBOX_CACHE") or Path.home() / ".cache" / "graybox")


def cache_dir(*parts: str) -> Path:
    """Return (and create) a folder under graybox's cache root."""
    path = cache_root().joinpath(*parts)
    path.mkdir(parents=True, exist_ok=True)
    return path


def content_hash(*chunks: str | bytes, length: int = 20) -> str:
    """Return a hex digest of the given chunks, in order."""
    h = hashlib.sha256()
    for c in chunks:
        h.update(c.encode() if isinstance(c, str) else c)
        h.update(b"\0")
    return h.hexdigest()[:length]


def file_sha256(path: Path) -> str:
    """Return the sha256 hex digest of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def cached_library(folder: Path, key: str) -> Path | None:
    """Return the library that ``folder``'s manifest names if it is intact, else None.

    Intact: the manifest parses, carries ``key``, and names a file in ``folder`` whose size and
    sha256 equal the recorded ones. The library is read, never loaded.
    """
    try:
        entry = json.loads((folder / MANIFEST).read_text())
        name, size, digest = entry["library"], entry["size"], entry["sha256"]
        if entry["key"] != key or Path(name).name != name:
            return None
        lib = folder / name
        if lib.stat().st_size != size or file_sha256(lib) != digest:
            return None
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return lib


def install_library(
    folder: Path, built: Path, stem: str, key: str, check: Callable[[Path], None] | None = None
) -> Path:
    """Move a freshly built library to its content-addressed name and record it; return it.

    Args:
        folder: the cache folder of this build (it holds the manifest).
        built: the library the build just wrote (a temporary name in ``folder``); consumed.
        stem: the library's name without suffix, e.g. "op".
        key: the build key the manifest records.
        check: called with ``built`` before anything is installed; raises CompilerError if
            the library is unusable (e.g. it does not load in a fresh process).

    The order makes every interruption safe: the old manifest goes first, the library is
    renamed into place (atomically), and the new manifest is written (atomically) last. Other
    ``<stem>*.so`` files in ``folder`` are stale (damaged or legacy) and are removed; a process
    that still maps one keeps its copy.

    Raises:
        CompilerError: ``built`` is not a shared library (empty, not ELF) or fails ``check``;
            it is removed and nothing is cached.
    """
    try:
        with open(built, "rb") as fh:
            head = fh.read(len(_ELF_MAGIC))
        if head != _ELF_MAGIC:
            raise CompilerError(
                f"building {stem} produced no shared library ({built.name} "
                f"starts with {head!r}); nothing was cached"
            )
        if check is not None:
            check(built)
    except BaseException:
        built.unlink(missing_ok=True)
        raise
    digest = file_sha256(built)
    lib = folder / f"{stem}-{digest[:16]}.so"
    (folder / MANIFEST).unlink(missing_ok=True)
    os.replace(built, lib)
    entry = {"key": key, "library": lib.name, "size": lib.stat().st_size, "sha256": digest}
    atomic_write(folder / MANIFEST, lambda fh: json.dump(entry, fh, indent=1), text=True)
    for stale in folder.glob(f"{stem}*.so"):
        if stale != lib:
            stale.unlink(missing_ok=True)
    return lib
