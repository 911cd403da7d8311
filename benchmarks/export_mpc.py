"""MPC with an exported gray box: CasADi's Opti and IPOPT track a joint-angle reference on the
Reacher, closed on the MuJoCo truth.

Run: .venv/bin/python benchmarks/export_mpc.py [--run runs/reacher-mpc] [--kinds nmoe,mwb,bb]
     [--n-train 1024] [--steps 150] [--horizon 20]

1. Identifies the kinds on the Reacher unless ``--run`` already holds them
   (``graybox sysid reacher --models KINDS --n-train N --n-test N --out RUN``).
2. Exports each: ``graybox export RUN --kind K --casadi RUN/K.casadi``, read back with
   ``casadi.Function.load``.
3. For each kind, closes the loop on the MuJoCo truth (``graybox.sim.Simulator``, with the
   spec's unmodelled friction and armature): every 10 ms, Opti minimizes the squared joint-angle
   error to the reference over the horizon (plus a small input term) subject to
   x_{k+1} = f(x_k, u_k) with the exported f and the actuators' limits, solved by IPOPT from
   the previous solution shifted; the first input is applied.

Prints each kind's export line, a few rows of the NMOE loop, and a table: tracking RMSE of the
joint angles [rad] (all steps, and after the first SETTLE seconds), the exported model's
one-step error along the loop (against MuJoCo), and IPOPT's wall time [ms] (the first solve,
which builds its functions, apart) and iterations per step. "zero input" is the reference's
own RMS error with the arm left at rest.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import casadi as cs
import numpy as np

from graybox.cli import main as graybox
from graybox.sim import Simulator
from graybox.sysid.load import load

SETTLE = 0.25  # [s] the tracking error is also reported after this start


def reference(t: np.ndarray) -> np.ndarray:
    """Return the joint-angle reference [rad] at times t [s], shape (2, len(t))."""
    return np.stack([0.8 * np.sin(np.pi * t), 0.9 * np.sin(2 * np.pi * t / 1.5)])


def build_mpc(fn: cs.Function, horizon: int, limit: np.ndarray, nq: int):
    """Return (opti, X, U, x0, ref): a tracking MPC on the exported ``fn``."""
    nx, nu = fn.size1_in(0), fn.size1_in(1)
    opti = cs.Opti()
    xs, us = opti.variable(nx, horizon + 1), opti.variable(nu, horizon)
    x0, ref = opti.parameter(nx), opti.parameter(nq, horizon)
    opti.subject_to(xs[:, 0] == x0)
    for k in range(horizon):
        opti.subject_to(xs[:, k + 1] == fn(xs[:, k], us[:, k]))
        opti.subject_to(opti.bounded(-limit, us[:, k], limit))
    scaled = us / cs.repmat(cs.DM(limit), 1, horizon)
    opti.minimize(cs.sumsqr(xs[:nq, 1:] - ref) + 1e-4 * cs.sumsqr(scaled))
    opti.solver(
        "ipopt",
        {"print_time": False, "expand": True},
        {"print_level": 0, "sb": "yes", "max_iter": 200, "tol": 1e-8},
    )
    return opti, xs, us, x0, ref


def closed_loop(fn: cs.Function, spec, steps: int, horizon: int, show: bool) -> dict:
    """Run the MPC on ``fn`` against the MuJoCo truth; return its statistics."""
    dt, nq = spec.simulation.dt, 2
    limit = np.array([a.limit for a in spec.actuators])
    opti, xs, us, x0, ref = build_mpc(fn, horizon, limit, nq)
    sim = Simulator(spec)
    x = np.zeros(fn.size1_in(0))
    sim.set_state(x)
    errors, model_errors, seconds, iterations, failures = [], [], [], [], 0
    x_guess, u_guess = np.tile(x[:, None], (1, horizon + 1)), np.zeros((len(limit), horizon))
    for step in range(steps):
        t = dt * (step + 1 + np.arange(horizon))
        opti.set_value(x0, x)
        opti.set_value(ref, reference(t))
        opti.set_initial(xs, x_guess)
        opti.set_initial(us, u_guess)
        start = time.perf_counter()
        try:
            sol = opti.solve()
        except RuntimeError:  # IPOPT stopped without converging: use where it stopped
            sol, failures = opti.debug, failures + 1
        seconds.append(time.perf_counter() - start)
        iterations.append(sol.stats()["iter_count"])
        plan_x, plan_u = sol.value(xs), np.atleast_2d(sol.value(us)).reshape(len(limit), -1)
        u = plan_u[:, 0]
        x_next = sim.step(u)
        model_errors.append(np.abs(np.array(fn(x, u)).ravel() - x_next).max())
        x = x_next
        errors.append(x[:nq] - reference(np.array([dt * (step + 1)]))[:, 0])
        x_guess = np.hstack([plan_x[:, 1:], plan_x[:, -1:]])
        u_guess = np.hstack([plan_u[:, 1:], plan_u[:, -1:]])
        if show and step % 25 == 24:
            r = reference(np.array([dt * (step + 1)]))[:, 0]
            print(
                f"  t {dt * (step + 1):4.2f} s  q_ref {r.round(3)}  q {x[:nq].round(3)}  "
                f"u {u.round(4)} N m"
            )
    settled = int(round(SETTLE / dt))  # the start, where every model's inputs saturate
    return {
        "rmse": float(np.sqrt(np.mean(np.square(errors)))),
        "settled": float(np.sqrt(np.mean(np.square(errors[settled:])))),
        "model": float(np.median(model_errors)),
        "first_ms": 1e3 * seconds[0],  # includes building IPOPT's functions
        "ms": 1e3 * np.array(seconds[1:]),
        "iter": np.array(iterations),
        "failures": failures,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", default="runs/reacher-mpc")
    parser.add_argument("--kinds", default="nmoe,mwb,bb")
    parser.add_argument("--n-train", type=int, default=1024)
    parser.add_argument("--steps", type=int, default=150)
    parser.add_argument("--horizon", type=int, default=20)
    args = parser.parse_args()
    run, kinds = Path(args.run), args.kinds.split(",")
    if not all((run / "models" / f"{k}.pt").is_file() for k in kinds):
        n = str(args.n_train)
        argv = ["sysid", "reacher", "--models", args.kinds, "--n-train", n, "--n-test", n]
        if graybox([*argv, "--out", str(run), "--no-plots", "--no-progress", "--overwrite"]):
            raise SystemExit("graybox sysid failed")
    rows = []
    for kind in kinds:
        path = run / f"{kind}.casadi"
        if graybox(["export", str(run), "--kind", kind, "--casadi", str(path)]):
            raise SystemExit(f"graybox export --kind {kind} failed")
        fn = cs.Function.load(str(path))
        spec = load(run, kind).spec
        if kind == kinds[0]:
            print(f"{kind} closed loop, horizon {args.horizon} ({args.horizon * 10} ms):")
        stats = closed_loop(fn, spec, args.steps, args.horizon, show=kind == kinds[0])
        rows.append((kind, stats))
    t = spec.simulation.dt * (1 + np.arange(args.steps))
    at_rest = float(np.sqrt(np.mean(np.square(reference(t)))))
    print(f"\nReacher, {args.steps} steps of {spec.simulation.dt * 1e3:.0f} ms on MuJoCo")
    print(
        f"| model | tracking RMSE [rad] | after {SETTLE} s | one-step error vs MuJoCo (median) | "
        "first solve ms | IPOPT ms (median / max) | iterations (median) | not converged |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for kind, s in rows:
        print(
            f"| {kind} | {s['rmse']:.4f} | {s['settled']:.1e} | {s['model']:.2e} | "
            f"{s['first_ms']:.0f} | "
            f"{np.median(s['ms']):.1f} / {s['ms'].max():.1f} | {int(np.median(s['iter']))} | "
            f"{s['failures']} |"
        )
    print(f"| zero input | {at_rest:.4f} | | | | | | |")


if __name__ == "__main__":
    main()
