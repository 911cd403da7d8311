"""Gymnasium environments of the paper's four systems; importing this module registers them.

``gymnasium.make("graybox/Hopper-v0")`` etc.; see :mod:`graybox.envs.system_env` for the
observation, action, reward, start states, termination and episode lengths.
"""

from gymnasium.envs.registration import register, registry

from graybox.envs.rewards import Reward, tolerance, tolerance_torch
from graybox.envs.system_env import EPISODE_STEPS, SystemEnv, resolve_spec

ENV_IDS = {
    "graybox/Reacher-v0": "reacher",
    "graybox/CartWithElasticWall-v0": "cart_elastic_wall",
    "graybox/Hopper-v0": "hopper",
    "graybox/HalfCheetah-v0": "half_cheetah",
}

for _id, _name in ENV_IDS.items():
    if _id not in registry:
        register(id=_id, entry_point="graybox.envs.system_env:SystemEnv", kwargs={"spec": _name})

__all__ = ["ENV_IDS", "EPISODE_STEPS", "Reward", "SystemEnv", "resolve_spec", "tolerance",
           "tolerance_torch"]
