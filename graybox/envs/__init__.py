"""Gymnasium environments of the bundled systems; importing this module registers them.

Every bundled spec with an ``[env] id`` is registered under it, e.g.
``gymnasium.make("graybox/Hopper-v0")``; see :mod:`graybox.envs.system_env` for the
observation, action, reward, start states, termination and episode lengths. Any other spec
runs as ``SystemEnv(spec)``.
"""

from gymnasium.envs.registration import register, registry

from graybox.envs.rewards import Reward, tolerance, tolerance_torch
from graybox.envs.system_env import SystemEnv
from graybox.spec import load_spec, spec_path, system_names


def env_ids() -> dict[str, str]:
    """Return {Gymnasium id: system name} of the bundled specs that declare one."""
    out = {}
    for name in system_names():
        env_id = load_spec(spec_path(name)).env.id
        if env_id is not None:
            out[env_id] = name
    return out


ENV_IDS = env_ids()

for _id, _name in ENV_IDS.items():
    if _id not in registry:
        register(id=_id, entry_point="graybox.envs.system_env:SystemEnv", kwargs={"spec": _name})

__all__ = ["ENV_IDS", "Reward", "SystemEnv", "env_ids", "tolerance", "tolerance_torch"]
