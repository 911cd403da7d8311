"""The white box's physics (graybox.symbolic.physics) against oracles: hand formulas, Pinocchio,
MuJoCo, finite differences; and the spec's [whitebox] table's bad input."""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import torch

from graybox.data import collect
from graybox.errors import SpecError
from graybox.kinds import assemble
from graybox.kinds.physics import true_values
from graybox.robot import Robot
from graybox.spec import load_spec, with_whitebox
from graybox.symbolic.physics import IMPEDANCE, JointLimit, Physics
from graybox.torchop import to_torch

REPO = Path(__file__).resolve().parents[1]


@cache
def spec_of(name: str):
    return load_spec(REPO / "models" / f"{name}.toml")


def true_theta(white, spec) -> torch.Tensor:
    """theta with the simulator's true drive terms (the rest at their nominal values)."""
    truth = true_values(spec, white.params.names, white.params.nominal)
    values = [max(truth.get(n, v), 1e-12) for n, v in zip(white.params.names, white.params.nominal)]
    return torch.as_tensor(white.params.to_theta(values))


def test_armature_is_on_the_mass_matrix_diagonal():
    """The extension's M and ABA with armature in p equal Pinocchio's with model.armature."""
    robot = Robot.from_urdf(REPO / "urdf" / "reacher.urdf")
    params = robot.parameters(masses=False, drives={"armature": {"joint0": 0.3, "joint1": 0.05}})
    model = robot.model
    model.armature[:] = [0.3, 0.05]
    fn = robot.rigid_body([])
    import casadi as cs

    p = cs.evalf(params.full_vector(cs.DM(params.theta_nominal), []))
    q, v, tau = np.array([0.4, -1.0]), np.array([0.5, 2.0]), np.array([0.01, -0.02])
    out = dict(zip(fn.name_out(), fn(q, v, tau, p)))
    data = model.createData()
    m_ref = pin.crba(model, data, q)
    np.testing.assert_allclose(
        np.array(out["M"]), np.triu(m_ref) + np.triu(m_ref, 1).T, rtol=1e-12, atol=1e-14
    )
    np.testing.assert_allclose(
        np.array(out["ddq_chol"]).ravel(), pin.aba(model, data, q, v, tau), rtol=1e-10, atol=1e-12
    )


def test_white_box_with_the_true_drives_is_near_mujoco():
    """On the Reacher (no friction loss), graybox's white box with the simulator's armature and
    damping predicts MuJoCo's step far better than the paper's explicit Euler step."""
    spec = spec_of("reacher")
    effects = dataclasses.replace(
        spec.effects, frictionloss=dict.fromkeys(spec.actuated_joints, 0.0)
    )
    spec = dataclasses.replace(spec, effects=effects)
    data = collect(spec, 128, seed=0)
    x, u, x_next = (torch.tensor(a) for a in (data.x, data.u, data.x_next))
    errors = {}
    for variant in ("spec", "paper"):
        s = with_whitebox(spec, variant)
        white = assemble(s, "c", 0, initial_error=0.0).white
        pred = white.ops[0](x, u, true_theta(white, s))[:, :4]
        errors[variant] = float((pred - x_next).pow(2).mean().sqrt())
    hold = float((x - x_next).pow(2).mean().sqrt())
    assert errors["spec"] < 0.01 * hold and errors["spec"] < 0.1 * errors["paper"], errors


def test_a_joint_past_its_limit_is_pushed_back_at_the_soft_constraints_rate():
    """At rest past a limit by r with no input, the joint's acceleration is d k r (the soft
    constraint's share d of its reference k r), whatever the joint's inertia."""
    robot = Robot.from_urdf(REPO / "urdf" / "reacher.urdf")
    model = robot.model
    jm = model.joints[model.getJointId("joint1")]
    for k in (1000.0, 4000.0):
        limit = JointLimit("joint1", jm.idx_q, jm.idx_v, -1.0, 1.0)
        physics = Physics(limits=(limit,), limit_stiffness=k, limit_damping=50.0)
        step = robot.step(1e-3, robot.joint_names, physics=physics)
        op = to_torch(step, "c")
        r = 0.01
        x = torch.tensor([[0.3, 1.0 + r, 0.0, 0.0]], dtype=torch.float64)
        out = op(x, torch.zeros(1, 2, dtype=torch.float64), torch.zeros(0, dtype=torch.float64))
        ddq = (out[0, 2:] - x[0, 2:]) / 1e-3
        assert float(ddq[1]) == pytest.approx(-IMPEDANCE * k * r, rel=1e-6)


@pytest.fixture(scope="module")
def hopper():
    """The Hopper's compliant white box at the URDF's values and 256 uniform samples."""
    spec = spec_of("hopper")
    data = collect(spec, 256, seed=4)
    return spec, assemble(spec, "c", 0, initial_error=0.0), data


def test_the_white_box_predicts_mujocos_contact_labels(hopper):
    """The contact forces the compliant white box reports (F > 1 N per frame) give MuJoCo's
    contact-mode label for >= 90 % of uniform Hopper samples, at the URDF's values."""
    spec, assembly, data = hopper
    out = assembly.white.ops[0](
        torch.tensor(data.x), torch.tensor(data.u), torch.as_tensor(assembly.params.theta_nominal)
    )
    forces = out[:, 12:].numpy()
    pred = [
        spec.mode_index({f for f, c in zip(spec.contact_frames, row) if c > 1.0}) for row in forces
    ]
    accuracy = float(np.mean(np.array(pred) == data.mode))
    assert accuracy >= 0.9, accuracy


def test_contact_free_states_get_no_contact_force(hopper):
    """States with every frame well above the ground, falling slowly, report zero forces and
    follow the contact-free step."""
    spec, assembly, data = hopper
    x = torch.tensor(data.x[data.mode == spec.mode_names.index("free")][:16])
    x[:, 1] += 0.5  # lift the base: every frame far above the ground
    x[:, 7] = 0.0  # no vertical base speed
    u = torch.zeros(len(x), 3, dtype=torch.float64)
    out = assembly.white.ops[0](x, u, torch.as_tensor(assembly.params.theta_nominal))
    assert torch.all(out[:, 12:] == 0)


def test_compliant_step_gradients_match_finite_differences(hopper):
    """torch.autograd.gradcheck of the compliant step (drives, limits, contact, 5 substeps)
    with respect to x, u and theta, on the torch backend, at contact states."""
    spec, assembly, data = hopper
    op = to_torch(assembly.white.steps[0], "torch")
    idx = np.flatnonzero(data.mode == spec.mode_names.index("toe"))[:2]
    x = torch.tensor(data.x[idx], requires_grad=True)
    u = torch.tensor(data.u[idx], requires_grad=True)
    theta = torch.as_tensor(assembly.params.theta_nominal).clone().requires_grad_(True)
    assert torch.autograd.gradcheck(
        lambda a, b, c: op(a, b, c)[:, :12], (x, u, theta), eps=1e-7, atol=1e-4, rtol=1e-3
    )


def test_contact_gate_weights_are_products_of_frame_probabilities():
    """h_m = prod_{c in m} p_c prod_{c not in m} (1 - p_c), normalized over the modes."""
    from graybox.nn.contact_gate import ContactGate

    class Fixed(torch.nn.Module):
        n_out = 2

        def forward(self, x, u):
            return torch.tensor([[0.9, 0.1], [0.0, 1.0]], dtype=torch.float64)

    modes = [[0], [1], [0, 1], []]
    gate = ContactGate(3, modes, Fixed())
    h = gate(torch.zeros(2, 2, dtype=torch.float64), torch.zeros(2, 1, dtype=torch.float64))
    f = Fixed()(None, None)
    p = torch.sigmoid(gate.weight * f + gate.bias)
    expected = torch.stack(
        [
            p[:, 0] * (1 - p[:, 1]),
            (1 - p[:, 0]) * p[:, 1],
            p[:, 0] * p[:, 1],
            (1 - p[:, 0]) * (1 - p[:, 1]),
        ],
        1,
    )
    torch.testing.assert_close(h, expected / expected.sum(1, keepdim=True))


@pytest.mark.parametrize(
    "old, new, key",
    [
        ('contact_model = "compliant"', 'contact_model = "rigid"', "whitebox.contact_model"),
        ('integrator = "semi_implicit"', 'integrator = "rk4"', "whitebox.integrator"),
        (
            "substeps = 5                   #",
            "substeps = 0                   #",
            "whitebox.substeps",
        ),
        (
            "damping = { prior = [0.0, 1.0] }",
            "damping = { prior = [-1.0, 1.0] }",
            "whitebox.drives.damping.prior",
        ),
        ("damping = { prior = [0.0, 1.0] }", "damping = -0.5", "whitebox.drives.damping"),
        (
            'integrator = "semi_implicit"',
            'integrator = "semi_implicit"\nconstraint_solver = "jacobi"',
            "whitebox.constraint_solver",
        ),
    ],
)
def test_bad_whitebox_fields_name_the_key(tmp_path, old, new, key):
    """An unknown contact model or integrator, substeps < 1 and a negative prior or value
    raise SpecError naming the dotted key, with the valid values."""
    text = (REPO / "models" / "hopper.toml").read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    assert old in text
    path = tmp_path / "hopper.toml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(SpecError) as err:
        load_spec(path)
    assert err.value.key == key


def test_a_limit_override_on_a_missing_joint_names_it(tmp_path):
    """[whitebox.limits] ranges of a joint the URDF lacks is an error naming the joint and
    the joints that exist."""
    text = (REPO / "models" / "hopper.toml").read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    old = "[whitebox.limits]\n"
    path = tmp_path / "hopper.toml"
    path.write_text(text.replace(old, old + "ranges = { knee = [0.0, 1.0] }\n", 1))
    with pytest.raises(SpecError, match="whitebox.limits.ranges.knee.*thigh_joint"):
        assemble(load_spec(path)).white  # noqa: B018 (building it raises)


def test_a_looped_step_equals_the_unrolled_one_on_both_backends():
    """Above its unroll limit the substeps become an MX loop over one substep function
    (small C for many contact frames); it must be the same step, with the same gradients,
    on the c and torch backends (the independent rows' Hopper: small enough to unroll)."""
    from graybox.kinds.white_box import mode_steps, spec_parameters, spec_robot

    spec = spec_of("hopper")
    spec = dataclasses.replace(
        spec, whitebox=dataclasses.replace(spec.whitebox, constraint_solver="independent")
    )
    robot = spec_robot(spec)
    params = spec_parameters(spec, robot)
    (unrolled,) = mode_steps(spec, robot, params)
    (looped,) = mode_steps(spec, robot, params, unroll_limit=0)
    assert unrolled.is_a("SXFunction") and not looped.is_a("SXFunction")
    rng = np.random.default_rng(0)
    x = rng.normal(0, 0.3, (16, 12))
    x[:, 1] += 1.2
    u, th = rng.uniform(-1, 1, (16, 3)), np.tile(params.theta_nominal, (16, 1))
    ins = [torch.tensor(v, requires_grad=True) for v in (x, u, th)]
    ref = to_torch(unrolled, "c")(*ins)
    grads = torch.autograd.grad(ref.sum(), ins)
    for backend in ("c", "torch"):
        out = to_torch(looped, backend)(*ins)
        assert torch.allclose(out, ref, atol=1e-10, rtol=0)
        for g, r in zip(torch.autograd.grad(out.sum(), ins), grads):
            assert torch.allclose(g, r, atol=1e-8, rtol=1e-8)
    small = [torch.tensor(v[:2], requires_grad=True) for v in (x, u, th)]
    assert torch.autograd.gradcheck(to_torch(looped, "c"), small, atol=1e-6)


def test_implicit_damping_is_mujocos_euler_correction():
    """implicit_damping gives (M + h D)^-1 M a for the drives' damping D, as MuJoCo's Euler
    integrator with eulerdamp: checked against numpy on a random SPD M."""
    import casadi as cs

    from graybox.symbolic.physics import Drive, implicit_damping

    rng = np.random.default_rng(0)
    a = rng.normal(size=(4, 4))
    mass = a @ a.T + 4 * np.eye(4)
    ddq = rng.normal(size=(4, 1))
    drives = (Drive("j1", 1, 1, damping=2.0), Drive("j3", 3, 3, damping=0.5))
    h = 0.002
    got = cs.evalf(implicit_damping(drives, cs.SX(mass), cs.SX(ddq), h, float))
    d = np.diag([0.0, 2.0, 0.0, 0.5])
    assert np.allclose(np.array(got), np.linalg.solve(mass + h * d, mass @ ddq), atol=1e-12)


def test_graybox_white_box_damps_implicitly_and_the_paper_s_does_not():
    """graybox's variant integrates drive damping as MuJoCo's Euler does; the paper's, and a
    spec that turns it off, explicitly."""
    from graybox.spec.whitebox_schema import WhiteBoxSpec

    assert WhiteBoxSpec.of("graybox").implicit_damping
    assert not WhiteBoxSpec.paper().implicit_damping
    assert not WhiteBoxSpec.of("graybox", implicit_damping=False).implicit_damping


@pytest.mark.parametrize("speed", [1.0, 0.01, 0.0])
def test_ur5_white_box_steps_as_the_mujoco_truth_with_friction_loss(speed):
    """At the true parameters (damping, armature, friction loss), graybox's white box of the
    UR5 steps as the MuJoCo simulator at sliding and at resting joints: friction rows solved
    together with MuJoCo's regularizer, damping implicit as MuJoCo's Euler."""
    from graybox.kinds.physics import true_values
    from graybox.kinds.white_box import spec_steps
    from graybox.sim import Simulator

    spec = spec_of("ur5")
    _, params, (step,) = spec_steps(spec)
    truth = true_values(spec, list(params.names), list(params.nominal))
    theta = params.to_theta(
        [
            truth[n] if truth.get(n) is not None else params.nominal[i]
            for i, n in enumerate(params.names)
        ]
    )
    sim = Simulator(spec)
    rng = np.random.default_rng(0)
    limit = np.array([a.limit for a in spec.actuators])
    for _ in range(20):
        x = np.concatenate([rng.uniform(-3, 3, 6), speed * rng.uniform(-2, 2, 6)])
        u = 0.05 * limit * rng.uniform(-1, 1, 6)
        sim.set_state(x)
        expected = sim.step(u)
        got = np.asarray(step(x, u, theta)).ravel()[:12]
        assert np.abs(got - expected).max() < 1e-6


def test_input_gain_and_offset_map_the_commanded_effort():
    """A drive's gain and offset (known or trainable) step as the white box fed
    gain * u + offset; trainable ones start at 1 and 0, the white box unchanged there."""
    from graybox.symbolic.physics import Drive

    robot = Robot.from_urdf(REPO / "urdf" / "reacher.urdf")
    model = robot.model
    joints = robot.joint_names
    idx = [
        (model.joints[model.getJointId(j)].idx_q, model.joints[model.getJointId(j)].idx_v)
        for j in joints
    ]
    gain, offset = np.array([0.8, 1.3]), np.array([0.05, -0.02])
    damped = [Drive(j, iq, iv, damping=0.1) for j, (iq, iv) in zip(joints, idx)]
    mapped = [dataclasses.replace(d, gain=g, offset=o) for d, g, o in zip(damped, gain, offset)]
    plain = robot.step(0.01, joints, physics=Physics(drives=tuple(damped)))
    known = robot.step(0.01, joints, physics=Physics(drives=tuple(mapped)))
    starts = {"gain": dict.fromkeys(joints, 1.0), "offset": dict.fromkeys(joints, 0.0)}
    params = robot.parameters(masses=False, drives=starts)
    named = [
        dataclasses.replace(d, gain=f"gain:{d.joint}", offset=f"offset:{d.joint}") for d in damped
    ]
    learned = robot.step(0.01, joints, params, physics=Physics(drives=tuple(named)))
    rng = np.random.default_rng(0)
    for _ in range(5):
        x, u = rng.uniform(-1, 1, 4), rng.uniform(-0.1, 0.1, 2)
        want = np.asarray(plain(x, gain * u + offset, [])).ravel()
        np.testing.assert_allclose(np.asarray(known(x, u, [])).ravel(), want, rtol=0, atol=1e-14)
        at_start = np.asarray(learned(x, u, params.theta_nominal)).ravel()
        np.testing.assert_allclose(at_start, np.asarray(plain(x, u, [])).ravel(), atol=1e-14)
        theta = params.to_theta([*gain, *offset])
        np.testing.assert_allclose(np.asarray(learned(x, u, theta)).ravel(), want, atol=1e-13)
    assert params.to_theta([*gain, *offset])[0] == pytest.approx(np.log(0.8))


def test_spec_gain_defaults_to_one_and_its_prior_starts_at_one(tmp_path):
    """[whitebox.drives] gain: a joint a table leaves out keeps gain 1; a prior starts at 1
    clipped into it; an offset may be negative."""
    text = (REPO / "models" / "reacher.toml").read_text()
    text = text.replace('"../urdf/', f'"{REPO / "urdf"}/')
    head = text[text.index("[whitebox.drives]") :].split("\n", 1)[0] + "\n"

    def with_drives(lines: str) -> str:
        return text.replace(head, head + lines, 1)

    path = tmp_path / "r.toml"
    offset = "offset = { value = -0.1, learn = true }\n"
    path.write_text(with_drives("gain = { joint0 = 0.9 }\n" + offset))
    wb = load_spec(path).whitebox
    assert dict(wb.drives["gain"].values) == {"joint0": 0.9, "joint1": 1.0}
    assert dict(wb.drives["offset"].values) == {"joint0": -0.1, "joint1": -0.1}
    path.write_text(with_drives("gain = { prior = [1.2, 2.0] }\n"))
    assert set(load_spec(path).whitebox.drives["gain"].values.values()) == {1.2}


def test_true_gain_is_the_simulators_actuator_gain():
    """report.json's true value of gain:<joint> is the truth's [effects] actuator_gain (its
    motors apply gain * u), of offset:<joint> 0."""
    spec = spec_of("ur5")
    spec = dataclasses.replace(spec, effects=dataclasses.replace(spec.effects, actuator_gain=0.8))
    joint = spec.actuated_joints[0]
    names = [f"gain:{joint}", f"offset:{joint}"]
    assert true_values(spec, names, [1.0, 0.0]) == {names[0]: 0.8, names[1]: 0.0}
