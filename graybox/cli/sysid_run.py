"""The work behind `graybox sysid` (argument handling is in graybox.cli.sysid).

Order of work: every input is checked (arguments, spec, data files, a resumed folder's
settings) before anything is created or deleted, so a rejected run leaves ``--out`` as it was.
"""

from __future__ import annotations

import contextlib
import math
import sys
from pathlib import Path

from graybox.cli.run_settings import check_resume, write_settings
from graybox.cli.sysid_args import check_args
from graybox.cli.sysid_logs import files_digest
from graybox.errors import GrayboxError, UsageError
from graybox.folder_lock import LOCK_NAME, clear_folder, folder_lock

# What a sysid run folder holds; --overwrite deletes only folders that hold one of these.
RUN_MARKERS = ("report.json", "checkpoints", "models", "data", "run.json", LOCK_NAME)


def _say(line: str) -> None:
    print(line, file=sys.stderr)


def _spec(args):
    from graybox.data.log_load import data_dt
    from graybox.robot.locked_joints import parse_locks
    from graybox.spec import resolve_spec
    from graybox.spec.from_urdf import spec_from_urdf

    if args.spec and args.urdf:
        raise GrayboxError("give either SPEC or --urdf, not both")
    if args.spec and args.contact_radius:
        raise GrayboxError(
            "--contact-radius is for --urdf: a spec file sets [whitebox.contact] radius"
        )
    if args.spec and args.saturate:
        raise GrayboxError("--saturate is for --urdf: a spec file sets [whitebox] effort_limits")
    if args.spec and args.lock:
        raise GrayboxError("--lock is for --urdf: edit a spec file's URDF to fix a joint")
    if args.spec and args.input_gain:
        raise GrayboxError(
            "--input-gain is for --urdf: a spec file sets [whitebox.drives] gain and offset"
        )
    if args.spec:
        return resolve_spec(args.spec), True
    if not args.urdf:
        raise GrayboxError("give a SPEC file, or --urdf with --contacts/--actuated/--data")
    if not args.data:
        raise GrayboxError("--urdf needs --data: there is no simulator for a robot without a spec")
    dt = args.dt or data_dt(args.data)
    if not dt:
        raise GrayboxError("--dt is required: the data's meta has no dt")
    contacts = tuple(c for c in args.contacts.split(",") if c)
    actuated = tuple(a for a in args.actuated.split(",") if a)
    spec = spec_from_urdf(
        args.urdf,
        contacts,
        actuated,
        float(dt),
        root_joint=args.root_joint,
        modes=args.modes,
        contact_radius=args.contact_radius,
        input_gain=args.input_gain,
        locked=parse_locks(args.lock),
        saturate=args.saturate,
    )
    return spec, False


def _check_out(args, spec) -> Path:
    """Return --out after checking it can be used; nothing is created or deleted here."""
    out = Path(args.out or f"runs/{spec.name}-seed{args.seed}")
    if args.resume and args.overwrite:
        raise GrayboxError("--resume continues --out; --overwrite replaces it: choose one")
    if out.exists() and not out.is_dir():
        raise GrayboxError(f"--out {out} is a file")
    if out.exists() and any(out.iterdir()) and not args.resume:
        if not args.overwrite:
            raise GrayboxError(f"--out {out} exists and is not empty; pass --overwrite to replace")
        if not any((out / name).exists() for name in RUN_MARKERS):
            raise GrayboxError(
                f"--out {out} is not a graybox run folder (none of "
                f"{', '.join(RUN_MARKERS)}): refusing to delete it"
            )
    return out


def _prepare_out(args, out: Path) -> None:
    """Replace (--overwrite) or create --out, once every input has been checked."""
    if out.exists() and args.overwrite and any(out.iterdir()):
        clear_folder(out)  # all but the lock file this run holds
    try:
        (out / "models").mkdir(parents=True, exist_ok=True)
        (out / "data").mkdir(exist_ok=True)
    except OSError as exc:
        raise GrayboxError(f"cannot create --out {out}: {exc.strerror}") from None


def _load_files(args, spec, out: Path):
    """Return (train, test, dropped) from --data/--test or a resumed run's data (None where
    it will be simulated), checked against the spec; --n-train draws from them in
    :func:`graybox.sysid.run.simulate_missing`."""
    from graybox.cli.sysid_logs import load_data
    from graybox.data import ops as D
    from graybox.data.dataset import load_npz
    from graybox.sysid.run import TEST_SET, TRAIN_SET

    train = test = None
    dropped = 0
    if args.data:
        train, dropped = load_data(args, spec, args.data)
        train = D.align_modes(train, spec, args.data)
    elif args.resume and (out / TRAIN_SET).is_file():
        train = load_npz(out / TRAIN_SET)
        _say(f"resuming with the run's {len(train)} training transitions")
    if args.test:
        test, more = load_data(args, spec, args.test, train)
        test, dropped = D.align_modes(test, spec, args.test), dropped + more
    elif args.resume and (out / TEST_SET).is_file():
        test = load_npz(out / TEST_SET)
    return train, test, dropped


def _check_args(args, simulated: bool) -> None:
    """Check the arguments that need the spec (those that need none ran first, see
    graybox.cli.sysid_args)."""
    if not simulated and not args.data:
        raise GrayboxError("no --data and no simulator")


def _check_data(args, spec, nx: int, train, test) -> None:
    """Refuse given transitions that do not fit the spec (widths, mode labels, dt) or that
    disagree with ``--dt``, before anything is written."""
    from graybox.data import ops as D

    for data, flag, what in ((train, "--data", "train"), (test, "--test", "test")):
        if data is None:
            continue
        dt = data.meta.get("dt")
        if args.dt and dt and not math.isclose(float(dt), args.dt, rel_tol=1e-9):
            raise UsageError(
                f"--dt {args.dt:g} s disagrees with the {flag} transitions' dt, {float(dt):g} s "
                "(transitions are not resampled): drop --dt or give the data's"
            )
        D.check_widths(data, spec, nx, what)


def _settings(args, spec, kinds) -> dict:
    """Return what identifies a sysid run: a resume must have the same."""
    return {
        "system": spec.name,
        "spec_hash": spec.hash,
        "models": list(kinds),
        "seed": args.seed,
        "n_train": args.n_train,
        "n_test": args.n_test,
        "sampler": args.sampler,
        "backend": args.backend,
        "label_weight": args.label_weight,
        "epochs": args.epochs,
        "data": files_digest(args.data),
        "test": files_digest(args.test),
        # only when on, so that the run.json of earlier runs still matches on --resume
        **({"rollout_horizon": args.rollout_horizon} if args.rollout_horizon != 1 else {}),
    }


def execute(args, out=sys.stdout) -> int:
    """Run `graybox sysid`; return the exit code (130 if a fit was interrupted)."""
    with contextlib.ExitStack() as held:  # holds --out's lock, once taken, to the end
        return _execute(args, out, held)


def _execute(args, out, held: contextlib.ExitStack) -> int:
    """Check every input, then lock --out (a second run on it exits 2) and run."""
    names = check_args(args)  # before the heavy imports: a typo is refused in under 1 s
    from graybox import kinds as K
    from graybox.kinds.spec_names import check_spec_names
    from graybox.spec import with_residual, with_whitebox
    from graybox.sysid.run import run

    spec, simulated = _spec(args)
    spec = with_residual(with_whitebox(spec, args.whitebox), args.residual)
    kinds = K.check_kinds(names if names is not None else K.default_kinds(spec), spec)
    _check_args(args, simulated)
    robot = check_spec_names(spec)  # names the dotted key of a joint or link the URDF lacks
    out_dir = _check_out(args, spec)
    settings = _settings(args, spec, kinds)
    if args.resume:
        check_resume(out_dir / "run.json", settings)
    train, test, dropped = _load_files(args, spec, out_dir)
    _check_data(args, spec, robot.nq + robot.nv, train, test)
    held.enter_context(folder_lock(out_dir))
    _prepare_out(args, out_dir)
    write_settings(out_dir / "run.json", settings)
    if dropped:
        _say(f"dropped {dropped} row(s) holding NaN or inf")
    done = run(
        spec,
        out_dir,
        kinds,
        train=train,
        test=test,
        simulated=simulated,
        seed=args.seed,
        n_train=args.n_train,
        n_test=args.n_test,
        sampler=args.sampler,
        epochs=args.epochs,
        rollout_horizon=args.rollout_horizon,
        label_weight=args.label_weight,
        backend=args.backend,
        resume=args.resume,
        plots=not args.no_plots,
        dropped_nonfinite=dropped,
        progress=not args.no_progress,
        log=_say,
    )
    result, written = done.result, done.written
    from graybox.sysid.report import format_table

    print(format_table(result.report), file=out)
    print(f"wrote {out_dir}: " + ", ".join(written), file=out)
    if result.interrupted:
        _say(
            f"interrupted during {result.report.interrupted}: kept its best checkpoint; the "
            "report holds the models that finished"
        )
        return 130
    return 0
