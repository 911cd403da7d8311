"""Command-line flags generated from a settings dataclass's fields (graybox.control.config).

Each field of :class:`~graybox.control.config.OnlineConfig` carries its flag's help, its least
legal count and any extra flag names in its metadata; ``graybox mbrl`` and ``graybox bench
mbrl`` build their flags from them, so a new setting is one field, not three lists.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterable, Mapping
from dataclasses import fields
from enum import StrEnum

from graybox.errors import UsageError
from graybox.vocabulary import choices


def flag(name: str) -> str:
    """Return the flag of a setting: ``--`` and its name with dashes."""
    return f"--{name.replace('_', '-')}"


def add_setting_flags(
    group,
    cls: type,
    names: Iterable[str],
    enums: Mapping[str, type[StrEnum]],
    *,
    overrides: bool = False,
) -> None:
    """Add one flag per field of ``cls`` named in ``names``.

    Args:
        group: an argparse parser or argument group.
        cls: a dataclass whose fields' metadata hold "help", "flags" (extra flag names) and
            "unset" (what a default of None means).
        names: the fields to add, in order.
        enums: the fields whose values are one of an enum's (the rest are integers).
        overrides: the flags default to None (keep the study's value) instead of the field's
            default.
    """
    by_name = {f.name: f for f in fields(cls)}
    for name in names:
        f = by_name[name]
        kind = {"choices": choices(enums[name])} if name in enums else {"type": int}
        shown = "the study's" if overrides else f.metadata.get("unset", "") or f.default
        shown = "" if shown is None else f" (default: {shown})"
        group.add_argument(
            flag(name),
            *f.metadata.get("flags", ()),
            dest=name,
            default=None if overrides else f.default,
            help=f.metadata["help"] + shown,
            **kind,
        )


def check_setting_counts(args: argparse.Namespace, cls: type, names: Iterable[str]) -> None:
    """Refuse a count below its field's least ("least" in its metadata), naming its flag.

    Cheap on purpose: it runs before any heavy import, so the refusal answers at once.
    """
    wanted = set(names)
    for f in fields(cls):
        least = f.metadata.get("least")
        value = getattr(args, f.name, None) if f.name in wanted else None
        if least is not None and value is not None and value < least:
            raise UsageError(f"{flag(f.name)} must be >= {least}, got {value}")
