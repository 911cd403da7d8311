"""MPPI control-step latency on the Hopper at the paper's settings (K = 128, T = 128), one core.

Run: .venv/bin/python benchmarks/mppi.py [--models nmoe,nmoe-module,bb,truth] [--steps 5]

Builds untrained NMOE and BB models of models/hopper.toml (``graybox.kinds.assemble``,
white-box backend "c", normalizer fitted on 256 uniform samples) and the MuJoCo truth
(``TruthDynamics``), then times ``Controller.act`` (one MPPI command: K x T model steps plus
costs) from the environment's start state under ``torch.set_num_threads(1)``, after one
warm-up step. "nmoe" is what ``make_controller`` plans with (the model's ``planner()``, a
``FusedNMOE``), "nmoe-module" the NMOE module itself. Prints wall-clock ms per control step
for each model (and the process CPU time, which a machine busy with other work inflates
less) and the line `nmoe <ms> ms per control step (goal <= 100 ms)`.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch

from graybox.control import TruthDynamics, make_controller
from graybox.data import collect
from graybox.data import ops as D
from graybox.envs import SystemEnv
from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]


def dynamics_of(kind: str, spec, normalizer):
    if kind == "truth":
        return TruthDynamics(spec)
    return assemble(spec, "c", 0).build(kind, normalizer).eval()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", default="nmoe,nmoe-module,bb,truth")
    parser.add_argument("--steps", type=int, default=5, help="timed steps per learned model")
    parser.add_argument("--truth-steps", type=int, default=1, help="timed steps for the truth")
    args = parser.parse_args()
    torch.set_num_threads(1)
    spec = load_spec(REPO / "models" / "hopper.toml")
    env = SystemEnv(spec)
    x, _ = env.reset(seed=0)
    normalizer = Normalizer.fit(*D.tensors(collect(spec, 256, seed=0))[:3])
    m = spec.mppi
    print(f"hopper MPPI K={m.samples} T={m.horizon}, torch threads {torch.get_num_threads()}")
    results = {}
    for kind in args.models.split(","):
        model = dynamics_of(kind.removesuffix("-module"), spec, normalizer)
        controller = make_controller(
            spec, model, reward=env.reward_fn, seed=0, fuse=not kind.endswith("-module")
        )
        controller.act(x)  # warm-up
        n = args.truth_steps if kind == "truth" else args.steps
        wall, cpu = [], []
        for _ in range(n):
            t0, c0 = time.perf_counter(), time.process_time()
            u = controller.act(x)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        results[kind] = 1e3 * float(np.median(wall))
        print(
            f"{kind:12s} {results[kind]:9.1f} ms per control step, CPU time "
            f"{1e3 * float(np.median(cpu)):7.1f} ms (median of {n}; input finite: "
            f"{bool(np.all(np.isfinite(u)))})"
        )
    if "nmoe" in results:
        print(f"nmoe {results['nmoe']:.1f} ms per control step (goal <= 100 ms)")
    if "nmoe" in results and "nmoe-module" in results:
        print(f"ratio nmoe-module/nmoe {results['nmoe-module'] / results['nmoe']:.2f}")


if __name__ == "__main__":
    main()
