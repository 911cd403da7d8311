"""Typed reading of TOML tables: getters that name the file and the dotted key on errors.

:class:`Table` wraps one TOML table; its getters convert and check a value (``get(name, conv,
expected)``), and :meth:`Table.done` rejects the keys nobody read. The converters below
raise ``TypeError``/``ValueError``, which the getter turns into a
:class:`~graybox.errors.SpecError` naming the key and the expected value.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from enum import StrEnum
from types import MappingProxyType
from typing import Any

from graybox.errors import SpecError
from graybox.vocabulary import choices

MISSING = object()


class Table:
    """A TOML table being read: typed getters, then :meth:`done` rejects leftover keys."""

    def __init__(self, path: str, data: Any, prefix: str):
        self.path, self.prefix = path, prefix
        if not isinstance(data, dict):
            self.fail("", f"expected a table, got {type(data).__name__}")
        self.data, self.seen = data, set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def fail(self, name: str, message: str):
        raise SpecError(self.path, self.key(name) if name else self.prefix or "<root>", message)

    def raw(self, name: str, default: Any = MISSING) -> Any:
        self.seen.add(name)
        if name not in self.data:
            if default is MISSING:
                self.fail(name, "required key is missing")
            return default
        return self.data[name]

    def get(self, name: str, conv: Callable[[Any], Any], expected: str, default=MISSING):
        value = self.raw(name, default)
        if value is default and default is not MISSING:
            return default
        try:
            return conv(value)
        except (TypeError, ValueError) as exc:
            detail = f" ({exc})" if str(exc) else ""
            self.fail(name, f"expected {expected}, got {value!r}{detail}")

    def choice(self, name: str, enum: type[StrEnum], default: str) -> str:
        """Return the value of ``name``, one of ``enum``'s (plain string), or ``default``."""
        legal = choices(enum)
        value = self.get(name, str_, f"one of {', '.join(legal)}", default)
        if value not in legal:
            self.fail(name, f"expected one of {', '.join(legal)}, got {value!r}")
        return str(value)

    def table(self, name: str, required: bool = False) -> Table:
        value = self.raw(name, MISSING if required else {})
        return Table(self.path, value, self.key(name))

    def done(self):
        extra = sorted(set(self.data) - self.seen)
        if extra:
            self.fail(extra[0], f"unknown key (known: {', '.join(sorted(self.seen))})")


def num(v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise TypeError
    return float(v)


def pos(v: Any) -> float:
    f = num(v)
    if not f > 0:
        raise ValueError("must be > 0")
    return f


def fraction(v: Any) -> float:
    f = num(v)
    if not 0 < f <= 1:
        raise ValueError("must be in (0, 1]")
    return f


def nonneg(v: Any) -> float:
    f = num(v)
    if not f >= 0:
        raise ValueError("must be >= 0")
    return f


def int_(v: Any, low: int = 1) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise TypeError
    if v < low:
        raise ValueError(f"must be >= {low}")
    return v


def bool_(v: Any) -> bool:
    if not isinstance(v, bool):
        raise TypeError
    return v


def str_(v: Any) -> str:
    if not isinstance(v, str) or not v:
        raise TypeError
    return v


def list_(conv: Callable[[Any], Any], length: int | None = None):
    def parse(v: Any) -> tuple:
        if not isinstance(v, list) or (length is not None and len(v) != length):
            raise TypeError
        return tuple(conv(x) for x in v)

    return parse


def range_(v: Any) -> tuple[float, float]:
    lo, hi = list_(num, 2)(v)
    if math.isnan(lo) or math.isnan(hi) or lo > hi:
        raise ValueError("need low <= high")
    return lo, hi


def ranges(v: Any) -> MappingProxyType:
    if not isinstance(v, dict):
        raise TypeError
    return MappingProxyType({str_(k): range_(r) for k, r in v.items()})


def per_joint(joints: tuple[str, ...]):
    """A scalar (same value on every actuated joint) or a table joint -> value."""

    def parse(v: Any) -> MappingProxyType:
        if isinstance(v, dict):
            unknown = sorted(set(v) - set(joints))
            if unknown:
                raise ValueError(f"not an actuated joint: {unknown[0]}")
            return MappingProxyType({k: nonneg(x) for k, x in v.items()})
        return MappingProxyType(dict.fromkeys(joints, nonneg(v)))

    return parse


def masses(v: Any) -> tuple[str, ...] | bool:
    return bool_(v) if isinstance(v, bool) else list_(str_)(v)


def unit3(v: Any) -> tuple[float, float, float]:
    n = list_(num, 3)(v)
    norm = math.sqrt(sum(x * x for x in n))
    if abs(norm - 1.0) > 1e-9:
        raise ValueError(f"must be a unit vector (norm {norm:.6g})")
    return n
