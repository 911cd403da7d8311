"""``graybox mbrl SPEC --model nmoe|bb|mbb|mwb|truth [--episodes N] [--seed S] --out DIR``."""

from __future__ import annotations

import argparse
import sys
from dataclasses import fields

from graybox.cli.settings_flags import add_setting_flags, check_setting_counts
from graybox.control.config import CHOICES, OnlineConfig

BASIC = ("episodes", "seed", "initial_samples")
QUICK = ("episode_steps", "horizon", "samples", "fit_steps", "refit_steps")
SETTINGS = tuple(f.name for f in fields(OnlineConfig) if f.name != "backend")
LEARNING = tuple(f for f in SETTINGS if f not in (*BASIC, *QUICK))  # the rest: a new setting


def register(subparsers) -> None:
    """Add the ``mbrl`` subcommand."""
    p = subparsers.add_parser(
        "mbrl",
        help="online model-based RL: MPPI on a model refitted after every episode",
        description="Start from a small random-input dataset, then per episode: control the "
        "system with MPPI on the current model, add the episode to the buffer and refit the "
        "model (warm start). Writes episodes.csv, learning_curve.png, buffer.npz and "
        "checkpoint.pt to --out; running again on the same --out resumes.",
    )
    p.add_argument(
        "spec",
        help="system spec: a TOML file (models/reacher.toml) or a bundled system's name (reacher)",
    )
    p.add_argument(
        "--model", required=True, help="a model kind (nmoe, bb, mbb, mwb, ...) or truth (MuJoCo)"
    )
    p.add_argument("--out", required=True, help="run folder (resumed if it holds this run)")
    add_setting_flags(p, OnlineConfig, BASIC, CHOICES)
    small = p.add_argument_group("overrides (quick runs, tests)")
    add_setting_flags(small, OnlineConfig, QUICK, CHOICES)
    learn = p.add_argument_group("learning options (default: the paper's loop)")
    add_setting_flags(learn, OnlineConfig, LEARNING, CHOICES)
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run or resume the loop; every failure is a GrayboxError (exit code 2)."""
    from graybox.errors import UsageError

    check_setting_counts(args, OnlineConfig, SETTINGS)  # before the heavy imports: at once
    config = OnlineConfig(**{name: getattr(args, name) for name in SETTINGS})
    from graybox.control.online import model_choices
    from graybox.control.run_folder import run_online
    from graybox.spec import resolve_spec

    if args.model not in model_choices():
        raise UsageError(
            f"unknown --model {args.model!r}; choose one of {', '.join(model_choices())}"
        )
    spec = resolve_spec(args.spec)
    rows = run_online(
        spec,
        args.model,
        args.out,
        config,
        progress=not args.no_progress,
        log=lambda line: print(line, file=sys.stderr),
    )
    last = rows[-1] if rows else None
    if last is not None:
        episodes = f"{len(rows)} episode{'' if len(rows) == 1 else 's'}"
        print(
            f"{spec.name} {args.model}: {episodes}, last return "
            f"{last['return']:.3g}; wrote {args.out}/episodes.csv",
            file=sys.stderr,
        )
    return 0
