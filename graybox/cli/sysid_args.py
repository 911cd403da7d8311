"""`graybox sysid`'s argument checks that need no heavy import: they run first.

Nothing here imports torch, CasADi, Pinocchio or MuJoCo, so a mistyped argument is refused
in well under a second, before the seconds those imports take. Every refusal is a
:class:`~graybox.errors.UsageError` naming the argument; an empty value is refused rather
than read as "use the default" (leave the argument out for that).
"""

from __future__ import annotations

import argparse
import math
import os

from graybox.errors import UsageError


def check_args(args: argparse.Namespace) -> list[str] | None:
    """Check the arguments that need no spec or data; return the ``--models`` kinds (None:
    the default kinds).

    Raises:
        UsageError: naming the argument (a count below 1, an empty or non-finite value, a
            ``--data`` or ``--test`` file that is missing or a folder).
    """
    for name in ("epochs", "n_train", "n_test", "rollout_horizon"):
        value = getattr(args, name)
        if value is not None and value < 1:
            raise UsageError(f"--{name.replace('_', '-')} must be positive, got {value}")
    if args.seed < 0:
        raise UsageError(f"--seed must be >= 0, got {args.seed}")
    if not (math.isfinite(args.label_weight) and args.label_weight >= 0):
        raise UsageError(
            f"--label-weight must be a finite weight >= 0 (0: off), got {args.label_weight}"
        )
    if args.dt is not None and not (math.isfinite(args.dt) and args.dt > 0):
        raise UsageError(f"--dt must be a positive, finite sample interval [s], got {args.dt}")
    if args.modes is not None and not args.modes.strip(" ,"):
        raise UsageError(
            "--modes is empty: give contact modes (e.g. a+b,a,free), or leave it out for "
            "every subset of the contact frames"
        )
    for flag, value in (("--data", args.data), ("--test", args.test)):
        if value is not None:
            check_files(flag, value)
    return model_names(args.models)


def model_names(text: str | None) -> list[str] | None:
    """Return the kinds of ``--models a,b`` (None when it is not given).

    Raises:
        UsageError: ``--models`` given but naming no kind (``--models ''``).
    """
    if text is None:
        return None
    names = [k.strip() for k in text.split(",") if k.strip()]
    if not names:
        raise UsageError(
            "--models is empty: give model kinds (e.g. nmoe,bb), or leave it out for "
            "every default kind"
        )
    return names


def check_files(flag: str, value: str) -> None:
    """Raise UsageError unless ``value`` (comma-separated paths) names existing files."""
    paths = [p.strip() for p in value.split(",") if p.strip()]
    if not paths:
        raise UsageError(f"{flag} is empty: give a data file, or leave {flag} out")
    for path in paths:
        if os.path.isdir(path):
            raise UsageError(f"{flag} {path}: is a folder; give a data file (.npz or .csv)")
        if not os.path.isfile(path):
            raise UsageError(f"{flag} {path}: no such file")
