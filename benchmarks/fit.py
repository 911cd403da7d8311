"""Fit time to early-stopping convergence: NMOE vs the BB baseline on the Hopper, one core.

Run: .venv/bin/python benchmarks/fit.py [--n-train 4096] [--models nmoe,bb] [--seed 0]
     [--threads 1,N]

Collects ``--n-train`` training and 4096 test transitions of models/hopper.toml, then fits
each model with graybox's default settings (``graybox.sysid.pipeline.identify``: early
stopping on a validation split) under ``torch.set_num_threads(1)``, once per graybox thread
count of ``--threads`` (the white box's C calls, :mod:`graybox.torchop.threads`; default 1
and every core). Prints one row per count and model (fit seconds, epochs, best epoch, stop
reason, test RMSE), `ratio nmoe/bb fit time <r>` (goal: NMOE <= 120 s at 2^12 samples) at
the first count, and each count's fit time against the first's, with whether the test RMSE
is the same to every bit.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import torch

from graybox.data import collect, holdout_seed
from graybox.spec import load_spec
from graybox.sysid.pipeline import identify
from graybox.torchop.threads import set_threads

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-train", type=int, default=2**12)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--models", default="nmoe,bb")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", default=f"1,{os.cpu_count()}", help="graybox thread counts")
    args = parser.parse_args()
    torch.set_num_threads(1)

    spec = load_spec(REPO / "models" / "hopper.toml")
    t0 = time.perf_counter()
    train = collect(spec, args.n_train, seed=args.seed)
    test = collect(spec, args.n_test, seed=holdout_seed(args.seed))
    print(
        f"hopper: collected {args.n_train} + {args.n_test} transitions in "
        f"{time.perf_counter() - t0:.1f} s; torch threads {torch.get_num_threads()}"
    )

    kinds = tuple(k for k in args.models.split(",") if k)
    counts = [int(n) for n in args.threads.split(",")]
    print(
        f"{'threads':>7} {'model':<6} {'fit [s]':>8} {'epochs':>6} {'best':>5} {'stopped':>10} "
        f"{'s/epoch':>8} {'test RMSE':>10} {'params':>7}"
    )
    runs = {}
    for n in counts:
        set_threads(n)
        report = identify(spec, train, test, kinds, seed=args.seed, progress=False).report
        runs[n] = rows = report.to_dict()["models"]
        for kind, e in rows.items():
            print(
                f"{n:>7} {kind:<6} {e['fit_seconds']:>8.1f} {e['epochs']:>6} {e['best_epoch']:>5} "
                f"{e['stopped_reason']:>10} {e['fit_seconds'] / max(e['epochs'], 1):>8.3f} "
                f"{e['test_rmse']:>10.4g} {e['n_params']:>7}",
                flush=True,
            )
    set_threads(None)
    first = runs[counts[0]]
    if "nmoe" in first and "bb" in first:
        nmoe, bb = first["nmoe"]["fit_seconds"], first["bb"]["fit_seconds"]
        print(f"goal nmoe <= 120 s: {'met' if nmoe <= 120 else 'NOT met'} ({nmoe:.1f} s)")
        print(f"ratio nmoe/bb fit time {nmoe / bb:.2f}")
    for n in counts[1:]:
        for kind, e in runs[n].items():
            ref = first[kind]
            same = e["test_rmse"] == ref["test_rmse"] and e["epochs"] == ref["epochs"]
            print(
                f"{kind} fit time, {n} threads / {counts[0]}: "
                f"{e['fit_seconds'] / ref['fit_seconds']:.2f} (same epochs and test RMSE: {same})"
            )


if __name__ == "__main__":
    main()
