"""A run folder's settings file: written when a run starts, compared when it resumes.

A resumed run must have the settings it was started with; otherwise its folder would mix two
runs (models of one seed, a report of another). The comparison names every setting that
differs.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError


def file_digest(path: str | None) -> str | None:
    """Return the SHA-256 (16 hex digits) of a file's bytes, None for no file."""
    if not path:
        return None
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def write_settings(path: Path, settings: dict) -> None:
    """Write ``settings`` as JSON atomically."""
    text = json.dumps(settings, indent=2, sort_keys=True) + "\n"
    atomic_write(path, lambda fh: fh.write(text), text=True)


def check_resume(path: Path, settings: dict) -> None:
    """Raise GrayboxError unless ``path`` holds exactly ``settings`` (naming what differs).

    A folder without a settings file (an older run, or nothing yet) cannot be resumed safely
    unless it is empty.
    """
    folder = path.parent
    if not path.is_file():
        if folder.is_dir() and any(folder.iterdir()):
            raise GrayboxError(
                f"--resume: {folder} holds no {path.name} (a run of an older "
                "graybox, or not a run): cannot check its settings; start anew"
            )
        return
    try:
        old = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise GrayboxError(f"--resume: cannot read {path}: {exc}") from None
    diff = sorted(k for k in set(settings) | set(old) if old.get(k) != settings.get(k))
    if diff:
        detail = "; ".join(f"{k}: {old.get(k)!r} there, {settings.get(k)!r} now" for k in diff)
        raise GrayboxError(
            f"--resume: {folder} holds a run of other settings ({detail}); use "
            "the same settings, a new --out, or --overwrite"
        )
