"""MBRL with the compiled MPPI rollout against the torch loop: the same episodes, how much faster.

Run: .venv/bin/python benchmarks/mbrl_compiled.py [--system hopper] [--model nmoe] [--seed 0]
     [--episodes 6] [--threads 1]

Runs the committed study's configuration of one (system, model, seed)
(``graybox.bench.mbrl.study_config``: the spec's ``[study]`` table) twice in fresh temporary
run folders, torch at one thread and ``--threads`` graybox threads (the white box's C calls
and the compiled rollout, :mod:`graybox.torchop.threads`; default 1): with
``make_controller``'s default (the compiled rollout) and with
``compiled=False`` (pytorch_mppi's Python loop over T). Prints each episode's return, steps
and one-step model RMSE on both paths, their largest differences, and the MPPI episode time
(``episode_seconds``: the episode without its refits) of both, with their ratio. The study's
own rows (``results/mbrl/results.csv``) are printed beside them where they exist.
"""

from __future__ import annotations

import argparse
import csv
import functools
import tempfile
from pathlib import Path

from graybox.bench.mbrl import study_config
from graybox.control import make_controller, online
from graybox.control.run_folder import run_online
from graybox.spec import load_spec, spec_path
from graybox.torchop.threads import set_threads

REPO = Path(__file__).resolve().parents[1]
KEYS = ("return", "steps", "model_rmse")


def run(spec, model: str, config, compiled: bool) -> list[dict]:
    """Return the episode rows of one run, planning compiled or with the torch loop."""
    # the loop builds its controllers with make_controller; this run's choice is its default
    online.make_controller = functools.partial(make_controller, compiled=compiled)
    try:
        with tempfile.TemporaryDirectory() as out:
            return run_online(spec, model, out, config, progress=False)
    finally:
        online.make_controller = make_controller


def committed(system: str, model: str, seed: int) -> dict[int, dict]:
    """Return the committed study's rows of one run, by episode (empty if it has none)."""
    path = REPO / "results" / "mbrl" / "results.csv"
    with open(path, newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if (r["system"], r["model"]) == (system, model)]
    return {int(r["episode"]): r for r in rows if int(r["seed"]) == seed}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--system", default="hopper")
    parser.add_argument("--model", default="nmoe")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--episodes", type=int, default=None, help="default: the study's")
    parser.add_argument("--threads", type=int, default=1, help="graybox threads")
    args = parser.parse_args()
    set_threads(args.threads)
    spec = load_spec(spec_path(args.system))
    config = study_config(spec, args.seed, episodes=args.episodes)
    print(f"{args.system} {args.model} seed {args.seed}, {args.threads} threads: {config}")
    rows = {c: run(spec, args.model, config, c) for c in (False, True)}
    study = committed(args.system, args.model, args.seed)
    print("episode  return: torch | compiled | study   steps   model RMSE: torch | compiled   s")
    gaps = {k: 0.0 for k in KEYS}
    for a, b in zip(rows[False], rows[True]):
        for k in KEYS:
            gaps[k] = max(gaps[k], abs(a[k] - b[k]))
        ref = study.get(a["episode"], {}).get("return", "-")
        print(
            f"{a['episode']:7d}  {a['return']:.12g} | {b['return']:.12g} | {ref}   "
            f"{a['steps']} | {b['steps']}   {a['model_rmse']:.12g} | {b['model_rmse']:.12g}   "
            f"{a['episode_seconds']:.2f} | {b['episode_seconds']:.2f}"
        )
    print(
        "largest difference, compiled - torch: "
        + ", ".join(f"{k} {v:.1e}" for k, v in gaps.items())
    )
    t_torch = sum(r["episode_seconds"] for r in rows[False])
    t_compiled = sum(r["episode_seconds"] for r in rows[True])
    print(
        f"MPPI episode time: torch loop {t_torch:.1f} s, compiled {t_compiled:.1f} s, "
        f"speed-up {t_torch / t_compiled:.2f}x"
    )


if __name__ == "__main__":
    main()
