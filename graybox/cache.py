"""Where graybox keeps compiled artefacts: ``$GRAYBOX_CACHE``, else ``~/.cache/graybox``."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def cache_dir(*parts: str) -> Path:
    """Return (and create) a folder under graybox's cache root."""
    root = Path(os.environ.get("GRAYBOX_CACHE") or Path.home() / ".cache" / "graybox")
    path = root.joinpath(*parts)
    path.mkdir(parents=True, exist_ok=True)
    return path


def content_hash(*chunks: str | bytes, length: int = 20) -> str:
    """Return a hex digest of the given chunks, in order."""
    h = hashlib.sha256()
    for c in chunks:
        h.update(c.encode() if isinstance(c, str) else c)
        h.update(b"\0")
    return h.hexdigest()[:length]
