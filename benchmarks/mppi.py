"""MPPI control-step latency at the paper's settings (K = T = 128), one core, side by side.

Run: .venv/bin/python benchmarks/mppi.py [--systems hopper,half_cheetah] [--models LIST]
     [--steps 5] [--truth-steps 3] [--threads N]

For each system, builds untrained NMOE and BB models of its spec (``graybox.kinds.assemble``,
white-box backend "c", normalizer fitted on 256 uniform samples) and the MuJoCo truth
(``TruthDynamics``), then times ``Controller.act`` (one MPPI command: K x T model steps plus
costs) from the environment's start state on one core (``torch.set_num_threads(1)`` and
graybox's threads at 1, :mod:`graybox.torchop.threads`; only ``nmoe-threads`` uses more),
after one warm-up step. The candidates:

- ``nmoe``, ``bb``: what ``make_controller`` plans with: the compiled rollout (lane C code,
  :mod:`graybox.control.compiled`), or, for a step above
  ``graybox.control.compiled.rollout.MAX_INSTRUCTIONS`` without a white box (BB's 256 x 256
  layers), torch's loop over ``torch.compile``'d steps (:mod:`graybox.control.compiled.inductor`);
  the line says which; its build (export, code generation, compiling or the cache) is timed on
  its own, and the first command (torch.compile's compiling) too;
- ``nmoe-torch``, ``bb-torch``: pytorch_mppi's Python loop over T on the model's
  ``planner()`` (the fused NMOE), the path before the compiled rollout;
- ``mwb``: the white boxes alone (MWB, compiled): the floor under NMOE's compiled step;
- ``nmoe-threads``: NMOE's compiled rollout with its K samples shared by ``--threads``
  threads (default: every core; the same commands bit for bit);
- ``nmoe-casadi``: CasADi's ``mapaccum`` over T and ``map`` over K of the same planning
  step, code-generated to C (:mod:`graybox.control.compiled.casadi_loop`);
- ``nmoe-inductor`` (not in the default list: minutes of compiling): the torch loop with
  pytorch_mppi's ``MPPI.compile()`` (``torch.compile`` of the dynamics and the cost).

Prints wall-clock ms per control step (and the process CPU time, which a machine busy with
other work inflates less), the largest difference of each candidate's first command from its
torch loop's (same seed; for candidates timed after it), and the ratios the targets name:
nmoe/truth (goal <= 0.05) and bb/nmoe (goal <= 1).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
import torch

from graybox.control import TruthDynamics, make_controller
from graybox.control.compiled import casadi_loop
from graybox.control.compiled.inductor import InductorRollout
from graybox.control.compiled.library import RolloutLibrary
from graybox.data import collect
from graybox.data import ops as D
from graybox.envs import SystemEnv
from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.spec import load_spec
from graybox.torchop.threads import set_threads

REPO = Path(__file__).resolve().parents[1]
MODELS = "truth,nmoe-torch,nmoe,nmoe-threads,mwb,nmoe-casadi,bb-torch,bb"


def controller_of(candidate: str, spec, env, normalizer, threads: int):
    """Return the MPPI controller of one candidate (see the module docstring)."""
    kind, _, path = candidate.partition("-")
    if kind == "truth":
        return make_controller(spec, TruthDynamics(spec), reward=env.reward_fn, seed=0)
    model = assemble(spec, "c", 0).build(kind, normalizer).eval()
    controller = make_controller(
        spec,
        model,
        reward=env.reward_fn,
        seed=0,
        compiled=path in ("", "casadi", "threads"),
        threads=threads if path == "threads" else 1,
    )
    if path == "casadi":
        plan = controller.mppi.rollout.plan
        m = controller.mppi
        source = casadi_loop.generate(plan, m.K, m.T)
        library = RolloutLibrary(source, plan.size1_in(0), plan.size1_in(1))
        m.rollout = lambda x0, u: library.costs(x0, u, np.zeros(0))
    elif path == "inductor":
        controller.mppi.compile()
    return controller


def time_system(
    name: str, candidates: list[str], steps: int, truth_steps: int, threads: int
) -> dict:
    """Time every candidate on one system; print a line each; return {candidate: ms}."""
    spec = load_spec(REPO / "models" / f"{name}.toml")
    env = SystemEnv(spec)
    x, _ = env.reset(seed=0)
    normalizer = Normalizer.fit(*D.tensors(collect(spec, 256, seed=0))[:3])
    m = spec.mppi
    print(f"{name} MPPI K={m.samples} T={m.horizon}, torch threads {torch.get_num_threads()}")
    results, cpu_ms, first = {}, {}, {}
    for candidate in candidates:
        t0 = time.perf_counter()
        controller = controller_of(candidate, spec, env, normalizer, threads)
        build = time.perf_counter() - t0
        t0 = time.perf_counter()
        first[candidate] = controller.act(x)  # warm-up (torch.compile's compiling, if any)
        warm = time.perf_counter() - t0
        n = truth_steps if candidate == "truth" else steps
        wall, cpu = [], []
        for _ in range(n):
            t0, c0 = time.perf_counter(), time.process_time()
            u = controller.act(x)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        results[candidate] = 1e3 * float(np.median(wall))
        cpu_ms[candidate] = 1e3 * float(np.median(cpu))
        ref = (
            first.get(candidate.partition("-")[0] + "-torch") if "-torch" not in candidate else None
        )
        ref = first.get("nmoe") if candidate == "nmoe-threads" else ref
        other = "1 thread's" if candidate == "nmoe-threads" else "torch's"
        same = (
            "" if ref is None else f"; first u - {other} {np.abs(first[candidate] - ref).max():.0e}"
        )
        rollout = getattr(controller.mppi, "rollout", None)
        path = "torch loop" if rollout is None else "compiled"
        path = "inductor" if isinstance(rollout, InductorRollout) else path
        path = f"{threads} thr." if candidate == "nmoe-threads" else path
        path = "mujoco" if candidate == "truth" else path
        print(
            f"  {candidate:12s} {path:10s} {results[candidate]:7.1f} ms per control step, CPU "
            f"{cpu_ms[candidate]:7.1f} ms (median of {n}; build {build:5.1f} s, first step "
            f"{warm:5.1f} s; "
            f"input finite: {bool(np.all(np.isfinite(u)))}{same})",
            flush=True,
        )
    return {"wall": results, "cpu": cpu_ms}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default="hopper,half_cheetah")
    parser.add_argument("--models", default=MODELS)
    parser.add_argument("--steps", type=int, default=5, help="timed steps per learned model")
    parser.add_argument("--truth-steps", type=int, default=3, help="timed steps for the truth")
    parser.add_argument(
        "--threads", type=int, default=os.cpu_count(), help="threads of nmoe-threads"
    )
    args = parser.parse_args()
    torch.set_num_threads(1)
    set_threads(1)  # the white box's C calls too; nmoe-threads passes its own count
    candidates = args.models.split(",")
    summary = []
    for name in args.systems.split(","):
        timings = time_system(name, candidates, args.steps, args.truth_steps, args.threads)
        for clock, r in timings.items():
            ratios = [f"{name} ({clock}):"]
            if "nmoe" in r and "truth" in r:
                ratios.append(f"nmoe/truth {r['nmoe'] / r['truth']:.3f} (goal <= 0.05)")
            if "nmoe-threads" in r and "truth" in r:
                ratios.append(
                    f"nmoe ({args.threads} threads)/truth {r['nmoe-threads'] / r['truth']:.3f}"
                )
            if "mwb" in r and "truth" in r:
                ratios.append(f"mwb/truth {r['mwb'] / r['truth']:.3f}")
            if "bb" in r and "nmoe" in r:
                ratios.append(f"bb/nmoe {r['bb'] / r['nmoe']:.2f} (goal <= 1)")
            for kind in ("nmoe", "bb"):
                if kind in r and f"{kind}-torch" in r:
                    ratios.append(f"{kind}-torch/{kind} {r[f'{kind}-torch'] / r[kind]:.2f}")
            if len(ratios) > 1:
                summary.append(" ".join(ratios))
    print("\n".join(summary))


if __name__ == "__main__":
    main()
