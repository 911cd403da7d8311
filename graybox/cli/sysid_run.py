"""The work behind `graybox sysid` (argument handling is in graybox.cli.sysid)."""

from __future__ import annotations

import dataclasses
import shutil
import sys
from pathlib import Path

from graybox.errors import GrayboxError

# What a sysid run folder holds; --overwrite deletes only folders that hold one of these.
RUN_MARKERS = ("report.json", "checkpoints", "models", "data")


def _spec(args):
    from graybox.data.dataset import load_npz
    from graybox.spec import load_spec
    from graybox.spec.from_urdf import spec_from_urdf

    if args.spec and args.urdf:
        raise GrayboxError("give either SPEC or --urdf, not both")
    if args.spec:
        return load_spec(args.spec), True
    if not args.urdf:
        raise GrayboxError("give a SPEC file, or --urdf with --contacts/--actuated/--data")
    if not args.data:
        raise GrayboxError("--urdf needs --data: there is no simulator for a robot without a spec")
    dt = args.dt or load_npz(args.data).meta.get("dt")
    if not dt:
        raise GrayboxError("--dt is required: the data's meta has no dt")
    contacts = tuple(c for c in args.contacts.split(",") if c)
    actuated = tuple(a for a in args.actuated.split(",") if a)
    return spec_from_urdf(args.urdf, contacts, actuated, float(dt)), False


def _out_dir(args, spec) -> Path:
    out = Path(args.out or f"runs/{spec.name}-seed{args.seed}")
    if args.resume and args.overwrite:
        raise GrayboxError("--resume continues --out; --overwrite replaces it: choose one")
    if out.exists() and not out.is_dir():
        raise GrayboxError(f"--out {out} is a file")
    if out.exists() and any(out.iterdir()) and not args.resume:
        if not args.overwrite:
            raise GrayboxError(f"--out {out} exists and is not empty; pass --overwrite to replace")
        if not any((out / name).exists() for name in RUN_MARKERS):
            raise GrayboxError(f"--out {out} is not a graybox run folder (none of "
                               f"{', '.join(RUN_MARKERS)}): refusing to delete it")
        shutil.rmtree(out)
    try:
        (out / "models").mkdir(parents=True, exist_ok=True)
        (out / "data").mkdir(exist_ok=True)
    except OSError as exc:
        raise GrayboxError(f"cannot create --out {out}: {exc.strerror}") from None
    return out


def _datasets(args, spec, simulated: bool, out: Path, say):
    from graybox.data import collect
    from graybox.data.dataset import load_npz, save_npz
    from graybox.sysid import data as D

    progress = not args.no_progress
    if args.data:
        train = load_npz(args.data)
        train, dropped = D.finite(train, args.data, args.drop_nonfinite)
        train = D.take(train, args.n_train, args.seed)
    elif args.resume and (out / "data" / "train.npz").is_file():
        train, dropped = load_npz(out / "data" / "train.npz"), 0
        say(f"resuming with the run's {len(train)} training transitions")
    else:
        if not simulated:
            raise GrayboxError("no --data and no simulator")
        n = args.n_train if args.n_train is not None else 256
        if n < 1:
            raise GrayboxError(f"--n-train must be positive, got {n}")
        say(f"simulating {n} training transitions of {spec.name} ({args.sampler} sampler)")
        train = collect(spec, n, seed=args.seed, sampler=args.sampler, progress=progress)
        save_npz(out / "data" / "train.npz", train)
        dropped = 0
    if args.test:
        test = load_npz(args.test)
        test, dropped_test = D.finite(test, args.test, args.drop_nonfinite)
        dropped += dropped_test
    elif args.resume and (out / "data" / "test.npz").is_file():
        test = load_npz(out / "data" / "test.npz")
    elif simulated:
        if args.n_test < 1:
            raise GrayboxError(f"--n-test must be positive, got {args.n_test}")
        say(f"simulating {args.n_test} test transitions")
        test = collect(spec, args.n_test, seed=args.seed + 1_000_003, sampler="uniform",
                       progress=progress)
        save_npz(out / "data" / "test.npz", test)
    else:
        train, test = D.split(train, 0.2, args.seed)
    if dropped:
        say(f"dropped {dropped} row(s) holding NaN or inf")
    return train, test, dropped


def execute(args, out=sys.stdout) -> int:
    """Run `graybox sysid`; return the exit code (130 if a fit was interrupted)."""
    from graybox.sysid import plots
    from graybox.sysid.kinds import check_kinds
    from graybox.sysid.load import recipe
    from graybox.sysid.pipeline import default_fit_config, identify
    from graybox.sysid.report import (
        format_table,
        save_model,
        write_identified_urdf,
        write_json_atomic,
    )

    def say(line: str) -> None:
        print(line, file=sys.stderr)

    kinds = check_kinds([k.strip() for k in args.models.split(",") if k.strip()])
    if args.epochs is not None and args.epochs < 1:
        raise GrayboxError(f"--epochs must be positive, got {args.epochs}")
    spec, simulated = _spec(args)
    out_dir = _out_dir(args, spec)
    train, test, dropped = _datasets(args, spec, simulated, out_dir, say)
    config = default_fit_config(len(train), args.seed)
    config = dataclasses.replace(config, label_weight=args.label_weight,
                                 **({"epochs": args.epochs} if args.epochs else {}))
    result = identify(spec, train, test, kinds, seed=args.seed, config=config,
                      backend=args.backend, true_values=simulated, out=out_dir,
                      progress=not args.no_progress, log=say, resume=args.resume)
    report = result.report
    report["dropped_nonfinite"] = dropped
    report["label_weight"] = args.label_weight
    for kind, model in result.models.items():
        save_model(out_dir / "models" / f"{kind}.pt", kind, model, recipe(spec))
    if result.white is not None:
        wb_kind = next((k for k in ("nmoe", "mwb") if k in result.models), None)
        if wb_kind is not None:
            table = report["models"][wb_kind]["parameters"]
            values = [table[n]["identified"] for n in result.white.params.names]
            write_identified_urdf(spec.urdf, out_dir / "identified.urdf", result.white.params,
                                  values)
    write_json_atomic(out_dir / "report.json", report)
    if not args.no_plots and report["models"]:
        plots.learning_curves(report, out_dir / "learning_curves.png")
        plots.parameter_trajectories(result.fits, report, out_dir / "parameters.png")
        if len(spec.modes) > 1 and len(spec.sampling.q) == 1 and "nmoe" in result.models:
            plots.gate_phase_plot(result.models["nmoe"], spec, out_dir / "gating_phase.png")
    print(format_table(report), file=out)
    print(f"wrote {out_dir}/report.json", file=out)
    if result.interrupted:
        say(f"interrupted during {report['interrupted']}: kept its best checkpoint; the report "
            "holds the models that finished")
        return 130
    return 0
