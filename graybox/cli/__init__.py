"""The `graybox` command: argument parsing and error reporting only; work happens in the library.

Each subcommand lives in its own module exposing ``register(subparsers)``; the registered
handler receives the parsed ``argparse.Namespace`` and returns an exit code.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from graybox._version import __version__
from graybox.errors import GrayboxError

SUBCOMMANDS = ("build-ext", "verify", "collect", "sysid", "bench", "mbrl")


def build_parser() -> argparse.ArgumentParser:
    """Return the parser with every subcommand registered."""
    import importlib
    import importlib.util

    parser = argparse.ArgumentParser(prog="graybox", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"graybox {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in SUBCOMMANDS:
        if importlib.util.find_spec(f"graybox.cli.{name.replace('-', '_')}") is not None:
            importlib.import_module(f"graybox.cli.{name.replace('-', '_')}").register(sub)
    return parser



def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code.

    0 on success, 1 on an internal error (a bug; ``--debug`` shows its traceback), 2 on bad
    input (a GrayboxError, or argparse's usage errors), 130 on Ctrl-C.
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except GrayboxError as exc:
        if args.debug:
            raise
        print(f"graybox {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"graybox {args.command}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # a bug, not bad input: one line, the traceback on request
        if args.debug:
            raise
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        print(f"graybox {args.command}: internal error: {type(exc).__name__}: {first} "
              "(rerun with --debug for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
