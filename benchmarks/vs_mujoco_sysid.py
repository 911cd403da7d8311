"""graybox against mujoco.sysid on the same UR5 logs: one-step and 50-step error, time, parameters.

Setup (once; mujoco.sysid's extras go into build/sysid-extras, not into the project's venv):

    bash benchmarks/sysid_env.sh

Run: .venv/bin/python benchmarks/vs_mujoco_sysid.py [--episodes 8] [--steps 300]
     [--test-episodes 2] [--window 50] [--max-iters 50] [--epochs N]
     [--in-class ur5|SPEC.toml|none] [--out-of-class ur5_actuators|SPEC.toml|none]
     [--out results/vs_mujoco_sysid]

For each truth, ``models/ur5.toml`` (in MuJoCo's class: damping, friction loss and armature
are joint parameters) and ``models/ur5_actuators.toml`` (the same arm plus actuator effects
MuJoCo has no parameter for: ripple, Stribeck friction, droop, gear loss, dead zone):

1. logs: random-input episodes of the simulator (:func:`graybox.data.log_simulate.simulate_log`,
   a fresh uniform torque every period, as ``graybox collect --sampler rollout``), positions
   and true velocities, written as CSV trajectory logs (train and held-out test, other seeds);
2. graybox: ``graybox sysid SPEC --data train.csv --test test.csv --models mwb,nmoe,ls``. The
   white box is the spec's (semi-implicit Euler in 5 substeps, MuJoCo's integrator and
   timestep); ur5_actuators' NMOE has the actuator residual (its spec, docs/residual.md);
3. mujoco.sysid (``benchmarks/mujoco_sysid_side.py``): the simulator's MJCF, the same
   parameters (5 link masses, armature, damping and friction loss per joint), started from
   graybox MWB's perturbed initial values (``report.json`` ``initial``), fitted on
   ``--window``-period windows of the same training logs;
4. every model on the same held-out transitions (``load_transitions`` of test.csv): one-step
   and 50-step open-loop RMSE over the 12 state coordinates, as
   :func:`graybox.fit.rollout_metrics.rollout_rmse` defines them (mujoco.sysid's MJCF stepped
   in MuJoCo); fit wall time; parameter errors against the simulator's values (for the
   out-of-class truth these are the in-class part: the effects have no MuJoCo parameter).

Prints a table and the targets; writes summary.txt and results.json to ``--out``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import tempfile
import time
from pathlib import Path

import mujoco_sysid_side as side  # noqa: E402  (this folder, run as a script)
import numpy as np
import torch

from graybox.cli import main as graybox
from graybox.data.log import LogColumns, read_log, write_log
from graybox.data.log_load import LogOptions, load_transitions
from graybox.data.log_simulate import simulate_log
from graybox.fit.rollout_metrics import rollout_rmse
from graybox.sim import Simulator
from graybox.spec import resolve_spec

REPO = Path(__file__).resolve().parents[1]
TRUTHS = {"in-class": "ur5", "out-of-class": "ur5_actuators"}  # models/<name>.toml
KINDS = ("mwb", "nmoe", "ls")
SHARED = ("mass", "armature", "damping", "friction")  # the parameters both tools identify
HORIZONS = (1, 10, 50)


def spec_path(system: str) -> Path:
    """The spec of a truth: a bundled name (models/<name>.toml) or a TOML path."""
    return Path(system) if system.endswith(".toml") else REPO / "models" / f"{system}.toml"


def make_logs(system: str, folder: Path, args) -> tuple[Path, Path]:
    """Write the train and test logs of ``system``; return their paths."""
    spec = resolve_spec(spec_path(system))
    system = spec_path(system).stem
    sim = Simulator(spec)
    columns = LogColumns.of(sim.state_names, sim.input_names)
    paths = folder / f"{system}_train.csv", folder / f"{system}_test.csv"
    for path, episodes, seed in zip(paths, (args.episodes, args.test_episodes), (0, 1)):
        write_log(path, simulate_log(spec, episodes, args.steps, seed=seed), columns)
    return paths


def graybox_models(system: str, train: Path, test: Path, folder: Path, epochs: int | None) -> dict:
    """Fit graybox's models through the CLI (``epochs``: its --epochs); return report.json."""
    out = folder / f"{spec_path(system).stem}_graybox"
    argv = [str(spec_path(system)), "--data", str(train), "--test", str(test)]
    argv += ["--models", ",".join(KINDS), "--out", str(out), "--no-progress", "--no-plots"]
    argv += ["--epochs", str(epochs)] if epochs else []
    code = graybox(["sysid", *argv, "--overwrite"])
    if code != 0:
        raise SystemExit(f"graybox sysid failed on {system} (exit {code})")
    return json.loads((out / "report.json").read_text())


def sysid_model(system: str, train: Path, test: Path, report: dict, args) -> dict:
    """Fit mujoco.sysid from MWB's start; return its row (and the true MJCF's, as a check)."""
    spec = resolve_spec(spec_path(system))
    sim = Simulator(spec)
    columns = LogColumns.of(sim.state_names, sim.input_names)
    episodes, _ = read_log(train, columns)
    params = report["models"]["mwb"]["parameters"]
    initial = {n: p["initial"] for n, p in params.items() if n.split(":")[0] in SHARED}
    found = side.fit(spec, episodes, initial, window=args.window, max_iters=args.max_iters)
    data = load_transitions(
        test, sim.state_names, sim.input_names, LogOptions(dt=spec.simulation.dt)
    )
    x, u, x_next = (torch.as_tensor(a) for a in (data.x, data.u, data.x_next))
    m = spec.simulation.substeps
    rows = {}
    for label, model in (
        ("mujoco.sysid", found.model),
        ("true MJCF", side.simulator_mjspec(spec).compile()),
    ):
        errors = rollout_rmse(side.mujoco_step(model, m), x, u, x_next, HORIZONS)
        rows[label] = {"rollout_rmse": {str(h): e for h, e in errors.items()}}
    truth = {n: params[n]["true"] for n in initial}
    rows["mujoco.sysid"].update(
        fit_seconds=found.seconds,
        iterations=found.iterations,
        parameters={
            n: {"initial": initial[n], "identified": v, "true": truth[n]}
            for n, v in found.identified.items()
        },
    )
    return rows


def parameter_errors(parameters: dict) -> dict[str, float]:
    """Median relative error [%] per group of the shared parameters, and their max."""
    groups: dict[str, list[float]] = {g: [] for g in SHARED}
    for name, p in parameters.items():
        group = name.split(":")[0]
        if group in groups and p.get("true"):
            groups[group].append(abs(p["identified"] - p["true"]) / abs(p["true"]))
    out = {g: 100 * float(np.median(v)) for g, v in groups.items() if v}
    every = [e for v in groups.values() for e in v]
    if every:
        out["max"] = 100 * float(np.max(every))
    return out


def rows_of(report: dict, sysid_rows: dict) -> dict[str, dict]:
    """Every tool's row: rollout errors, fit time, parameter errors."""
    rows = {}
    for kind in KINDS:
        m = report["models"][kind]
        rows[kind] = {
            "rollout_rmse": m["rollout_rmse"],
            "fit_seconds": m["fit_seconds"],
            "parameter_error_pct": parameter_errors(m.get("parameters", {})),
        }
    for label, row in sysid_rows.items():
        rows[label] = {**row, "parameter_error_pct": parameter_errors(row.get("parameters", {}))}
    return rows


def table(truth: str, system: str, rows: dict[str, dict]) -> list[str]:
    """The text table of one truth."""
    head = f"{'model':14s} {'1-step':>9s} {'10-step':>9s} {'50-step':>9s} {'fit [s]':>8s}"
    head += "  param. error % (median mass/armature/damping/friction; max)"
    lines = [f"{truth} truth: {system}", head]
    for label, row in rows.items():
        r, p = row["rollout_rmse"], row["parameter_error_pct"]
        fit = f"{row['fit_seconds']:8.1f}" if "fit_seconds" in row else f"{'-':>8s}"
        params = " / ".join(f"{p[g]:.1f}" if g in p else "-" for g in SHARED)
        params += f"; {p['max']:.1f}" if "max" in p else ""
        lines.append(
            f"{label:14s} {r['1']:9.4g} {r['10']:9.4g} {r['50']:9.4g} {fit}  {params or '-'}"
        )
    return lines


def targets(results: dict) -> list[str]:
    """The issue's target lines of the truths run, with numbers."""
    lines = []
    if "in-class" in results:
        inc = results["in-class"]["rows"]
        a, b = inc["mwb"]["rollout_rmse"]["50"], inc["mujoco.sysid"]["rollout_rmse"]["50"]
        lines.append(
            f"in-class: MWB 50-step {a:.4g} <= 2 x mujoco.sysid's {b:.4g} (ratio {a / b:.3g}): "
            + ("holds" if a <= 2 * b else "fails")
        )
    out = results.get("out-of-class", {}).get("rows")
    for h, name in (("1", "one-step"), ("50", "50-step")) if out else ():
        a, b = out["nmoe"]["rollout_rmse"][h], out["mujoco.sysid"]["rollout_rmse"][h]
        lines.append(
            f"out-of-class: NMOE {name} {a:.4g} <= 0.5 x mujoco.sysid's {b:.4g} "
            f"(ratio {a / b:.3g}): " + ("holds" if a <= 0.5 * b else "fails")
        )
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=8, help="training episodes per truth")
    p.add_argument("--steps", type=int, default=300, help="control periods per episode")
    p.add_argument("--test-episodes", type=int, default=2, help="held-out episodes")
    p.add_argument("--window", type=int, default=50, help="mujoco.sysid's window [periods]")
    p.add_argument("--max-iters", type=int, default=50, help="mujoco.sysid's iterations")
    p.add_argument("--epochs", type=int, help="graybox's --epochs (default: its own, by size)")
    p.add_argument("--out", default=str(REPO / "results" / "vs_mujoco_sysid"))
    for truth, system in TRUTHS.items():
        p.add_argument(
            f"--{truth}",
            default=system,
            help=f"the {truth} truth: a bundled name or a spec TOML path, or none (default: "
            f"{system})",
        )
    p.add_argument(
        "--reuse-mujoco",
        help="results.json of an earlier run with the same log settings: take mujoco.sysid's "
        "rows from it instead of refitting (its fit sees only the logs and the seed's initial "
        "guess, not graybox's white box), to remeasure graybox alone",
    )
    args = p.parse_args(argv)
    saved = json.loads(Path(args.reuse_mujoco).read_text()) if args.reuse_mujoco else None
    if saved is None:
        side.import_sysid()  # fail before the long part when the extras are missing
    started = time.perf_counter()
    results, lines = {}, []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        chosen = {t: getattr(args, t.replace("-", "_")) for t in TRUTHS}
        for truth, system in ((t, s) for t, s in chosen.items() if s != "none"):
            train, test = make_logs(system, folder, args)
            with contextlib.redirect_stdout(io.StringIO()):
                report = graybox_models(system, train, test, folder, args.epochs)
            if saved is None:
                rows = rows_of(report, sysid_model(system, train, test, report, args))
            else:  # mujoco.sysid's rows as measured then, graybox's anew
                kept = {k: r for k, r in saved[truth]["rows"].items() if k not in KINDS}
                rows = {**rows_of(report, {}), **kept}
            name = spec_path(system).stem
            results[truth] = {"system": name, "rows": rows}
            lines += [*table(truth, name, rows), ""]
            print("\n".join(table(truth, name, rows)), "\n", flush=True)
    lines += targets(results)
    settings = (
        f"logs: {args.episodes} training and {args.test_episodes} test episodes x {args.steps} "
        f"periods of 10 ms per truth; mujoco.sysid on {args.window}-period windows, at most "
        f"{args.max_iters} iterations; total {time.perf_counter() - started:.0f} s"
    )
    lines.append(settings)
    print("\n".join(lines[-4:]))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.txt").write_text("\n".join(lines) + "\n")
    results["settings"] = vars(args) | {"note": settings}
    results["settings"].pop("out")
    results["settings"].pop("reuse_mujoco")
    (out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
