"""Trajectory logs: time to read and prepare one, and the measurements behind the defaults.

Prints three tables:

1. reading + preparing a log of about 10,000 rows (CSV, positions only, velocities
   estimated, ``--input-delay auto``) into transitions: target <= 2 s; and the time of the
   white box's output-error velocities (``graybox sysid --velocity model``);
2. velocity error (RMS, rad/s) of each estimator on the reacher's random-input rollouts
   with 16-bit encoders plus Gaussian noise, at several periods (the default: Savitzky–Golay
   with the cross-validated window);
3. position error (RMS, rad) of resampling jittered timestamps, cubic against linear.

Usage: ``python benchmarks/log_prepare.py [--rows 10000] [--skip-spline]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.interpolate

from graybox.data import log_prepare as P
from graybox.data.derivatives import choose_window, derivative
from graybox.data.log import LogColumns, write_log
from graybox.data.log_load import LogOptions, load_transitions
from graybox.data.log_simulate import corrupt, fine_spec, simulate_log
from graybox.sim import Simulator
from graybox.spec import resolve_spec
from graybox.sysid.velocities import refit_velocities

REFIT_BUDGET = 300.0  # [s]: a refit estimated to take longer is skipped (solo12: ~2900 s)


def timing(system: str, rows: int) -> tuple[str, int, int, float, int, str]:
    """Return (system, rows, columns, seconds to read + prepare, delay found, seconds of the
    white box's output-error velocities (``--velocity model``), or
    "skipped" where they are estimated over its budget)."""
    spec = resolve_spec(system)
    sim = Simulator(spec)
    columns = LogColumns.of(sim.state_names, sim.input_names)
    steps = 99
    episodes = max(1, rows // (steps + 1))
    log = corrupt(
        simulate_log(spec, episodes, steps, seed=0, delay=1),
        seed=1,
        noise=2e-4,
        input_noise=0.01,
        floating=sim.floating,
    )
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "log.csv"
        write_log(path, log, columns)
        n_columns = len(path.read_text().splitlines()[0].split(","))
        start = time.perf_counter()
        data = load_transitions(
            path, sim.state_names, sim.input_names, LogOptions(input_delay="auto")
        )
        seconds = time.perf_counter() - start
    record = refit_velocities(spec, data, max_seconds=REFIT_BUDGET)[1]
    refit = (
        f"skipped (about {record.estimated_seconds:.0f})"
        if record.skipped
        else f"{record.seconds:.1f}"
    )
    return system, episodes * (steps + 1), n_columns, seconds, data.meta["input_delay_steps"], refit


def spline_velocity(q: np.ndarray, dt: float) -> np.ndarray:
    """Velocities from a smoothing spline (smoothing by generalized cross validation)."""
    t = np.arange(len(q)) * dt
    return np.stack(
        [
            scipy.interpolate.make_smoothing_spline(t, q[:, j]).derivative()(t)
            for j in range(q.shape[1])
        ],
        axis=1,
    )


def velocity_rows(skip_spline: bool) -> list[list[str]]:
    """Return the velocity-error table's rows."""
    base = resolve_spec("reacher")
    ten = dataclasses.replace(base, simulation=dataclasses.replace(base.simulation, substeps=10))
    rows = []
    for spec in (ten, fine_spec(ten, 2), fine_spec(ten, 10)):
        dt = spec.simulation.dt
        truth = simulate_log(spec, 8, 400, seed=3)
        for noise in (2e-4, 1e-3):
            noisy = corrupt(truth, seed=4, noise=noise)
            window = choose_window([tr.q for tr in noisy])
            estimators = {
                "central": lambda q: derivative(q, dt, method="central"),
                **{f"sg{w}": lambda q, w=w: derivative(q, dt, window=w) for w in (5, 9, 15)},
                "sg-cv": lambda q: derivative(q, dt, window=window),
            }
            if not skip_spline:
                estimators["spline"] = lambda q: spline_velocity(q, dt)
            row = [f"{dt:g}", f"{noise:g}", str(window)]
            for estimate in estimators.values():
                err = np.concatenate([estimate(n.q) - t.v for t, n in zip(truth, noisy)])
                row.append(f"{np.sqrt(np.mean(err**2)):.3f}")
            rows.append(row)
    return rows


def interpolation_rows() -> list[list[str]]:
    """Return the resampling table's rows: jitter σ, RMS error of rows, cubic, linear."""
    base = resolve_spec("reacher")
    out = []
    for substeps, jitter in ((20, 3e-4), (20, 1e-3)):
        spec = dataclasses.replace(
            base, simulation=dataclasses.replace(base.simulation, substeps=substeps)
        )
        kw = {"oversample": substeps, "seed": 2}
        truth = simulate_log(spec, 10, 200, **kw)
        jittered = simulate_log(spec, 10, 200, jitter=jitter, **kw)
        raw = np.concatenate([(j.q - t.q).ravel() for j, t in zip(jittered, truth)])
        row = [f"{jitter * 1e3:g}", f"{np.sqrt(np.mean(raw**2)):.2e}"]
        for method in P.PositionInterpolation:
            errors = []
            for j, t in zip(jittered, truth):
                grid = P.resample(j, spec.simulation.dt, positions=method)
                n = min(len(grid), len(t))
                errors.append((grid.q[:n] - t.q[:n]).ravel())
            row.append(f"{np.sqrt(np.mean(np.concatenate(errors) ** 2)):.2e}")
        out.append(row)
    return out


def table(header: list[str], rows: list[list[str]]) -> str:
    """Return a Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10_000)
    parser.add_argument("--skip-spline", action="store_true", help="skip the slow spline")
    args = parser.parse_args()
    rows = [timing(system, args.rows) for system in ("reacher", "solo12")]
    print("Reading + preparing a log (CSV, no velocities, --input-delay auto; target <= 2 s)")
    print("and then the output-error velocities (--velocity model)")
    header = ["system", "rows", "columns", "seconds", "delay found (true 1)", "refit [s]"]
    print(
        table(
            header,
            [[s, str(n), str(c), f"{t:.2f}", str(d), r] for s, n, c, t, d, r in rows],
        )
    )
    print("\nVelocity RMS error [rad/s], reacher random-input rollouts, 16-bit encoders + noise")
    header = ["dt [s]", "noise [rad]", "cv window", "central", "sg5", "sg9", "sg15", "sg-cv"]
    print(table(header + ([] if args.skip_spline else ["spline"]), velocity_rows(args.skip_spline)))
    print("\nPosition RMS error [rad] after resampling jittered timestamps (reacher, dt 0.01 s)")
    print(table(["jitter σ [ms]", "rows as logged", "cubic", "linear"], interpolation_rows()))


if __name__ == "__main__":
    main()
