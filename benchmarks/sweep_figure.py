"""One data-efficiency figure from several sweep folders (e.g. one per training size).

Run: .venv/bin/python benchmarks/sweep_figure.py --results results/data_efficiency_ooc_256,...
     --out results/data_efficiency_ooc.png

``graybox bench data-efficiency`` writes a figure of its own folder; sweeps run one size at a
time (as the out-of-class ones were) each have a folder. This joins their ``results.csv``
rows (a run found in two folders: the first folder's row) and draws the same figure
(:func:`graybox.bench.figures.data_efficiency_rows`: median and interquartile range over
seeds, each system's current spec).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from graybox.bench.figures import data_efficiency_rows
from graybox.bench.results import ResultsStore, run_key


def joined(folders: list[Path]) -> list[dict]:
    """Return the rows of every folder's results.csv, each run once (the first folder's)."""
    rows, seen = [], set()
    for folder in folders:
        path = folder / "results.csv"
        if not path.is_file():
            raise SystemExit(f"sweep_figure: {path} does not exist")
        for row in ResultsStore(path).rows:
            if run_key(row) not in seen:
                seen.add(run_key(row))
                rows.append(row)
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", required=True, help="comma-separated sweep folders")
    p.add_argument("--out", required=True, type=Path, help="the PNG to write")
    args = p.parse_args()
    rows = joined([Path(f) for f in args.results.split(",") if f])
    png = data_efficiency_rows(rows, args.out)
    print(f"wrote {png} ({len(rows)} runs)" if png else "sweep_figure: no finite rows")


if __name__ == "__main__":
    main()
