"""``graybox collect SPEC --n N --seed S --out FILE [--sampler uniform|rollout] [--overwrite]``."""

from __future__ import annotations

import argparse
import json
import os
import sys
import zipfile

from graybox.errors import DataError, UsageError
from graybox.vocabulary import Sampler, choices

MAX_N = 10**9  # far beyond a day of simulation; larger counts are typos


def register(subparsers) -> None:
    """Add the ``collect`` subcommand."""
    p = subparsers.add_parser(
        "collect",
        help="simulate transitions of a system and write them to an NPZ file",
        description="Simulate N transitions of the system described by SPEC (MuJoCo ground "
        "truth) and write x, u, x_next, mode and meta to an NPZ file.",
    )
    p.add_argument(
        "spec",
        help="system spec: a TOML file (models/hopper.toml) or a bundled system's name (hopper)",
    )
    p.add_argument("--n", type=int, required=True, help=f"number of transitions (1 to {MAX_N})")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument(
        "--out",
        required=True,
        help="output .npz file (an existing graybox dataset "
        "is replaced; any other existing file needs --overwrite)",
    )
    p.add_argument(
        "--sampler",
        choices=choices(Sampler),
        default=Sampler.UNIFORM.value,
        help="uniform (the paper's; default) or rollout",
    )
    p.add_argument(
        "--overwrite", action="store_true", help="replace --out even if it is not a graybox dataset"
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Collect and save; every failure is a GrayboxError (exit code 2)."""
    if not 1 <= args.n <= MAX_N:  # before the heavy imports: refused in under a second
        raise UsageError(f"--n must be between 1 and {MAX_N}, got {args.n}")
    if args.seed < 0:
        raise UsageError(f"--seed must be >= 0, got {args.seed}")
    from graybox.data import collect, save_npz
    from graybox.spec import resolve_spec

    out = check_out(args.out, overwrite=args.overwrite)
    spec = resolve_spec(args.spec)
    check_fits_in_memory(args.n, len(spec.actuated_joints))
    dataset = collect(spec, args.n, seed=args.seed, sampler=args.sampler, progress=args.n >= 5000)
    save_npz(out, dataset)
    fractions = ", ".join(f"{k} {v:.1%}" for k, v in dataset.mode_fractions().items())
    print(
        f"wrote {len(dataset)} transitions of {spec.name} to {args.out} ({fractions})",
        file=sys.stderr,
    )
    return 0


def check_out(path: str, *, overwrite: bool) -> str:
    """Return the absolute path of ``--out`` after checking that it may be written.

    Raises:
        DataError: it is a directory; its folder is missing or not writable; or it is an
            existing file that is not a graybox dataset and ``overwrite`` is False.
    """
    out = os.path.abspath(path)
    folder = os.path.dirname(out)
    if os.path.isdir(out):
        raise DataError(
            f"--out {path!r} is a directory; give a file name such as "
            f"{os.path.join(path, 'data.npz')!r}"
        )
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise DataError(f"cannot write --out {path!r}: {folder!r} is not a writable folder")
    if os.path.exists(out) and not overwrite and not is_graybox_dataset(out):
        raise DataError(
            f"--out {path!r} exists and is not a graybox dataset; pass --overwrite to replace it"
        )
    return out


def is_graybox_dataset(path: str) -> bool:
    """Return whether ``path`` is an NPZ file whose ``meta`` JSON holds ``graybox_version``."""
    import numpy as np

    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as npz:
            meta = json.loads(str(npz["meta"][()]))
    except (OSError, ValueError, KeyError, EOFError, AttributeError, TypeError, zipfile.BadZipFile):
        return False  # not an NPZ (np.load of a .npy has no context manager), or no meta
    return isinstance(meta, dict) and "graybox_version" in meta


def check_fits_in_memory(n: int, n_inputs: int) -> None:
    """Refuse ``--n`` transitions whose arrays cannot fit in this machine's memory.

    The estimate is a lower bound (x and x_next have at least two entries per input, float64;
    an int64 mode label), so only counts that surely do not fit are refused.

    Raises:
        UsageError: naming --n, the estimated size and the memory.
    """
    need = n * 8 * (5 * n_inputs + 1)
    have = physical_memory()
    if have is not None and need > have:
        raise UsageError(
            f"--n {n} needs at least {need / 2**30:.1f} GiB for its arrays; this "
            f"machine has {have / 2**30:.1f} GiB of memory"
        )


def physical_memory() -> int | None:
    """Return this machine's physical memory in bytes, or None if unknown."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None
