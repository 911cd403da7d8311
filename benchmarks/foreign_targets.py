"""Someone else's robot through ``graybox sysid --urdf`` (issue 22, item 6): targets.

Per seed, ``benchmarks/foreign_sim.py`` (a simulation that does not use graybox: spheres of
1 cm at the foot frames, label-free training samples) writes the data, and then
``graybox sysid --urdf ROBOT --contacts FEET --actuated JOINTS --data train.npz --test
test.npz`` fits every model, as a user would call it. The reference is the URDF's nominal
rigid body in the contact mode MuJoCo reports (the paper's projected per-mode white box, the
URDF's values, told the true mode), as in ``benchmarks/quadruped_targets.py``. Prints the
test RMSEs, the contact radii graybox started from and identified, the medians over seeds,
and one line per target: NMOE <= 0.8 x BB, NMOE below the nominal model in the true mode.

Run: PYTHONPATH=benchmarks .venv/bin/python benchmarks/foreign_targets.py [--robot go1]
     [--seeds 0] [--n-train 2048] [--n-test 4096] [--models nmoe,bb,mbb,mwb]
     [--out results/foreign_targets]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import foreign_sim
import numpy as np
from quadruped_targets import _verdict, nominal_errors

from graybox.cli import main as graybox
from graybox.data import Dataset, load_npz
from graybox.spec.from_urdf import spec_from_urdf

REPO = Path(__file__).resolve().parents[1]


def labelled(spec, test: Dataset, contacts: np.ndarray, feet) -> Dataset:
    """Return ``test`` with each sample's mode index in ``spec`` (-1 where none matches)."""
    index = {frozenset(m.contacts): k for k, m in enumerate(spec.modes)}
    modes = [
        index.get(frozenset(f for b, f in enumerate(feet) if int(c) >> b & 1), -1) for c in contacts
    ]
    return Dataset(test.x, test.u, test.x_next, np.asarray(modes))


def run_seed(robot: str, seed: int, n_train: int, n_test: int, models: str, out: Path) -> dict:
    folder = out / f"{robot}-seed{seed}"
    report = folder / "run" / "report.json"
    if not (folder / "robot.json").is_file():
        foreign_sim.main(
            ["--robot", robot, "--out", str(folder), "--seed", str(seed)]
            + ["--n-train", str(n_train), "--n-test", str(n_test)]
        )
    info = json.loads((folder / "robot.json").read_text())
    feet, actuated = info["feet"], info["actuated"]
    urdf = str(foreign_sim.find_urdf(foreign_sim.ROBOTS[robot][0]))  # any example-robot-data
    if not report.is_file():
        args = ["sysid", "--urdf", urdf, "--root-joint", "free_flyer", "--contacts", ",".join(feet)]
        args += ["--actuated", ",".join(actuated), "--dt", str(info["dt"])]
        args += ["--data", str(folder / "train.npz"), "--test", str(folder / "test.npz")]
        args += ["--models", models, "--seed", str(seed), "--out", str(folder / "run")]
        if graybox([*args, "--overwrite", "--no-progress", "--no-plots"]) != 0:
            raise SystemExit(f"seed {seed}: graybox sysid failed")
    nominal_file = folder / "nominal.json"
    if not nominal_file.is_file():
        spec = spec_from_urdf(urdf, feet, actuated, info["dt"], root_joint="free_flyer")
        contacts = np.load(folder / "test_contacts.npy")
        test = labelled(spec, load_npz(folder / "test.npz"), contacts, feet)
        nominal_file.write_text(json.dumps(nominal_errors(spec, test), indent=1))
    return {
        **json.loads(report.read_text()),
        "nominal": json.loads(nominal_file.read_text()),
    }


def radii(report: dict) -> dict[str, str]:
    """Return per model 'initial -> identified' of its contact radii [m]."""
    out = {}
    for kind, m in report["models"].items():
        rows = {k: v for k, v in (m.get("parameters") or {}).items() if "radius" in k}
        if rows:
            out[kind] = ", ".join(
                f"{v['initial']:.4f} -> {v['identified']:.4f}" for v in rows.values()
            )
    return out


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="go1", choices=sorted(foreign_sim.ROBOTS))
    parser.add_argument("--seeds", default="0")
    parser.add_argument("--n-train", type=int, default=2048)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--models", default="nmoe,bb,mbb,mwb")
    parser.add_argument("--out", default=str(REPO / "results" / "foreign_targets"))
    args = parser.parse_args(argv)
    reports = []
    for seed in map(int, args.seeds.split(",")):
        r = run_seed(args.robot, seed, args.n_train, args.n_test, args.models, Path(args.out))
        reports.append(r)
        rmse = {k: round(m["test_rmse"], 4) for k, m in r["models"].items()}
        nominal = {k: round(v, 4) for k, v in r["nominal"].items()}
        print(f"seed {seed}: {rmse}  nominal: {nominal}")
        for kind, text in radii(r).items():
            print(f"  {kind} contact radii: {text}")
    med = {
        k: float(np.median([r["models"][k]["test_rmse"] for r in reports]))
        for k in reports[0]["models"]
    }
    nom = {k: float(np.median([r["nominal"][k] for r in reports])) for k in reports[0]["nominal"]}
    fit = {k: float(np.median([r["models"][k]["fit_seconds"] for r in reports])) for k in med}
    print(
        f"{args.robot}, {len(reports)} seed(s), median test RMSE:",
        {k: f"{v:.4g}" for k, v in med.items()},
    )
    print("nominal references:", {k: f"{v:.4g}" for k, v in nom.items()})
    print("median fit seconds:", {k: f"{v:.0f}" for k, v in fit.items()})
    n = med["nmoe"]
    print(_verdict("nmoe <= 0.8 x bb", n <= 0.8 * med["bb"], f"{n:.4g} vs {0.8 * med['bb']:.4g}"))
    ref = nom["nominal_labelled_mode"]
    print(_verdict("nmoe < nominal URDF model in the true mode", n < ref, f"{n:.4g} vs {ref:.4g}"))


if __name__ == "__main__":
    main()
