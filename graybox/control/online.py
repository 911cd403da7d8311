"""Online model-based RL (paper, section 4.4): MPPI on a learned model, refit after every episode.

The loop, for one system, model kind and seed:

1. a random-input dataset: ``initial_samples`` transitions of the "uniform" sampler of
   :func:`graybox.data.collect` (fresh spec-range state, uniform input), seeded with
   ``seed``; the model is built on its statistics (the normalizer stays fixed after) and
   fitted from scratch with graybox's default settings and the kind's warm start (NMOE first
   fits an MWB and starts from its top gate and parameters), as identification does;
2. per episode: one episode of the environment with MPPI planning on the current model; its
   transitions join the buffer; the model is refitted on the whole buffer, warm-started (the
   same weights, a fresh Adam) for at most ``refit_steps`` optimizer steps.

After the first fit and after every episode the loop hands its :class:`OnlineState` to a
store (:class:`RunStore`), which may also give back a state to resume from: the loop itself
does no file work (the run folder is :mod:`graybox.control.run_folder`).

``kind = "truth"`` plans with MuJoCo itself (:class:`~graybox.control.mppi.TruthDynamics`)
and learns nothing. An MPPI step that returns a non-finite input ends its episode as failed
(the state is logged); the run goes on.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import torch

from graybox import kinds as K
from graybox.control.config import OnlineConfig
from graybox.control.episode import episode_seed, random_episodes, run_episode
from graybox.control.mppi import TruthDynamics, make_controller
from graybox.data import Dataset, collect
from graybox.data import ops as D
from graybox.envs.system_env import SystemEnv
from graybox.errors import GrayboxError, UsageError
from graybox.fit import default_fit_config, fit
from graybox.nn import Normalizer
from graybox.nn.manifold import state_rmse
from graybox.spec.schema import SystemSpec
from graybox.vocabulary import StopReason

TRUTH = "truth"
COLUMNS = (
    "system",
    "model",
    "seed",
    "episode",
    "return",
    "steps",
    "failed",
    "terminated",
    "model_rmse",
    "episode_seconds",
    "fit_seconds",
    "seconds",
    "n_buffer",
)


def model_choices() -> tuple[str, ...]:
    """Return what ``graybox mbrl --model`` accepts: the registered kinds and ``truth``."""
    return (*K.names(), TRUTH)


@dataclass
class OnlineState:
    """What a run has done: its settings, one row per finished episode (:data:`COLUMNS`), the
    buffer of transitions, and the model's weights (None for the truth)."""

    settings: dict
    rows: list[dict] = field(default_factory=list)
    buffer: Dataset | None = None
    model: dict | None = None


class RunStore(Protocol):
    """Where a run keeps its state: :meth:`load` one to resume (None: a new run), :meth:`save`
    after the first fit and after every episode."""

    def load(self, settings: dict) -> OnlineState | None: ...

    def save(self, state: OnlineState) -> None: ...


def run_settings(spec: SystemSpec, kind: str, config: OnlineConfig) -> dict:
    """Return what identifies a run: all but ``episodes`` must match for a resume."""
    steps = config.episode_steps or spec.env.episode_steps
    return {
        "system": spec.name,
        "model": kind,
        "seed": config.seed,
        "spec_hash": spec.hash,
        "env_steps": int(steps),
        **{k: v for k, v in dataclasses.asdict(config).items() if k != "episodes"},
    }


def one_step_rmse(dynamics, data: Dataset, blocks=()) -> float:
    """Return the one-step RMSE [state units] of ``dynamics`` on ``data`` (NaN if empty), the
    same :func:`graybox.nn.manifold.state_rmse` as the test metrics (``blocks``: the state's
    unit blocks, so a quaternion's sign does not count)."""
    if len(data) == 0:
        return float("nan")
    with torch.no_grad():
        pred = dynamics(torch.tensor(data.x), torch.tensor(data.u))
    return state_rmse(pred.double(), torch.tensor(data.x_next), blocks)


class Learner:
    """The model of one kind, its first fit and its refits."""

    def __init__(self, spec: SystemSpec, kind: str, config: OnlineConfig, normalizer: Normalizer):
        self.kind, self.config, self.normalizer = kind, config, normalizer
        self.assembly = K.assemble(spec, config.backend, config.seed)
        self.model = self.assembly.build(kind, normalizer)

    def first_fit(self, data: Dataset) -> None:
        """Fit from scratch with the kind's warm start (Ctrl-C raises KeyboardInterrupt)."""
        train = D.tensors(data)
        config = self._fit_config(len(data), self.config.seed, self.config.fit_steps)
        try:
            ws = self.assembly.warm_start(self.kind, self.model, self.normalizer, train, config)
        except K.FitInterrupted:
            raise KeyboardInterrupt from None
        _stop_if_interrupted(self.assembly.train(self.kind, self.model, ws))

    def refit(self, data: Dataset, episode: int, step: int = 0) -> None:
        """Refit the current weights on ``data`` (a fresh Adam, ``refit_steps`` at most);
        ``step`` > 0: a refit within the episode, after that many steps."""
        seed = self.config.seed + episode + 1 + 1000 * step
        config = self._fit_config(len(data), seed, self.config.refit_steps)
        _stop_if_interrupted(
            fit(self.model, D.tensors(data), config, progress=False, desc=f"refit {self.kind}")
        )
        self.model.eval()

    def _fit_config(self, n: int, seed: int, max_steps: int | None):
        config = default_fit_config(n, seed, max_steps)
        return dataclasses.replace(config, rollout_horizon=self.config.rollout_horizon)


def _stop_if_interrupted(result) -> None:
    """An interrupted fit (fit swallows Ctrl-C) interrupts the loop too, so that the episode
    is not recorded and a resumed run repeats it."""
    if result.stopped_reason == StopReason.INTERRUPTED:
        raise KeyboardInterrupt


def initial_data(spec: SystemSpec, config: OnlineConfig) -> Dataset:
    """Return the random-input dataset the first fit sees (``config.initial_sampler``)."""
    if config.initial_sampler == "env":
        return random_episodes(
            spec, config.initial_samples, seed=config.seed, episode_steps=config.episode_steps
        )
    return collect(spec, config.initial_samples, seed=config.seed)


def check_run(spec: SystemSpec, kind: str, config: OnlineConfig) -> None:
    """Raise UsageError for an unknown kind or one that cannot model ``spec``, GrayboxError
    for a spec that has no reward to control for (``OnlineConfig`` refuses its own counts
    when it is made)."""
    if kind not in model_choices():
        raise UsageError(f"unknown model {kind!r}; choose one of {', '.join(model_choices())}")
    reason = K.get(kind).applies(spec) if kind != TRUTH else None
    if reason is not None:
        raise UsageError(f"{kind} cannot model {spec.name}: {reason}")
    if not spec.reward.terms:
        raise GrayboxError(f"{spec.name}: the spec has no [reward] terms to control for")


def run_loop(
    spec: SystemSpec,
    kind: str,
    config: OnlineConfig,
    store: RunStore,
    *,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    threads: int | None = 1,
) -> list[dict]:
    """Run (or resume from ``store``) the online MBRL loop; return one row per episode.

    Args:
        spec: the system (with ``[mppi]`` and ``[reward]`` settings).
        kind: a registered model kind, or "truth".
        config: the loop's settings.
        store: keeps the run's state (see :class:`RunStore`).
        progress: a tqdm bar over the episodes.
        log: receives one line per notable event (failed episodes, resume).
        threads: torch intra-op threads during the run (None: leave torch's setting).
    """
    check_run(spec, kind, config)
    previous = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(threads)
    try:
        return _run(spec, kind, config, store, progress, log)
    finally:
        torch.set_num_threads(previous)


def _start(spec, kind, config, store, env, log) -> tuple[OnlineState, Learner | None]:
    """Return the state to continue from and the learner (None for the truth)."""
    settings = run_settings(spec, kind, config)
    state = store.load(settings)
    if state is not None:
        learner = None
        if kind != TRUTH:
            learner = Learner(spec, kind, config, Normalizer(env.sim.nx, env.sim.nu))
            learner.model.load_state_dict(state.model)
        log(f"resuming: {len(state.rows)} of {config.episodes} episodes done")
        return state, learner
    state = OnlineState(settings)
    if kind == TRUTH:
        return state, None
    state.buffer = initial_data(spec, config)
    learner = Learner(spec, kind, config, Normalizer.fit(*D.tensors(state.buffer)[:3]))
    learner.first_fit(state.buffer)
    state.model = learner.model.state_dict()
    store.save(state)
    return state, learner


def _run(spec, kind, config: OnlineConfig, store: RunStore, progress, log) -> list[dict]:
    from tqdm.std import tqdm

    env = SystemEnv(spec, max_episode_steps=config.episode_steps)
    state, learner = _start(spec, kind, config, store, env, log)
    dynamics = TruthDynamics(spec) if learner is None else learner.model
    identity = {k: state.settings[k] for k in ("system", "model", "seed")}
    bar = tqdm(
        total=config.episodes,
        initial=min(len(state.rows), config.episodes),
        disable=not progress,
        desc=f"mbrl {spec.name} {kind}",
        unit="episode",
    )
    try:
        for episode in range(len(state.rows), config.episodes):
            row = _episode(spec, env, dynamics, learner, state, config, episode, log)
            state.rows.append({**identity, **row})
            if learner is not None:
                state.model = learner.model.state_dict()
            store.save(state)
            bar.update(1)
            bar.set_postfix(ret=f"{row['return']:.3g}", rmse=f"{row['model_rmse']:.3g}")
    finally:
        bar.close()
    return state.rows


def _episode(spec, env, dynamics, learner, state: OnlineState, config, episode, log) -> dict:
    """Run one episode, add it to the buffer, refit; return its row (without the identity)."""
    t0 = time.perf_counter()
    seed = episode_seed(config.seed, episode)
    controller = make_controller(
        spec,
        dynamics,
        reward=env.reward_fn,
        seed=seed,
        horizon=config.horizon,
        samples=config.samples,
    )
    fit_time = [0.0]

    def refit_within(partial: Dataset):
        t = time.perf_counter()
        learner.refit(D.concat(state.buffer, partial), episode, step=len(partial))
        fit_time[0] += time.perf_counter() - t
        return learner.model

    result = run_episode(
        env,
        controller,
        seed=seed,
        log=log,
        refit=refit_within if learner is not None else None,
        refit_every=config.refit_every,
    )
    t_episode = time.perf_counter() - t0 - fit_time[0]
    data = result["data"]
    rmse = one_step_rmse(dynamics, data, env.unit_blocks)
    state.buffer = data if state.buffer is None else D.concat(state.buffer, data)
    t1 = time.perf_counter()
    if learner is not None:
        learner.refit(state.buffer, episode)
    return {
        "episode": episode,
        "return": result["return"],
        "steps": result["steps"],
        "failed": int(result["failed"]),
        "terminated": int(result["terminated"]),
        "model_rmse": rmse,
        "episode_seconds": t_episode,
        "fit_seconds": time.perf_counter() - t1 + fit_time[0],
        "seconds": time.perf_counter() - t0,
        "n_buffer": len(state.buffer),
    }
