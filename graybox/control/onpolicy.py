"""On-policy transitions: the states control visits, from MPPI on the MuJoCo truth.

Uniform samples cover the spec's ranges evenly; a controller visits a thin, different part of
them (a hopping Hopper presses on its joint limits most of the time). A model for planning
must be right there too, so identification reports a second test RMSE on these transitions
(``graybox.sysid.pipeline.identify(..., tests={"onpolicy": ...})``).
"""

from __future__ import annotations

from graybox.control.episode import episode_seed, labelled, run_episode
from graybox.control.mppi import TruthDynamics, make_controller
from graybox.data import ops as D
from graybox.data.dataset import Dataset
from graybox.envs.system_env import SystemEnv
from graybox.errors import UsageError
from graybox.spec.schema import SystemSpec


def onpolicy_dataset(
    spec: SystemSpec,
    episodes: int,
    *,
    seed: int,
    episode_steps: int | None = None,
    horizon: int | None = None,
    samples: int | None = None,
) -> Dataset:
    """Return the transitions of ``episodes`` MPPI episodes on the truth, start states and
    noise seeded with ``seed`` (MPPI T and K: the spec's ``[mppi]`` unless given).

    Raises:
        UsageError: ``episodes`` below 1.
    """
    if episodes < 1:
        raise UsageError(f"episodes must be >= 1, got {episodes}")
    env = SystemEnv(spec, max_episode_steps=episode_steps)
    truth = TruthDynamics(spec)
    data = None
    for e in range(episodes):
        s = episode_seed(seed, e)
        controller = make_controller(
            spec, truth, reward=env.reward_fn, seed=s, horizon=horizon, samples=samples
        )
        episode = run_episode(env, controller, seed=s)["data"]
        data = episode if data is None else D.concat(data, episode)
    return labelled(spec, data, "onpolicy", seed)
