"""Robot loading, frames, modes and bad input."""

from __future__ import annotations

import pytest
from conftest import load_robot

from graybox.errors import FrameNotFound, GrayboxError, URDFError
from graybox.robot import Contact, Robot
from graybox.symbolic.modes import check_mode, enumerate_modes


@pytest.mark.parametrize(
    ("name", "nq", "nv"),
    [
        ("double_pendulum", 2, 2),
        ("ur5", 6, 6),
        ("panda", 9, 9),
        ("solo12", 19, 18),
        ("go1", 19, 18),
    ],
)
def test_example_robot_data_names_load(name, nq, nv):
    """Each example-robot-data name loads with its natural root joint (the name, not the
    bundled urdf/solo12.urdf, which is a file and loads fixed unless told)."""
    robot = load_robot(name)
    assert (robot.nq, robot.nv) == (nq, nv)


def test_free_flyer_on_a_file(tmp_path):
    """root_joint="free_flyer" adds a 7/6-dimensional root to a URDF file."""
    from graybox.robot.sources import resolve

    path, _ = resolve("double_pendulum")
    robot = Robot.from_urdf(path, root_joint="free_flyer")
    assert (robot.nq, robot.nv) == (9, 8)


def test_missing_urdf_names_the_file():
    """A URDF that does not exist raises URDFError naming the file."""
    with pytest.raises(URDFError, match="no_such_robot.urdf"):
        Robot.from_urdf("no_such_robot.urdf")


def test_unparsable_urdf_names_file_and_parser_message(tmp_path):
    """A URDF that does not parse raises URDFError with the file and the parser's message."""
    bad = tmp_path / "broken.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(URDFError, match="broken.urdf"):
        Robot.from_urdf(bad)


def test_unknown_frame_lists_frames():
    """An unknown frame raises FrameNotFound listing the frames that exist."""
    robot = load_robot("hopper")
    with pytest.raises(FrameNotFound, match="toe") as info:
        robot.frame_id("tiptoe")
    assert "heel" in info.value.available


def test_duplicated_frame_in_mode_is_an_error():
    """A mode that lists a frame twice is refused."""
    with pytest.raises(GrayboxError, match="twice"):
        check_mode(("toe", "toe"), ["toe", "heel"])


def test_enumerate_modes_in_paper_order():
    """All subsets by size, then the free mode: the paper's Hopper mode order."""
    assert enumerate_modes(["toe", "heel"]) == [("toe",), ("heel",), ("toe", "heel"), ()]


def test_planar_contact_rows_are_in_plane():
    """A planar robot's point contacts constrain x and z; a spatial robot's all three rows."""
    assert load_robot("hopper").contact_rows(["toe"]) == (0, 2)
    assert load_robot("solo12").contact_rows(["FL_FOOT"]) == (0, 1, 2)


def test_step_rejects_bad_actuation():
    """Unknown actuated joints and non-positive dt are refused with clear errors."""
    robot = load_robot("hopper")
    with pytest.raises(GrayboxError, match="unknown actuated joint"):
        robot.step(0.01, ["elbow"])
    with pytest.raises(GrayboxError, match="dt"):
        robot.step(0.0, ["thigh_joint"])


@pytest.mark.parametrize("old", [("toe",), ["toe"], "toe"])
def test_step_refuses_frames_for_contact(old):
    """A step's contact is a Contact; the old form (frames as contact=) is refused in a line."""
    robot = load_robot("hopper")
    for build in (
        lambda: robot.step(0.01, ["thigh_joint"], contact=old),
        lambda: robot.forward_dynamics(contact=old),
    ):
        with pytest.raises(GrayboxError, match=r"pass Contact\(frames=\.\.\.\)") as info:
            build()
        assert "\n" not in str(info.value)


def test_contact_copies_and_refuses_a_string():
    """Contact holds tuples (copies of its inputs); frames="toe" is refused."""
    frames, rows = ["toe"], [0, 2]
    contact = Contact(frames=frames, rows=rows)
    frames.append("heel"), rows.append(1)
    assert contact.frames == ("toe",) and contact.rows == (0, 2) and contact.compliant == ()
    with pytest.raises(GrayboxError, match="not a string"):
        Contact(frames="toe")


def test_any_example_robot_data_urdf_is_a_robot_name():
    """Beyond the curated names (their natural root joints known), the stem of any of
    example-robot-data's URDF files names it, on a fixed base; an ambiguous stem does not."""
    from graybox.errors import URDFError
    from graybox.robot.sources import example_robot_data_dir, resolve

    path, root = resolve("z1")
    assert path == example_robot_data_dir() / "z1_description" / "urdf" / "z1.urdf"
    assert root is None
    assert Robot.from_urdf("xarm7").model.nv == 7
    with pytest.raises(URDFError, match="an example-robot-data URDF file such as z1"):
        resolve("anymal")  # anymal_b's and anymal_c's
