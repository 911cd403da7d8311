"""Trajectory logs made from the ground-truth simulator, clean or as an encoder sees them.

:func:`simulate_log` runs random-input episodes of a spec's MuJoCo model and records them
as a robot would: one row per control period, optionally with timestamp jitter and an input
delay. :func:`corrupt` adds what real sensors add (encoder quantization, noise, input noise)
and drops the velocities. Tests and benchmarks use them as oracles for the log path.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from graybox.data.floating_states import FloatingSampler
from graybox.data.log import Trajectory
from graybox.data.states import StateSampler
from graybox.errors import UsageError
from graybox.sim import Simulator
from graybox.spec import SystemSpec

ENCODER_BITS = 16  # positions quantized to 2π / 2**bits per count


def fine_spec(spec: SystemSpec, oversample: int) -> SystemSpec:
    """Return ``spec`` stepped ``oversample`` times per period: the same MuJoCo timestep
    (``oversample`` must divide ``simulation.substeps``), so the physics is unchanged."""
    sim = spec.simulation
    if oversample < 1 or sim.substeps % oversample:
        raise UsageError(
            f"oversample {oversample} must divide the spec's {sim.substeps} substeps per period"
        )
    fine = dataclasses.replace(sim, dt=sim.dt / oversample, substeps=sim.substeps // oversample)
    return dataclasses.replace(spec, simulation=fine)


def simulate_log(
    spec: SystemSpec,
    episodes: int,
    steps: int,
    *,
    seed: int,
    delay: int = 0,
    oversample: int = 1,
    jitter: float = 0.0,
    effects: bool = True,
    commands: Callable[[np.random.Generator, np.ndarray], np.ndarray] | None = None,
    at_rest: bool = False,
) -> list[Trajectory]:
    """Simulate ``episodes`` random-input episodes of ``steps + 1`` rows each.

    Row k logs the command ``u_k`` (uniform in the spec's input range, or
    ``commands(rng, t)`` of the rows' nominal times t, shape (steps + 1, nu)); the simulator
    applies ``u_{k-delay}`` over period k (zeros before the first). With ``oversample``
    m > 1 the state is available every dt/m, and a row's timestamp (and logged state) is
    off its nominal ``k dt`` by a whole number of those fine steps, drawn from
    N(0, jitter²) and clipped to less than half a period (the first row is on time).

    Returns:
        The episodes, with true velocities ``v`` (graybox's convention).
    """
    rng = np.random.default_rng(seed)
    sim = Simulator(fine_spec(spec, oversample), effects=effects)
    nominal_t = np.arange(steps + 1) * spec.simulation.dt
    states = FloatingSampler(sim) if sim.floating else StateSampler(sim)
    dt, m = spec.simulation.dt, oversample
    out = []
    for e in range(episodes):
        if commands is None:
            u = np.array([states.sample_input(rng) for _ in range(steps + 1)])
        else:
            u = np.asarray(commands(rng, nominal_t), dtype=float)
        applied = np.concatenate([np.zeros((delay, sim.nu)), u])[: steps + 1]
        start = states.sample_state(rng)
        if at_rest:  # from rest, as a robot starts a run
            start[sim.nq :] = 0.0
        sim.set_state(start)
        fine = [sim.get_state()]
        for k in range(steps + 1):
            for _ in range(m):
                fine.append(sim.step(applied[k]))
        fine = np.array(fine)
        reach = (m - 1) // 2
        offset = np.clip(np.round(rng.normal(0.0, jitter, steps + 1) / (dt / m)), -reach, reach)
        offset = offset.astype(int) if jitter > 0 else np.zeros(steps + 1, dtype=int)
        offset[0] = 0
        index = m * np.arange(steps + 1) + offset
        x = fine[index]
        t = index * (dt / m)
        rows = np.arange(steps + 1) + 1 + e * (steps + 1)
        out.append(Trajectory(t, x[:, : sim.nq], u, x[:, sim.nq :], rows, f"episode {e}"))
    return out


def corrupt(
    trajectories: list[Trajectory],
    *,
    seed: int,
    bits: int = ENCODER_BITS,
    noise: float = 0.0,
    input_noise: float = 0.0,
    floating: bool = False,
) -> list[Trajectory]:
    """Return the episodes as sensors report them: positions plus N(0, noise²) [rad or m],
    quantized to 2π/2**bits per count (a floating base's pose is left as it is), inputs plus
    N(0, (input_noise · std(u))²) per column, and no velocities."""
    rng = np.random.default_rng(seed)
    step = 2.0 * np.pi / 2**bits
    out = []
    for tr in trajectories:
        q = tr.q.copy()
        joints = slice(7, None) if floating else slice(None)
        q[:, joints] = np.round((q[:, joints] + rng.normal(0, noise, q[:, joints].shape)) / step)
        q[:, joints] *= step
        scale = input_noise * np.maximum(tr.u.std(axis=0), 1e-12)
        u = tr.u + rng.normal(0.0, 1.0, tr.u.shape) * scale
        out.append(Trajectory(tr.t, q, u, None, tr.rows, tr.source))
    return out
