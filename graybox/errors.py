"""The errors graybox raises: one base class, specific subclasses that carry context."""

from __future__ import annotations

from collections.abc import Iterable


class GrayboxError(Exception):
    """Base class of every error graybox raises on purpose."""


class URDFError(GrayboxError):
    """A URDF that does not exist or does not parse."""

    def __init__(self, path: str, message: str):
        self.path = path
        super().__init__(f"cannot load URDF {path!r}: {message}")


class FrameNotFound(GrayboxError):
    """A frame name that the robot does not have."""

    def __init__(self, name: str, available: Iterable[str]):
        self.name = name
        self.available = sorted(set(available))
        super().__init__(f"unknown frame {name!r}; the robot has: {', '.join(self.available)}")


class ShapeError(GrayboxError):
    """An array whose shape or dtype is not the expected one."""

    def __init__(self, what: str, expected: str, actual: str):
        super().__init__(f"{what}: expected {expected}, got {actual}")


class DeviceError(ShapeError):
    """Tensors on a device the operation cannot use, or on different devices."""


class CompilerError(GrayboxError):
    """The C toolchain is missing or failed."""


class SpecError(GrayboxError):
    """A system spec (TOML) that is malformed; names the file and the key."""

    def __init__(self, path: str, key: str, message: str):
        self.path, self.key = path, key
        super().__init__(f"{path}: {key}: {message}")


class DataError(GrayboxError):
    """A dataset that cannot be used as given."""


class UsageError(GrayboxError):
    """An argument outside what is accepted: a count below 1, an unknown choice."""
