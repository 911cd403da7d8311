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
from graybox.data.log_simulate import simulate_log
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
    """Simulate ``episodes`` Fourier-torque episodes of ``steps + 1`` rows each, from rest,
    logged as :func:`~graybox.data.log_simulate.simulate_log` logs (same arguments, true
    velocities)."""
    limit = np.array([a.limit for a in spec.actuators])

    def commands(rng: np.random.Generator, t: np.ndarray) -> np.ndarray:
        u = fourier_torques(rng, t, limit)
        return u + DITHER * limit * rng.uniform(-1.0, 1.0, u.shape)

    return simulate_log(
        spec, episodes, steps, seed=seed, delay=delay, oversample=oversample, jitter=jitter,
        commands=commands, at_rest=True,
    )  # fmt: skip
