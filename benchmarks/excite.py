"""Excitation pays: identify a simulated UR5 from a designed and from random trajectories.

Run: .venv/bin/python benchmarks/excite.py [--robot ur5] [--duration 10] [--randoms 5]
     [--starts 2] [--noise 0.5,3] [--seeds 0,1,2] [--criteria cond,logdet]

The truth is MuJoCo, from the robot's URDF (meshes stripped) with every link's mass and
inertia scaled by a factor in [0.7, 1.3] (seeded) and joint damping, friction loss and
armature that the URDF lacks (DAMPING, FRICTIONLOSS, ARMATURE). The nominal URDF designs the
trajectories: ``graybox.excite`` over ``--duration`` seconds (one per ``--criteria``), and
``--randoms`` random Fourier trajectories with the same harmonics and limits (the reference
of excite's comparison). Each is tracked in MuJoCo (2 ms steps) by PD control plus the
nominal feedforward; (q, v, u) are logged every 10 ms, u with Gaussian noise of ``--noise``
N m (each of a list), and a is the central difference of the logged v. Then, as a user
would, ordinary least squares on the base regressor (Pinocchio's joint-torque regressor plus
armature, viscous and smoothed Coulomb columns, reduced to the nominal model's base
parameters) gives the base parameters; the errors are against the truth's base parameters:
- ``rel. error``: ||beta_hat - beta|| / ||beta||;
- ``drive error``: the median over joints and terms of |hat - true| / true of the armature,
  damping and friction loss that are base parameters on their own;
- ``torque RMSE``: of Y(beta_hat - beta) at random states within the limits [N m].
Prints one row per trajectory and noise seed, then the targets: excite's errors <= 0.5 x the
random median's, and excite's condition number <= 0.2 x the random median's.
"""

from __future__ import annotations

import argparse
import re
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from graybox.excite import Criterion, DesignOptions, Layout, design_excitation, limits_of
from graybox.excite.baseline import random_coefficients
from graybox.excite.design import trajectory, trajectory_criteria
from graybox.excite.limits import rest_position
from graybox.excite.problem import Problem
from graybox.excite.regressor import random_states, regressor
from graybox.robot import Robot
from graybox.robot.sources import resolve

DAMPING, FRICTIONLOSS, ARMATURE = 1.0, 0.5, 0.1  # [N m s/rad], [N m], [kg m^2]
SIM_DT, LOG_EVERY = 0.002, 5  # MuJoCo step [s]; log every 5 steps (10 ms)
KP, KD = 400.0, 40.0  # PD gains [N m/rad], [N m s/rad]


def write_urdfs(robot: str, folder: Path, seed: int) -> tuple[Path, Path]:
    """Write the stripped nominal URDF and the truth (masses and inertias scaled)."""
    path, _ = resolve(robot)
    text = re.sub(
        r"<visual>.*?</visual>|<collision>.*?</collision>", "", Path(path).read_text(), flags=re.S
    )
    nominal = folder / "nominal.urdf"
    nominal.write_text(text)
    tree = ET.ElementTree(ET.fromstring(text))
    rng = np.random.default_rng(seed)
    for inertial in tree.getroot().iter("inertial"):
        s = rng.uniform(0.7, 1.3)
        mass = inertial.find("mass")
        mass.set("value", repr(float(mass.get("value")) * s))
        inertia = inertial.find("inertia")
        for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"):
            inertia.set(key, repr(float(inertia.get(key)) * s))
    truth = folder / "truth.urdf"
    tree.write(truth)
    return nominal, truth


def mujoco_truth(urdf: Path, joints: tuple[str, ...]) -> mujoco.MjModel:
    """Compile the truth URDF with motors, damping, friction loss and armature."""
    spec = mujoco.MjSpec.from_file(str(urdf))
    spec.compiler.boundmass, spec.compiler.boundinertia = 1e-9, 1e-12
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.fusestatic = False
    spec.option.timestep = SIM_DT
    for name in joints:
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_motor()
        joint = spec.joint(name)
        joint.damping = [DAMPING, 0.0, 0.0]
        joint.frictionloss = FRICTIONLOSS
        joint.armature = ARMATURE
        joint.actfrclimited = mujoco.mjtLimited.mjLIMITED_FALSE
    return spec.compile()


def track(mj: mujoco.MjModel, layout: Layout, basis, coefficients, duration: float, rng, noise):
    """Track the trajectory with PD + feedforward; return the log (q, v, a, u), each (N, n)."""
    times = np.arange(0.0, duration + 1e-9, SIM_DT)
    ref = trajectory(layout, basis, coefficients, times)
    data = mujoco.MjData(mj)
    data.qpos[:] = ref.q[0]
    logs = {"q": [], "v": [], "u": []}
    for k in range(len(times)):
        u = ref.u[k] + KP * (ref.q[k] - data.qpos) + KD * (ref.v[k] - data.qvel)
        if k % LOG_EVERY == 0:
            logs["q"].append(data.qpos.copy())
            logs["v"].append(data.qvel.copy())
            logs["u"].append(u + rng.normal(0.0, noise, size=u.shape))
        data.ctrl[:] = u
        mujoco.mj_step(mj, data)
    q, v, u = (np.array(logs[s]) for s in ("q", "v", "u"))
    a = np.gradient(v, SIM_DT * LOG_EVERY, axis=0)
    return q[1:-1], v[1:-1], a[1:-1], u[1:-1]


def identify(layout: Layout, cols: list[int], q, v, a, u) -> tuple[np.ndarray, float]:
    """Return (base parameters by least squares, condition number of the base regressor)."""
    w = regressor(layout, q, v, a)[..., cols].reshape(-1, len(cols))
    beta, *_ = np.linalg.lstsq(w, u.ravel(), rcond=None)
    return beta, float(np.linalg.cond(w))


def truth_parameters(layout: Layout, urdf: Path) -> np.ndarray:
    """Return theta of the truth: its URDF's inertias and the MuJoCo drive terms."""
    model = pin.buildModelFromUrdf(str(urdf))
    n = len(layout.joints)
    return layout.parameters(
        model, np.full(n, ARMATURE), np.full(n, DAMPING), np.full(n, FRICTIONLOSS)
    )


def errors(layout, base, beta_hat, beta, validation) -> dict[str, float]:
    """Return the rel. error, the drive error and the torque RMSE of identified base params."""
    names = [layout.parameter_names()[c] for c in base.independent]
    drive = [
        abs(beta_hat[i] - beta[i]) / abs(beta[i])
        for i, name in enumerate(names)
        if name.split(":")[0] in ("armature", "damping", "friction")
        and np.allclose(base.combination[i], 0.0)
    ]
    return {
        "rel. error": float(np.linalg.norm(beta_hat - beta) / np.linalg.norm(beta)),
        "drive error": float(np.median(drive)) if drive else float("nan"),
        "torque RMSE": float(np.sqrt(np.mean((validation @ (beta_hat - beta)) ** 2))),
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robot", default="ur5")
    p.add_argument("--duration", type=float, default=10.0)
    p.add_argument("--randoms", type=int, default=5)
    p.add_argument("--starts", type=int, default=2)
    p.add_argument("--noise", default="0.5,3", help="torque noise std [N m], a comma list")
    p.add_argument("--seeds", default="0,1,2", help="noise seeds")
    p.add_argument("--criteria", default="cond,logdet", help="designs to compare")
    args = p.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        nominal, truth = write_urdfs(args.robot, Path(tmp), seed=0)
        run(args, nominal, truth, seeds)


def run(args, nominal: Path, truth: Path, seeds: list[int]) -> None:
    robot = Robot.from_urdf(nominal)
    joints = tuple(robot.joint_names)
    layout = Layout.of(robot.model, joints)
    limits = limits_of(layout)
    trajectories, designs = {}, {}
    for criterion in args.criteria.split(","):
        options = DesignOptions(
            duration=args.duration,
            starts=args.starts,
            random_trajectories=20,
            criterion=Criterion(criterion),
        )
        t0 = time.perf_counter()
        design = design_excitation(layout, limits, options)
        print(
            f"excite --criterion {criterion}: {time.perf_counter() - t0:.0f} s, cond "
            f"{design.condition_number:.1f} vs random median {design.random_median:.1f} "
            f"(ratio {design.condition_number / design.random_median:.3f}), log det "
            f"{design.log_det:.1f} vs {np.median(design.random_log_dets):.1f}"
        )
        trajectories[f"excite:{criterion}"] = design.trajectory.coefficients
        designs[criterion] = design
    base = designs[args.criteria.split(",")[0]].base
    basis, cols = options.basis(), list(base.independent)
    problem = Problem(
        layout, basis, limits.shrunk(options.margin), base, options.criterion,
        options.design_times(),
    )  # fmt: skip
    rng = np.random.default_rng(1)
    rest = rest_position(layout, limits, seed=1)
    for k in range(args.randoms):
        x = random_coefficients(problem, rest, rng)
        trajectories[f"random {k}"] = x.reshape(len(joints), basis.size)
    mj = mujoco_truth(truth, joints)
    beta = base.of(truth_parameters(layout, truth))
    vq, vv, va = random_states(layout, limits.lower, limits.upper, limits.velocity, 500, seed=7)
    validation = regressor(layout, vq, vv, va)[..., cols].reshape(-1, len(cols))
    for noise in (float(s) for s in args.noise.split(",")):
        rows = []
        for name, coefficients in trajectories.items():
            planned = trajectory(layout, basis, coefficients, options.output_times())
            cond_plan = trajectory_criteria(layout, base, planned)[0]
            for seed in seeds:
                rng = np.random.default_rng(seed)
                log = track(mj, layout, basis, coefficients, args.duration, rng, noise)
                beta_hat, cond = identify(layout, cols, *log)
                err = errors(layout, base, beta_hat, beta, validation)
                times = np.arange(1, len(log[0]) + 1) * SIM_DT * LOG_EVERY
                ref = trajectory(layout, basis, coefficients, times).q
                track_rms = float(np.sqrt(np.mean((log[0] - ref) ** 2)))
                rows.append((name, seed, cond_plan, cond, track_rms, err))
        print(f"\ntorque noise {noise:g} N m:")
        print_table(rows, args.criteria.split(","))


def print_table(rows, criteria) -> None:
    """Print one row per trajectory and seed, the medians and the target lines."""
    keys = ("rel. error", "drive error", "torque RMSE")
    print(
        f"{'trajectory':<14} {'seed':>4} {'cond plan':>10} {'cond log':>9} {'track rad':>9} "
        + " ".join(f"{k:>12}" for k in keys)
    )
    for name, seed, cp, cl, tr, err in rows:
        print(
            f"{name:<14} {seed:>4} {cp:>10.1f} {cl:>9.1f} {tr:>9.4f} "
            + " ".join(f"{err[k]:>12.4f}" for k in keys)
        )
    ran = [r for r in rows if r[0].startswith("random")]
    for criterion in criteria:
        exc = [r for r in rows if r[0] == f"excite:{criterion}"]
        print(f"excite --criterion {criterion} against the random trajectories' median:")
        _targets(exc, ran, keys)


def _targets(exc, ran, keys) -> None:
    med = {k: (np.median([r[5][k] for r in exc]), np.median([r[5][k] for r in ran])) for k in keys}
    cond = (np.median([r[2] for r in exc]), np.median([r[2] for r in ran]))
    for k, (e, r) in med.items():
        print(
            f"  {k}: excite {e:.4f}, random {r:.4f}, ratio {e / r:.3f}  "
            f"(target <= 0.5: {'holds' if e <= 0.5 * r else 'fails'})"
        )
    verdict = "holds" if cond[0] <= 0.2 * cond[1] else "fails"
    print(
        f"  condition number: excite {cond[0]:.1f}, random {cond[1]:.1f}, ratio "
        f"{cond[0] / cond[1]:.3f}  (target <= 0.2: {verdict})"
    )


if __name__ == "__main__":
    main()
