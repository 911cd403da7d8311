"""MuJoCo ground truth: same dynamics as Pinocchio on the same URDF, exact wall, labels."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from graybox.errors import FrameNotFound
from graybox.kinds import spec_robot
from graybox.sim import Simulator
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]
SYSTEMS = ["reacher", "cart_elastic_wall", "hopper", "half_cheetah"]


def spec_of(name: str):
    """Load models/<name>.toml."""
    return load_spec(REPO / "models" / f"{name}.toml")


@pytest.mark.parametrize("name", SYSTEMS)
def test_joint_order_matches_pinocchio(name):
    """MuJoCo's qpos/qvel joint order equals Pinocchio's for the same URDF (nq = nv)."""
    spec = spec_of(name)
    sim = Simulator(spec)
    model = pin.buildModelFromUrdf(spec.urdf)
    assert model.nq == model.nv == sim.nq == sim.nv
    assert tuple(model.names)[1:] == sim.joint_names


@pytest.mark.parametrize("name", SYSTEMS)
def test_mass_matrix_and_bias_match_pinocchio(name, rng):
    """With effects off, mj_fullM / qfrc_bias equal pin.crba / nonLinearEffects to 1e-8."""
    spec = spec_of(name)
    sim = Simulator(spec, effects=False)
    model = spec_robot(spec).model  # the URDF plus the drives' known armature
    data = model.createData()
    m, d = sim.model, sim.data
    full = np.zeros((m.nv, m.nv))
    for _ in range(5):
        q = rng.uniform(-1.0, 1.0, m.nq)
        v = rng.uniform(-3.0, 3.0, m.nv)
        sim.set_state(np.concatenate([q, v]))
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        np.testing.assert_allclose(full, mass, rtol=0, atol=1e-8)
        np.testing.assert_allclose(d.qfrc_bias, pin.nonLinearEffects(model, data, q, v), atol=1e-8)


def test_effects_change_the_model():
    """With effects on, armature enters the mass matrix and damping is set per joint."""
    spec = spec_of("half_cheetah")
    on, off = Simulator(spec).model, Simulator(spec, effects=False).model
    armature, damping = spec.effects.armature["bthigh"], spec.effects.damping["bthigh"]
    assert armature > 0 and damping > 0
    assert np.allclose(on.dof_armature[3:], armature) and np.allclose(off.dof_armature, 0.0)
    assert on.dof_damping[3] == damping and off.dof_damping[3] == 0.0


def _cart_white_box(x, xd, u, spec, mass, h, steps):
    """Semi-implicit Euler (MuJoCo's) of the paper's cart equation, x0 = 0."""
    w = spec.wall
    s = np.sin(np.deg2rad(30.0))
    for _ in range(steps):
        wall = w.stiffness * (0.0 - x) - w.damping * xd if x < 0.0 else 0.0
        xd = xd + h * (u + wall - mass * 9.81 * s) / mass
        x = x + h * xd
    return x, xd


@pytest.mark.parametrize("x0, v0, u", [(-0.02, -0.5, 1.0), (0.1, -1.0, -2.0), (-0.05, 1.5, 3.0)])
def test_cart_follows_the_white_box_wall_equation(x0, v0, u):
    """With effects off, one dt of the cart equals the paper's k/b wall equation (1e-10)."""
    spec = spec_of("cart_elastic_wall")
    sim = Simulator(spec, effects=False)
    model = pin.buildModelFromUrdf(spec.urdf)
    mass = pin.crba(model, model.createData(), np.zeros(1))[0, 0]
    sim.set_state(np.array([x0, v0]))
    x1 = sim.step(np.array([u]))
    expected = _cart_white_box(
        x0, v0, u, spec, mass, spec.simulation.timestep, spec.simulation.substeps
    )
    np.testing.assert_allclose(x1, expected, rtol=0, atol=1e-10)
    touched = x0 < 0.0 or expected[0] < 0.0
    assert sim.last_mode() == spec.mode_names.index("wall" if touched else "free")


def test_wall_force_is_k_pen_minus_b_v_and_one_sided():
    """The wall force is k*pen - b*vn while penetrating and zero outside."""
    spec = spec_of("cart_elastic_wall")
    sim = Simulator(spec)
    k, b = spec.wall.stiffness, spec.wall.damping
    sim.set_state(np.array([-0.03, -0.4]))
    assert sim.wall_force() == pytest.approx(k * 0.03 + b * 0.4, rel=1e-12)
    assert sim.contact_set() == {"cart_bottom"}
    sim.set_state(np.array([0.01, -0.4]))
    assert sim.wall_force() == 0.0 and sim.contact_set() == frozenset()


def test_hopper_contact_labels():
    """A level foot pressed 2 mm into the floor is heel_toe; lifted 5 cm it is free."""
    spec = spec_of("hopper")
    sim = Simulator(spec)
    x = np.zeros(sim.nx)
    sim.set_state(x)
    low = sim.frame_positions()[:, 2].min() - 0.005  # sphere radius
    x[1] = -low - 0.002
    sim.set_state(x)
    assert sim.contact_set() == {"heel", "toe"}
    sim.step(np.zeros(3))
    assert spec.mode_names[sim.last_mode()] == "heel_toe"
    x[1] = -low + 0.05
    sim.set_state(x)
    sim.step(np.zeros(3))
    assert spec.mode_names[sim.last_mode()] == "free"


def test_state_is_copied_not_aliased():
    """set_state copies its input and get_state returns a copy."""
    sim = Simulator(spec_of("reacher"))
    x = np.array([0.1, 0.2, 0.3, 0.4])
    sim.set_state(x)
    x[0] = 5.0
    got = sim.get_state()
    got[1] = 7.0
    np.testing.assert_array_equal(sim.get_state(), [0.1, 0.2, 0.3, 0.4])


def test_missing_contact_frame_lists_frames(tmp_path):
    """A URDF lacking a contact frame the spec names raises FrameNotFound listing frames."""
    urdf = (REPO / "urdf" / "hopper.urdf").read_text()
    start = urdf.index('  <link name="toe">')
    end = urdf.index("</joint>", urdf.index('<joint name="toe_fixed"')) + len("</joint>")
    (tmp_path / "hopper.urdf").write_text(urdf[:start] + urdf[end:])
    text = (REPO / "models" / "hopper.toml").read_text()
    (tmp_path / "hopper.toml").write_text(text.replace("../urdf/hopper.urdf", "hopper.urdf"))
    with pytest.raises(FrameNotFound) as err:
        Simulator(load_spec(tmp_path / "hopper.toml"))
    assert err.value.name == "toe" and "heel" in str(err.value) and "foot" in str(err.value)
