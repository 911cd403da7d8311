"""`graybox report RUN`: (re)write a sysid run folder's report.html from its report.json."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "report",
        help="(re)write RUN/report.html from RUN/report.json",
        description="Write the self-contained report page (tables, intervals, identifiability, "
        "white-box configuration, figures) of a `graybox sysid` run folder.",
    )
    p.add_argument("run", help="the run folder (graybox sysid --out)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Write the page, then print its path."""
    from graybox.sysid.report_html import write_report_html

    print(f"wrote {write_report_html(args.run)}")
    return 0
