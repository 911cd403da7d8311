"""The README's data-efficiency table: median test RMSE over seeds, per system and model.

Run: .venv/bin/python benchmarks/sweep_table.py [--results results/data_efficiency_256]
     [--paper results/data_efficiency_paper_5seeds] [--n 256] [--out-of-class]

Reads the ``results.csv`` of ``graybox bench data-efficiency`` runs (graybox's white box and,
beside it, the paper's configuration ``--whitebox paper``), keeps the rows at ``--n``
training samples, and prints a markdown table of each model's median test RMSE over the seeds
it has (the count is printed per system; a model with fewer seeds than the others is marked),
the best per row in bold, then the in-class target of the residual issue (NMOE <= MWB) per
system, with the number of seeds where it holds. With ``--out-of-class`` (systems whose truth
holds effects outside the white box's class) it prints that issue's out-of-class targets
instead: NMOE <= 0.8 x MWB at 256 samples (0.5 x from 2048), NMOE <= 0.5 x min(BB, MBB).
Both end with the fit-time target: NMOE's median fit time (warm start included) <= 1.5 x MWB's,
with the per-seed ratios.
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np

from graybox.bench.figures import current_rows
from graybox.bench.results import ResultsStore

MODELS = ("nmoe", "bb", "mbb", "mwb")


def medians(
    path: Path, n: int, column: str = "test_rmse"
) -> dict[str, dict[str, dict[int, float]]]:
    """Return {system: {model: {seed: column's value}}} at ``n`` samples."""
    out: dict[str, dict[str, dict[int, float]]] = defaultdict(lambda: defaultdict(dict))
    for row in current_rows(ResultsStore(path).rows):  # each system's current spec
        if int(row["n_train"]) == n and float(row["effects_scale"]) == 1.0:
            out[row["system"]][row["model"]][int(row["seed"])] = float(row[column])
    return out


FIT_RATIO = 1.5  # the residual issue: NMOE's fit (its MWB warm start included) <= 1.5 x MWB's


def fit_time_targets(times: dict) -> list[str]:
    """Return one line per system: the ratio of NMOE's and MWB's median fit times, and the
    range of the per-seed ratios."""
    lines = []
    for system, runs in times.items():
        if "nmoe" not in runs or "mwb" not in runs:
            continue
        nmoe, mwb = runs["nmoe"], runs["mwb"]
        ratio = float(np.median(list(nmoe.values())) / np.median(list(mwb.values())))
        per = [nmoe[k] / mwb[k] for k in sorted(set(nmoe) & set(mwb))]
        verdict = "holds" if ratio <= FIT_RATIO else "FAILS"
        lines.append(
            f"{system}: fit NMOE / MWB {ratio:.2f} <= {FIT_RATIO}: {verdict}; per seed "
            f"{min(per):.2f}-{max(per):.2f}, {sum(r <= FIT_RATIO for r in per)}/{len(per)}"
        )
    return lines


def table(ours: dict, paper: dict) -> list[str]:
    """Return the markdown table's lines."""
    head = "| system | seeds | NMOE | NMOE, the paper's white box | BB | MBB | MWB |"
    lines = [head, "| --- | --- | --- | --- | --- | --- | --- |"]
    for system, runs in ours.items():
        seeds = max(len(v) for v in runs.values())
        cells = {m: float(np.median(list(runs[m].values()))) for m in MODELS if m in runs}
        best = min(cells.values())

        def cell(m: str) -> str:
            if m not in cells:
                return "—"
            text = f"{cells[m]:.4g}"
            text = f"**{text}**" if cells[m] == best else text
            return text if len(runs[m]) == seeds else f"{text} ({len(runs[m])} seeds)"

        theirs = paper.get(system, {}).get("nmoe")
        p = f"{np.median(list(theirs.values())):.4g} ({len(theirs)} seeds)" if theirs else "—"
        row = [system, str(seeds), cell("nmoe"), p, cell("bb"), cell("mbb"), cell("mwb")]
        lines.append("| " + " | ".join(row) + " |")
    return lines


def in_class_targets(ours: dict) -> list[str]:
    """Return one line per system: NMOE <= MWB on the median, and per seed."""
    lines = []
    for system, runs in ours.items():
        if "nmoe" not in runs or "mwb" not in runs:
            continue
        nmoe, mwb = runs["nmoe"], runs["mwb"]
        a, b = np.median(list(nmoe.values())), np.median(list(mwb.values()))
        common = sorted(set(nmoe) & set(mwb))  # per seed: the seeds both have
        per_seed = sum(nmoe[k] <= mwb[k] for k in common)
        verdict = "holds" if a <= b else "FAILS"
        lines.append(
            f"{system}: NMOE {a:.4g} <= MWB {b:.4g} ({a / b:.3f}): {verdict}; "
            f"per seed {per_seed}/{len(common)}"
        )
    return lines


def out_of_class_targets(ours: dict, n: int) -> list[str]:
    """Return two lines per system: NMOE against MWB and against the better black box, on the
    medians (the issue's statistic), with the seeds where each holds."""
    factor = 0.8 if n < 2048 else 0.5
    lines = []
    for system, runs in ours.items():
        if not all(m in runs for m in MODELS):
            continue
        med = {m: float(np.median(list(runs[m].values()))) for m in MODELS}
        common = sorted(set.intersection(*(set(runs[m]) for m in MODELS)))
        for ref, value, limit, per in (
            ("MWB", med["mwb"], factor, lambda k: runs["mwb"][k]),
            (
                "min(BB, MBB)",
                min(med["bb"], med["mbb"]),
                0.5,
                lambda k: min(runs["bb"][k], runs["mbb"][k]),
            ),
        ):
            ratio = med["nmoe"] / value
            held = sum(runs["nmoe"][k] <= limit * per(k) for k in common)
            verdict = "holds" if ratio <= limit else "FAILS"
            lines.append(
                f"{system}: NMOE {med['nmoe']:.4g} <= {limit} x {ref} {value:.4g} "
                f"({ratio:.3f}): {verdict}; per seed {held}/{len(common)}"
            )
    return lines


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", default="results/data_efficiency_256")
    p.add_argument("--paper", default="results/data_efficiency_paper_5seeds")
    p.add_argument("--n", type=int, default=256)
    p.add_argument("--out-of-class", action="store_true", help="the out-of-class targets")
    args = p.parse_args(argv)
    ours = medians(Path(args.results) / "results.csv", args.n)
    paper_csv = Path(args.paper) / "results.csv"
    paper = medians(paper_csv, args.n) if paper_csv.is_file() else {}
    print("\n".join(table(ours, paper)))
    print()
    targets = out_of_class_targets(ours, args.n) if args.out_of_class else in_class_targets(ours)
    targets += fit_time_targets(medians(Path(args.results) / "results.csv", args.n, "fit_seconds"))
    print("\n".join(targets))


if __name__ == "__main__":
    main()
