"""A log of an arm graybox was not tuned on, made by a script that does not use graybox.

It tracks a trajectory CSV (``graybox excite``'s: t, q:, v:, u: per joint) with PD plus the
CSV's feedforward in plain MuJoCo, the way a user with their own simulator (or robot) would,
and writes the log graybox reads (t, q:, v:, u: per joint; u is the applied effort, held over
each period). The robot is example-robot-data's Unitree Z1 by default; its gripper joint is
fixed in the simulated URDF (``graybox sysid --lock jointGripper`` does the same on graybox's
side), and its meshes are dropped (MuJoCo's inertias come from the URDF's ``<inertial>``).

The truth differs from the URDF as a real arm would: link masses scaled by factors in
[0.8, 1.2] (inertias kept: outside graybox's mass parameter, which scales both), armature
0.05 kg m^2, damping 0.8 N m s/rad and friction loss 0.3 N m on each arm joint, torque noise
N(0, 0.5 N m) on the applied effort (logged as applied); the SO-101 (``--robot so101``, its
gripper fixed) gets drives of its own scale (``DRIVES``). MuJoCo clips each joint's
actuator force at the URDF's effort limit (``actuatorfrcrange``), as a drive saturates.

``--cable K`` adds an effect that is not any joint's own: a cable (a hose, a dress pack)
pulling the last link's centre of mass towards a fixed anchor with a spring of K N/m, applied
at every MuJoCo step (``xfrc_applied`` between ``mj_step1`` and ``mj_step2``). Its torque on
each joint depends on the whole configuration, so a per-joint actuator network cannot hold it.

Run (docs: README, "Trajectory logs"):
    graybox excite --urdf Z1_URDF --actuated joint1,...,joint6 --duration 10 --starts 1 \
        --iterations 40 --random 10 --out z1/traj.csv
    python benchmarks/untuned_arm_log.py --traj z1/traj.csv --out z1/log.csv [--kp 100 --kd 2]
    graybox sysid --urdf Z1_URDF --lock jointGripper --actuated joint1,...,joint6 \
        --data z1/log.csv --out z1/run
where Z1_URDF is printed by ``python benchmarks/untuned_arm_log.py --where``.
"""

from __future__ import annotations

import argparse
import csv
import glob
import json
import re
import sys

import mujoco
import numpy as np

ROBOTS = {  # file, joints fixed
    "z1": ("z1_description/urdf/z1.urdf", ("jointGripper",)),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", ()),
    "so101": ("so_arm_description/urdf/so101.urdf", ("gripper",)),
    "kinova": ("kinova_description/robots/kinova.urdf", ()),  # 3 continuous joints
}
# each arm joint's true drive: armature [kg m^2], damping [N m s/rad], friction loss [N m], and
# the torque noise's standard deviation [N m]; the SO-101's hobby servos (0.1 kg links) at a
# tenth of the industrial arms' friction and a 25th of their noise
DRIVES = {"so101": (0.01, 0.1, 0.05, 0.02)}
DRIVE = (0.05, 0.8, 0.3, 0.5)


def urdf_of(robot: str) -> str:
    pattern = f"{sys.prefix}/lib/python*/site-packages/cmeel.prefix/share/example-robot-data/"
    hits = glob.glob(pattern + "robots/" + ROBOTS[robot][0])
    if not hits:
        raise SystemExit(f"example-robot-data's {robot} not found under {sys.prefix}")
    return hits[0]


def truth(robot: str, joints: list[str], seed: int) -> mujoco.MjModel:
    text = open(urdf_of(robot)).read()
    for fixed in ROBOTS[robot][1]:
        text = re.sub(rf'(<joint name="{fixed}" type=")\w+', r"\1fixed", text)
    text = re.sub(r"<visual>.*?</visual>|<collision>.*?</collision>", "", text, flags=re.S)
    spec = mujoco.MjSpec.from_string(text)
    rng = np.random.default_rng(seed)
    for joint in spec.joints:
        if joint.name in joints:
            armature, damping, friction, _ = DRIVES.get(robot, DRIVE)
            joint.armature, joint.damping, joint.frictionloss = armature, [damping, 0, 0], friction
    for joint in joints:
        act = spec.add_actuator(name=joint, target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_motor()
    for body in spec.bodies[1:]:
        body.mass *= rng.uniform(0.8, 1.2)
    spec.option.timestep = 0.002
    return spec.compile()


def step(m: mujoco.MjModel, d: mujoco.MjData, n: int, cable: float, anchor: np.ndarray) -> None:
    """Advance n MuJoCo steps; with ``cable`` > 0, the last body's spring force towards
    ``anchor`` at each step, from that step's positions."""
    if cable == 0.0:
        mujoco.mj_step(m, d, nstep=n)
        return
    body = m.nbody - 1
    for _ in range(n):
        mujoco.mj_step1(m, d)
        d.xfrc_applied[body, :3] = -cable * (d.xipos[body] - anchor)
        mujoco.mj_step2(m, d)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--traj", help="trajectory CSV (t, q:, v:, u: per joint)")
    p.add_argument("--out", help="log CSV to write")
    p.add_argument("--robot", default="z1", choices=sorted(ROBOTS))
    p.add_argument("--kp", type=float, default=100.0)
    p.add_argument("--kd", type=float, default=2.0)
    p.add_argument("--substeps", type=int, default=5, help="MuJoCo steps per logged period")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--cable", type=float, default=0.0, help="cable stiffness [N/m] (0: none)")
    p.add_argument("--anchor", default="0.3,0.0,0.0", help="the cable's anchor x,y,z [m]")
    p.add_argument("--truth-out", help="JSON to write the true parameters to, by graybox's names")
    p.add_argument("--where", action="store_true", help="print the robot's URDF and exit")
    args = p.parse_args()
    if args.where:
        print(urdf_of(args.robot))
        return
    rows = list(csv.DictReader(open(args.traj)))
    joints = [k[2:] for k in rows[0] if k.startswith("q:")]
    q_ref, v_ref, u_ref = (
        np.array([[float(r[f"{c}:{j}"]) for j in joints] for r in rows]) for c in "qvu"
    )
    m = truth(args.robot, joints, args.seed)
    d = mujoco.MjData(m)
    qa = [m.joint(j).qposadr[0] for j in joints]
    va = [m.joint(j).dofadr[0] for j in joints]
    d.qpos[qa] = q_ref[0]
    rng = np.random.default_rng(args.seed + 1)
    anchor = np.array([float(c) for c in args.anchor.split(",")])
    with open(args.out, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", *(f"{c}:{j}" for c in "qvu" for j in joints)])
        for i in range(len(rows) - 1):
            u = u_ref[i] + args.kp * (q_ref[i] - d.qpos[qa]) + args.kd * (v_ref[i] - d.qvel[va])
            u = u + rng.normal(0.0, DRIVES.get(args.robot, DRIVE)[3], len(joints))
            w.writerow([f"{d.time:.6f}", *d.qpos[qa], *d.qvel[va], *u])
            d.ctrl[:] = u
            step(m, d, args.substeps, args.cable, anchor)
    print(f"wrote {args.out}: {len(rows) - 1} rows; true masses {np.round(m.body_mass[1:], 4)}")
    if args.truth_out:
        with open(args.truth_out, "w") as fh:
            json.dump(true_values(m, args.robot, joints), fh, indent=1)


def true_values(m: mujoco.MjModel, robot: str, joints: list[str]) -> dict[str, float]:
    """The truth's link masses and drives under graybox's parameter names (a body MuJoCo
    fused with its fixed children holds their masses too)."""
    armature, damping, friction, _ = DRIVES.get(robot, DRIVE)
    out = {f"mass:{m.body(i).name}": float(m.body_mass[i]) for i in range(1, m.nbody)}
    for j in joints:
        out |= {f"armature:{j}": armature, f"damping:{j}": damping, f"friction:{j}": friction}
    return out


if __name__ == "__main__":
    main()
