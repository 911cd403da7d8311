"""Where graybox's bundled files are: the checkout's top-level ``models/`` and ``urdf/``, or
their copies inside an installed wheel (``graybox/bundled/models``, ``graybox/bundled/urdf``).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

_CHECKOUT = Path(__file__).resolve().parents[1]
FOLDERS = ("models", "urdf")


def bundled_dir(folder: str) -> Path:
    """Return the folder of the bundled specs ("models") or URDFs ("urdf")."""
    if folder not in FOLDERS:
        raise ValueError(f"folder must be one of {FOLDERS}, got {folder!r}")
    checkout = _CHECKOUT / folder
    if checkout.is_dir() and any(checkout.iterdir()):
        return checkout
    return Path(str(resources.files("graybox") / "bundled" / folder))


def bundled_urdfs() -> dict[str, Path]:
    """Return the bundled URDFs by stem (``hopper`` -> .../hopper.urdf)."""
    return {p.stem: p for p in sorted(bundled_dir("urdf").glob("*.urdf"))}
