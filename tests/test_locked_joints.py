"""Joints held fixed (``--lock``): the derived URDF against Pinocchio's buildReducedModel."""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest

from graybox.errors import GrayboxError
from graybox.robot.locked_joints import lock_joints, parse_locks
from graybox.robot.sources import example_robot_data_dir

PANDA = example_robot_data_dir() / "panda_description" / "urdf" / "panda.urdf"
Z1 = example_robot_data_dir() / "z1_description" / "urdf" / "z1.urdf"


def _reduced(urdf, locks: dict[str, float]) -> pin.Model:
    """Pinocchio's own: the full model reduced with the locked joints at their values."""
    full = pin.buildModelFromUrdf(str(urdf))
    q = pin.neutral(full)
    ids = []
    for name, value in locks.items():
        jid = full.getJointId(name)
        q[full.joints[jid].idx_q] = value
        ids.append(jid)
    return pin.buildReducedModel(full, ids, q)


@pytest.mark.parametrize(
    ("urdf", "locks"),
    [
        (Z1, {"jointGripper": -0.7}),  # revolute, the gripper of a 6-dof arm
        (PANDA, {"panda_finger_joint1": 0.03, "panda_finger_joint2": 0.01}),  # prismatic
        (PANDA, {"panda_joint4": -1.2, "panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}),
    ],
)
def test_a_locked_urdf_has_the_dynamics_of_pinocchios_reduced_model(urdf, locks):
    locked = pin.buildModelFromUrdf(str(lock_joints(urdf, locks)))
    oracle = _reduced(urdf, locks)
    assert locked.nq == oracle.nq and [n for n in locked.names] == [n for n in oracle.names]
    data, odata = locked.createData(), oracle.createData()
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = pin.randomConfiguration(locked, -np.ones(locked.nq), np.ones(locked.nq))
        v, a = rng.normal(size=locked.nv), rng.normal(size=locked.nv)
        np.testing.assert_allclose(
            pin.rnea(locked, data, q, v, a), pin.rnea(oracle, odata, q, v, a), atol=1e-9
        )
        np.testing.assert_allclose(pin.crba(locked, data, q), pin.crba(oracle, odata, q), atol=1e-9)
        pin.framesForwardKinematics(locked, data, q)
        pin.framesForwardKinematics(oracle, odata, q)
        for frame in ("link06", "gripperMover", "panda_leftfinger", "panda_rightfinger"):
            if locked.existFrame(frame):
                np.testing.assert_allclose(
                    data.oMf[locked.getFrameId(frame)].homogeneous,
                    odata.oMf[oracle.getFrameId(frame)].homogeneous,
                    atol=1e-9,
                )


def test_the_default_position_is_zero_or_the_limit_nearest_it():
    panda = pin.buildModelFromUrdf(str(lock_joints(PANDA, {"panda_joint4": None})))
    oracle = _reduced(PANDA, {"panda_joint4": -0.0698})  # its range is [-3.0718, -0.0698]
    q = pin.neutral(panda)
    data, odata = panda.createData(), oracle.createData()
    np.testing.assert_allclose(
        pin.crba(panda, data, q), pin.crba(oracle, odata, pin.neutral(oracle)), atol=1e-9
    )


def test_meshes_stay_readable_from_the_cached_copy():
    """The copy lives in graybox's cache, away from the source's meshes: its references
    are made absolute (the z1's package:// collision meshes included)."""
    import mujoco

    from graybox.robot.urdf_meshes import resolve_meshes

    copy = lock_joints(Z1, {"jointGripper": 0.0})
    assert not resolve_meshes(copy, drop=True).needed
    assert mujoco.MjSpec.from_file(str(copy)).compile().nmesh == 2
    assert lock_joints(Z1, {"jointGripper": 0.0}) == copy  # the same locks, the same file


@pytest.mark.parametrize(
    ("locks", "message"),
    [
        ({"nope": None}, "--lock nope: no such joint; the moving joints: joint1"),
        ({"gripperStator": None}, "--lock gripperStator: a fixed joint"),
        ({"jointGripper": 0.5}, "--lock jointGripper=0.5: outside its limits [-1.5707, 0]"),
    ],
)
def test_bad_locks_are_named(locks, message):
    with pytest.raises(GrayboxError, match=message.replace("[", r"\[").replace("]", r"\]")):
        lock_joints(Z1, locks)


def test_parse_locks():
    assert parse_locks("a, b=0.25,c=-1") == {"a": None, "b": 0.25, "c": -1.0}
    assert parse_locks(None) == {} and parse_locks("") == {}
    for bad, message in (("a,a", "given twice"), ("=1", "names no joint"), ("a=x", "number")):
        with pytest.raises(GrayboxError, match=message):
            parse_locks(bad)
    with pytest.raises(GrayboxError, match="finite"):
        parse_locks("a=nan")


def test_sysid_with_lock_reads_a_log_without_the_locked_joint(tmp_path):
    """The Z1's log holds its six arm joints, not the gripper: without --lock the missing
    column is named with the hint; with it, the run fits (LS: seconds) and the run folder
    rebuilds the model from its own copy of the locked URDF."""
    import contextlib
    import io

    from graybox import load
    from graybox.cli import main

    joints = [f"joint{i}" for i in range(1, 7)]
    rng = np.random.default_rng(0)
    t = np.arange(40) * 0.01
    columns = ["t", *(f"q:{j}" for j in joints), *(f"u:{j}" for j in joints)]
    q = 0.3 * np.sin(np.outer(t, rng.uniform(1, 3, 6))) + np.array([0, 1.0, -1.0, 0, 0, 0])
    u = rng.normal(0, 0.5, (40, 6))
    log = tmp_path / "z1.csv"
    np.savetxt(
        log, np.column_stack([t, q, u]), delimiter=",", header=",".join(columns), comments=""
    )
    argv = ["sysid", "--urdf", str(Z1), "--actuated", ",".join(joints), "--data", str(log)]
    argv += ["--models", "ls", "--velocity", "savgol", "--no-progress", "--no-plots"]
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        assert main([*argv, "--out", str(tmp_path / "a")]) == 2
    assert "missing columns: q:jointGripper (a joint the log does not hold" in err.getvalue()
    assert "--lock jointGripper)" in err.getvalue()
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
        assert main([*argv, "--lock", "jointGripper", "--out", str(tmp_path / "b")]) == 0
    model = load(tmp_path / "b", "ls")
    assert model.spec.urdf.startswith(str(tmp_path / "b"))
    report = json.loads((tmp_path / "b" / "report.json").read_text())  # a log's error bars
    assert report["models"]["ls"]["uncertainty_estimator"].startswith("Newey–West")
    # the run keeps the test transitions it split from --data: export checks against them
    out = io.StringIO()
    casadi_file = str(tmp_path / "ls.casadi")
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(out):
        assert main(["export", str(tmp_path / "b"), "--kind", "ls", "--casadi", casadi_file]) == 0
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
        fewer = [*argv, "--lock", "jointGripper", "--n-train", "20", "--out", str(tmp_path / "c")]
        assert main(fewer) == 0
    held_x = np.load(tmp_path / "b" / "data" / "heldout.npz")["x"]
    # --n-train draws from what the whole log's test set leaves: the same test set
    np.testing.assert_array_equal(np.load(tmp_path / "c" / "data" / "heldout.npz")["x"], held_x)
    held = held_x.shape[0]
    assert 6 <= held <= 10  # about 20 % of the 39 transitions, in whole windows
    assert f"on the run's {held} test samples" in out.getvalue()
