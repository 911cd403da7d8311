"""``graybox collect SPEC --n N --seed S --out FILE [--sampler uniform|rollout]``."""

from __future__ import annotations

import argparse
import os
import sys

from graybox.errors import DataError, UsageError


def register(subparsers) -> None:
    """Add the ``collect`` subcommand."""
    p = subparsers.add_parser(
        "collect",
        help="simulate transitions of a system and write them to an NPZ file",
        description="Simulate N transitions of the system described by SPEC (MuJoCo ground "
        "truth) and write x, u, x_next, mode and meta to an NPZ file.",
    )
    p.add_argument("spec", help="system spec, e.g. models/hopper.toml")
    p.add_argument("--n", type=int, required=True, help="number of transitions (>= 1)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--out", required=True, help="output .npz file")
    p.add_argument("--sampler", default="uniform", help="uniform (paper; default) or rollout")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Collect and save; every failure is a GrayboxError (exit code 2)."""
    from graybox.data import SAMPLERS, collect, save_npz
    from graybox.spec import load_spec

    if args.n < 1:
        raise UsageError(f"--n must be >= 1, got {args.n}")
    if args.sampler not in SAMPLERS:
        raise UsageError(f"unknown --sampler {args.sampler!r}; choose {' or '.join(SAMPLERS)}")
    out = os.path.abspath(args.out)
    folder = os.path.dirname(out)
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK) or os.path.isdir(out):
        raise DataError(f"cannot write --out {args.out!r}: {folder!r} is not a writable folder")
    spec = load_spec(args.spec)
    dataset = collect(spec, args.n, seed=args.seed, sampler=args.sampler, progress=args.n >= 5000)
    save_npz(out, dataset)
    fractions = ", ".join(f"{k} {v:.1%}" for k, v in dataset.mode_fractions().items())
    print(
        f"wrote {len(dataset)} transitions of {spec.name} to {args.out} ({fractions})",
        file=sys.stderr,
    )
    return 0
