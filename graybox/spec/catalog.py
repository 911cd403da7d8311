"""The bundled system specs: ``models/*.toml`` of a checkout, or the copy inside a wheel.

A system is its TOML and its URDF, nothing else: every study and environment finds the systems
here, so a new system needs no code. In a source checkout the specs are the repository's
``models/`` folder; an installed wheel carries them as ``graybox/bundled/models`` (with
``graybox/bundled/urdf`` beside it, so the specs' relative URDF paths hold in both).
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path

from graybox.errors import UsageError
from graybox.resources import bundled_dir
from graybox.spec.loader import load_spec
from graybox.spec.schema import SystemSpec


class UnknownSystem(UsageError):
    """A system name without a bundled spec; lists the systems that exist."""

    def __init__(self, name: str, available: Iterable[str]):
        self.name, self.available = name, sorted(available)
        super().__init__(f"unknown system {name!r}; systems: {', '.join(self.available)}")


def models_dir() -> Path:
    """Return the folder of the bundled specs (the checkout's ``models/`` if there is one)."""
    return bundled_dir("models")


def spec_path(system: str, folder: Path | None = None) -> Path:
    """Return ``<models>/<system>.toml``; an unknown name raises :class:`UnknownSystem`."""
    folder = Path(folder) if folder is not None else models_dir()
    path = folder / f"{system}.toml"
    if not path.is_file():
        raise UnknownSystem(system, (p.stem for p in folder.glob("*.toml")))
    return path


def resolve_spec(spec: SystemSpec | str | Path) -> SystemSpec:
    """Return a spec given itself, a TOML path, or the name of a bundled system."""
    if isinstance(spec, SystemSpec):
        return spec
    path = Path(spec)
    if not path.suffix and not path.exists():
        path = spec_path(path.name)
    return load_spec(path)


def system_names(folder: Path | None = None) -> tuple[str, ...]:
    """Return the bundled systems, simplest first (fewest modes, then fewest joints).

    The order is cached per process, keyed by each file's path, modification time and size:
    editing, adding or removing a spec orders the folder again.
    """
    folder = Path(folder) if folder is not None else models_dir()
    return _ordered(tuple(_stamp(p) for p in sorted(folder.glob("*.toml"))))


def _stamp(path: Path) -> tuple[str, int, int]:
    """Return (path, mtime [ns], size [bytes]) of a spec file: what invalidates the cache."""
    stat = path.stat()
    return str(path), stat.st_mtime_ns, stat.st_size


@lru_cache(maxsize=16)  # one entry per state of a folder
def _ordered(stamps: tuple[tuple[str, int, int], ...]) -> tuple[str, ...]:
    specs = [load_spec(path) for path, _, _ in stamps]
    specs.sort(key=lambda s: (len(s.modes), len(s.sampling.v), s.name))
    return tuple(s.name for s in specs)
