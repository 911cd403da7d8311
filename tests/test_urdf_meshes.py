"""Collision meshes that MuJoCo cannot open as written: package:// URIs resolved, the rest
dropped where the caller says they are decoration (identified.xml)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from graybox.robot.sources import example_robot_data_dir
from graybox.robot.urdf_meshes import find_mesh, resolve_meshes

TETRAHEDRON = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"

URDF = """<robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="5" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial>
      <mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual><geometry><mesh filename="package://mypkg/meshes/arm.dae"/></geometry></visual>
    <collision><geometry><mesh filename="{collision}"/></geometry></collision>
    <collision><geometry><mesh filename="package://mypkg/meshes/missing.stl"/></geometry></collision>
  </link>
</robot>
"""


def _package(tmp_path: Path) -> Path:
    """A ROS-like package tree: src/mypkg/urdf/r.urdf and src/mypkg/meshes/arm.obj."""
    src = tmp_path / "src"
    (src / "mypkg" / "meshes").mkdir(parents=True)
    (src / "mypkg" / "urdf").mkdir()
    (src / "mypkg" / "meshes" / "arm.obj").write_text(TETRAHEDRON)
    urdf = src / "mypkg" / "urdf" / "r.urdf"
    urdf.write_text(URDF.format(collision="package://mypkg/meshes/arm.obj"))
    return urdf


def test_a_package_uri_names_the_file_in_the_package_above_the_urdf(tmp_path):
    urdf = _package(tmp_path)
    stl = (tmp_path / "src" / "mypkg" / "meshes" / "arm.obj").resolve()
    roots = [urdf.parent]
    assert find_mesh("package://mypkg/meshes/arm.obj", roots) == stl
    assert find_mesh("package://other/robots/mypkg/meshes/arm.obj", roots) == stl  # a suffix
    assert find_mesh("../meshes/arm.obj", roots) == stl
    assert find_mesh(str(stl), roots) == stl
    assert find_mesh("package://mypkg/meshes/missing.stl", roots) is None
    assert find_mesh("package://x/arm.obj", roots) is None  # a bare file name is not enough
    assert find_mesh("https://example.com/arm.obj", roots) is None


def test_resolved_meshes_load_in_mujoco_and_unreadable_ones_are_dropped_only_when_asked(
    tmp_path,
):
    urdf = _package(tmp_path)
    kept = resolve_meshes(urdf)
    assert kept.needed and kept.unresolved == ("package://mypkg/meshes/missing.stl",)
    assert kept.dropped == ()
    dropped = resolve_meshes(urdf, drop=True)
    assert dropped.dropped == ("package://mypkg/meshes/missing.stl",)
    model = mujoco.MjSpec.from_string(dropped.text).compile()
    assert model.nmesh == 1 and model.ngeom == 1  # the visual is MuJoCo's to discard
    np.testing.assert_allclose(model.body_mass[1], 1.5)
    # a copy away from the meshes finds them above the original it names
    away = tmp_path / "run" / "identified.urdf"
    away.parent.mkdir()
    away.write_text(urdf.read_text())
    assert resolve_meshes(away, drop=True).dropped == (
        "package://mypkg/meshes/arm.obj",
        "package://mypkg/meshes/missing.stl",
    )
    found = resolve_meshes(away, [urdf], drop=True)
    assert found.dropped == ("package://mypkg/meshes/missing.stl",)
    assert mujoco.MjSpec.from_string(found.text).compile().nmesh == 1


def test_a_urdf_mujoco_opens_as_written_needs_nothing(tmp_path):
    urdf = _package(tmp_path)
    urdf.write_text(
        URDF.format(collision="../meshes/arm.obj").replace(
            '<collision><geometry><mesh filename="package://mypkg/meshes/missing.stl"/></geometry>'
            "</collision>",
            "",
        )
    )
    assert not resolve_meshes(urdf, drop=True).needed
    assert mujoco.MjSpec.from_file(str(urdf)).compile().nmesh == 1


def test_identified_mjcf_of_an_example_robot_data_arm_with_package_meshes_loads(tmp_path):
    """example-robot-data's z1 names its meshes package://example-robot-data/...: the
    identified MJCF of a URDF copied into a run folder finds them, and MuJoCo's masses are
    Pinocchio's (the oracle: the same URDF through pin)."""
    from graybox.spec.from_urdf import spec_from_urdf
    from graybox.sysid.identified_mjcf import identified_mjcf

    source = example_robot_data_dir() / "z1_description" / "urdf" / "z1.urdf"
    copy = tmp_path / "identified.urdf"
    copy.write_text(source.read_text())
    joints = [f"joint{i}" for i in range(1, 7)]
    spec = spec_from_urdf(str(source), [], actuated=joints, dt=0.01)
    dropped: list[str] = []
    model = mujoco.MjModel.from_xml_string(identified_mjcf(spec, copy, {}, dropped))
    assert dropped == [] and model.nmesh >= 1 and model.nu == 6
    pin_model = pin.buildModelFromUrdf(str(source))
    assert np.isclose(model.body_mass.sum(), sum(i.mass for i in pin_model.inertias), rtol=1e-5)
