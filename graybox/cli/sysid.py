"""`graybox sysid`: identify a gray-box model (NMOE) and its baselines from transitions."""

from __future__ import annotations

import argparse
import sys

from graybox.cli.sysid_logs import add_data_arguments
from graybox.vocabulary import Backend, Residual, RootJoint, Sampler, WhiteBoxVariant, choices


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "sysid",
        help="fit NMOE and the BB/MBB/MWB baselines, report and save them",
        description="Fit the Nested Mixture of Experts and its baselines on transition data and "
        "evaluate them on a test set. Without --data, training and test data are simulated with "
        "the spec's MuJoCo model. Writes report.json, models/, checkpoints/, identified.urdf "
        "and plots to --out.",
    )
    p.add_argument(
        "spec", nargs="?", help="system spec: a TOML file or a bundled system's name (hopper, ...)"
    )
    add_data_arguments(p)  # --data, --test and how logs become transitions
    p.add_argument(
        "--models",
        default=None,
        help="comma-separated model kinds (default: "
        "every default kind that can model the system; see graybox.kinds)",
    )
    p.add_argument(
        "--n-train",
        type=int,
        default=None,
        help="training samples (default 256 simulated; of --data: all, or of logs 32-step windows)",
    )
    p.add_argument("--n-test", type=int, default=4096, help="simulated test samples (4096)")
    p.add_argument(
        "--sampler",
        choices=choices(Sampler),
        default=Sampler.UNIFORM.value,
        help="simulation sampler",
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", help="output folder (default runs/<system>-seed<seed>)")
    p.add_argument("--overwrite", action="store_true", help="allow an existing --out")
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue an interrupted run in --out from its checkpoints and data",
    )
    p.add_argument("--drop-nonfinite", action="store_true", help="drop rows with NaN/inf")
    p.add_argument(
        "--backend", choices=choices(Backend), default=Backend.C.value, help="white-box backend"
    )
    p.add_argument(
        "--whitebox",
        choices=("spec", WhiteBoxVariant.PAPER.value),
        default="spec",
        help="the white box: the spec's [whitebox] (graybox's: drives, limits, "
        "compliant contact, substeps) or the paper's (per-mode projected contact, "
        "one Euler step)",
    )
    p.add_argument(
        "--residual",
        choices=("spec", *choices(Residual)),
        default="spec",
        help="where NMOE's network enters: the spec's [networks.nmoe] residual, 'state' (the "
        "paper's eq. 1: whole next states mixed by g), 'force' (a generalized force the white "
        "box integrates), 'actuator' (a per-joint network's torque added to each actuated "
        "joint's input) or 'auto' (NMOE fitted with each of 'actuator' and 'force', the one "
        "with the lower validation error kept)",
    )
    p.add_argument(
        "--label-weight",
        type=float,
        default=0.0,
        help="supervise the top gate h with contact labels (0: off, as the paper)",
    )
    p.add_argument("--epochs", type=int, default=None, help="maximum epochs (default: by size)")
    p.add_argument(
        "--rollout-horizon",
        type=int,
        default=1,
        help="trajectory data: add the multi-step loss over windows of N transitions (1: off, "
        "the default; on the UR5 logs N = 10 cut NMOE's 50-step error 39 %% for 3x the time)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--no-plots", action="store_true", help="skip the figures")
    _add_own_robot_arguments(p)
    p.set_defaults(handler=run)


def _add_own_robot_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of a robot given by its URDF instead of a spec."""
    own = p.add_argument_group("a robot without a spec file")
    own.add_argument("--urdf", help="URDF of the robot (instead of SPEC)")
    own.add_argument("--contacts", default="", help="comma-separated contact frames")
    own.add_argument("--actuated", default="", help="comma-separated actuated joints (input order)")
    own.add_argument(
        "--dt", type=float, default=None, help="sample interval [s] (default: the data's meta)"
    )
    own.add_argument(
        "--root-joint",
        choices=choices(RootJoint),
        default=RootJoint.AUTO.value,
        help="auto (a named robot's own: solo12, go1 float; a file is fixed), fixed or free_flyer",
    )
    own.add_argument(
        "--modes",
        default=None,
        help="contact modes, e.g. a+b,a,b,free (default: every subset of up to 4 frames)",
    )
    own.add_argument(
        "--input-gain",
        action="store_true",
        help="--urdf: learn a gain and an offset per actuated joint, applied effort = gain * "
        "commanded + offset (a spec file sets [whitebox.drives] gain and offset)",
    )
    own.add_argument(
        "--contact-radius",
        default=None,
        help="--urdf: the contact frames' sphere radius [m], R (every frame) or frame=R,...; "
        "the start of the learned radius instead of its estimate from the URDF's geometry",
    )
    own.add_argument(
        "--saturate",
        action="store_true",
        help="--urdf: each drive's applied effort saturates at the URDF's <limit effort>, as "
        "MuJoCo's actuatorfrcrange (a spec file sets [whitebox] effort_limits)",
    )
    own.add_argument(
        "--lock",
        default=None,
        help="--urdf: joints held fixed, NAME[=VALUE],... (a gripper the log does not hold; "
        "VALUE default 0, or its limit nearest 0)",
    )


def run(args: argparse.Namespace) -> int:
    from graybox.cli.sysid_run import execute

    return execute(args, out=sys.stdout)
