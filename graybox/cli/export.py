"""`graybox export RUN --kind K --casadi FILE`: a fitted model as a serialized casadi.Function."""

from __future__ import annotations

import argparse

from graybox.vocabulary import Symbolic, choices


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export",
        help="write a fitted model as a casadi.Function (x, u) -> x_next",
        description="Write the fitted model of a `graybox sysid` run folder as a serialized "
        "casadi.Function x_next = f(x, u) (white box at the identified parameters, networks, "
        "gates, normalization, unit-block projection), for CasADi's Opti, acados or any NLP "
        "solver; read it with casadi.Function.load(FILE). It is checked against the torch "
        "model on the run's test set first.",
    )
    p.add_argument("run", help="the run folder (graybox sysid --out)")
    p.add_argument("--kind", default="nmoe", help="the model kind to export (default nmoe)")
    p.add_argument("--casadi", required=True, metavar="FILE", help="the file to write")
    p.add_argument(
        "--symbolic",
        choices=choices(Symbolic),
        default="sx",
        help="scalar (sx, the default: fastest for small networks) or matrix (mx) expressions",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Export, then print one line: the file, the function's size and its check."""
    from graybox.export import export_run

    report = export_run(args.run, args.kind, args.casadi, args.symbolic)
    fn = report.function
    check = (
        f"max |casadi - torch| {report.max_error:.1e} on the run's {report.n_test} test samples"
        if report.n_test
        else "not checked (the run holds no test set)"
    )
    print(
        f"wrote {report.path}: {fn.name()}(x[{fn.size1_in(0)}], u[{fn.size1_in(1)}]) -> "
        f"x_next[{fn.size1_out(0)}], {fn.n_instructions()} instructions ({args.symbolic}); {check}"
    )
    return 0
