"""A floating-base robot simulated by a script that does not use graybox (issue 22, item 6).

It writes what a user brings: MuJoCo transitions of a URDF robot, in graybox's NPZ format
(x = Pinocchio's [q; v], u, x_next), the training file without contact labels. Nothing here
imports graybox (Pinocchio only names the joints' order): the MuJoCo model is built from the
URDF with ``mujoco.MjSpec`` alone (visual and mesh geometry dropped, a sphere of ``--radius``
at each foot frame, a floor, a free joint, one motor per actuated joint; the URDF's
``<dynamics damping friction>`` become MuJoCo's joint damping and friction loss by MuJoCo's
own importer). The defaults are example-robot-data's go1, which the residual issue does not
describe.

States are drawn as a user exciting a robot on the ground would cover them: the base at a
random height that puts the lowest foot between 1 cm in the air and 1.5 cm into the floor,
tilted by up to 0.3 rad, joints uniform within their limits (half of the samples) or normal
about the middle of their ranges (0.1 of the range; the other half, where several feet
touch), velocities normal (base 0.5 m/s and rad/s, joints 2 rad/s), torques uniform within
``--torque`` (15 %) of the effort limits. Each transition is ``--substeps`` MuJoCo steps.

Run: python benchmarks/foreign_sim.py --out DIR [--robot go1] [--n-train 2048]
     [--n-test 4096] [--radius 0.01] [--torque 0.15] [--seed 0]
Writes DIR/train.npz and DIR/test.npz (x, u, x_next), DIR/test_contacts.npy (per test
sample, which feet touch the floor at the step's end: a bitmask in the feet's order) and
DIR/robot.json (the URDF within example-robot-data, the feet, the actuated joints, dt).
"""

from __future__ import annotations

import argparse
import glob
import json
import re
import sys
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

ROBOTS = {  # example-robot-data's file, its feet, its actuated joints
    "go1": (
        "go1_description/urdf/go1.urdf",
        ("FL_foot", "FR_foot", "RL_foot", "RR_foot"),
        tuple(
            f"{leg}_{j}_joint" for leg in ("FL", "FR", "RL", "RR") for j in ("hip", "thigh", "calf")
        ),
    ),
    "anymal_c": (
        "anymal_c_simple_description/urdf/anymal.urdf",
        ("LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"),
        tuple(f"{leg}_{j}" for leg in ("LF", "LH", "RF", "RH") for j in ("HAA", "HFE", "KFE")),
    ),
    "solo12": (
        "solo_description/robots/solo12.urdf",
        ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"),
        tuple(f"{leg}_{j}" for leg in ("FL", "FR", "HL", "HR") for j in ("HAA", "HFE", "KFE")),
    ),
}


def find_urdf(relative: str) -> Path:
    """Return example-robot-data's file under this Python's prefix."""
    pattern = (
        f"{sys.prefix}/lib/python*/site-packages/cmeel.prefix/share/example-robot-data/robots/"
    )
    hits = glob.glob(pattern + relative)
    if not hits:
        raise SystemExit(f"example-robot-data's {relative} not found under {sys.prefix}")
    return Path(hits[0])


def strip_geometry(urdf: str) -> str:
    """Drop every <visual> and every <collision> (meshes MuJoCo cannot open, and collision
    shapes this simulation does not want: only the feet touch the floor); make a singular
    dummy inertia diagonal."""
    urdf = re.sub(r"<visual>.*?</visual>", "", urdf, flags=re.S)
    urdf = re.sub(r"<collision>.*?</collision>", "", urdf, flags=re.S)
    # go1's dummy root link has a singular inertia (every entry 1e-6), and anymal_c's hatch
    # every entry 0.001, which MuJoCo refuses: their diagonal instead
    return re.sub(r"<inertia [^>]*/>", _valid_inertia, urdf)


def _valid_inertia(match: re.Match) -> str:
    tag = match.group(0)
    value = {k: float(v) for k, v in re.findall(r'(i[xyz]{2})="([^"]+)"', tag)}
    ixx, iyy, izz = value.get("ixx", 0.0), value.get("iyy", 0.0), value.get("izz", 0.0)
    ixy, ixz, iyz = value.get("ixy", 0.0), value.get("ixz", 0.0), value.get("iyz", 0.0)
    tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    if np.linalg.eigvalsh(tensor).min() > 1e-12 * max(1.0, abs(tensor).max()):
        return tag
    return f'<inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>'


def build(urdf_path: Path, feet, actuated, radius: float, timestep: float) -> mujoco.MjModel:
    """Return the MuJoCo model (see the module docstring)."""
    spec = mujoco.MjSpec.from_string(strip_geometry(urdf_path.read_text()))
    spec.compiler.fusestatic = False
    spec.compiler.discardvisual = True
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.balanceinertia = True  # anymal_c's camera links break A + B >= C
    spec.option.timestep = timestep
    base = spec.worldbody.first_body()
    base.add_freejoint()
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 1], condim=3)
    for foot in feet:
        spec.body(foot).add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[radius, 0, 0])
    for joint in actuated:
        spec.add_actuator(name=joint, target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)
    return spec.compile()


def pinocchio_order(model, urdf_path: Path) -> np.ndarray:
    """Return, in Pinocchio's joint order (its URDF parser's, which is not MuJoCo's), each
    joint's index among MuJoCo's one-dof joints."""
    pm = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
    names = [model.joint(i).name for i in range(1, model.njnt)]
    return np.array([names.index(n) for n in pm.names[2:]])


def pin_state(data, order: np.ndarray) -> np.ndarray:
    """Return Pinocchio's [q; v]: quaternion (x, y, z, w), base velocity in the base frame,
    joints in Pinocchio's order."""
    q, v = data.qpos.copy(), data.qvel.copy()
    w, xyz = q[3], q[4:7]
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, q[3:7])
    lin_local = rot.reshape(3, 3).T @ v[0:3]
    return np.concatenate([q[0:3], xyz, [w], q[7:][order], lin_local, v[3:6], v[6:][order]])


def draw_state(model, data, rng) -> None:
    """Set a random state (see the module docstring) into ``data``."""
    lo, hi = model.jnt_range[1:, 0], model.jnt_range[1:, 1]
    if rng.random() < 0.5:  # anywhere within the limits
        data.qpos[7:] = rng.uniform(lo, hi)
    else:  # near the middle of every range, where several feet share the ground
        data.qpos[7:] = np.clip(rng.normal((lo + hi) / 2, 0.1 * (hi - lo)), lo, hi)
    axis = rng.normal(size=3)
    axis[2] = 0.0
    angle = rng.uniform(0, 0.3)
    quat = np.empty(4)
    mujoco.mju_axisAngle2Quat(quat, axis / np.linalg.norm(axis), angle)
    yaw = np.empty(4)
    mujoco.mju_axisAngle2Quat(yaw, np.array([0.0, 0.0, 1.0]), rng.uniform(-np.pi, np.pi))
    mujoco.mju_mulQuat(data.qpos[3:7], yaw, quat)
    data.qpos[0:3] = [rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0]
    mujoco.mj_kinematics(model, data)
    sphere = model.geom_type == mujoco.mjtGeom.mjGEOM_SPHERE
    lowest = np.min(data.geom_xpos[sphere, 2] - model.geom_size[sphere, 0])
    data.qpos[2] = -lowest + rng.uniform(-0.015, 0.01)
    data.qvel[0:6] = rng.normal(scale=0.5, size=6)
    data.qvel[6:] = rng.normal(scale=2.0, size=model.nv - 6)


def touching(model, data, feet_geoms) -> int:
    """Return the bitmask of feet in contact with the floor."""
    mask = 0
    for c in data.contact[: data.ncon]:
        for k, g in enumerate(feet_geoms):
            if g in (c.geom1, c.geom2):
                mask |= 1 << k
    return mask


def simulate(model, order, n: int, substeps: int, torque: float, rng) -> dict[str, np.ndarray]:
    """Return ``n`` transitions (x, u, x_next, contacts); ``order``: :func:`pinocchio_order`."""
    data = mujoco.MjData(model)
    effort = np.array([model.actuator_forcerange[a, 1] for a in range(model.nu)])
    sphere = np.flatnonzero(model.geom_type == mujoco.mjtGeom.mjGEOM_SPHERE)
    rows = {"x": [], "u": [], "x_next": [], "contacts": []}
    while len(rows["x"]) < n:
        mujoco.mj_resetData(model, data)
        draw_state(model, data, rng)
        u = rng.uniform(-torque, torque, size=model.nu) * effort
        x = pin_state(data, order)
        data.ctrl[:] = u
        for _ in range(substeps):
            mujoco.mj_step(model, data)
        x_next = pin_state(data, order)
        if not np.all(np.isfinite(x_next)):
            continue
        rows["x"].append(x)
        rows["u"].append(u)
        rows["x_next"].append(x_next)
        rows["contacts"].append(touching(model, data, sphere))
    return {k: np.asarray(v) for k, v in rows.items()}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--robot", default="go1", choices=sorted(ROBOTS))
    p.add_argument("--n-train", type=int, default=2048)
    p.add_argument("--n-test", type=int, default=4096)
    p.add_argument("--radius", type=float, default=0.01)
    p.add_argument("--dt", type=float, default=0.01)
    p.add_argument("--substeps", type=int, default=5)
    p.add_argument("--torque", type=float, default=0.15, help="share of the effort limits")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    relative, feet, actuated = ROBOTS[args.robot]
    urdf = find_urdf(relative)
    model = build(urdf, feet, actuated, args.radius, args.dt / args.substeps)
    # motors limited to the URDF's effort limits (MuJoCo's importer sets the joints' ranges)
    text = urdf.read_text()
    for a, joint in enumerate(actuated):
        limit = re.search(rf'<joint name="{joint}".*?effort="([0-9.]+)"', text, flags=re.S)
        model.actuator_forcerange[a] = [-float(limit.group(1)), float(limit.group(1))]
        model.actuator_forcelimited[a] = 1
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    order = pinocchio_order(model, urdf)
    train = simulate(model, order, args.n_train, args.substeps, args.torque, rng)
    test = simulate(model, order, args.n_test, args.substeps, args.torque, rng)
    np.savez(out / "train.npz", x=train["x"], u=train["u"], x_next=train["x_next"])
    np.savez(out / "test.npz", x=test["x"], u=test["u"], x_next=test["x_next"])
    np.save(out / "test_contacts.npy", test["contacts"])
    info = {"urdf": relative, "feet": feet, "actuated": actuated, "dt": args.dt}
    (out / "robot.json").write_text(json.dumps(info, indent=1))
    share = np.mean([bin(int(c)).count("1") for c in test["contacts"]])
    print(
        f"{args.robot}: wrote {args.n_train} + {args.n_test} transitions to {out}; "
        f"feet in contact per test sample {share:.2f}"
    )


if __name__ == "__main__":
    main()
