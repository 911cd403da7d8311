"""`graybox build-ext`: compile the Pinocchio-on-CasADi extension now (once per pin/casadi)."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("build-ext", help="build the Pinocchio-on-CasADi extension into the cache",
                       description="Compile graybox's Pinocchio-on-casadi::SX extension against "
                       "the installed pin and casadi wheels (about 2 minutes, once per version "
                       "pair); later calls are cache hits.")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import time

    from graybox.symbolic.native_build import library_path

    t0 = time.perf_counter()
    path = library_path(verbose=True)
    print(f"extension: {path} ({time.perf_counter() - t0:.2f} s)")
    return 0
