"""The model-kind registry: each kind of model graybox fits is one registration.

A :class:`ModelKind` says what a kind is called, whether it uses the white box, how to build
it from a spec (:class:`BuildContext`), the options its ``[networks.<kind>]`` table may set
(with their defaults), and how to warm-start it. Its objective is the built model's own
``loss`` method (:meth:`graybox.nn.expert.Expert.loss`); a kind with a closed-form fit
instead of gradient training (least squares) gives ``train``.

Adding a kind is one file that calls :func:`register`, plus its import in
``graybox/kinds/__init__.py`` (or, for a kind outside graybox, a call to :func:`register`
before use); nothing else in graybox names the kinds.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from graybox.errors import GrayboxError

if TYPE_CHECKING:
    from graybox.kinds.context import BuildContext, WarmStart
    from graybox.nn.expert import Expert
    from graybox.spec.schema import SystemSpec


@dataclass(frozen=True)
class ModelKind:
    """One kind of model.

    Attributes:
        name: the kind's name in specs, the CLI and reports ("nmoe").
        label: its name in tables and figures ("NMOE").
        uses_white_box: whether it is built on the spec's white-box steps.
        build: ``build(ctx) -> Expert``, an untrained model.
        options: the keys of ``[networks.<name>]`` and their defaults; a spec's value must
            have the default's type (tuples of positive ints for layer widths).
        warm_start: ``warm_start(model, ws) -> seconds`` before the fit (e.g. from a fitted
            MWB); the seconds of reused fits, counted into this kind's fit time.
        reuses: kinds whose fitted model the warm start takes when fitted in the same run
            (they are fitted first).
        train: a closed-form fit ``train(model, ws) -> FitResult`` instead of gradient
            training.
        applies: ``applies(spec) -> None`` if the kind can model the system, else the reason.
        default: whether ``graybox sysid`` and the sweep fit it when no kinds are given.
        color: its matplotlib colour in figures.
        choices: the valid values of its string options.
        variants: ``variants(options) -> option overrides``: when the options ask for a
            choice made by fitting (NMOE's ``residual = "auto"``), the option sets to fit,
            of which the pipeline keeps the one with the lowest validation error
            (:func:`graybox.sysid.pipeline.identify`); empty: the options as they are.
    """

    name: str
    label: str
    uses_white_box: bool
    build: Callable[[BuildContext], Expert]
    options: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    warm_start: Callable[[Expert, WarmStart], float] | None = None
    reuses: tuple[str, ...] = ()
    train: Callable[[Expert, WarmStart], Any] | None = None
    applies: Callable[[SystemSpec], str | None] = lambda spec: None
    default: bool = True
    color: str | None = None
    choices: Mapping[str, tuple[str, ...]] = field(default_factory=lambda: MappingProxyType({}))
    variants: Callable[[Mapping[str, Any]], tuple[Mapping[str, Any], ...]] = lambda options: ()


_KINDS: dict[str, ModelKind] = {}


def register(kind: ModelKind) -> ModelKind:
    """Add ``kind`` to the registry (a name registered twice is an error); return it."""
    if kind.name in _KINDS:
        raise GrayboxError(f"model kind {kind.name!r} is already registered")
    _KINDS[kind.name] = kind
    return kind


def unregister(name: str) -> None:
    """Remove a registered kind (tests, plug-ins)."""
    _KINDS.pop(name, None)


@contextmanager
def registered(kind: ModelKind) -> Iterator[ModelKind]:
    """Register ``kind`` for the duration of the block."""
    register(kind)
    try:
        yield kind
    finally:
        unregister(kind.name)


def names() -> tuple[str, ...]:
    """Return the registered kinds' names, in registration order."""
    return tuple(_KINDS)


def get(name: str) -> ModelKind:
    """Return a registered kind; an unknown name raises an error listing the kinds."""
    try:
        return _KINDS[name]
    except KeyError:
        raise GrayboxError(f"unknown model kind {name!r}; kinds: {', '.join(_KINDS)}") from None


def check_kinds(kinds: Sequence[str], spec: SystemSpec | None = None) -> tuple[str, ...]:
    """Return the kinds without duplicates; unknown kinds (and, given a spec, kinds that
    cannot model it) raise an error naming them."""
    kinds = tuple(dict.fromkeys(kinds))
    if not kinds:
        raise GrayboxError(f"no model kinds given; kinds: {', '.join(_KINDS)}")
    unknown = [k for k in kinds if k not in _KINDS]
    if unknown:
        raise GrayboxError(
            f"unknown model kind(s) {', '.join(unknown)}; kinds: {', '.join(_KINDS)}"
        )
    if spec is not None:
        for k in kinds:
            reason = _KINDS[k].applies(spec)
            if reason is not None:
                raise GrayboxError(f"model kind {k!r} cannot model {spec.name}: {reason}")
    return kinds


def default_kinds(spec: SystemSpec | None = None) -> tuple[str, ...]:
    """Return the kinds fitted when none are named: the default ones that can model ``spec``."""
    return tuple(
        k.name for k in _KINDS.values() if k.default and (spec is None or k.applies(spec) is None)
    )


def fit_order(kinds: Sequence[str]) -> tuple[str, ...]:
    """Return ``kinds`` with every kind another one reuses moved before it."""
    reused = {r for k in kinds for r in get(k).reuses if r in kinds}
    return tuple(sorted(kinds, key=lambda k: (k not in reused, kinds.index(k))))
