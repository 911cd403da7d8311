"""Is one fitted model of a run better than another on a test set, or is it a few samples?

Run: .venv/bin/python benchmarks/paired_errors.py RUN [--kinds mwb,nmoe] [--seeds 1000003,7]
     [--n 4096]

Loads two models of a ``graybox sysid`` run folder (:func:`graybox.sysid.load.load`) and,
on uniform test sets of the run's spec (``collect(spec, n, seed)``; the first default seed is
the one every ``graybox bench data-efficiency`` sweep tests on), prints per model the RMSE,
the median squared error, the largest squared errors and the RMSE without the largest five;
then the second model's paired per-sample difference: its mean with its standard error and
the share of samples where the second is better. A test RMSE is a mean of squares, so a few
samples can decide it (a contact event, a joint at its stick-slip threshold).
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from graybox.data import TEST_SEED, collect
from graybox.nn.manifold import state_errors
from graybox.sysid.load import load

TOP = 5


def errors(model, test) -> np.ndarray:
    """Return each test sample's squared next-state error (N,)."""
    x, u, x_next = (torch.as_tensor(np.asarray(a)) for a in (test.x, test.u, test.x_next))
    with torch.no_grad():
        return state_errors(model.module(x, u), x_next, model.module.unit_blocks).numpy()


def lines(name: str, e: np.ndarray) -> str:
    top = np.sort(e)[::-1]
    return (
        f"  {name:6s} RMSE {np.sqrt(e.mean()):.5g}  median sq. error {np.median(e):.3g}  "
        f"largest {', '.join(f'{v:.3g}' for v in top[:TOP])}  "
        f"RMSE without them {np.sqrt(top[TOP:].mean()):.5g}"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--kinds", default="mwb,nmoe", help="two kinds: the reference, the other")
    p.add_argument("--seeds", default=f"{TEST_SEED},7", help="test-set seeds")
    p.add_argument("--n", type=int, default=4096, help="test samples per set")
    args = p.parse_args()
    kinds = args.kinds.split(",")
    if len(kinds) != 2:
        raise SystemExit("paired_errors: --kinds takes two kinds, e.g. mwb,nmoe")
    models = [load(args.run, k) for k in kinds]
    for seed in (int(s) for s in args.seeds.split(",")):
        test = collect(models[0].spec, args.n, seed=seed)
        e = [errors(m, test) for m in models]
        print(f"{models[0].spec.name}: {args.n} uniform test samples, seed {seed}")
        for k, ek in zip(kinds, e, strict=True):
            print(lines(k, ek))
        d = e[1] - e[0]
        se = d.std() / np.sqrt(d.size)
        print(
            f"  {kinds[1]} - {kinds[0]} per sample: mean {d.mean():.3g} +- {se:.3g} (1 s.e.), "
            f"{kinds[1]} better on {np.mean(d < 0):.0%} of samples"
        )


if __name__ == "__main__":
    main()
