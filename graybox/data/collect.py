"""Collect transition datasets from the ground-truth simulator.

Samplers:

- ``"uniform"`` (the paper's): each transition starts from a fresh state drawn by
  :class:`~graybox.data.states.StateSampler` with an input uniform in its range, and is
  simulated for one ``dt``.
- ``"rollout"``: transitions along random-input trajectories. A trajectory starts from a
  state drawn as for "uniform", applies a fresh uniform input every step and restarts after
  ``sampling.rollout_length`` steps, or earlier when the state is not finite, a velocity
  leaves ten times its sampling range, or the base height drops below
  ``sampling.min_base_height`` (a fallen legged robot, whose body would sink through the
  floor: only its contact frames collide).

Collection is deterministic given the seed: all randomness comes from one
``numpy.random.default_rng(seed)`` and MuJoCo is deterministic.
"""

from __future__ import annotations

import numpy as np

from graybox._version import __version__
from graybox.data.dataset import Dataset
from graybox.data.floating_states import FloatingSampler
from graybox.data.states import StateSampler
from graybox.errors import UsageError
from graybox.sim import Simulator
from graybox.spec import SystemSpec
from graybox.vocabulary import Sampler, choices

SAMPLERS = choices(Sampler)
# Training sets use the seeds 0, 1, ...; a test set's seed is far from them: the sweeps'
# fixed test set is drawn with TEST_SEED, and a run with training seed s tests on
# holdout_seed(s) (graybox sysid, the notebooks, the benchmarks).
TEST_SEED = 1_000_003


def holdout_seed(seed: int = 0) -> int:
    """Return the seed of the test set that goes with training seed ``seed``."""
    return TEST_SEED + seed


def collect(
    spec: SystemSpec,
    n: int,
    *,
    seed: int,
    sampler: str = "uniform",
    progress: bool = False,
    effects: bool = True,
) -> Dataset:
    """Simulate ``n`` transitions of ``spec``'s system.

    Args:
        spec: the system spec.
        n: number of transitions (>= 1).
        seed: seed of the numpy Generator that draws states and inputs.
        sampler: "uniform" or "rollout" (see the module docstring).
        progress: show a tqdm progress bar (for long runs).
        effects: simulate the spec's hard-to-model effects.

    Returns:
        The dataset, with mode labels and ``meta``.

    Raises:
        UsageError: ``n < 1`` or an unknown sampler.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise UsageError(f"the number of samples must be a positive integer, got {n!r}")
    if sampler not in SAMPLERS:
        raise UsageError(f"sampler: expected one of {', '.join(SAMPLERS)}, got {sampler!r}")
    rng = np.random.default_rng(seed)
    sim = Simulator(spec, effects=effects)
    states = FloatingSampler(sim) if sim.floating else StateSampler(sim)
    x = np.empty((n, sim.nx))
    u = np.empty((n, sim.nu))
    x_next = np.empty((n, sim.nx))
    mode = np.empty(n, dtype=np.int64)
    bar = _progress(n, spec.name, progress)
    if sampler == Sampler.UNIFORM:
        i = 0
        while i < n:
            x0, u0 = states.sample_state(rng), states.sample_input(rng)
            sim.set_state(x0)
            x1 = sim.step(u0)
            if not np.all(np.isfinite(x1)):
                continue
            x[i], u[i], x_next[i], mode[i] = x0, u0, x1, sim.last_mode()
            i += 1
            bar.update()
    else:
        _rollouts(sim, states, rng, x, u, x_next, mode, bar)
    bar.close()
    meta = {
        "system": spec.name,
        "dt": spec.simulation.dt,
        "state_names": list(sim.state_names),
        "input_names": list(sim.input_names),
        "mode_names": list(spec.mode_names),
        "mode_contacts": [list(m.contacts) for m in spec.modes],
        "spec_hash": spec.hash,
        "seed": int(seed),
        "sampler": sampler,
        "effects": effects,
        "graybox_version": __version__,
    }
    return Dataset(x, u, x_next, mode, meta)


def _rollouts(sim, states, rng, x, u, x_next, mode, bar) -> None:
    """Fill the arrays with transitions along random-input rollouts."""
    s = sim.spec.sampling
    v_bound = 10.0 * np.maximum(np.abs(states.v_lo), np.abs(states.v_hi)) + 1e-9
    i_height = states.i_height if states.ground else None
    n, i, steps = x.shape[0], 0, 0
    x0 = states.sample_state(rng)
    sim.set_state(x0)
    while i < n:
        u0 = states.sample_input(rng)
        x1 = sim.step(u0)
        steps += 1
        ok = bool(np.all(np.isfinite(x1)))
        if ok:
            x[i], u[i], x_next[i], mode[i] = x0, u0, x1, sim.last_mode()
            i += 1
            bar.update()
        fallen = (
            i_height is not None
            and s.min_base_height is not None
            and x1[i_height] < s.min_base_height
        )
        if not ok or fallen or steps >= s.rollout_length or np.any(np.abs(x1[sim.nq :]) > v_bound):
            x1, steps = states.sample_state(rng), 0
            sim.set_state(x1)
        x0 = x1


class _NoBar:
    def update(self, k: int = 1) -> None:
        pass

    def close(self) -> None:
        pass


def _progress(n: int, name: str, enabled: bool):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=n, desc=f"collect {name}", unit="sample", mininterval=0.5)
