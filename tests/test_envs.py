"""The Gymnasium environments of the four systems and their rewards (paper, appendix C)."""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
import pytest
import torch
from gymnasium.utils.env_checker import check_env

from graybox.envs import ENV_IDS, SystemEnv, tolerance, tolerance_torch
from graybox.envs.rewards import PlanarChain
from graybox.robot import Robot


@pytest.fixture(scope="module")
def envs():
    """One unwrapped environment per registered id (made once: building them takes a while)."""
    return {i: gym.make(i).unwrapped for i in ENV_IDS}


# Gymnasium advises actions in [-1, 1]; these envs take physical inputs in the actuator limits.
@pytest.mark.filterwarnings("ignore:.*symmetric and normalized")
@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_check_env(envs, env_id):
    """Each registered environment passes Gymnasium's environment checker."""
    check_env(envs[env_id])


def test_tolerance_is_one_inside_the_bounds():
    """tolerance is 1 on [lb, ub], its ends included, with or without a margin."""
    s = np.array([0.7, 1.0, 2.5, 1e9])
    assert np.all(tolerance(s, (0.7, np.inf), 0.0) == 1.0)
    assert np.all(tolerance(s[:3], (0.7, 2.5), 2.0) == 1.0)


def test_tolerance_decays_linearly_over_the_margin():
    """Outside the bounds, tolerance falls linearly with the distance, reaching 0 at the margin."""
    d = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    np.testing.assert_allclose(tolerance(2.0 - d, (2.0, np.inf), 2.0), 1.0 - d / 2.0)
    np.testing.assert_allclose(tolerance(0.35 + d, (-0.35, 0.35), 2.0), 1.0 - d / 2.0)


def test_tolerance_is_zero_far_away_and_an_indicator_without_margin():
    """tolerance is 0 beyond the margin, 0 outside the bounds when margin = 0, and 0 for NaN."""
    assert np.all(tolerance(np.array([-1.0, -100.0]), (2.0, np.inf), 2.0) == 0.0)
    np.testing.assert_array_equal(tolerance(np.array([0.029, 0.031]), (0.0, 0.03), 0.0), [1.0, 0.0])
    assert tolerance(np.array([np.nan]), (0.0, 1.0), 1.0)[0] == 0.0


def test_tolerance_torch_equals_numpy(rng):
    """The torch tolerance equals the numpy one (to rounding), for every kind of bounds and
    margin, NaN included."""
    s = np.concatenate([rng.uniform(-5, 15, 200), [np.nan, 2.0, 0.35, -0.35, 1.0]])
    for bounds, margin in [
        ((2.0, np.inf), 2.0),
        ((-0.35, 0.35), 0.0),
        ((-np.inf, 1.0), 0.5),
        ((-0.35, 0.35), 0.7),
        ((2.0, np.inf), 0.0),
        ((-np.inf, 1.0), 0.0),
        ((-np.inf, np.inf), 0.0),
        ((-np.inf, np.inf), 1.0),
    ]:
        np.testing.assert_allclose(
            tolerance_torch(torch.tensor(s), bounds, margin).numpy(),
            tolerance(s, bounds, margin),
            rtol=0,
            atol=1e-12,
        )


@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_torch_reward_equals_numpy_reward(envs, env_id, rng):
    """The batched torch reward (MPPI's running cost) equals the environment's numpy reward."""
    env = envs[env_id]
    x = np.stack([env.nominal_state()] * 64) + rng.normal(0.0, 0.5, (64, env.sim.nx))
    x[:, env.sim.nq :] *= 10.0  # velocities reaching the velocity terms' margins
    u = rng.uniform(-1, 1, (64, env.sim.nu))
    r = env.reward_fn(x, u)
    np.testing.assert_allclose(
        env.reward_fn.torch(torch.tensor(x), torch.tensor(u)).numpy(), r, atol=1e-12
    )
    assert np.all((r >= 0) & (r <= 1))


def test_fingertip_kinematics_match_mujoco(envs, rng):
    """The Reacher's planar fingertip kinematics (from the Pinocchio model) equal MuJoCo's."""
    env = envs["graybox/Reacher-v0"]
    chain = PlanarChain(Robot.from_urdf(env.system.urdf).model, "fingertip")
    body = env.sim.model.body("fingertip").id
    for q in rng.uniform(-3, 3, (10, 2)):
        env.sim.set_state(np.concatenate([q, [0.0, 0.0]]))
        mujoco.mj_kinematics(env.sim.model, env.sim.data)
        np.testing.assert_allclose(chain.position(q), env.sim.data.xpos[body][:2], atol=1e-12)


def test_reacher_reward_is_one_at_the_target(envs):
    """The Reacher earns 1 on the target, 0 at the stretched start and 0 with the arm folded."""
    env = envs["graybox/Reacher-v0"]
    tx, ty = env.reward_fn.target
    r, l0, l1 = np.hypot(tx, ty), 0.1, 0.11
    elbow = np.arccos((r**2 - l0**2 - l1**2) / (2 * l0 * l1))
    shoulder = np.arctan2(ty, tx) - np.arctan2(l1 * np.sin(elbow), l0 + l1 * np.cos(elbow))
    assert env.reward_fn(np.array([shoulder, elbow, 0.0, 0.0])) == 1.0
    assert env.reward_fn(env.nominal_state()) == 0.0
    assert (
        env.reward_fn(
            np.array([[a, b, 0.0, 0.0] for a in np.linspace(-3, 3, 13) for b in (-3.0, 3.0)])
        ).max()
        == 0.0
    )


@pytest.mark.parametrize("env_id", ["graybox/Hopper-v0", "graybox/HalfCheetah-v0"])
def test_legged_start_touches_the_floor(envs, env_id):
    """A legged robot's nominal start has its lowest contact point on the floor."""
    env = envs[env_id]
    q = env.nominal_state()[: env.sim.nq]
    assert abs(env.contact_clearance(q)) < 1e-12


def test_fallen_hopper_terminates(envs):
    """The Hopper's episode terminates once the base drops below min_base_height."""
    env = envs["graybox/Hopper-v0"]
    x = env.nominal_state()
    x[1] = env.system.sampling.min_base_height - 0.1
    env.reset(seed=0, options={"state": x})
    _, reward, terminated, truncated, _ = env.step(np.zeros(env.sim.nu))
    assert terminated and not truncated


def test_pitched_over_hopper_terminates(envs):
    """The Hopper's episode terminates once |pitch| exceeds reward.max_base_pitch, not before."""
    env = envs["graybox/Hopper-v0"]
    limit = env.system.reward.max_base_pitch
    pitch = env.sim.joint_names.index(env.system.sampling.pitch_joint)
    for angle, ends in ((limit - 0.05, False), (limit + 0.05, True)):
        x = env.nominal_state()
        x[pitch] = angle
        assert env.fallen(x) == ends
        env.reset(seed=0, options={"state": x})
        assert env.step(np.zeros(env.sim.nu))[2] == ends


def test_cart_starts_above_the_wall(envs):
    """The cart's episodes start at rest 0.3 m up the rail (START), within the noise."""
    env = envs["graybox/CartWithElasticWall-v0"]
    x, _ = env.reset(seed=0)
    assert abs(x[0] - 0.3) <= env.init_noise and abs(x[1]) <= env.init_noise


def test_episode_truncates_after_max_steps():
    """An episode is truncated after max_episode_steps steps."""
    env = SystemEnv("cart_elastic_wall", max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(np.zeros(1))[3] for _ in range(3)]
    assert flags == [False, False, True]


def test_importing_registers_every_declared_id_without_parsing_a_spec():
    """`import graybox.envs` registers exactly the ids the specs declare (as load_spec reads
    them) without loading the spec parser, MuJoCo or torch; gymnasium.make then builds one."""
    import json
    import subprocess
    import sys

    from graybox.spec import load_spec, spec_path, system_names

    script = (
        "import json, sys\nimport graybox.envs\n"
        "from gymnasium.envs.registration import registry\n"
        "ids = sorted(i for i in registry if i.startswith('graybox/'))\n"
        "heavy = [m for m in ('graybox.spec.loader', 'mujoco', 'torch') if m in sys.modules]\n"
        "import gymnasium\nenv = gymnasium.make('graybox/Reacher-v0').unwrapped\n"
        "print(json.dumps([ids, heavy, env.system.name]))"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ids, heavy, made = json.loads(done.stdout.strip().splitlines()[-1])
    declared = {load_spec(spec_path(n)).env.id for n in system_names()} - {None}
    assert ids == sorted(declared) and heavy == [] and made == "reacher"
