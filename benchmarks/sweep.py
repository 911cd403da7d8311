"""Sweep throughput: fits per hour of `graybox bench data-efficiency` with 1 and 2 Ray workers.

Run: .venv/bin/python benchmarks/sweep.py [--system cart_elastic_wall] [--sizes 128,256]
     [--seeds 4] [--models bb,mwb] [--epochs 150] [--n-test 512] [--workers 1,2]

Each worker count runs the same tiny sub-sweep from scratch in its own folder (a fresh local
Ray with that many CPUs; the test set is collected once beforehand and copied in), timed from
the call to its return, Ray start-up included. It prints fits per hour and the ratio of each
worker count to the first (the goal on 2 cores: 2 workers >= 1.7x 1 worker). The load average
is printed too: other processes on the machine lower the ratio.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

from graybox.bench import run
from graybox.bench.results import ResultsStore
from graybox.bench.sweep import fixed_test_set, load_system
from graybox.data.dataset import save_npz


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--system", default="cart_elastic_wall")
    parser.add_argument("--sizes", default="128,256")
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--models", default="bb,mwb")
    parser.add_argument("--epochs", type=int, default=150)
    parser.add_argument("--n-test", type=int, default=512)
    parser.add_argument("--workers", default="1,2")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    models = args.models.split(",")
    root = Path(tempfile.mkdtemp(prefix="graybox-sweep-bench-"))
    try:
        tests = root / "test_sets"
        tests.mkdir()
        save_npz(
            tests / f"{args.system}-n{args.n_test}.npz",
            fixed_test_set(load_system(args.system), args.n_test),
        )
        runs = len(sizes) * args.seeds * len(models)
        print(
            f"sub-sweep: {args.system}, sizes {sizes}, {args.seeds} seeds, models {models}, "
            f"epochs {args.epochs}, n_test {args.n_test}: {runs} fits on {os.cpu_count()} "
            f"cores (load average before: {os.getloadavg()[0]:.2f})"
        )
        print(
            f"{'workers':>7} {'wall [s]':>9} {'fits/hour':>10} {'sum fit [s]':>12} "
            f"{'ratio':>6}  load"
        )
        first = first_fit = None
        for workers in map(int, args.workers.split(",")):
            out = root / f"w{workers}"
            shutil.copytree(tests, out / "test_sets")
            t0 = time.perf_counter()
            summary = run.data_efficiency(
                out,
                [args.system],
                sizes,
                list(range(args.seeds)),
                models,
                workers=workers,
                epochs=args.epochs,
                n_test=args.n_test,
                progress=False,
            )
            wall = time.perf_counter() - t0
            assert summary.fitted == runs, summary
            fit_sum = sum(r["fit_seconds"] for r in ResultsStore(out / "results.csv").rows)
            rate = runs / wall * 3600
            first, first_fit = first or rate, first_fit or fit_sum
            print(
                f"{workers:>7} {wall:>9.1f} {rate:>10.0f} {fit_sum:>12.1f} "
                f"{rate / first:>6.2f}  {os.getloadavg()[0]:.2f}",
                flush=True,
            )
        print(
            f"a fit took {fit_sum / first_fit:.2f}x as long with {workers} workers as with "
            "the first count: above 1, the workers shared cores with each other or with "
            "other processes"
        )
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
