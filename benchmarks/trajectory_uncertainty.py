"""Do the identified parameters' error bars cover the truth on a logged trajectory?

Runs ``graybox sysid`` with the arguments after ``--`` and, for every white-box model, computes
the parameters' std twice on the same training rows: as the run reports it (on trajectories
the Newey–West sandwich, graybox.fit.correlated) and Gauss–Newton's (J^T J)^+, which counts
every row as independent. Against the true values (a JSON by graybox's parameter names, as
``benchmarks/untuned_arm_log.py --truth-out`` writes), it prints per parameter |error| / std
under each, and how many true values lie within 2 std.

    python benchmarks/untuned_arm_log.py --robot so101 --traj traj.csv --out log.csv \\
        --kp 20 --kd 0.5 --seed 3 --truth-out truth.json
    python benchmarks/trajectory_uncertainty.py --truth truth.json -- --threads 1 sysid \\
        --urdf SO101_URDF --lock gripper --actuated shoulder_pan,... --data log.csv \\
        --models mwb,nmoe --out run
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

import graybox.sysid.pipeline as pipeline
from graybox.cli import main as graybox_main

SPREADS: dict[str, tuple] = {}  # white box path -> (as reported, Gauss–Newton)


def _both(model, path, x, u, x_next, *args, **kwargs):
    reported = ORIGINAL(model, path, x, u, x_next, *args, **kwargs)
    plain = ORIGINAL(model, path, x, u, x_next, *args, correlated=False, **kwargs)
    SPREADS.setdefault("fits", []).append((reported, plain))
    return reported


ORIGINAL = pipeline.parameter_uncertainty


def coverage(spread, truth: dict[str, float]) -> tuple[list[str], int, int, float]:
    """Return (the table's rows, true values within 2 std, parameters compared, median z)."""
    rows, zs = [], []
    for name, value, std in zip(spread.names, spread.identified, spread.std, strict=True):
        if name not in truth or not np.isfinite(std) or std == 0:
            continue
        z = abs(value - truth[name]) / std
        zs.append(z)
        rows.append(f"  {name:28s} true {truth[name]:<10.4g} identified {value:<10.4g} {z:9.2f}")
    zs = np.array(zs)
    return rows, int((zs <= 2).sum()), len(zs), float(np.median(zs)) if zs.size else np.nan


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--truth", required=True, help="JSON of true values by parameter name")
    p.add_argument("sysid", nargs=argparse.REMAINDER, help="-- then graybox's arguments")
    args = p.parse_args()
    truth = json.load(open(args.truth))
    pipeline.parameter_uncertainty = _both
    code = graybox_main([a for a in args.sysid if a != "--"])
    for reported, plain in SPREADS.get("fits", []):
        print(f"\n{reported.scope}: {reported.n_rows} rows; |identified - true| / std")
        for label, spread in (("as reported", reported), ("Gauss–Newton", plain)):
            rows, inside, n, median = coverage(spread, truth)
            print(
                f"{label} ({spread.estimator}): {inside} of {n} within 2 std, median {median:.3g}"
            )
            if label == "as reported":
                print("\n".join(rows))
    sys.exit(code)


if __name__ == "__main__":
    main()
