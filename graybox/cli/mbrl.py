"""``graybox mbrl SPEC --model nmoe|bb|mbb|mwb|truth [--episodes N] [--seed S] --out DIR``."""

from __future__ import annotations

import argparse
import sys

from graybox.vocabulary import InitialSampler, choices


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
    p.add_argument("--episodes", type=int, default=20, help="episodes in total (default 20)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--out", required=True, help="run folder (resumed if it holds this run)")
    p.add_argument(
        "--initial",
        type=int,
        default=256,
        help="random-input transitions before the first episode (default 256)",
    )
    small = p.add_argument_group("overrides (quick runs, tests)")
    small.add_argument("--episode-steps", type=int, default=None, help="episode length")
    small.add_argument("--horizon", type=int, default=None, help="MPPI horizon T")
    small.add_argument("--samples", type=int, default=None, help="MPPI samples K")
    small.add_argument("--fit-steps", type=int, default=None, help="first-fit step budget")
    small.add_argument(
        "--refit-steps", type=int, default=2000, help="optimizer steps per refit (default 2000)"
    )
    learn = p.add_argument_group("learning options (default: the paper's loop)")
    learn.add_argument(
        "--initial-sampler",
        choices=choices(InitialSampler),
        default="uniform",
        help="initial data: uniform in the spec's ranges (the paper's) or random-input "
        "episodes from the task's start states",
    )
    learn.add_argument(
        "--refit-every",
        type=int,
        default=0,
        help="also refit every N steps within an episode (0: only after each episode)",
    )
    learn.add_argument(
        "--rollout-horizon",
        type=int,
        default=1,
        help="multi-step loss over windows of N transitions (1: one-step loss only)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run or resume the loop; every failure is a GrayboxError (exit code 2)."""
    from graybox.errors import UsageError

    for name in (  # before the heavy imports: a count below 1 is refused in under a second
        "episodes",
        "initial",
        "episode_steps",
        "horizon",
        "samples",
        "fit_steps",
        "refit_steps",
    ):
        value = getattr(args, name)
        if value is not None and value < 1:
            raise UsageError(f"--{name.replace('_', '-')} must be >= 1, got {value}")
    if args.seed < 0:
        raise UsageError(f"--seed must be >= 0, got {args.seed}")
    from graybox.control.online import OnlineConfig, model_choices
    from graybox.control.run_folder import run_online
    from graybox.spec import resolve_spec

    if args.model not in model_choices():
        raise UsageError(
            f"unknown --model {args.model!r}; choose one of {', '.join(model_choices())}"
        )
    spec = resolve_spec(args.spec)
    config = OnlineConfig(
        episodes=args.episodes,
        seed=args.seed,
        initial_samples=args.initial,
        episode_steps=args.episode_steps,
        horizon=args.horizon,
        samples=args.samples,
        fit_steps=args.fit_steps,
        refit_steps=args.refit_steps,
        initial_sampler=args.initial_sampler,
        refit_every=args.refit_every,
        rollout_horizon=args.rollout_horizon,
    )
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
