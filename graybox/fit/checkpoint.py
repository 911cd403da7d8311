"""Atomic checkpoint files: torch.save to a temporary file in the same folder, then os.replace."""

from __future__ import annotations

from pathlib import Path

import torch

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError

LAST = "last.pt"  # the resume point: the state after the last completed epoch
BEST = "best.pt"  # the model state_dict of the best epoch


def save_atomic(payload: dict, path: str | Path) -> Path:
    """Write ``payload`` with torch.save so that ``path`` is either the old or the new file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write(path, lambda f: torch.save(payload, f))


def load(path: str | Path) -> dict:
    """Return a checkpoint payload (tensors on the CPU); weights_only, so no code is run."""
    path = Path(path)
    if not path.is_file():
        raise GrayboxError(f"no checkpoint at {path}")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated or foreign file: zip, pickle and OS errors vary
        reason = " ".join(str(exc).split()[:12]) or type(exc).__name__  # one line
        raise GrayboxError(
            f"cannot read checkpoint {path}: truncated, or not a file graybox saved "
            f"(torch: {reason})"
        ) from exc
