"""benchmarks/fourier_log.py: smooth-excitation logs are the simulator's, delay included."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from graybox.sim import Simulator
from graybox.spec import resolve_spec

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
fourier_log = pytest.importorskip("fourier_log")

UR5 = Path(__file__).resolve().parents[1] / "models" / "ur5.toml"


def test_log_replays_with_the_delayed_commands():
    """Replaying the logged commands one period late from the first row gives the logged
    states; the torques stay within their share of the limits plus the dither."""
    spec = resolve_spec(UR5)
    (tr,) = fourier_log.fourier_log(spec, 1, 20, seed=0, delay=1)
    sim = Simulator(spec)
    sim.set_state(np.concatenate([tr.q[0], tr.v[0]]))
    states = [sim.step(u) for u in np.concatenate([np.zeros((1, sim.nu)), tr.u[:-1]])]
    np.testing.assert_allclose(np.array(states)[:-1], np.c_[tr.q, tr.v][1:], atol=1e-12)
    np.testing.assert_allclose(tr.t, np.arange(21) * spec.simulation.dt)
    limit = np.array([a.limit for a in spec.actuators])
    share = fourier_log.SHARE + fourier_log.DITHER
    assert (np.abs(tr.u) <= share * limit + 1e-9).all()
