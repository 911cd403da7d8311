"""A robot no spec describes: a 6-dof arm of example-robot-data identified through the CLI.

Run: .venv/bin/python benchmarks/arm_targets.py [--robot ur5] [--n-train 256] [--seeds 0,1,2]
     [--models nmoe,ls,bb,mwb] [--out results/arm_targets]

The arm is simulated in MuJoCo from its URDF (visual and collision meshes stripped: MuJoCo
needs only the inertias) with joint damping, friction loss and armature that its URDF does
not have (DAMPING, FRICTIONLOSS, ARMATURE below); uniform states, velocities and torques.
Then, as a user with logs would, ``graybox sysid --urdf <robot> --actuated <all joints>
--data train.npz --test test.npz`` fits the models with graybox's defaults for a URDF-only
robot (masses start at the URDF's values; the drives' armature, damping and friction are
unknown and start at 1 % of their default priors' tops: 0.001 kg m^2, 0.01 N m s/rad,
0.01 N m, far from the truth). Prints the test RMSE per model and seed, the medians, and the
target line `nmoe <= ls at <n>: holds|fails`.
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
from pathlib import Path

import numpy as np

from graybox.cli import main as graybox
from graybox.data import TEST_SEED, collect, save_npz
from graybox.robot import Robot
from graybox.robot.sources import resolve
from graybox.spec import load_spec

DAMPING, FRICTIONLOSS, ARMATURE = 1.0, 0.5, 0.1  # [N m s/rad], [N m], [kg m^2]
TRUTH = {"damping": DAMPING, "friction": FRICTIONLOSS, "armature": ARMATURE}
REPO = Path(__file__).resolve().parents[1]


def write_system(robot: str, folder: Path) -> Path:
    """Write a stripped URDF and a spec simulating the arm with the effects; return the spec."""
    path, _ = resolve(robot)
    text = Path(path).read_text()
    text = re.sub(r"<visual>.*?</visual>|<collision>.*?</collision>", "", text, flags=re.S)
    urdf = folder / f"{robot}.urdf"
    urdf.write_text(text)
    r = Robot.from_urdf(urdf)
    model = r.model
    joints = [n for n in r.joint_names if model.joints[model.getJointId(n)].nv == 1]
    efforts = {n: float(model.effortLimit[model.joints[model.getJointId(n)].idx_v]) for n in joints}
    acts = "\n".join(
        f'[[actuators]]\njoint = "{n}"\nlimit = {max(e, 1.0)}\ngear = 1.0\n'
        for n, e in efforts.items()
    )
    q = ", ".join(f"{n} = [-3.0, 3.0]" for n in joints)
    v = ", ".join(f"{n} = [-2.0, 2.0]" for n in joints)
    spec = folder / f"{robot}.toml"
    spec.write_text(f'''urdf = "{urdf.name}"
[simulation]
dt = 0.01
substeps = 5
floor = false
{acts}
[[modes]]
name = "free"
contacts = []
[effects]
damping = {DAMPING}
frictionloss = {FRICTIONLOSS}
armature = {ARMATURE}
[sampling]
q = {{ {q} }}
v = {{ {v} }}
[networks]
[mppi]
horizon = 8
samples = 8
temperature = 0.01
noise = 0.1
[reward]
terms = []
''')
    return spec


def run(robot: str, n_train: int, seed: int, models: str, out: Path) -> dict:
    """Collect the data and run graybox sysid --urdf on it; return the report."""
    run_dir = out / f"{robot}-n{n_train}-seed{seed}"
    if (run_dir / "report.json").is_file():
        return json.loads((run_dir / "report.json").read_text())
    with tempfile.TemporaryDirectory() as tmp:
        spec = load_spec(write_system(robot, Path(tmp)))
        train, test = Path(tmp) / "train.npz", Path(tmp) / "test.npz"
        save_npz(train, collect(spec, n_train, seed=seed))
        save_npz(test, collect(spec, 4096, seed=TEST_SEED))
        code = graybox(
            [
                "sysid",
                "--urdf",
                robot,
                "--actuated",
                ",".join(spec.actuated_joints),
                "--data",
                str(train),
                "--test",
                str(test),
                "--models",
                models,
                "--seed",
                str(seed),
                "--out",
                str(run_dir),
                "--overwrite",
                "--no-progress",
                "--no-plots",
            ]
        )
    if code != 0:
        raise SystemExit(f"graybox sysid exited {code}")
    return json.loads((run_dir / "report.json").read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="ur5")
    parser.add_argument("--n-train", type=int, default=256)
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--models", default="nmoe,ls,bb,mwb")
    parser.add_argument("--out", default=str(REPO / "results" / "arm_targets"))
    args = parser.parse_args()
    out = Path(args.out)
    reports = [
        run(args.robot, args.n_train, int(s), args.models, out) for s in args.seeds.split(",")
    ]
    kinds = list(reports[0]["models"])
    for s, r in zip(args.seeds.split(","), reports):
        print(f"seed {s}: " + "  ".join(f"{k} {r['models'][k]['test_rmse']:.4g}" for k in kinds))
    med = {k: float(np.median([r["models"][k]["test_rmse"] for r in reports])) for k in kinds}
    print("median test RMSE: " + "  ".join(f"{k} {v:.4g}" for k, v in med.items()))
    nmoe = reports[0]["models"].get("nmoe", {}).get("parameters", {})
    for name in (n for n in nmoe if n.split(":")[0] in ("armature", "damping", "friction")):
        rows = [r["models"]["nmoe"]["parameters"][name] for r in reports]
        print(
            f"  nmoe {name:<28} initial {np.median([x['initial'] for x in rows]):.4g} -> "
            f"identified {np.median([x['identified'] for x in rows]):.4g} "
            f"(true {TRUTH[name.split(':')[0]]})"
        )
    if "nmoe" in med and "ls" in med:
        verdict = "holds" if med["nmoe"] <= med["ls"] else "fails"
        print(f"nmoe <= ls at {args.n_train}: {verdict} ({med['nmoe']:.4g} vs {med['ls']:.4g})")


if __name__ == "__main__":
    main()
