"""A spec for a robot graybox was not tuned on: example-robot-data's Panda as a 7-dof arm.

Run: .venv/bin/python benchmarks/panda_spec.py --out panda
then e.g. .venv/bin/python benchmarks/noisy_arm.py --spec panda/panda.toml
or .venv/bin/python benchmarks/vs_mujoco_sysid.py --in-class panda/panda.toml
   --out-of-class panda/panda_actuators.toml

Writes ``panda.urdf`` (example-robot-data's ``panda_description/urdf/panda.urdf`` with its
visual and collision geometry removed, so that MuJoCo's URDF import needs no meshes, and the
two finger joints fixed: the hand is one rigid body) and ``panda.toml`` (drives on the seven
arm joints at the Panda's torque limits, MuJoCo effects damping 0.6, friction loss 0.3,
armature 0.05, the arm's link masses trainable from 50 % off), and ``panda_actuators.toml``:
the same plus actuator effects outside the white box's class on every joint
(:data:`UNMODELLED`: ripple, Stribeck friction, droop, gear loss, dead zone, in proportions
other than the UR5's) and NMOE's actuator residual. The numbers were chosen for the check,
not fitted to any result: the docs' Panda measurements come from these specs.
"""

from __future__ import annotations

import argparse
import xml.etree.ElementTree as ET
from pathlib import Path

from graybox.robot.sources import EXAMPLE_ROBOTS, example_robot_data_dir

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
LIMITS = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # N m (Franka's datasheet)
RANGES = ((-2.797, 2.797), (-1.663, 1.663), (-2.797, 2.797), (-2.972, -0.170))
RANGES += ((-2.797, 2.797), (0.083, 3.652), (-2.797, 2.797))  # 0.1 rad inside the limits

SPEC = """description = "panda 7-dof (example-robot-data, meshes stripped, fingers fixed), drives"
urdf = "panda.urdf"

[simulation]
dt = 0.01
substeps = 5
floor = false
contact_force_threshold = 1.0

{actuators}
[contacts]
frames = []

[[modes]]
name = "free"
contacts = []

[effects]
damping = 0.6
frictionloss = 0.3
armature = 0.05
actuator_gain = 1.0

[sampling]
placement = "none"
q = {{ {q} }}
v = {{ {v} }}
rollout_length = 100

[parameters]
masses = {masses}
initial_error = 0.5

[whitebox]
integrator = "semi_implicit"
substeps = 5
joint_limits = true

[whitebox.drives]
armature = {{ prior = [0.0, 1.0] }}
damping = {{ prior = [0.0, 10.0] }}
friction = {{ prior = [0.0, 5.0] }}

[networks]
activation = "elu"
gate_hidden = [16]
nmoe = {{ {nmoe} }}
bb = {{ hidden = [256, 256] }}
mbb = {{ hidden = [128] }}

[mppi]
horizon = 32
samples = 64
temperature = 0.01
noise = 0.1

[reward]
terms = []
"""


UNMODELLED = """[effects.unmodelled]
input_delay = 0
sign_velocity = 0.1

""" + "".join(
    f"""[effects.unmodelled.{j}]
ripple = [{0.04 * lim:g}, {5 if lim > 20 else 7}]
stribeck = [{0.06 * lim:g}, 0.3]
droop = 0.04
gear_loss = 0.04
dead_zone = {0.01 * lim:g}

"""
    for j, lim in zip(JOINTS, LIMITS)
)


def rigid_urdf(source: Path) -> str:
    """Return the URDF at ``source`` without visual or collision elements, fingers fixed."""
    root = ET.parse(source).getroot()
    for link in root.iter("link"):
        for child in [c for c in link if c.tag in ("visual", "collision")]:
            link.remove(child)
    for joint in root.iter("joint"):
        if joint.get("name", "").startswith("panda_finger_joint"):
            joint.set("type", "fixed")
            for child in [c for c in joint if c.tag in ("limit", "axis", "dynamics")]:
                joint.remove(child)
    return ET.tostring(root, encoding="unicode")


def spec_text(actuators_outside: bool = False) -> str:
    """Return panda.toml's text (``actuators_outside``: panda_actuators.toml's)."""
    actuators = "\n".join(
        f'[[actuators]]\njoint = "{j}"\nlimit = {lim}\ngear = 1.0\n'
        for j, lim in zip(JOINTS, LIMITS)
    )
    q = ", ".join(f"{j} = [{lo}, {hi}]" for j, (lo, hi) in zip(JOINTS, RANGES))
    v = ", ".join(f"{j} = [-1.5, 1.5]" for j in JOINTS)
    masses = [f"panda_link{i}" for i in range(2, 8)]
    nmoe = 'hidden = [32], residual = "actuator"' if actuators_outside else "hidden = [32]"
    text = SPEC.format(actuators=actuators, q=q, v=v, masses=masses, nmoe=nmoe)
    if actuators_outside:
        text = text.replace("\n[sampling]", "\n" + UNMODELLED + "[sampling]")
    return text


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="folder for the URDF and the two specs")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    source = example_robot_data_dir() / EXAMPLE_ROBOTS["panda"].relpath
    (out / "panda.urdf").write_text(rigid_urdf(source))
    (out / "panda.toml").write_text(spec_text())
    (out / "panda_actuators.toml").write_text(spec_text(actuators_outside=True))
    print(f"wrote {out / 'panda.urdf'}, {out / 'panda.toml'}, {out / 'panda_actuators.toml'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
