"""[effects.unmodelled]: drive effects outside the white box's class, applied in MuJoCo."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from types import MappingProxyType

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from graybox.data import collect
from graybox.errors import ShapeError, SpecError
from graybox.kinds import spec_robot
from graybox.sim import Simulator
from graybox.spec import load_spec
from graybox.spec.unmodelled_schema import JointEffectsSpec, UnmodelledSpec

REPO = Path(__file__).resolve().parents[1]
NEW_SPECS = ["ur5", "ur5_actuators", "hopper_actuators", "half_cheetah_actuators"]
VARIANTS = {
    "ur5_actuators": "ur5",
    "hopper_actuators": "hopper",
    "half_cheetah_actuators": "half_cheetah",
}


def spec_of(name: str):
    """Load models/<name>.toml."""
    return load_spec(REPO / "models" / f"{name}.toml")


def one_substep(spec, **effects):
    """``spec`` with one MuJoCo substep per sample and its ``[effects]`` fields replaced."""
    sim = dataclasses.replace(spec.simulation, substeps=1)
    return dataclasses.replace(
        spec, simulation=sim, effects=dataclasses.replace(spec.effects, **effects)
    )


def expected_torque(fx: JointEffectsSpec, sign_velocity: float, q, v, tau) -> float:
    """The documented drive torque of one joint, written out with math (the oracle)."""
    tau_dz = math.copysign(max(abs(tau) - fx.dead_zone, 0.0), tau) if tau else 0.0
    tau_m = tau_dz / (1.0 + fx.droop * abs(v))
    ripple = fx.ripple_amplitude * math.sin(fx.ripple_harmonic * q)
    stribeck = fx.stribeck_excess * math.exp(-((v / fx.stribeck_velocity) ** 2))
    return tau_m + ripple - (stribeck + fx.gear_loss * abs(tau_m)) * math.tanh(v / sign_velocity)


def random_state(sim: Simulator, rng) -> np.ndarray:
    """A state inside the spec's sampling ranges (fixed-base arms: every coordinate)."""
    s = sim.spec.sampling
    q = [rng.uniform(*s.q[j]) for j in sim.joint_names]
    v = [rng.uniform(*s.v[j]) for j in sim.joint_names]
    return np.array(q + v)


def test_mujoco_applies_the_documented_drive_torque(rng):
    """The generalized force MuJoCo applies on each actuated joint (actuator + applied) equals
    the documented formula at the known (q, v, tau), small commands in the dead zone included."""
    spec = one_substep(spec_of("ur5_actuators"))
    table = spec.effects.unmodelled
    sim = Simulator(spec)
    limits = np.array([a.limit for a in spec.actuators])
    for k in range(6):
        x = random_state(sim, rng)
        u = rng.uniform(-limits, limits) * (0.005 if k == 0 else 1.0)  # k = 0: in the dead zone
        sim.set_state(x)
        sim.step(u)
        applied = sim.data.qfrc_actuator + sim.data.qfrc_applied
        for i, joint in enumerate(spec.actuated_joints):
            want = expected_torque(table.of(joint), table.sign_velocity, x[i], x[6 + i], u[i])
            assert applied[i] == pytest.approx(want, rel=1e-12, abs=1e-12)
        if k == 0:
            np.testing.assert_allclose(sim.data.qfrc_actuator, u, atol=1e-12)  # the command


def test_ripple_changes_the_next_state_by_h_m_inverse_tau(rng):
    """With only a ripple A sin(n q) on the elbow (no damping or friction), one semi-implicit
    Euler step differs from the plain sim's by dv = h M(q)^-1 e A sin(n q) and dq = h dv, M
    from Pinocchio."""
    base = spec_of("ur5")
    zero = MappingProxyType(dict.fromkeys(base.actuated_joints, 0.0))
    ripple = UnmodelledSpec(joints=MappingProxyType({"elbow_joint": JointEffectsSpec(3.0, 4)}))
    plain = Simulator(one_substep(base, damping=zero, frictionloss=zero))
    rippled = Simulator(one_substep(base, damping=zero, frictionloss=zero, unmodelled=ripple))
    model = spec_robot(base).model
    model.armature[:] += np.array([base.effects.armature[j] for j in base.actuated_joints])
    h = base.simulation.dt
    for _ in range(3):
        x = random_state(plain, rng)
        u = rng.uniform(-10.0, 10.0, 6)
        plain.set_state(x)
        rippled.set_state(x)
        dx = rippled.step(u) - plain.step(u)
        tau = np.zeros(6)
        tau[2] = 3.0 * np.sin(4.0 * x[2])
        mass = pin.crba(model, model.createData(), x[:6])
        dv = h * np.linalg.solve(np.triu(mass) + np.triu(mass, 1).T, tau)
        np.testing.assert_allclose(dx[6:], dv, rtol=1e-8, atol=1e-12)
        np.testing.assert_allclose(dx[:6], h * dv, rtol=1e-8, atol=1e-14)


def delayed(spec, periods: int):
    """``spec`` with an input delay of ``periods`` and nothing else unmodelled."""
    return dataclasses.replace(
        spec,
        effects=dataclasses.replace(spec.effects, unmodelled=UnmodelledSpec(input_delay=periods)),
    )


def rollout(sim: Simulator, x0, us, past=None) -> np.ndarray:
    """States after each command of ``us`` from ``x0``, shape (T, nx)."""
    sim.set_state(x0, past)
    return np.array([sim.step(u) for u in us])


@pytest.mark.parametrize("periods", [1, 3])
def test_input_delay_shifts_the_response_by_n_periods(rng, periods):
    """With a delay of N periods the trajectory under u_0..u_T equals the undelayed one under
    the N earlier commands (held u_0 by default, or the given ones) followed by u_0..u_{T-N}."""
    spec = spec_of("ur5")
    plain, late = Simulator(spec), Simulator(delayed(spec, periods))
    x0 = random_state(plain, rng)
    us = rng.uniform(-20.0, 20.0, (12, 6))
    held = np.concatenate([np.repeat(us[:1], periods, 0), us[:-periods]])
    np.testing.assert_allclose(rollout(late, x0, us), rollout(plain, x0, held), atol=1e-12)
    past = rng.uniform(-20.0, 20.0, (periods, 6))
    given = np.concatenate([past, us[:-periods]])
    np.testing.assert_allclose(rollout(late, x0, us, past), rollout(plain, x0, given), atol=1e-12)
    assert not np.allclose(rollout(late, x0, us), rollout(plain, x0, us))


def test_a_lone_transition_holds_its_command_through_the_delay(rng):
    """An independently drawn transition (set_state, then one step: the uniform sampler) sees
    its command held through the delay, so it equals the undelayed transition."""
    spec = spec_of("ur5")
    plain, late = Simulator(spec), Simulator(delayed(spec, 2))
    x0, u = random_state(plain, rng), rng.uniform(-20.0, 20.0, 6)
    np.testing.assert_allclose(rollout(late, x0, [u]), rollout(plain, x0, [u]), atol=0)


def test_rollout_samples_see_the_delay_and_uniform_samples_do_not():
    """collect's rollout sampler (one trajectory here) sees a delay after its first step;
    its uniform sampler (lone transitions) gives the undelayed data."""
    spec = spec_of("ur5")
    for sampler, differ in (("rollout", True), ("uniform", False)):
        late = collect(delayed(spec, 1), 8, seed=3, sampler=sampler)
        plain = collect(spec, 8, seed=3, sampler=sampler)
        np.testing.assert_array_equal(late.u, plain.u)
        np.testing.assert_allclose(late.x_next[0], plain.x_next[0], atol=0)
        assert (not np.allclose(late.x_next[1:], plain.x_next[1:])) == differ


def test_past_inputs_of_the_wrong_shape_raise_shape_error():
    """set_state refuses past inputs that are not (N, nu), naming the argument."""
    sim = Simulator(delayed(spec_of("ur5"), 2))
    with pytest.raises(ShapeError, match="past_inputs"):
        sim.set_state(np.zeros(12), np.zeros((3, 6)))


def test_effects_off_drops_the_unmodelled_effects_and_the_delay(rng):
    """Simulator(effects=False) of an out-of-class variant equals that of its in-class base."""
    x0 = random_state(Simulator(spec_of("ur5")), rng)
    us = rng.uniform(-20.0, 20.0, (4, 6))
    variant = spec_of("ur5_actuators")
    table = dataclasses.replace(variant.effects.unmodelled, input_delay=2)
    variant = dataclasses.replace(
        variant, effects=dataclasses.replace(variant.effects, unmodelled=table)
    )
    a = rollout(Simulator(variant, effects=False), x0, us)
    b = rollout(Simulator(spec_of("ur5"), effects=False), x0, us)
    np.testing.assert_allclose(a, b, atol=0)


def spec_file(tmp_path: Path, old: str, new: str) -> Path:
    """models/ur5_actuators.toml in tmp_path (URDF path absolute), ``old`` replaced by ``new``."""
    text = (REPO / "models" / "ur5_actuators.toml").read_text()
    text = text.replace('"../urdf/ur5.urdf"', f'"{(REPO / "urdf" / "ur5.urdf").as_posix()}"')
    assert old in text
    path = tmp_path / "ur5_actuators.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    "old,new,key",
    [
        (
            "[effects.unmodelled.wrist_3_joint]",
            "[effects.unmodelled.wrist_4_joint]",
            "effects.unmodelled.wrist_4_joint",
        ),
        ("ripple = [1.4, 8]", "ripple = [1.4, 0]", "effects.unmodelled.wrist_1_joint.ripple"),
        ("ripple = [1.4, 8]", "ripple = [1.4, 2.5]", "effects.unmodelled.wrist_1_joint.ripple"),
        (
            "stribeck = [1.4, 0.4]",
            "stribeck = [1.4, 0.0]",
            "effects.unmodelled.wrist_1_joint.stribeck",
        ),
        ("droop = 0.05", "droop = -0.05", "effects.unmodelled.shoulder_pan_joint.droop"),
        ("gear_loss = 0.05", "gear_loss = 1.0", "effects.unmodelled.shoulder_pan_joint.gear_loss"),
        ("dead_zone = 1.5", "deadzone = 1.5", "effects.unmodelled.shoulder_pan_joint.deadzone"),
        ("input_delay = 0", "input_delay = 0.5", "effects.unmodelled.input_delay"),
        ("input_delay = 0", "input_delay = -1", "effects.unmodelled.input_delay"),
        ("sign_velocity = 0.1", "sign_velocity = 0", "effects.unmodelled.sign_velocity"),
    ],
)
def test_bad_unmodelled_entries_name_the_dotted_key(tmp_path, old, new, key):
    """A bad value, an unknown key or a joint that is not actuated raises SpecError naming the
    dotted key."""
    with pytest.raises(SpecError) as err:
        load_spec(spec_file(tmp_path, old, new))
    assert err.value.key == key


def test_an_unknown_joint_lists_the_actuated_ones(tmp_path):
    """A sub-table that is not an actuated joint says so and lists the actuated joints."""
    old = "[effects.unmodelled.wrist_3_joint]"
    with pytest.raises(SpecError, match="not an actuated joint.*wrist_3_joint"):
        load_spec(spec_file(tmp_path, old, "[effects.unmodelled.ee_fixed_joint]"))


@pytest.mark.parametrize("name", NEW_SPECS)
def test_new_specs_build_and_match_pinocchio(name, rng):
    """Each new spec loads; with effects off MuJoCo's mass matrix and bias forces equal
    Pinocchio's (1e-8); with effects on, 64 rollout transitions stay finite."""
    spec = spec_of(name)
    sim = Simulator(spec, effects=False)
    model = spec_robot(spec).model
    data = model.createData()
    m, d = sim.model, sim.data
    full = np.zeros((m.nv, m.nv))
    for _ in range(3):
        x = random_state(sim, rng) if spec.sampling.placement == "none" else None
        if x is None:
            x = np.concatenate([rng.uniform(-1.0, 1.0, m.nq), rng.uniform(-3.0, 3.0, m.nv)])
        sim.set_state(x)
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        q, v = x[: m.nq], x[m.nq :]
        mass = pin.crba(model, data, q)
        np.testing.assert_allclose(full, np.triu(mass) + np.triu(mass, 1).T, atol=1e-8)
        np.testing.assert_allclose(d.qfrc_bias, pin.nonLinearEffects(model, data, q, v), atol=1e-8)
    data = collect(spec, 64, seed=0, sampler="rollout")
    assert np.all(np.isfinite(data.x_next))


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_variants_are_their_base_plus_unmodelled_effects(name):
    """An out-of-class variant equals its bundled base spec but for [effects.unmodelled] (on
    every actuated joint), its env id, its [study] mbrl flag and NMOE's residual."""
    variant, base = spec_of(name), spec_of(VARIANTS[name])
    assert set(variant.effects.unmodelled.joints) == set(variant.actuated_joints)
    assert all(j.active for j in variant.effects.unmodelled.joints.values())
    assert not base.effects.unmodelled.active
    assert variant.env.id != base.env.id or variant.env.id is None
    same = dataclasses.replace(
        variant,
        name=base.name,
        path=base.path,
        hash=base.hash,
        description=base.description,
        effects=dataclasses.replace(variant.effects, unmodelled=base.effects.unmodelled),
        env=base.env,
        study=dataclasses.replace(variant.study, mbrl=base.study.mbrl),
        networks=dataclasses.replace(
            variant.networks,
            kinds={
                **variant.networks.kinds,
                "nmoe": {
                    k: v for k, v in variant.networks.kinds["nmoe"].items() if k != "residual"
                },
            },
        ),
    )
    assert same == base
