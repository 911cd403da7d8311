"""The floating-base ground truth (issue 13): MuJoCo's free joint in Pinocchio's state
convention, checked against Pinocchio; the quadruped's sampler; the batched truth."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest
import torch

from graybox.control.mppi import TruthDynamics
from graybox.data import collect
from graybox.data.floating_states import FloatingSampler
from graybox.envs import SystemEnv
from graybox.robot import Robot
from graybox.sim import Simulator
from graybox.sim.floating import from_mujoco, to_mujoco
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def solo():
    return load_spec(REPO / "models" / "solo12.toml")


def test_conversions_are_inverse_and_match_pinocchios_kinematics_and_dynamics(solo):
    sim = Simulator(solo, effects=False)
    model = Robot.from_urdf(solo.urdf, root_joint="free_flyer").model
    data = model.createData()
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        q[2] = 5.0  # in the air: no contact
        v = rng.normal(size=model.nv)
        x = np.concatenate([q, v])
        assert np.allclose(from_mujoco(to_mujoco(x, 19), 19), x, atol=1e-14)
        sim.set_state(x)
        assert np.allclose(sim.get_state(), x, atol=1e-14)
        tau = rng.normal(size=12)
        sim.data.ctrl[:] = tau
        mujoco.mj_forward(sim.model, sim.data)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        for frame in solo.contact_frames:
            mj = sim.data.xpos[sim.model.body(frame).id]
            assert np.allclose(data.oMf[model.getFrameId(frame)].translation, mj, atol=1e-12)
        ddq = pin.aba(model, data, q, v, np.concatenate([np.zeros(6), tau]))
        # joint and angular accelerations are convention-free; they depend on v's conversion
        assert np.allclose(sim.data.qacc[6:], ddq[6:], atol=1e-8)
        assert np.allclose(sim.data.qacc[3:6], ddq[3:6], atol=1e-8)


def test_the_sampler_levels_several_feet_on_the_floor(solo):
    sim = Simulator(solo)
    sampler = FloatingSampler(sim)
    rng = np.random.default_rng(1)
    touching = []
    for _ in range(40):
        x = sampler.sample_state(rng)
        assert abs(np.linalg.norm(x[3:7]) - 1) < 1e-12
        sim.set_state(x)
        low = sim.frame_positions()[:, 2] - sampler._radius
        assert low.min() > -0.0031  # at most the penetration range below the floor
        touching.append(int((low < 1e-6).sum()))
    assert max(touching) == 4 and 0 in touching and 2 in touching


def test_collect_labels_every_mode_and_keeps_quaternions_unit(solo):
    data = collect(solo, 160, seed=0)
    assert np.allclose(np.linalg.norm(data.x_next[:, 3:7], axis=1), 1, atol=1e-9)
    assert len(set(data.mode.tolist())) >= 12  # of the 16 modes, drawn uniformly
    assert data.meta["state_names"][3] == "q:root_joint:qx"


def test_the_batched_truth_steps_as_the_simulator(solo):
    truth = TruthDynamics(solo)
    data = collect(solo, 6, seed=2)
    out = truth(torch.tensor(data.x), torch.tensor(data.u)).numpy()
    assert np.allclose(out, data.x_next, atol=1e-9)


@pytest.fixture(scope="module")
def stand(solo):
    return SystemEnv(solo)


def test_the_standing_task_starts_level_on_its_feet(stand):
    """Starts: unit quaternions, the spec's crouch, the lowest foot on the floor; the nominal
    start is level, at rest."""
    x0 = stand.nominal_state()
    np.testing.assert_array_equal(x0[3:7], [0.0, 0.0, 0.0, 1.0])
    names = stand.sim.state_names
    for joint, value in stand.system.env.start.items():
        assert x0[names.index(f"q:{joint}")] == value
    assert abs(stand.contact_clearance(x0[: stand.sim.nq])) < 1e-12
    for seed in range(3):
        x, _ = stand.reset(seed=seed)
        assert abs(np.linalg.norm(x[3:7]) - 1.0) < 1e-12
        assert abs(stand.contact_clearance(x[: stand.sim.nq])) < 1e-12


def test_base_up_is_the_rotations_zz_entry(solo, rng):
    """The base_up reward signal equals R[2, 2] of the base's rotation (Pinocchio's)."""
    from graybox.envs.rewards import Reward

    term = type(solo.reward.terms[0])(signal="base_up", bounds=(-1.0, 1.0), margin=2.0)
    spec = dataclasses.replace(solo, reward=dataclasses.replace(solo.reward, terms=(term,)))
    names = Simulator(solo, effects=False).state_names
    signal = Reward(spec, names)._signals[0]
    for _ in range(5):
        x = np.zeros(len(names))
        quat = rng.normal(size=4)
        x[3:7] = quat / np.linalg.norm(quat)
        rotation = pin.Quaternion(x[3:7]).toRotationMatrix()  # (x, y, z, w) as in q
        assert signal(x, np) == pytest.approx(rotation[2, 2], abs=1e-12)


@pytest.mark.parametrize("angle", [0.5, 0.9])
def test_a_tilted_base_has_fallen_and_costs_the_fall_cost(stand, angle):
    """Tilted beyond reward.max_base_pitch about any horizontal axis, the episode ends and
    MPPI's running cost adds FALL_COST; within it, neither."""
    from graybox.control.mppi import FALL_COST, running_cost
    from graybox.envs.system_env import fall_limits

    limit = stand.system.reward.max_base_pitch
    x = stand.nominal_state()
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    x[3:7] = pin.Quaternion(pin.AngleAxis(angle, axis)).coeffs()
    assert stand.fallen(x) == (angle > limit)
    cost = running_cost(stand.reward_fn, None, fall_limits(stand.system, stand.sim.state_names))
    c = cost(torch.tensor(x[None]), torch.zeros(1, stand.sim.nu, dtype=torch.float64))
    extra = float(c[0] + stand.reward_fn.torch(torch.tensor(x[None]))[0])
    assert extra == pytest.approx(FALL_COST if angle > limit else 0.0)


def test_without_torque_the_legs_fold_and_the_episode_ends(stand):
    """Zero torque: the base sinks below sampling.min_base_height and the episode terminates
    (what the task asks MPPI to prevent)."""
    stand.reset(seed=0)
    for _ in range(60):
        x, _, terminated, truncated, _ = stand.step(np.zeros(stand.sim.nu))
        if terminated:
            break
    assert terminated and not truncated
    assert x[2] < stand.system.sampling.min_base_height
