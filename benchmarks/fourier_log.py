"""Trajectory logs under smooth excitation: random Fourier torques, not a fresh one per period.

:func:`graybox.data.log_simulate.simulate_log` draws a new uniform torque every period, so the
acceleration jumps every 10 ms and velocities cannot be recovered from 100 Hz positions (on
the UR5, central differences of *exact* positions are 0.42 rad/s RMS off). A robot is
excited smoothly (``graybox excite`` designs Fourier trajectories); :func:`fourier_log` logs
the same way as ``simulate_log`` (delay, fine steps, jittered timestamps) with a torque per
joint that is a finite Fourier series plus a small dither (a fresh uniform torque every
period, :data:`DITHER`), held over each period. Without the dither ``--input-delay auto``'s
linear proxy cannot see a one-period delay (held-out errors 0.472, 0.473, ... for 0, 1, ...:
it picks 0); with it, it finds the delay, and central differences of exact positions are
0.03 rad/s RMS off.
"""

from __future__ import annotations

import numpy as np

from graybox.data.log import Trajectory
from graybox.data.log_simulate import fine_spec
from graybox.data.states import StateSampler
from graybox.sim import Simulator
from graybox.spec import SystemSpec

HARMONICS = 5
BASE_FREQUENCY = 0.2  # [Hz]
SHARE = 0.15  # peak torque, of each joint's limit
DITHER = 0.05  # a fresh uniform torque every period, +- this share of the limit


def fourier_torques(rng: np.random.Generator, t: np.ndarray, limit: np.ndarray) -> np.ndarray:
    """Return torques [N·m], shape (len(t), nu): per joint Σ_k a_k sin(2π k f t + φ_k),
    a_k ~ N(0, 1/k²), φ_k uniform, scaled to a peak of ``SHARE`` of ``limit`` over ``t``."""
    k = np.arange(1, HARMONICS + 1)
    amp = rng.normal(size=(len(limit), HARMONICS)) / k
    phase = rng.uniform(0.0, 2 * np.pi, size=(len(limit), HARMONICS))
    wave = np.sin(2 * np.pi * BASE_FREQUENCY * k[None, :, None] * t + phase[..., None])
    u = (amp[..., None] * wave).sum(axis=1).T
    return SHARE * limit * u / np.abs(u).max(axis=0)


def fourier_log(
    spec: SystemSpec,
    episodes: int,
    steps: int,
    *,
    seed: int,
    delay: int = 0,
    oversample: int = 1,
    jitter: float = 0.0,
) -> list[Trajectory]:
    """Simulate ``episodes`` Fourier-torque episodes of ``steps + 1`` rows each, logged as
    :func:`~graybox.data.log_simulate.simulate_log` logs (same arguments, true velocities)."""
    rng = np.random.default_rng(seed)
    sim = Simulator(fine_spec(spec, oversample))
    states = StateSampler(sim)
    limit = np.array([a.limit for a in spec.actuators])
    dt, m = spec.simulation.dt, oversample
    out = []
    for e in range(episodes):
        commands = fourier_torques(rng, np.arange(steps + 1) * dt, limit)
        commands += DITHER * limit * rng.uniform(-1.0, 1.0, commands.shape)
        applied = np.concatenate([np.zeros((delay, sim.nu)), commands])[: steps + 1]
        start = states.sample_state(rng)
        start[sim.nq :] = 0.0  # from rest, as a robot starts a run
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
        rows = np.arange(steps + 1) + 1 + e * (steps + 1)
        out.append(
            Trajectory(index * (dt / m), x[:, : sim.nq], commands, x[:, sim.nq :], rows, f"ep {e}")
        )
    return out
