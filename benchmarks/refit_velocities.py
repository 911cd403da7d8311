"""Velocities of a position-only log: Savitzky–Golay against the output-error refit, any spec.

Run: .venv/bin/python benchmarks/refit_velocities.py [--system hopper] [--episodes 4]
     [--steps 100] [--oversample 20] [--noise 1e-4] [--finer 1,4]

Simulates ``--episodes`` random-input episodes of the spec's robot in MuJoCo with
``--oversample`` physics steps a period (the truth), writes them as a position-only log
(16-bit encoders plus N(0, noise²), no velocities: ``graybox.data.log_simulate.corrupt``),
reads it as ``graybox sysid`` does (Savitzky–Golay velocities), and refits the velocities by
:func:`graybox.sysid.velocities.refit_velocities` at each ``--finer`` (the refit's substeps
per the white box's). Prints each estimate's velocity error (RMS against the simulator's),
the refit's position cost, steps and wall time.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np

from graybox.data.log import LogColumns, write_log
from graybox.data.log_load import LogOptions, load_transitions
from graybox.data.log_simulate import corrupt, simulate_log
from graybox.sim.simulator import Simulator
from graybox.spec import resolve_spec
from graybox.sysid.velocities import refit_velocities


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--system", default="hopper", help="a bundled system or a spec TOML")
    p.add_argument("--episodes", type=int, default=4)
    p.add_argument("--steps", type=int, default=100, help="control periods per episode")
    p.add_argument("--oversample", type=int, default=20, help="the truth's steps a period")
    p.add_argument("--noise", type=float, default=1e-4, help="encoder noise [rad or m]")
    p.add_argument("--finer", default="1,4", help="the refit's integration factors")
    args = p.parse_args(argv)
    spec = resolve_spec(args.system)
    sim = Simulator(spec)
    columns = LogColumns.of(sim.state_names, sim.input_names)
    fine = dataclasses.replace(spec.simulation, substeps=args.oversample)
    episodes = simulate_log(
        dataclasses.replace(spec, simulation=fine),
        args.episodes,
        args.steps,
        seed=3,
        oversample=args.oversample,
    )
    logs = corrupt(episodes, seed=4, floating=sim.floating, noise=args.noise)
    with tempfile.TemporaryDirectory() as tmp:
        clean, noisy = Path(tmp) / "clean.csv", Path(tmp) / "noisy.csv"
        write_log(clean, episodes, columns)
        write_log(noisy, logs, columns)
        read = (
            load_transitions(f, sim.state_names, sim.input_names, LogOptions())
            for f in (clean, noisy)
        )
        exact, data = read
    nq = sim.nq

    def error(x):
        return float(np.sqrt(np.mean((x[:, nq:] - exact.x[:, nq:]) ** 2)))

    step_ms = 1e3 * spec.simulation.dt / args.oversample
    print(
        f"{spec.name}: {len(data)} transitions, truth {step_ms:g} ms steps, white box "
        f"{spec.whitebox.substeps} substeps; encoder noise {args.noise:g}"
    )
    print(f"  Savitzky-Golay       velocity error {error(data.x):.4g}")
    for finer in (int(f) for f in args.finer.split(",")):
        t0 = time.perf_counter()
        fitted, record = refit_velocities(spec, data, finer=finer)
        print(
            f"  refit {finer}x finer      velocity error {error(fitted.x):.4g}  position cost "
            f"{record.cost_before:.3g} -> {record.cost_after:.3g} in {record.steps} steps, "
            f"converged {record.converged}, {time.perf_counter() - t0:.0f} s (compile included)"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
