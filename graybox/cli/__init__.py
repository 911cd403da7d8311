"""The `graybox` command: argument parsing and error reporting only; work happens in the library.

Each subcommand lives in its own module exposing ``register(subparsers)``; the registered
handler receives the parsed ``argparse.Namespace`` and returns an exit code.

Exit codes: 0 success, 1 internal error (a bug), 2 bad input (a GrayboxError or a usage
error), 3 ``graybox verify`` found an error above its tolerance, 130 Ctrl-C. Every error is one
line on stderr; the library's INFO log lines (e.g. "building the extension") go there too.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import sys
from collections.abc import Iterator, Sequence

from graybox._version import __version__
from graybox.errors import GrayboxError

SUBCOMMANDS = (
    "build-ext",
    "verify",
    "collect",
    "sysid",
    "bench",
    "mbrl",
    "export",
    "excite",
    "report",
)


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line: ``<prog>: error: <message>``.

    argparse gives subparsers the class of their parent, so every subcommand inherits it.
    """

    def error(self, message: str):
        """Print ``<prog>: error: <message>`` (one line) to stderr and exit with code 2."""
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())}\n")


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """Return the parser with every subcommand registered, or only the one named ``only``.

    Registering one subcommand imports only its module: a usage error of that command then
    costs none of the imports the other commands' options need.
    """
    import importlib
    import importlib.util

    parser = OneLineParser(prog="graybox", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"graybox {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    parser.add_argument(
        "--threads",
        type=int,
        help="threads of graybox's C calls: the white box, the compiled MPPI rollout "
        "(default: every core, or GRAYBOX_THREADS; any count gives the same results)",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name in SUBCOMMANDS if only not in SUBCOMMANDS else (only,):
        if importlib.util.find_spec(f"graybox.cli.{name.replace('-', '_')}") is not None:
            importlib.import_module(f"graybox.cli.{name.replace('-', '_')}").register(sub)
    return parser


@contextlib.contextmanager
def _log_to_stderr() -> Iterator[None]:
    """Print the "graybox" logger's INFO records to stderr (as ``graybox: <message>``)."""
    logger = logging.getLogger("graybox")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("graybox: %(message)s"))
    level = logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code.

    0 on success, 1 on an internal error (a bug; ``--debug`` shows its traceback), 2 on bad
    input (a GrayboxError, or argparse's usage errors, printed as one line), 3 when ``graybox
    verify`` finds an error above its tolerance, 130 on Ctrl-C.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(_subcommand(argv))
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or a usage error (already printed)
        return exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 2
    with _log_to_stderr():
        return _run(args)


def _subcommand(argv: Sequence[str]) -> str | None:
    """Return the first argument that is not an option or the value of ``--threads``."""
    words = iter(argv)
    for word in words:
        if word == "--threads":
            next(words, None)
        elif not word.startswith("-"):
            return word
    return None


def _run(args: argparse.Namespace) -> int:
    """Call the subcommand's handler; turn exceptions into one line on stderr and a code."""
    try:
        if getattr(args, "threads", None) is not None:  # imported only then (torch, casadi)
            from graybox.torchop.threads import set_threads

            set_threads(args.threads)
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
        print(
            f"graybox {args.command}: internal error: {type(exc).__name__}: {first} "
            "(rerun with --debug for the traceback)",
            file=sys.stderr,
        )
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
