"""The exporters: one function per torch module class, each writing its module as CasADi.

An exporter is ``export_fn(module, ctx, *inputs) -> expression``: the module's forward pass
on CasADi symbols (``casadi.SX`` or ``casadi.MX`` column vectors, one sample), with its
weights as numeric constants. Which inputs a class takes is its own forward's: experts and
mixtures ``(x, u) -> x_next``, gates ``(x, u) -> weights``, layers ``(z) -> z``.
:func:`export` dispatches on the module's exact class, so a subclass that changes
``forward`` is refused rather than exported with its parent's formula. A new module type is
one :func:`exporter`-decorated function away; an unknown one raises :class:`NoCasadiForm`
naming its class and where it sits in the model.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from graybox.errors import GrayboxError

if TYPE_CHECKING:
    from graybox.export.context import ExportContext

ExportFn = Callable[..., Any]

_EXPORTERS: dict[type, ExportFn] = {}


class NoCasadiForm(GrayboxError):
    """A module (or a part of one) that graybox cannot write as a CasADi expression."""

    def __init__(self, cls: type, where: str, reason: str | None = None):
        self.cls, self.where = cls, where
        reason = reason or (
            "no exporter is registered for this module class (graybox.export.exporter adds "
            f"one; registered: {', '.join(registered_names())})"
        )
        super().__init__(f"{cls.__name__} at {where!r} has no CasADi form: {reason}")


def exporter(*classes: type) -> Callable[[ExportFn], ExportFn]:
    """Return a decorator registering ``fn`` as the exporter of ``classes`` (exact classes).

    A class registered twice is an error (one formula per class).
    """

    def decorate(fn: ExportFn) -> ExportFn:
        for cls in classes:
            if cls in _EXPORTERS and _EXPORTERS[cls] is not fn:
                raise GrayboxError(f"an exporter for {cls.__name__} is already registered")
            _EXPORTERS[cls] = fn
        return fn

    return decorate


def unregister(cls: type) -> None:
    """Remove the exporter of ``cls`` (tests, plug-ins)."""
    _EXPORTERS.pop(cls, None)


def registered_names() -> list[str]:
    """Return the names of the classes that have an exporter, sorted."""
    return sorted(cls.__name__ for cls in _EXPORTERS)


def export(module: Any, ctx: ExportContext, *inputs):
    """Return ``module``'s forward pass on the CasADi ``inputs`` (see the module docstring).

    Raises:
        NoCasadiForm: no exporter is registered for ``type(module)``.
    """
    fn = _EXPORTERS.get(type(module))
    if fn is None:
        raise NoCasadiForm(type(module), ctx.where(module))
    return fn(module, ctx, *inputs)
