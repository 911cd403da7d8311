"""`graybox bench`: the paper's supervised experiments (data-efficiency sweep, gating studies)."""

from __future__ import annotations

import argparse
import sys

from graybox.cli.settings_flags import add_setting_flags, check_setting_counts
from graybox.control.config import CHOICES, STUDY_SETTINGS, OnlineConfig
from graybox.errors import UsageError
from graybox.vocabulary import WhiteBoxVariant

WHITEBOX_CHOICES = ("spec", WhiteBoxVariant.PAPER.value)  # the specs' white boxes or the paper's


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "bench",
        help="the paper's data-efficiency sweep and gating studies (Ray)",
        description="Reproduce the paper's supervised experiments. Fits run as "
        "Ray tasks (one CPU each) on a local Ray or a cluster; results resume.",
    )
    studies = p.add_subparsers(dest="study", required=True)
    _register_data_efficiency(studies)
    _register_gating(studies)
    _register_mbrl(studies)


def _systems_option(p: argparse.ArgumentParser, default: str = "every one in models/") -> None:
    p.add_argument("--systems", default=None, help=f"comma-separated bundled systems ({default})")


def _register_data_efficiency(studies) -> None:
    d = studies.add_parser(
        "data-efficiency",
        help="test RMSE against training size",
        description="Fit each model kind for each system, training size and "
        "seed; evaluate on a fixed 2^12-sample test set per system. Writes "
        "results.csv (one row per run; finished runs are skipped), "
        "test_sets/ and data_efficiency.png to --out.",
    )
    _systems_option(d)
    d.add_argument("--sizes", default="256,512,1024,2048,4096", help="training sizes")
    d.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (5)")
    d.add_argument(
        "--models",
        default=None,
        help="comma-separated model kinds (default: the registry's default kinds)",
    )
    d.add_argument("--out", default="results/data_efficiency")
    d.add_argument(
        "--whitebox",
        choices=WHITEBOX_CHOICES,
        default="spec",
        help="graybox's white boxes (the specs') or the paper's configuration "
        "(per-mode projected contact, one Euler step); use its own --out",
    )
    _common(d)
    d.set_defaults(handler=run_data_efficiency)


def _register_gating(studies) -> None:
    g = studies.add_parser(
        "gating",
        help="what the gates h (cart) and g (reacher) learn",
        description='phase (specs with [study] gating = "phase", the cart): NMOE\'s top '
        "gate h on three zero-input simulated trajectories and the phase plane. effects "
        '(gating = "effects", the reacher): NMOE\'s mean white-box responsibility E[g] '
        "against the simulated joint damping and friction. Writes CSVs and "
        "gating_<system>.png.",
    )
    g.add_argument(
        "--seeds",
        type=int,
        default=3,
        help="seeds 0..N-1 per effects level (3); the phase study uses seed 0",
    )
    g.add_argument("--n-train", type=int, default=1024, help="training samples (1024)")
    g.add_argument(
        "--levels",
        default=None,
        help="factors on the spec's joint damping and friction (default: the spec's "
        "[study] gating_levels)",
    )
    g.add_argument(
        "--parts",
        default="phase,effects",
        help="which studies: phase (the cart's h), effects (the reacher's g); the "
        "systems are those whose spec's [study] gating names the study",
    )
    g.add_argument("--out", default="results/gating")
    g.add_argument(
        "--whitebox",
        choices=WHITEBOX_CHOICES,
        default="spec",
        help="the specs' white boxes or the paper's configuration (use its own --out)",
    )
    _common(g)
    g.set_defaults(handler=run_gating)


def _register_mbrl(studies) -> None:
    m = studies.add_parser(
        "mbrl",
        help="MPPI on online-refitted models (paper, figure 5)",
        description="Run `graybox mbrl` for each system, model and seed as "
        "Ray tasks, with each spec's reduced [study] settings. Run folders go to "
        "--out/runs/ and resume; results.csv, mbrl.png and summary.csv go to --out.",
    )
    _systems_option(m, "default: those with a [reward] and [study] mbrl = true")
    m.add_argument(
        "--models",
        default=None,
        help="comma-separated models (default: the default kinds and truth)",
    )
    m.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (5)")
    m.add_argument("--out", default="results/mbrl")
    _ray_options(m)
    small = m.add_argument_group("overrides of the study's settings, for every system")
    add_setting_flags(small, OnlineConfig, STUDY_SETTINGS, CHOICES, overrides=True)
    m.set_defaults(handler=run_mbrl)


def _ray_options(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--address",
        default=None,
        help="Ray cluster address (host:port, ray://host:port or auto; default: a "
        "local Ray on this machine's cores)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="at most N tasks at once (a local Ray gets N CPUs; default: all cores)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _common(p: argparse.ArgumentParser) -> None:
    _ray_options(p)
    p.add_argument(
        "--epochs",
        type=int,
        default=None,
        help="cap on the epochs (default: graybox's budget by size; for tests)",
    )
    p.add_argument("--n-test", type=int, default=4096, help="test samples (4096, the paper's)")


def _names(text: str | None, flag: str) -> list[str] | None:
    """Return the items of a comma-separated option (None when it is not given).

    Raises:
        UsageError: the option is given but empty (``--models ''``): leave it out instead.
    """
    if text is None:
        return None
    names = [s.strip() for s in text.split(",") if s.strip()]
    if not names:
        raise UsageError(f"{flag} is empty: give comma-separated values, or leave it out")
    return names


def _numbers(text: str | None, flag: str, conv=int) -> list | None:
    try:
        return None if text is None else [conv(s) for s in _names(text, flag)]
    except ValueError:
        raise UsageError(f"{flag}: expected comma-separated numbers, got {text!r}") from None


def _check_counts(args: argparse.Namespace) -> None:
    """Refuse a count below 1 (before any heavy import: it answers in under a second)."""
    for name in ("seeds", "workers", "epochs", "n_test", "n_train"):
        value = getattr(args, name, None)
        if value is not None and value < 1:
            raise UsageError(f"--{name.replace('_', '-')} must be >= 1, got {value}")


def _log(line: str) -> None:
    print(line, file=sys.stderr)


def run_data_efficiency(args: argparse.Namespace) -> int:
    _check_counts(args)
    systems, kinds = _names(args.systems, "--systems"), _names(args.models, "--models")
    sizes = _numbers(args.sizes, "--sizes")
    from graybox.bench.run import data_efficiency
    from graybox.kinds import default_kinds

    s = data_efficiency(
        args.out,
        systems,
        sizes,
        list(range(args.seeds)),
        kinds if kinds is not None else list(default_kinds()),
        address=args.address,
        workers=args.workers,
        epochs=args.epochs,
        n_test=args.n_test,
        progress=not args.no_progress,
        log=_log,
        whitebox=args.whitebox,
    )
    print(
        f"data-efficiency: {s.fitted} runs fitted, {s.skipped} skipped; results in "
        f"{args.out}/results.csv" + "".join(f"; figure {p}" for p in s.figures)
    )
    return 0


def run_gating(args: argparse.Namespace) -> int:
    _check_counts(args)
    levels, parts = _numbers(args.levels, "--levels", float), _names(args.parts, "--parts")
    from graybox.bench.run import gating

    s = gating(
        args.out,
        list(range(args.seeds)),
        n_train=args.n_train,
        levels=levels,
        address=args.address,
        workers=args.workers,
        epochs=args.epochs,
        n_test=args.n_test,
        parts=parts,
        progress=not args.no_progress,
        log=_log,
        whitebox=args.whitebox,
    )
    print(
        f"gating: {s.fitted} fits, {s.skipped} skipped; results in {args.out}"
        + "".join(f"; figure {p}" for p in s.figures)
    )
    return 0


def run_mbrl(args: argparse.Namespace) -> int:
    _check_counts(args)
    systems, models = _names(args.systems, "--systems"), _names(args.models, "--models")
    check_setting_counts(args, OnlineConfig, STUDY_SETTINGS)
    from graybox.bench.mbrl import mbrl_study, mbrl_systems
    from graybox.kinds import default_kinds

    overrides = {k: getattr(args, k) for k in STUDY_SETTINGS}
    s = mbrl_study(
        args.out,
        systems if systems is not None else mbrl_systems(),
        models if models is not None else [*default_kinds(), "truth"],
        list(range(args.seeds)),
        address=args.address,
        workers=args.workers,
        progress=not args.no_progress,
        log=_log,
        **overrides,
    )
    print(
        f"mbrl: {s.fitted} runs done, {s.skipped} skipped; results in {args.out}/results.csv"
        + "".join(f"; figure {p}" for p in s.figures)
    )
    return 0
