"""Print the data-collection rate (uniform and rollout samplers) of each system as a table.

Usage: ``.venv/bin/python benchmarks/collect.py [--n 4096]``. One process, one core.
Goal: >= 2000 Hopper samples/s with the uniform sampler.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from graybox.data import SAMPLERS, collect
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    """Time collect() for every spec in models/ and print samples per second."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=4096)
    args = parser.parse_args()
    print(f"| system | {' | '.join(f'{s} samples/s' for s in SAMPLERS)} | uniform mode fractions |")
    print("| --- |" + " --- |" * (len(SAMPLERS) + 1))
    for path in sorted((REPO / "models").glob("*.toml")):
        spec = load_spec(path)
        rates, fractions = [], ""
        for sampler in SAMPLERS:
            start = time.perf_counter()
            data = collect(spec, args.n, seed=0, sampler=sampler)
            rates.append(args.n / (time.perf_counter() - start))
            if sampler == "uniform":
                fractions = ", ".join(f"{k} {v:.1%}" for k, v in data.mode_fractions().items())
        print(f"| {spec.name} | {' | '.join(f'{r:,.0f}' for r in rates)} | {fractions} |")


if __name__ == "__main__":
    main()
