"""The floating-base ground truth (issue 13): MuJoCo's free joint in Pinocchio's state
convention, checked against Pinocchio; the quadruped's sampler; the batched truth."""

from __future__ import annotations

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
from graybox.errors import GrayboxError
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


def test_floating_specs_have_no_environment_yet(solo):
    with pytest.raises(GrayboxError, match="floating-base"):
        SystemEnv(solo)
