"""A model kind's options: its defaults merged with the spec's ``[networks.<kind>]`` table.

A spec value must have its default's type; layer widths are tuples of positive integers.
Errors are :class:`~graybox.errors.SpecError` naming the file and the dotted key.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from graybox.errors import SpecError
from graybox.kinds import registry
from graybox.spec.schema import SystemSpec


def kind_options(
    spec: SystemSpec, name: str, overrides: Mapping[str, Any] | None = None
) -> Mapping[str, Any]:
    """Return the options of kind ``name`` for ``spec``, with ``overrides`` (one of the
    kind's ``variants``) in place of the spec's entries."""
    kind = registry.get(name)
    given = {**spec.networks.kinds.get(name, {}), **(overrides or {})}
    out = dict(kind.options)
    for key, value in given.items():
        where = f"networks.{name}.{key}"
        if key not in kind.options:
            known = ", ".join(kind.options) or "none"
            raise SpecError(spec.path, where, f"unknown option (known: {known})")
        out[key] = _checked(spec, where, kind.options[key], value)
        allowed = kind.choices.get(key)
        if allowed is not None and out[key] not in allowed:
            raise SpecError(
                spec.path, where, f"expected one of {', '.join(allowed)}, got {out[key]!r}"
            )
    return MappingProxyType(out)


def _checked(spec: SystemSpec, where: str, default: Any, value: Any) -> Any:
    if isinstance(default, tuple):  # layer widths
        if not isinstance(value, tuple) or not all(
            isinstance(v, int) and not isinstance(v, bool) and v >= 1 for v in value
        ):
            raise SpecError(
                spec.path, where, f"expected an array of layer widths >= 1, got {value!r}"
            )
        return value
    if isinstance(default, bool) != isinstance(value, bool) or not isinstance(value, type(default)):
        if not (
            isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool)
        ):
            raise SpecError(spec.path, where, f"expected {type(default).__name__}, got {value!r}")
        value = float(value)
    return value


def check_networks(spec: SystemSpec) -> int:
    """Check ``[networks]``: every sub-table a registered kind, the activation the paper's,
    gates of one hidden layer; return the gates' hidden width (0: linear gates)."""
    net = spec.networks
    for name in net.kinds:
        if name not in registry.names():
            raise SpecError(
                spec.path,
                f"networks.{name}",
                f"not a model kind (kinds: {', '.join(registry.names())})",
            )
    if net.activation != "elu":
        raise SpecError(
            spec.path,
            "networks.activation",
            f"{net.activation!r} is not supported; the paper's networks use 'elu'",
        )
    if len(net.gate_hidden) > 1:
        raise SpecError(
            spec.path,
            "networks.gate_hidden",
            f"has {len(net.gate_hidden)} "
            "layers; gates have one hidden layer (the paper's FC(16, softmax))",
        )
    return net.gate_hidden[0] if net.gate_hidden else 0
