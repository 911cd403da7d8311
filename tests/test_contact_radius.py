"""Contact radii from a URDF's geometry (graybox.robot.contact_radius), learned and set by hand."""

from __future__ import annotations

import casadi as cs
import numpy as np
import pytest
import trimesh

from graybox.cli import main
from graybox.errors import GrayboxError
from graybox.kinds.physics import contact_radii, radius_entry
from graybox.kinds.white_box import mode_steps, spec_parameters, spec_robot
from graybox.robot.contact_radius import RadiusSource, estimate_radii, support_radius
from graybox.spec.from_urdf import parse_contact_radius, spec_from_urdf

BALL = 0.03  # [m] the foot's radius

URDF = """<?xml version="1.0"?>
<robot name="ball_foot">
  <link name="base"/>
  <link name="cart">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="slider_x" type="prismatic">
    <parent link="base"/><child link="cart"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="100" velocity="100"/>
  </joint>
  <link name="foot">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><mesh filename="{mesh}"/></geometry></collision>
  </link>
  <joint name="slider" type="prismatic">
    <parent link="cart"/><child link="foot"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="100" velocity="100"/>
  </joint>
  <link name="sole"/>
  <joint name="sole_fixed" type="fixed">
    <parent link="foot"/><child link="sole"/><origin xyz="0 0 -{ball}"/>
  </joint>
  <link name="bare"/>
  <joint name="bare_fixed" type="fixed">
    <parent link="base"/><child link="bare"/><origin xyz="0.5 0 0"/>
  </joint>
</robot>
"""


@pytest.fixture
def urdf(tmp_path):
    """Two prismatic sliders (x, then z) whose foot is an icosphere mesh of radius BALL; frames at
    its centre ("foot"), at its bottom ("sole") and on a link without geometry ("bare")."""
    trimesh.creation.icosphere(subdivisions=3, radius=BALL).export(tmp_path / "ball.stl")
    path = tmp_path / "ball_foot.urdf"
    path.write_text(URDF.format(mesh="ball.stl", ball=BALL))
    return path


def test_mesh_fit_gives_the_ball_radius_at_its_centre(urdf):
    """A frame at the centre of a ball mesh gets the ball's radius within 5 %."""
    (est,) = estimate_radii(urdf, ["foot"], {})
    assert est.source is RadiusSource.MESH_FIT
    assert est.radius == pytest.approx(BALL, rel=0.05)


def test_mesh_fit_gives_zero_at_the_ball_bottom(urdf):
    """A frame at the bottom of the ball (on its surface) gets a radius near 0 (< 5 % of it)."""
    (est,) = estimate_radii(urdf, ["sole"], {})
    assert est.source is RadiusSource.MESH_FIT
    assert est.radius < 0.05 * BALL


def test_no_geometry_takes_the_default_with_a_warning(urdf, caplog):
    """A frame whose rigid body has no geometry gets the documented default and a warning."""
    from graybox.robot.contact_radius import DEFAULT_RADIUS

    (est,) = estimate_radii(urdf, ["bare"], {})
    assert (est.radius, est.source) == (DEFAULT_RADIUS, RadiusSource.DEFAULT)
    assert any("bare" in r.getMessage() and r.levelname == "WARNING" for r in caplog.records)


def test_user_radius_and_collision_sphere_win(urdf):
    """The user's radius overrides the mesh; a bundled URDF's collision sphere is kept."""
    (est,) = estimate_radii(urdf, ["foot"], {"foot": 0.07})
    assert (est.radius, est.source) == (0.07, RadiusSource.USER)
    hopper = estimate_radii("urdf/hopper.urdf", ["toe"], {})[0]
    assert (hopper.radius, hopper.source) == (0.005, RadiusSource.COLLISION_SPHERE)


def test_support_radius_is_the_lowest_point_in_the_cone():
    """The support height is the deepest point below the frame inside the cone; none: None."""
    pts = np.array([[0.0, 0.0, -0.02], [0.001, 0.0, -0.03], [0.5, 0.0, -0.4], [0, 0, 0.1]])
    assert support_radius(pts) == pytest.approx(0.03)
    assert support_radius(pts[2:]) is None


def _spec(urdf, radius=None):
    return spec_from_urdf(urdf, ["foot"], ["slider_x", "slider"], 0.01, contact_radius=radius)


def test_urdf_spec_learns_the_estimated_radius(urdf):
    """A --urdf robot's radius is a trainable entry starting at its estimate (or the user's)."""
    spec = _spec(urdf)
    params = spec_parameters(spec, spec_robot(spec))
    start = params.nominal[params.index(radius_entry("foot"))]
    assert start == pytest.approx(contact_radii(spec)[0])
    assert start == pytest.approx(BALL, rel=0.05)
    given = _spec(urdf, "0.02")
    params = spec_parameters(given, spec_robot(given))
    assert params.nominal[params.index(radius_entry("foot"))] == 0.02


def test_radius_gradient_in_contact_is_finite_and_matches_finite_differences(urdf):
    """In contact, d x_next / d log(radius) is finite, nonzero and equals central differences."""
    spec = _spec(urdf, "0.03")
    robot = spec_robot(spec)
    params = spec_parameters(spec, robot)
    (step,) = mode_steps(spec, robot, params)
    x = np.array([0.0, 0.025, 0.2, -0.1])  # the centre 5 mm below its radius: in contact
    u = np.zeros(2)
    theta = params.theta_nominal
    i = params.index(radius_entry("foot"))
    th = cs.SX.sym("th", params.size)
    jac = cs.Function("j", [th], [cs.jacobian(step(x, u, th), th)])(theta).full()[:, i]
    h = 1e-6
    e = np.zeros(params.size)
    e[i] = h
    fd = (step(x, u, theta + e).full() - step(x, u, theta - e).full()).ravel() / (2 * h)
    assert np.all(np.isfinite(jac)) and abs(jac[3]) > 1e-3
    np.testing.assert_allclose(jac, fd, rtol=1e-4, atol=1e-8)


@pytest.mark.parametrize(
    ("text", "named"),
    [("-0.01", "-0.01"), ("foot=0", "foot=0"), ("toe=0.01", "toe"), ("abc", "abc")],
)
def test_parse_contact_radius_rejects_bad_values(text, named):
    """--contact-radius refuses radii <= 0, non-numbers and unknown frames, naming them."""
    with pytest.raises(GrayboxError, match="--contact-radius") as info:
        parse_contact_radius(text, ["foot"])
    assert named in str(info.value)


def test_cli_contact_radius_bad_values_exit_2(urdf, tmp_path, capsys):
    """graybox sysid --contact-radius with a negative radius or an unknown frame exits 2."""
    data = tmp_path / "d.npz"
    np.savez(data, x=np.zeros((2, 2)), u=np.zeros((2, 1)), x_next=np.zeros((2, 2)))
    base = ["sysid", "--urdf", str(urdf), "--contacts", "foot", "--actuated", "slider_x,slider"]
    base += ["--data", str(data), "--dt", "0.01", "--out", str(tmp_path / "run")]
    for bad, named in (("-1", "-1"), ("heel=0.01", "heel")):
        assert main([*base, "--contact-radius", bad]) == 2
        err = capsys.readouterr().err
        assert "--contact-radius" in err and named in err
    spec_file = ["sysid", "cart_elastic_wall", "--contact-radius", "0.01", "--out", base[-1]]
    assert main(spec_file) == 2
    assert "--contact-radius is for --urdf" in capsys.readouterr().err


def _contact_table(radius):
    from graybox.spec.toml_table import Table
    from graybox.spec.whitebox_loader import parse_whitebox

    return parse_whitebox(Table("s.toml", {"contact": {"radius": radius}}, "whitebox"), ("j",))


def test_spec_radius_table_can_be_learned():
    """[whitebox.contact] radius: a frame table is known; { value, learn = true } is learned."""
    known = _contact_table({"foot": 0.02})
    assert (dict(known.contact_radius), known.contact_radius_learn) == ({"foot": 0.02}, False)
    learned = _contact_table({"value": 0.01, "learn": True})
    assert (dict(learned.contact_radius), learned.contact_radius_learn) == ({"": 0.01}, True)
    estimated = _contact_table({"learn": True})
    assert (dict(estimated.contact_radius), estimated.contact_radius_learn) == ({}, True)


def test_spec_radius_errors_name_the_key():
    """A learned radius starting at 0 and an unknown key fail naming whitebox.contact.radius."""
    from graybox.errors import SpecError

    with pytest.raises(SpecError, match=r"whitebox\.contact\.radius\.value"):
        _contact_table({"value": 0.0, "learn": True})
    with pytest.raises(SpecError, match=r"whitebox\.contact\.radius\.lern"):
        _contact_table({"value": 0.01, "lern": True})


def test_radius_table_with_an_unknown_frame_is_refused(urdf):
    """A radius for a frame that is not a contact frame is a SpecError naming the frame."""
    import dataclasses
    from types import MappingProxyType

    from graybox.errors import SpecError

    spec = _spec(urdf)
    wb = dataclasses.replace(spec.whitebox, contact_radius=MappingProxyType({"heel": 0.01}))
    with pytest.raises(SpecError, match="'heel' is not a contact frame"):
        contact_radii(dataclasses.replace(spec, whitebox=wb))


def test_estimated_radii_are_learned_and_spheres_kept_known(urdf):
    """A mesh-fitted radius is learned (from >= 1 mm) even without learn; a given one only with."""
    import dataclasses
    from types import MappingProxyType

    from graybox.kinds.physics import MIN_LEARNED_RADIUS, learned_radii

    spec = spec_from_urdf(urdf, ["foot", "sole"], ["slider_x", "slider"], 0.01, modes="free")
    known = dataclasses.replace(
        spec.whitebox, contact_radius_learn=False, contact_radius=MappingProxyType({"sole": 0.004})
    )
    radii = learned_radii(dataclasses.replace(spec, whitebox=known))
    assert list(radii) == ["foot"] and radii["foot"] == pytest.approx(BALL, rel=0.05)
    learn = dataclasses.replace(known, contact_radius_learn=True)
    assert learned_radii(dataclasses.replace(spec, whitebox=learn))["sole"] == 0.004
    free = dataclasses.replace(spec.whitebox, contact_radius=MappingProxyType({}))
    assert learned_radii(dataclasses.replace(spec, whitebox=free))["sole"] == MIN_LEARNED_RADIUS


def test_missing_mesh_file_falls_back_to_the_default(tmp_path, caplog):
    """A URDF whose mesh file is missing (a run folder's copy) gets the default and warnings."""
    from graybox.robot.contact_radius import DEFAULT_RADIUS

    path = tmp_path / "no_mesh.urdf"
    path.write_text(URDF.format(mesh="missing.stl", ball=BALL))
    (est,) = estimate_radii(path, ["foot"], {})
    assert (est.radius, est.source) == (DEFAULT_RADIUS, RadiusSource.DEFAULT)
    assert any("missing.stl" in r.getMessage() for r in caplog.records)


def test_saved_recipe_rebuilds_the_learned_radii_without_the_meshes(urdf, tmp_path_factory, caplog):
    """A run's recipe carries the radii's starts: the URDF copied beside the run (no mesh
    beside it) rebuilds the same learned frames from the same starts, without warnings."""
    import shutil

    from graybox.kinds.physics import learned_radii
    from graybox.sysid.load import recipe, spec_of

    spec = spec_from_urdf(urdf, ["foot", "sole", "bare"], ["slider_x", "slider"], 0.01)
    saved = recipe(spec)
    copy = tmp_path_factory.mktemp("run") / "ball_foot.urdf"
    shutil.copy(urdf, copy)
    caplog.clear()
    rebuilt = spec_of({**saved, "urdf": str(copy)})
    assert learned_radii(rebuilt) == learned_radii(spec)
    assert learned_radii(spec)["foot"] == pytest.approx(BALL, rel=0.05)
    assert rebuilt.hash == spec.hash
    assert not [r for r in caplog.records if r.levelname == "WARNING"]
    older = {k: v for k, v in saved.items() if k != "contact_radius"}  # a recipe of before
    assert learned_radii(spec_of({**older, "urdf": str(copy)}))["foot"] != pytest.approx(BALL)


def test_a_loaded_urdf_run_takes_its_radius_from_theta_without_reading_meshes(
    urdf, tmp_path, caplog
):
    """graybox.load of a --urdf run: the learned radius comes from the saved theta, and the
    URDF's meshes are not read again (a run folder's copy often cannot open them, and go1's
    load printed a warning per foot)."""
    import json

    from graybox.sysid.load import load

    out, data = tmp_path / "run", tmp_path / "log.npz"
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.05, 0.05, size=(32, 4))  # the foot about the floor, in contact or not
    np.savez(data, x=x, u=rng.normal(size=(32, 2)), x_next=x + 0.01 * rng.normal(size=(32, 4)))
    argv = ["sysid", "--urdf", str(urdf), "--contacts", "foot", "--actuated", "slider_x,slider"]
    argv += ["--dt", "0.01", "--data", str(data), "--epochs", "2"]
    argv += ["--models", "mwb", "--contact-radius", "0.02", "--no-plots", "--no-progress"]
    argv += ["--backend", "torch"]  # no C compile
    assert main([*argv, "--out", str(out)]) == 0
    report = json.loads((out / "report.json").read_text())
    learned = report["models"]["mwb"]["parameters"][radius_entry("foot")]["identified"]
    assert learned != pytest.approx(0.02, abs=1e-9)  # it moved
    (tmp_path / "ball.stl").unlink()  # the mesh is gone: an estimate would warn
    caplog.clear()
    model = load(out, "mwb", backend="torch").module
    wb = next(iter(model.white_boxes().values()))
    radius = float(wb.physical()[list(wb.params.names).index(radius_entry("foot"))])
    assert radius == pytest.approx(learned, rel=1e-12)
    assert not [r for r in caplog.records if "radius" in r.getMessage()]
