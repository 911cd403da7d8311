"""benchmarks/mujoco_sysid_side.py: the MJCF mujoco.sysid fits is the simulator's, stepped alike."""

from __future__ import annotations

import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
import torch

from graybox.data.states import StateSampler
from graybox.sim import Simulator
from graybox.spec import resolve_spec

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
side = pytest.importorskip("mujoco_sysid_side")

UR5 = Path(__file__).resolve().parents[1] / "models" / "ur5.toml"


def test_mjcf_steps_as_the_simulator():
    """The benchmark's MJCF, stepped by mujoco_step, gives the simulator's next states."""
    spec = resolve_spec(UR5)
    sim = Simulator(spec)
    rng = np.random.default_rng(0)
    states = StateSampler(sim)
    x = np.array([states.sample_state(rng) for _ in range(5)])
    u = np.array([states.sample_input(rng) for _ in range(5)])
    expected = []
    for xi, ui in zip(x, u):
        sim.set_state(xi)
        expected.append(sim.step(ui))
    step = side.mujoco_step(side.simulator_mjspec(spec).compile(), spec.simulation.substeps)
    got = step(torch.as_tensor(x), torch.as_tensor(u)).numpy()
    np.testing.assert_allclose(got, np.array(expected), atol=1e-9)


def test_mass_setter_scales_the_inertia():
    """Writing a mass scales the body's inertia with it and keeps its centre of mass."""
    spec = resolve_spec(UR5)
    mj = side.simulator_mjspec(spec)
    nominal = {b.name: (b.mass, np.array(b.fullinertia)) for b in mj.bodies if b.name != "world"}
    before = mj.compile()
    side.write_parameter(mj, "mass:forearm_link", 2 * nominal["forearm_link"][0], nominal)
    after = mj.compile()
    i = mujoco.mj_name2id(after, mujoco.mjtObj.mjOBJ_BODY, "forearm_link")
    np.testing.assert_allclose(after.body_mass[i], 2 * before.body_mass[i])
    np.testing.assert_allclose(after.body_inertia[i], 2 * before.body_inertia[i], rtol=1e-9)
    np.testing.assert_allclose(after.body_ipos[i], before.body_ipos[i])
