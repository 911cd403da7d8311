"""Online model-based RL (paper, section 4.4): MPPI on a learned model, refit after every episode.

The loop, for one system, model kind and seed:

1. a random-input dataset: ``initial_samples`` transitions (256 by default) of the "uniform"
   sampler of :func:`graybox.data.collect` (fresh spec-range state, uniform input), seeded
   with ``seed``; the model is built on its statistics (the normalizer stays fixed after) and
   fitted from scratch with graybox's default settings (NMOE first fits an MWB and starts from
   its top gate and parameters, as :func:`graybox.sysid.pipeline.identify` does);
2. per episode: one episode of the environment with MPPI planning on the current model; its
   transitions join the buffer; the model is refitted on the whole buffer, warm-started (the
   same weights, a fresh Adam) for at most ``refit_steps`` optimizer steps;
3. after every episode ``--out`` gets ``buffer.npz`` (all transitions so far),
   ``checkpoint.pt`` (model weights, episodes done, the rows), ``episodes.csv`` and
   ``learning_curve.png``. A run started again on the same folder resumes after its last
   finished episode, if it has the same settings (spec content hash, seed, sizes and budgets;
   only ``episodes`` may grow); a folder of other settings is an error, never reused.

``kind = "truth"`` plans with MuJoCo itself (:class:`~graybox.control.mppi.TruthDynamics`)
and learns nothing. An MPPI step that returns a non-finite input ends its episode as failed
(the state is logged); the run goes on.
"""

from __future__ import annotations

import csv
import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from graybox.atomic import atomic_write
from graybox.control.mppi import Controller, TruthDynamics, make_controller
from graybox.data import Dataset, collect, load_npz, save_npz
from graybox.envs.system_env import DEFAULT_EPISODE_STEPS, EPISODE_STEPS, SystemEnv
from graybox.errors import GrayboxError, UsageError
from graybox.fit import FitConfig, fit, save_atomic
from graybox.fit import load_checkpoint as load_state
from graybox.nn import Normalizer, perturbed_theta
from graybox.spec.schema import SystemSpec
from graybox.sysid import data as D
from graybox.sysid.kinds import KINDS, WHITE_BOX_KINDS, build_model, white_box_ops
from graybox.sysid.pipeline import default_fit_config, warm_start_from_mwb
from graybox.sysid.whitebox import build_white_box

MODEL_CHOICES = (*KINDS, "truth")
COLUMNS = ("system", "model", "seed", "episode", "return", "steps", "failed", "terminated",
           "model_rmse", "episode_seconds", "fit_seconds", "seconds", "n_buffer")
CHECKPOINT, BUFFER, CSV, PLOT = "checkpoint.pt", "buffer.npz", "episodes.csv", "learning_curve.png"


@dataclass(frozen=True)
class OnlineConfig:
    """Settings of :func:`run_online`.

    Attributes:
        episodes: episodes to run in total (a resumed run continues up to this many).
        seed: seeds the initial data, model initialisation, fits, start states and MPPI noise.
        initial_samples: size of the random-input dataset.
        episode_steps: episode length (None: the environment's, see ``EPISODE_STEPS``).
        horizon, samples: MPPI T and K (None: the spec's).
        fit_steps: optimizer-step budget of the first fit (None: ``default_fit_config``'s).
        refit_steps: optimizer-step budget of each warm-started refit.
        backend: white-box op backend ("c" on the CPU).
    """

    episodes: int = 20
    seed: int = 0
    initial_samples: int = 256
    episode_steps: int | None = None
    horizon: int | None = None
    samples: int | None = None
    fit_steps: int | None = None
    refit_steps: int = 2000
    backend: str = "c"


def fit_config(n: int, seed: int, max_steps: int | None) -> FitConfig:
    """Return the default fit settings for ``n`` samples, capped at ``max_steps`` steps."""
    config = default_fit_config(n, seed)
    if max_steps is None:
        return config
    per_epoch = max(1, -(-int(0.8 * n) // config.batch_size))
    return dataclasses.replace(config, epochs=max(1, max_steps // per_epoch))


def episode_seed(seed: int, episode: int) -> int:
    """Return the seed of one episode's start state and MPPI noise."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0])


def run_episode(env: SystemEnv, controller: Controller, *, seed: int,
                log: Callable[[str], None] = lambda s: None) -> dict:
    """Run one episode; return its transitions, return, steps, and whether MPPI failed or the
    environment terminated it (e.g. a fallen Hopper).

    A non-finite MPPI input ends the episode as failed (the state is logged); the transitions
    until then are kept.
    """
    x, _ = env.reset(seed=seed)
    controller.reset()
    xs, us, xn, modes, total, failed, terminated = [], [], [], [], 0.0, False, False
    for _ in range(env.max_episode_steps):
        u = controller.act(x)
        if not np.all(np.isfinite(u)):
            failed = True
            log(f"MPPI returned a non-finite input at step {len(xs)}, state "
                f"{np.array2string(x, precision=4)}; episode marked failed")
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
    nx, nu = env.sim.nx, env.sim.nu
    data = Dataset(np.reshape(xs, (-1, nx)), np.reshape(us, (-1, nu)), np.reshape(xn, (-1, nx)),
                   np.array(modes, dtype=np.int64))
    return {"data": data, "return": total, "steps": len(xs), "failed": failed,
            "terminated": terminated}


def one_step_rmse(dynamics, data: Dataset) -> float:
    """Return the one-step RMSE [state units] of ``dynamics`` on ``data`` (NaN if empty)."""
    if len(data) == 0:
        return float("nan")
    with torch.no_grad():
        pred = dynamics(torch.tensor(data.x), torch.tensor(data.u))
    return float((pred.double() - torch.tensor(data.x_next)).pow(2).mean().sqrt())


def concat(a: Dataset, b: Dataset) -> Dataset:
    """Return the transitions of ``a`` followed by those of ``b`` (``a``'s meta)."""
    mode = (np.concatenate([a.mode, b.mode]) if a.mode is not None and b.mode is not None
            else None)
    return Dataset(np.concatenate([a.x, b.x]), np.concatenate([a.u, b.u]),
                   np.concatenate([a.x_next, b.x_next]), mode, a.meta)


class _Learner:
    """The model of one kind, its first fit and its refits."""

    def __init__(self, spec: SystemSpec, kind: str, config: OnlineConfig, normalizer):
        self.spec, self.kind, self.config, self.normalizer = spec, kind, config, normalizer
        self.ops, self.params, self.theta0 = [], None, None
        if kind in WHITE_BOX_KINDS:
            white = build_white_box(spec)
            self.ops, self.params = white_box_ops(white.steps, config.backend), white.params
            generator = torch.Generator().manual_seed(config.seed)
            self.theta0 = perturbed_theta(self.params, spec.parameters.initial_error, generator)
        self.model = self._build(kind, normalizer)

    def _build(self, kind, normalizer):
        return build_model(kind, self.spec, normalizer, ops=self.ops, params=self.params,
                           theta_init=self.theta0, seed=self.config.seed)

    def first_fit(self, data: Dataset) -> None:
        train = D.tensors(data)
        config = fit_config(len(data), self.config.seed, self.config.fit_steps)
        if self.kind == "nmoe":
            mwb = self._build("mwb", self.normalizer)
            _fit(mwb, train, config)
            warm_start_from_mwb(self.model, mwb)
        _fit(self.model, train, config)

    def refit(self, data: Dataset, episode: int) -> None:
        config = fit_config(len(data), self.config.seed + episode + 1, self.config.refit_steps)
        _fit(self.model, D.tensors(data), config)


def _fit(model, train, config: FitConfig) -> None:
    """Fit quietly; an interrupted fit (fit swallows Ctrl-C) interrupts the loop too, so that
    the episode is not recorded and a resumed run repeats it."""
    if fit(model, train, config, progress=False).stopped_reason == "interrupted":
        raise KeyboardInterrupt


def run_online(spec: SystemSpec, kind: str, out: str | Path, config: OnlineConfig, *,
               progress: bool = True, log: Callable[[str], None] = lambda s: None,
               threads: int | None = 1) -> list[dict]:
    """Run (or resume) the online MBRL loop; return one row per finished episode.

    Args:
        spec: the system (with ``[mppi]`` and ``[reward]`` settings).
        kind: nmoe, bb, mbb, mwb or truth.
        out: the run folder (created; an existing run of the same settings is resumed).
        config: the loop's settings.
        progress: a tqdm bar over the episodes.
        log: receives one line per notable event (failed episodes, resume).
        threads: torch intra-op threads during the run (None: leave torch's setting).

    Raises:
        UsageError: an unknown kind or a count below 1.
        GrayboxError: a spec without reward terms, or ``out`` holding another run.
    """
    if kind not in MODEL_CHOICES:
        raise UsageError(f"unknown model {kind!r}; choose one of {', '.join(MODEL_CHOICES)}")
    if config.episodes < 1 or config.initial_samples < 1:
        raise UsageError("episodes and initial samples must be >= 1")
    if not spec.reward.terms:
        raise GrayboxError(f"{spec.name}: the spec has no [reward] terms to control for")
    previous = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(threads)
    try:
        return _run(spec, kind, Path(out), config, progress, log)
    finally:
        torch.set_num_threads(previous)


def run_settings(spec: SystemSpec, kind: str, config: OnlineConfig) -> dict:
    """Return what identifies a run: all but ``episodes`` must match for a resume."""
    steps = config.episode_steps or EPISODE_STEPS.get(spec.name, DEFAULT_EPISODE_STEPS)
    return {"system": spec.name, "model": kind, "seed": config.seed, "spec_hash": spec.hash,
            "env_steps": int(steps),
            **{k: v for k, v in dataclasses.asdict(config).items() if k != "episodes"}}


def resume_state(out: Path, spec: SystemSpec, kind: str, config: OnlineConfig) -> dict | None:
    """Return the checkpoint of the run in ``out`` (None: no run there yet).

    Raises:
        GrayboxError: ``out`` holds a run of other settings (named), or another checkpoint.
    """
    path = Path(out) / CHECKPOINT
    if not path.is_file():
        return None
    state = load_state(path)
    settings = run_settings(spec, kind, config)
    if not isinstance(state, dict) or state.get("settings") != settings:
        old = (state.get("settings") or state.get("identity") or {}) if isinstance(
            state, dict) else {}
        diff = sorted(k for k in settings if old.get(k) != settings[k])
        raise GrayboxError(f"{out} holds another run (it differs in {', '.join(diff)}); "
                           "use a new --out, or delete the folder to start over")
    return state


def _run(spec, kind, out: Path, config: OnlineConfig, progress, log) -> list[dict]:
    if out.exists() and not out.is_dir():
        raise GrayboxError(f"{out} is a file, not a run folder")
    out.mkdir(parents=True, exist_ok=True)
    env = SystemEnv(spec, max_episode_steps=config.episode_steps)
    settings = run_settings(spec, kind, config)
    identity = {k: settings[k] for k in ("system", "model", "seed")}
    learner, rows, buffer = None, [], None
    state = resume_state(out, spec, kind, config)
    if state is not None:
        rows = list(state["rows"])
        if state["n_buffer"]:
            full = load_npz(out / BUFFER)
            buffer = D.subset(full, np.arange(state["n_buffer"]))
        if kind != "truth":
            learner = _Learner(spec, kind, config, Normalizer(env.sim.nx, env.sim.nu))
            learner.model.load_state_dict(state["model"])
        log(f"resuming {out} after episode {len(rows) - 1}")
    elif kind != "truth":
        buffer = collect(spec, config.initial_samples, seed=config.seed)
        learner = _Learner(spec, kind, config, Normalizer.fit(*D.tensors(buffer)[:3]))
        learner.first_fit(buffer)
        _save(out, settings, rows, buffer, learner)
    dynamics = TruthDynamics(spec) if kind == "truth" else learner.model
    from tqdm.std import tqdm

    bar = tqdm(total=config.episodes, initial=min(len(rows), config.episodes),
               disable=not progress, desc=f"mbrl {spec.name} {kind}", unit="episode")
    try:
        for episode in range(len(rows), config.episodes):
            t0 = time.perf_counter()
            seed = episode_seed(config.seed, episode)
            controller = make_controller(spec, dynamics, reward=env.reward_fn, seed=seed,
                                         horizon=config.horizon, samples=config.samples)
            result = run_episode(env, controller, seed=seed, log=log)
            t_episode = time.perf_counter() - t0
            data = result["data"]
            rmse = one_step_rmse(dynamics, data)
            buffer = data if buffer is None else concat(buffer, data)
            t1 = time.perf_counter()
            if learner is not None:
                learner.refit(buffer, episode)
                learner.model.eval()
            row = {**identity, "episode": episode, "return": result["return"],
                   "steps": result["steps"], "failed": int(result["failed"]),
                   "terminated": int(result["terminated"]),
                   "model_rmse": rmse, "episode_seconds": t_episode,
                   "fit_seconds": time.perf_counter() - t1,
                   "seconds": time.perf_counter() - t0, "n_buffer": len(buffer)}
            rows.append(row)
            _save(out, settings, rows, buffer, learner)
            bar.update(1)
            bar.set_postfix(ret=f"{row['return']:.3g}", rmse=f"{rmse:.3g}")
    finally:
        bar.close()
    return rows


def _save(out: Path, settings: dict, rows: list[dict], buffer, learner) -> None:
    """Write the buffer, then the checkpoint (the resume point), then the CSV and the plot."""
    if buffer is not None:
        save_npz(out / BUFFER, buffer)
    save_atomic({"format": 2, "settings": settings, "rows": rows,
                 "n_buffer": len(buffer) if buffer is not None else 0,
                 "model": learner.model.state_dict() if learner is not None else None},
                out / CHECKPOINT)
    write_csv(out / CSV, rows)
    if rows:
        plot_learning_curve(rows, out / PLOT)


def write_csv(path: Path, rows: list[dict]) -> None:
    """Write the episode rows (:data:`COLUMNS`) to ``path`` atomically."""
    def write(fh) -> None:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)

    atomic_write(path, write, text=True)


def plot_learning_curve(rows: list[dict], path: Path) -> None:
    """Plot the return per episode (failed episodes marked x) to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ep = np.array([r["episode"] for r in rows])
    ret = np.array([r["return"] for r in rows])
    failed = np.array([bool(r["failed"]) for r in rows])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ep, ret, "o-", label=rows[0]["model"])
    if failed.any():
        ax.plot(ep[failed], ret[failed], "rx", label="MPPI failed")
    ax.set(xlabel="episode", ylabel="return", title=f"{rows[0]['system']}, seed {rows[0]['seed']}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
