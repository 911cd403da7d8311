"""White-box expert speed: compiled gray-box dynamics vs Pinocchio's own numeric derivatives.

Run: .venv/bin/python benchmarks/whitebox.py [--batches 1,64,4096]

Prints per-sample microseconds on one core for (a) the c backend forward, (b) c forward + VJP
wrt (x, u, theta), (c) the torch backend forward + VJP, (d) pin.aba and
pin.computeABADerivatives called per sample from a Python loop on the same states (the
reference), plus symbolic generation / C compile / cache-hit times. The last lines are
`ratio <robot> <(b) / (d: derivatives) at the largest batch>` (goal: <= 1). Then one row per
system spec and white box (``--whitebox spec``, graybox's default, and ``paper``): the SX op
counts of its steps and the c forward + VJP of the step its models evaluate, beside
pin.computeABADerivatives times the substeps.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import torch

from graybox.robot import Contact, Robot
from graybox.torchop import to_torch
from graybox.torchop.threads import set_threads

REPO = Path(__file__).resolve().parents[1]


def best_time(fn, min_total: float = 0.3, repeats: int = 3) -> float:
    """Return the best per-call seconds of fn over a few timed loops."""
    fn()
    n, best = 1, float("inf")
    while True:
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        dt = time.perf_counter() - t0
        if dt >= min_total / repeats or n > 1_000_000:
            break
        n *= 4
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        best = min(best, (time.perf_counter() - t0) / n)
    return best


def cases():
    hopper = Robot.from_urdf(REPO / "urdf" / "hopper.urdf")
    solo = Robot.from_urdf("solo12")
    return [
        ("hopper", hopper, ("thigh_joint", "leg_joint", "foot_joint"), ("toe",), 0.008),
        ("solo12", solo, solo.joint_names[1:], ("FL_FOOT", "HR_FOOT"), 0.005),
    ]


def states(robot: Robot, batch: int, rng: np.random.Generator) -> np.ndarray:
    from graybox.verify import random_state

    qs = [random_state(robot.model, rng)[0] for _ in range(batch)]
    return np.hstack([np.array(qs), rng.standard_normal((batch, robot.nv))])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batches", default="1,64,4096")
    parser.add_argument(
        "--specs",
        default="reacher,cart_elastic_wall,hopper,half_cheetah",
        help="systems whose spec white boxes (graybox's and the paper's) to time ('' skips)",
    )
    args = parser.parse_args(argv)
    batches = [int(b) for b in args.batches.split(",")]
    torch.set_num_threads(1)
    set_threads(1)  # one core: graybox's C calls on one thread too (graybox.torchop.threads)
    rng = np.random.default_rng(0)
    rows, ratios = [], []
    for name, robot, actuated, contact, dt in cases():
        ps = robot.parameters(masses=True)
        t0 = time.perf_counter()
        step = robot.step(dt, actuated, params=ps, contact=Contact(frames=contact))
        t_gen = time.perf_counter() - t0
        with tempfile.TemporaryDirectory() as tmp:
            old = os.environ.get("GRAYBOX_CACHE")
            os.environ["GRAYBOX_CACHE"] = tmp
            t0 = time.perf_counter()
            c_op = to_torch(step, "c")
            t_compile = time.perf_counter() - t0
            t0 = time.perf_counter()
            to_torch(step, "c")
            t_hit = time.perf_counter() - t0
            if old is None:
                del os.environ["GRAYBOX_CACHE"]
            else:
                os.environ["GRAYBOX_CACHE"] = old
        t_op = to_torch(step, "torch")
        print(
            f"{name}: contact {contact}, {step.n_instructions()} SX instructions; symbolic "
            f"generation {t_gen:.2f} s, C compile {t_compile:.1f} s, cache hit {t_hit:.3f} s"
        )
        model, data = robot.model, robot.model.createData()
        for batch in batches:
            xs = states(robot, batch, rng)
            x = torch.tensor(xs)
            u = torch.tensor(rng.standard_normal((batch, len(actuated))))
            theta = torch.tensor(ps.theta_nominal)
            grads = [t.clone().requires_grad_(True) for t in (x, u, theta)]
            ybar = torch.ones(batch, x.shape[1], dtype=torch.float64)

            def fwd_bwd(op):
                out = op(*grads)
                torch.autograd.grad(out, grads, ybar)

            a = best_time(lambda: c_op(x, u, theta)) / batch
            b = best_time(lambda: fwd_bwd(c_op)) / batch
            c = best_time(lambda: fwd_bwd(t_op), repeats=1 if batch > 64 else 3) / batch
            qs, vs = xs[:, : robot.nq], xs[:, robot.nq :]
            taus = rng.standard_normal((batch, robot.nv))
            n_ref = min(batch, 512)

            def aba_loop():
                for i in range(n_ref):
                    pin.aba(model, data, qs[i], vs[i], taus[i])

            def deriv_loop():
                for i in range(n_ref):
                    pin.computeABADerivatives(model, data, qs[i], vs[i], taus[i])

            d1 = best_time(aba_loop) / n_ref
            d2 = best_time(deriv_loop) / n_ref
            rows.append((name, batch, a, b, c, d1, d2))
        ratios.append((name, rows[-1][3] / rows[-1][6]))
    print()
    print(
        f"{'robot':<8} {'batch':>6} {'(a) c fwd':>10} {'(b) c fwd+vjp':>14} "
        f"{'(c) torch fwd+vjp':>18} {'(d) pin.aba':>12} {'(d) pin.dABA':>13}   [us/sample]"
    )
    for name, batch, a, b, c, d1, d2 in rows:
        print(
            f"{name:<8} {batch:>6} {a * 1e6:>10.2f} {b * 1e6:>14.2f} {c * 1e6:>18.2f} "
            f"{d1 * 1e6:>12.2f} {d2 * 1e6:>13.2f}"
        )
    print()
    for name, ratio in ratios:
        print(f"ratio {name} {ratio:.3f}")
    if args.specs:
        spec_table(args.specs.split(","), max(batches), rng)


def spec_step(system: str, whitebox: str):
    """Return a spec's white-box step as its models evaluate it: the one compliant step, or
    every projected mode merged into one function (common subexpressions eliminated)."""
    from graybox.kinds.white_box import spec_steps
    from graybox.nn.step_bank import combined_step
    from graybox.spec import load_spec, with_whitebox

    spec = with_whitebox(load_spec(REPO / "models" / f"{system}.toml"), whitebox)
    robot, params, steps = spec_steps(spec)
    merged = steps[0] if len(steps) == 1 else combined_step(steps)
    return spec, robot, params, steps, merged


def spec_table(systems, batch: int, rng: np.random.Generator) -> None:
    """Print, per system and white box (graybox's spec / the paper's), the SX op counts of
    the per-mode steps and of the evaluated step, and its c forward + VJP per sample, beside
    pin.computeABADerivatives per sample (x substeps, what a numeric step would call)."""
    print(
        f"\n{'system':<18} {'whitebox':<8} {'modes':>5} {'substeps':>8} {'ops per mode':>13} "
        f"{'ops evaluated':>13} {'c fwd+vjp':>10} {'pin.dABA x substeps':>20}   [us/sample]"
    )
    for system in systems:
        for whitebox in ("spec", "paper"):
            spec, robot, params, steps, merged = spec_step(system, whitebox)
            op = to_torch(merged, "c")
            x = torch.tensor(states(robot, batch, rng))
            u = torch.tensor(rng.uniform(-1, 1, (batch, len(spec.actuated_joints))))
            theta = torch.tensor(params.theta_nominal)
            grads = [t.clone().requires_grad_(True) for t in (x, u, theta)]

            def fwd_bwd():
                out = op(*grads)
                torch.autograd.grad(out, grads, torch.ones_like(out))

            t = best_time(fwd_bwd) / batch
            model, data = robot.model, robot.model.createData()
            xs = x.numpy()
            n = min(batch, 512)

            def deriv_loop():
                for i in range(n):
                    q, v = xs[i, : robot.nq], xs[i, robot.nq :]
                    pin.computeABADerivatives(model, data, q, v, np.zeros(robot.nv))

            ref = best_time(deriv_loop) / n * spec.whitebox.substeps
            per_mode = sum(s.n_instructions() for s in steps) // len(steps)
            print(
                f"{system:<18} {whitebox:<8} {len(steps):>5} {spec.whitebox.substeps:>8} "
                f"{per_mode:>13} {merged.n_instructions():>13} {t * 1e6:>10.2f} {ref * 1e6:>20.2f}"
            )


if __name__ == "__main__":
    main()
