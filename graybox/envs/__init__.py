"""Gymnasium environments of the bundled systems; importing this module registers them.

Every bundled spec with an ``[env] id`` is registered under it, e.g.
``gymnasium.make("graybox/Hopper-v0")``; see :mod:`graybox.envs.system_env` for the
observation, action, reward, start states, termination and episode lengths. Any other spec
runs as ``SystemEnv(spec)``.

Registering is lazy: it reads only the ``[env] id`` of each bundled TOML. No spec is parsed or
checked, no URDF read, and neither MuJoCo nor torch imported, until ``gymnasium.make`` builds
an environment (its entry point is a string) or :class:`SystemEnv` or a reward is first used.
"""

from __future__ import annotations

import importlib
import tomllib
from pathlib import Path

from gymnasium.envs.registration import register, registry

from graybox.errors import SpecError
from graybox.resources import bundled_dir

ENTRY_POINT = "graybox.envs.system_env:SystemEnv"
_LAZY = {  # name -> module, imported on first access (PEP 562)
    "SystemEnv": "graybox.envs.system_env",
    "Reward": "graybox.envs.rewards",
    "tolerance": "graybox.envs.rewards",
    "tolerance_torch": "graybox.envs.rewards",
}


def env_ids(folder: Path | None = None) -> dict[str, str]:
    """Return {Gymnasium id: system name} of the bundled specs that declare one.

    Reads each TOML's ``[env] id`` alone; ``gymnasium.make`` checks the whole spec.

    Raises:
        SpecError: a file of the folder is not TOML.
    """
    folder = Path(folder) if folder is not None else bundled_dir("models")
    out = {}
    for path in sorted(folder.glob("*.toml")):
        try:
            with open(path, "rb") as fh:
                env = tomllib.load(fh).get("env")
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise SpecError(str(path), "<file>", f"cannot read: {exc}") from exc
        env_id = env.get("id") if isinstance(env, dict) else None
        if isinstance(env_id, str):
            out[env_id] = path.stem
    return out


ENV_IDS = env_ids()

for _id, _name in ENV_IDS.items():
    if _id not in registry:
        register(id=_id, entry_point=ENTRY_POINT, kwargs={"spec": _name})


def __getattr__(name: str):
    """Import :class:`SystemEnv` and the rewards on first access (they import MuJoCo, torch)."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value
    return value


__all__ = ["ENV_IDS", "Reward", "SystemEnv", "env_ids", "tolerance", "tolerance_torch"]
