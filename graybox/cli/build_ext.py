"""`graybox build-ext`: compile the Pinocchio-on-CasADi extension now (once per pin/casadi)."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "build-ext",
        help="build the Pinocchio-on-CasADi extension into the cache",
        description="Compile graybox's Pinocchio-on-casadi::SX extension against "
        "the installed pin and casadi wheels (about 2 minutes, once per version "
        "pair); later calls are cache hits. A damaged cached build is rebuilt. "
        "Exits 2 if the library it leaves does not match its checksum, does not "
        "load, or reports the wrong ABI.",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Build (or find) the extension, then verify what is left: checksum, load, ABI string.

    Raises:
        CompilerError: the build failed or its result does not pass those checks (exit 2).
    """
    import time

    from graybox.symbolic.extension import load_library
    from graybox.symbolic.native_build import check_cached, library_path

    t0 = time.perf_counter()
    path = library_path()
    check_cached(path)  # before loading: a damaged library would crash this process
    load_library(path)
    print(f"extension: {path} ({time.perf_counter() - t0:.2f} s)")
    return 0
