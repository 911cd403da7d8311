"""One episode of a system's environment under a policy (MPPI, or random inputs), and
random-input episodes as a dataset.

A policy is anything with ``reset()`` and ``act(x) -> u``: :class:`~graybox.control.mppi.
Controller` (MPPI on a model or the truth) or :class:`RandomInputs`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from graybox.data import ops as D
from graybox.data.dataset import Dataset
from graybox.envs.system_env import SystemEnv
from graybox.errors import UsageError
from graybox.spec.schema import SystemSpec


class Policy(Protocol):
    """What :func:`run_episode` drives the environment with."""

    def reset(self) -> None: ...

    def act(self, x: np.ndarray) -> np.ndarray: ...

    def set_dynamics(self, dynamics) -> None:
        """Plan with ``dynamics`` from the next ``act`` on (a refit during an episode)."""


def episode_seed(seed: int, episode: int) -> int:
    """Return the seed of one episode's start state and MPPI noise."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0])


def run_episode(
    env: SystemEnv,
    controller: Policy,
    *,
    seed: int,
    log: Callable[[str], None] = lambda s: None,
    refit: Callable[[Dataset], object] | None = None,
    refit_every: int = 0,
) -> dict:
    """Run one episode; return its transitions, return, steps, and whether MPPI failed or the
    environment terminated it (e.g. a fallen Hopper).

    A non-finite MPPI input ends the episode as failed (the state is logged); the transitions
    until then are kept. With ``refit`` and ``refit_every`` > 0, every ``refit_every`` steps
    ``refit(episode so far)`` is called and the controller plans with the dynamics it returns
    from then on (None: unchanged).
    """
    x, _ = env.reset(seed=seed)
    controller.reset()
    xs, us, xn, modes, total, failed, terminated = [], [], [], [], 0.0, False, False
    nx, nu = env.sim.nx, env.sim.nu
    for t in range(env.max_episode_steps):
        if refit is not None and refit_every > 0 and t > 0 and t % refit_every == 0:
            dynamics = refit(_dataset(xs, us, xn, modes, nx, nu))
            if dynamics is not None:
                controller.set_dynamics(dynamics)
        u = controller.act(x)
        if not np.all(np.isfinite(u)):
            failed = True
            log(
                f"MPPI returned a non-finite input at step {len(xs)}, state "
                f"{np.array2string(x, precision=4)}; episode marked failed"
            )
            break
        x1, r, terminated, truncated, info = env.step(u)
        if np.all(np.isfinite(x1)):
            xs.append(x)
            us.append(np.clip(u, -env.u_limit, env.u_limit))
            xn.append(x1)
            modes.append(info["mode"])
        total += r
        x = x1
        if terminated or truncated:
            break
    return {
        "data": _dataset(xs, us, xn, modes, nx, nu),
        "return": total,
        "steps": len(xs),
        "failed": failed,
        "terminated": terminated,
    }


def _dataset(xs, us, xn, modes, nx: int, nu: int) -> Dataset:
    return Dataset(
        np.reshape(xs, (-1, nx)),
        np.reshape(us, (-1, nu)),
        np.reshape(xn, (-1, nx)),
        np.array(modes, dtype=np.int64),
    )


class RandomInputs:
    """A policy of inputs drawn uniformly in ``±limit`` at every step (seeded)."""

    def __init__(self, limit: np.ndarray, seed: int):
        self.limit = np.asarray(limit, dtype=float)
        self._rng = np.random.default_rng(seed)

    def reset(self) -> None:
        """Nothing to forget (the policy has no state)."""

    def act(self, x: np.ndarray) -> np.ndarray:
        """Return a random input, shape (nu,)."""
        return self._rng.uniform(-self.limit, self.limit)

    def set_dynamics(self, dynamics) -> None:
        """Nothing to replan: random inputs use no model."""


def random_episodes(
    spec: SystemSpec, n: int, *, seed: int, episode_steps: int | None = None
) -> Dataset:
    """Return ``n`` transitions of environment episodes under random inputs.

    Each episode starts where the task starts (``[env]``'s start state and noise) and applies
    inputs uniform within ``[mppi] input_scale`` times the actuator limits, what MPPI may
    apply, until the environment ends it or ``episode_steps``; episodes follow one another,
    seeded from ``seed``, until ``n`` transitions are in (the last one cut).

    Raises:
        UsageError: ``n`` below 1.
    """
    if n < 1:
        raise UsageError(f"the number of transitions must be >= 1, got {n}")
    env = SystemEnv(spec, max_episode_steps=episode_steps)
    scale = spec.mppi.input_scale if spec.mppi is not None else 1.0
    data, e = None, 0
    while data is None or len(data) < n:
        s = episode_seed(seed, 1_000_000 + e)
        episode = run_episode(env, RandomInputs(scale * env.u_limit, s), seed=s)["data"]
        data = episode if data is None else D.concat(data, episode)
        e += 1
    data = D.subset(data, np.arange(n))
    return labelled(spec, data, "env_random", seed)


def labelled(spec: SystemSpec, data: Dataset, sampler: str, seed: int) -> Dataset:
    """Return ``data`` with the meta of a dataset of ``spec`` (mode names and contact sets,
    so that its labels can be matched to any spec's modes)."""
    meta = {
        "system": spec.name,
        "dt": spec.simulation.dt,
        "sampler": sampler,
        "seed": int(seed),
        "spec_hash": spec.hash,
        "mode_names": list(spec.mode_names),
        "mode_contacts": [list(m.contacts) for m in spec.modes],
    }
    return Dataset(data.x, data.u, data.x_next, np.asarray(data.mode), meta)
