"""The worked example: a noisy UR5 log identified end to end by one ``graybox sysid`` command.

Run: .venv/bin/python benchmarks/noisy_arm.py [--episodes 8] [--steps 300] [--test-episodes 2]
     [--excitation fourier|random] [--spec models/ur5.toml] [--velocity savgol|central|model|auto]
     [--logs DIR] [--logs-only] [--out results/noisy_arm]

Writes three trajectory logs (CSV) of the UR5 simulated in MuJoCo at a 0.5 ms timestep,
with a one-period (10 ms) input delay, into ``--logs`` (default: a temporary folder). The
excitation is smooth, random Fourier torques (``benchmarks/fourier_log.py``), or with
``--excitation random`` a fresh uniform torque every period (``simulate_log``, whose
velocities 100 Hz positions cannot give):

* ``noisy.csv``: what a robot's logger records: positions only (no ``v:`` columns), 16-bit
  encoders (2π/2^16 rad per count) plus N(0, (1e-4 rad)²) noise, 1 % torque noise (of each
  joint's torque std), and timestamps off their 10 ms grid by N(0, (0.3 ms)²) (in 0.5 ms
  steps: rows are logged at the simulator's fine steps, their timestamps true);
* ``clean.csv``: the same episodes with exact positions, true velocities and on-grid times;
* ``test.csv``: held-out clean episodes (another seed), with true velocities.

Then, unless ``--logs-only``, it runs the example's one command on each training log,

    graybox sysid models/ur5.toml --data noisy.csv --test test.csv --input-delay auto \
        --models mwb,nmoe --out noisy

(and ``--data clean.csv --out clean``), and prints the target: NMOE's one-step error on the
clean test log from the noisy log <= 1.5 x that from the clean log, both runs find the delay
(1 period), and MWB's damping within 30 % of the truth (1.0 N m s/rad) on every joint.
The runs go beside the logs; ``--out`` gets summary.txt.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import io
import json
import tempfile
import time
from pathlib import Path

from fourier_log import fourier_log  # this folder, run as a script

from graybox.cli import main as graybox
from graybox.data.log import LogColumns, write_log
from graybox.data.log_simulate import corrupt, simulate_log
from graybox.sim import Simulator
from graybox.spec import resolve_spec

REPO = Path(__file__).resolve().parents[1]
SPEC = REPO / "models" / "ur5.toml"
OVERSAMPLE = 20  # 0.5 ms physics steps per 10 ms period: the timestamp jitter's resolution
JITTER = 3e-4  # [s]
ENCODER_NOISE = 1e-4  # [rad]
TORQUE_NOISE = 0.01  # of each joint's torque std
DELAY = 1  # [periods]
DAMPING_TOLERANCE = 0.3


EXCITATIONS = {"fourier": fourier_log, "random": simulate_log}


def write_logs(
    folder: Path,
    episodes: int,
    steps: int,
    test_episodes: int,
    excitation: str,
    spec_file=SPEC,
    oversample: int = OVERSAMPLE,
) -> dict[str, Path]:
    """Write noisy.csv, clean.csv and test.csv to ``folder`` (the truth simulated with
    ``oversample`` MuJoCo steps a period); return their paths."""
    simulate = EXCITATIONS[excitation]
    spec = resolve_spec(spec_file)
    sim = dataclasses.replace(spec.simulation, substeps=oversample)
    truth = dataclasses.replace(spec, simulation=sim)
    columns = LogColumns.of(*(lambda s: (s.state_names, s.input_names))(Simulator(spec)))
    run = dict(delay=DELAY, oversample=oversample)  # same seed: the same episodes
    jittered = simulate(truth, episodes, steps, seed=0, jitter=JITTER, **run)
    logs = {
        "noisy": corrupt(jittered, seed=2, noise=ENCODER_NOISE, input_noise=TORQUE_NOISE),
        "clean": simulate(truth, episodes, steps, seed=0, **run),
        "test": simulate(truth, test_episodes, steps, seed=1, **run),
    }
    paths = {}
    for name, episodes_ in logs.items():
        paths[name] = folder / f"{name}.csv"
        write_log(paths[name], episodes_, columns)
    return paths


def identify(train: Path, test: Path, out: Path, spec_file=SPEC, velocity=None) -> dict:
    """Run the example's command (``--velocity`` only if given); return its report.json."""
    argv = ["sysid", str(spec_file), "--data", str(train), "--test", str(test), "--input-delay"]
    argv += ["auto", "--models", "mwb,nmoe", "--out", str(out), "--overwrite", "--no-progress"]
    argv += ["--velocity", velocity] if velocity else []
    with contextlib.redirect_stdout(io.StringIO()):
        code = graybox([*argv, "--no-plots"])
    if code != 0:
        raise SystemExit(f"graybox sysid failed on {train} (exit {code})")
    return json.loads((out / "report.json").read_text())


def target_lines(noisy: dict, clean: dict) -> list[str]:
    """The target's three parts, with numbers."""
    a, b = (r["models"]["nmoe"]["test_rmse"] for r in (noisy, clean))
    delays = [r["input_delay_steps"] for r in (noisy, clean)]
    damping = {
        n.split(":", 1)[1]: p["relative_error_identified"]
        for n, p in noisy["models"]["mwb"]["parameters"].items()
        if n.startswith("damping:")
    }
    worst = max(damping, key=damping.get)
    return [
        f"NMOE one-step on the clean test log: noisy {a:.4g} <= 1.5 x clean {b:.4g} "
        f"(ratio {a / b:.3g}): " + ("holds" if a <= 1.5 * b else "fails"),
        f"input delay found: noisy {delays[0]}, clean {delays[1]} (truth {DELAY}): "
        + ("holds" if delays == [DELAY, DELAY] else "fails"),
        f"MWB damping from the noisy log within {DAMPING_TOLERANCE:.0%} of the truth: worst "
        f"{worst} {damping[worst]:.1%}: "
        + ("holds" if damping[worst] <= DAMPING_TOLERANCE else "fails"),
    ]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=8, help="training episodes")
    p.add_argument("--steps", type=int, default=300, help="control periods per episode")
    p.add_argument("--test-episodes", type=int, default=2, help="held-out episodes")
    p.add_argument("--excitation", choices=tuple(EXCITATIONS), default="fourier")
    p.add_argument("--logs", help="folder for the logs and runs (default: a temporary one)")
    p.add_argument("--logs-only", action="store_true", help="write the logs and stop")
    p.add_argument("--spec", default=str(SPEC), help="the arm's spec (its truth's effects too)")
    p.add_argument(
        "--velocity",
        help="graybox sysid --velocity for the noisy log (savgol, central, model or auto; "
        "default: graybox's, auto)",
    )
    p.add_argument(
        "--oversample",
        type=int,
        default=OVERSAMPLE,
        help=f"the truth's MuJoCo steps per 10 ms period (default {OVERSAMPLE}: 0.5 ms)",
    )
    p.add_argument(
        "--refit-finer",
        type=int,
        help="the output-error refit's substeps per the white box's (default: graybox's, "
        "graybox.sysid.velocities.FINER)",
    )
    p.add_argument("--out", default=str(REPO / "results" / "noisy_arm"))
    args = p.parse_args(argv)
    if args.refit_finer:
        import graybox.sysid.velocities as refit

        refit.FINER = args.refit_finer
    with contextlib.ExitStack() as stack:
        folder = Path(args.logs or stack.enter_context(tempfile.TemporaryDirectory()))
        folder.mkdir(parents=True, exist_ok=True)
        paths = write_logs(
            folder,
            args.episodes,
            args.steps,
            args.test_episodes,
            args.excitation,
            args.spec,
            args.oversample,
        )
        print("wrote " + ", ".join(str(p) for p in paths.values()))
        if args.logs_only:
            return 0
        started = time.perf_counter()
        reports = {
            k: identify(paths[k], paths["test"], folder / k, args.spec, v)
            for k, v in (("noisy", args.velocity), ("clean", None))  # clean: v logged
        }
    lines = []
    for name, r in reports.items():
        m = r["models"]
        lines.append(
            f"{name:6s} delay {r['input_delay_steps']}  "
            + "  ".join(
                f"{k} one-step {m[k]['test_rmse']:.4g}, 50-step {m[k]['rollout_rmse']['50']:.4g}"
                for k in ("mwb", "nmoe")
            )
        )
    lines += target_lines(reports["noisy"], reports["clean"])
    lines.append(
        f"logs: {Path(args.spec).stem}, {args.excitation} excitation, {args.episodes} x "
        f"{args.steps} training periods, noisy velocities {args.velocity or 'default'}"
        f"{f' (refit {args.refit_finer}x finer)' if args.refit_finer else ''}, truth "
        f"{10 / args.oversample:g} ms steps, "
        f"{args.test_episodes} test "
        f"episodes; both runs {time.perf_counter() - started:.0f} s"
    )
    print("\n".join(lines))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.txt").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
