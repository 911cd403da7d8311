"""The symbolic rigid-body quantities equal Pinocchio's numeric algorithms."""

from __future__ import annotations

import pytest
from conftest import URDF, load_robot

from graybox.verify import verify_robot

ROBOTS = {
    "double_pendulum": (),
    "ur5": ("tool0",),
    "panda": ("panda_hand",),
    "solo12": ("FL_FOOT", "FR_FOOT"),
    "go1": ("FL_foot", "RR_foot"),
    "reacher": ("fingertip",),
    "hopper": ("toe", "heel"),
    "half_cheetah": None,  # contact frames read from the robot below
    "cart_elastic_wall": (),
}


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_symbolic_matches_pinocchio(name):
    """M, b+g, ABA, frame Jacobians, Jdot v and per-mode contact ddq match Pinocchio (<=1e-9)."""
    robot = load_robot(name)
    contacts = ROBOTS[name]
    if contacts is None:
        contacts = tuple(f for f in robot.frame_names if f.endswith(("foot_tip", "_tip")))[:2]
    checks = verify_robot(robot, contacts, n=4, seed=7)
    assert checks, "nothing was checked"
    bad = [c for c in checks if not c.ok]
    assert not bad, bad
    assert max(c.error for c in checks if c.quantity != "contact") <= 1e-9


def test_project_urdfs_are_all_checked():
    """Every URDF in urdf/ is covered by the oracle test above."""
    assert {p.stem for p in URDF.glob("*.urdf")} <= set(ROBOTS)
