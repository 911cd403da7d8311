"""``graybox excite --urdf ROBOT --actuated j1,... --duration T [--harmonics 5] [--out F]``."""

from __future__ import annotations

import argparse
import os

from graybox.errors import DataError, UsageError
from graybox.vocabulary import choices


def register(subparsers) -> None:
    """Add the ``excite`` subcommand."""
    from graybox.vocabulary import ExcitationCriterion as Criterion

    p = subparsers.add_parser(
        "excite",
        help="design an exciting joint trajectory for identification and write it to a CSV",
        description="Design finite Fourier series joint trajectories that start and end at "
        "rest, keep the URDF's position, velocity and effort limits (effort through the "
        "nominal model's inverse dynamics) and minimize the condition number of the stacked "
        "base regressor (drive columns included), or maximize log det of the information "
        "matrix. Write t, q:<joint>, v:<joint>, a:<joint>, u:<joint> (nominal feedforward) to "
        "a CSV and compare the condition number with random Fourier trajectories.",
    )
    p.add_argument("--urdf", required=True, help="robot: a URDF file or an example-robot-data name")
    p.add_argument("--actuated", required=True, help="comma-separated joints to excite")
    p.add_argument("--duration", type=float, required=True, help="T [s]")
    p.add_argument("--harmonics", type=int, default=5, help="harmonics per joint (default 5)")
    p.add_argument(
        "--base-frequency",
        type=float,
        default=0.1,
        help="f_base [Hz] (default 0.1); the base period 1/f_base must fit in --duration",
    )
    p.add_argument("--dt", type=float, default=0.01, help="output sample period [s] (default 0.01)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--out", default="traj.csv", help="output CSV (default traj.csv)")
    p.add_argument(
        "--criterion",
        choices=choices(Criterion),
        default=Criterion.CONDITION.value,
        help="cond: minimize the condition number (default); logdet: maximize log det",
    )
    p.add_argument(
        "--q-limits", default="", help="position limits: NAME=LO:HI,... or LO:HI for all"
    )
    p.add_argument("--v-limits", default="", help="speed limits: NAME=V,... or V for all joints")
    p.add_argument("--effort-limits", default="", help="effort limits: NAME=E,... or E for all")
    p.add_argument(
        "--effort-scale", type=float, default=1.0, help="fraction of the effort limits to use"
    )
    p.add_argument("--starts", type=int, default=3, help="optimizer starts (default 3)")
    p.add_argument("--iterations", type=int, default=100, help="SLSQP iterations per start")
    p.add_argument(
        "--random", type=int, default=20, help="random trajectories to compare with (default 20)"
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Design, write the CSV, print the comparison; every bad input is a GrayboxError."""
    from graybox.excite import DesignOptions, Layout, design_excitation, limits_of
    from graybox.excite.io import write_csv
    from graybox.excite.problem import Criterion
    from graybox.robot import Robot

    for flag, value in (("--starts", args.starts), ("--iterations", args.iterations)):
        if value < 1:
            raise UsageError(f"{flag} must be at least 1, got {value}")
    if args.random < 1:
        raise UsageError(f"--random must be at least 1, got {args.random}")
    options = DesignOptions(
        harmonics=args.harmonics,
        base_frequency=args.base_frequency,
        duration=args.duration,
        dt=args.dt,
        criterion=Criterion(args.criterion),
        starts=args.starts,
        iterations=args.iterations,
        random_trajectories=args.random,
        seed=args.seed,
    )
    options.basis()  # bad harmonics, duration or dt fail before the robot loads
    out = _check_out(args.out)
    robot = Robot.from_urdf(args.urdf, root_joint=None)
    joints = tuple(j.strip() for j in args.actuated.split(",") if j.strip())
    layout = Layout.of(robot.model, joints)
    limits = limits_of(
        layout,
        positions=_overrides(args.q_limits, "--q-limits", joints, _range),
        velocities=_overrides(args.v_limits, "--v-limits", joints, _number),
        efforts=_overrides(args.effort_limits, "--effort-limits", joints, _number),
        effort_scale=args.effort_scale,
    )
    design = design_excitation(layout, limits, options)
    write_csv(out, joints, design.trajectory)
    print(format_design(robot.name, joints, options, design, args.out))
    return 0


def format_design(name, joints, options, design, out: str) -> str:
    """Return the printed summary: criteria of the design against the random median."""
    import numpy as np

    n = len(design.trajectory.t)
    used = ", ".join(f"{k} {v:.2f}" for k, v in design.usage.items())
    median_logdet = float(np.median(design.random_log_dets))
    columns = design.base.rank + len(design.base.dependent)
    return "\n".join(
        [
            f"{name}: {len(joints)} joints, {options.duration:g} s, {options.harmonics} harmonics "
            f"of {options.base_frequency:g} Hz, {n} samples (dt {options.dt:g} s), "
            f"criterion {design.criterion}, {design.seconds:.1f} s",
            f"base parameters: {design.base.rank} of {columns} regressor columns",
            f"{'':<28}{'condition number':>18}{'log det':>10}",
            f"{'designed':<28}{design.condition_number:>18.1f}{design.log_det:>10.1f}",
            f"{f'random median ({len(design.random_condition_numbers)})':<28}"
            f"{design.random_median:>18.1f}{median_logdet:>10.1f}",
            f"condition number ratio designed / random median: "
            f"{design.condition_number / design.random_median:.3f}",
            f"largest fraction of each limit used: {used}",
            f"wrote {out} ({n} rows: t, q:, v:, a:, u: per joint)",
        ]
    )


def _number(flag: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise UsageError(f"{flag}: {text!r} is not a number") from None


def _range(flag: str, text: str) -> tuple[float, float]:
    lo, sep, hi = text.partition(":")
    if not sep:
        raise UsageError(f"{flag}: {text!r} is not LO:HI")
    return _number(flag, lo), _number(flag, hi)


def _overrides(text: str, flag: str, joints, parse) -> dict:
    """Return {joint: value} of ``NAME=VALUE,...``; a bare VALUE applies to every joint."""
    named: dict = {}
    every = None
    for entry in (e.strip() for e in text.split(",") if e.strip()):
        name, sep, value = entry.rpartition("=")
        if sep:
            named[name.strip()] = parse(flag, value)
        else:
            every = parse(flag, entry)
    return (dict.fromkeys(joints, every) if every is not None else {}) | named


def _check_out(path: str) -> str:
    """Return ``--out`` after checking that its folder exists and it is not a directory."""
    out = os.path.abspath(path)
    if os.path.isdir(out):
        raise DataError(f"--out {path!r} is a directory; give a file name such as traj.csv")
    folder = os.path.dirname(out)
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise DataError(f"cannot write --out {path!r}: {folder!r} is not a writable folder")
    return out
