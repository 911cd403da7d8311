"""`graybox verify URDF`: check the symbolic model against Pinocchio numerics."""

from __future__ import annotations

import argparse

from graybox.vocabulary import RootJoint, choices

TOLERANCE_EXCEEDED = 3  # the exit code when a check fails (1 is reserved for internal errors)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "verify",
        help="check a robot's symbolic dynamics against Pinocchio",
        description="Check a robot's symbolic dynamics (mass matrix, nonlinear "
        "effects, ABA, frame Jacobians, Jdot v, contact-projected ddq per mode) "
        "against Pinocchio's numeric algorithms at random states. Exit code 3 if "
        "any error exceeds its tolerance (0 if none; 2 bad input; 1 a bug).",
    )
    p.add_argument("urdf", help="URDF file or example-robot-data name (e.g. solo12)")
    p.add_argument(
        "--root-joint",
        choices=choices(RootJoint),
        default=RootJoint.AUTO.value,
        help="root joint (default: fixed for files, natural for named robots)",
    )
    p.add_argument("--contacts", default="", help="comma-separated contact frames")
    p.add_argument("--n", type=int, default=20, help="number of random states (default 20)")
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Verify and print the table; return 0, or TOLERANCE_EXCEEDED if any check fails."""
    from graybox.errors import GrayboxError
    from graybox.robot import Robot
    from graybox.verify import format_checks, verify_robot

    if args.n <= 0:
        raise GrayboxError(f"--n must be positive, got {args.n}")
    robot = Robot.from_urdf(args.urdf, root_joint=args.root_joint)
    contacts = tuple(c for c in args.contacts.split(",") if c)
    checks = verify_robot(robot, contacts, n=args.n, seed=args.seed)
    print(f"{robot.name}: nq={robot.nq} nv={robot.nv}, {args.n} random states")
    print(format_checks(checks))
    bad = [c for c in checks if not c.ok]
    print("all within tolerance" if not bad else f"{len(bad)} check(s) exceed tolerance")
    return TOLERANCE_EXCEEDED if bad else 0
