"""The paper's gating studies (section 4.3): what the top gate h and the bottom gate g learn.

A spec takes part through ``[study] gating``:

- ``"phase"`` (the paper's cart): NMOE fitted on a one-dof system with two modes; three
  zero-input trajectories from random initial states, simulated in MuJoCo, and h on their
  states and over the (q, qdot) phase plane at u = 0. h_1 is the first mode (the cart's wall
  contact), h_2 the second (free).
- ``"effects"`` (the paper's reacher): NMOE fitted on data simulated with the joint damping
  and dry friction scaled by ``[study] gating_levels`` (0: the white box's own assumption,
  none of either); the mean white-box responsibility E[g_wb] over the test states per level
  is the sweep's ``white_box_share``.

Pure computation: the runner (``graybox.bench.run``) writes the CSVs and figures.
"""

from __future__ import annotations

import numpy as np
import torch

from graybox.bench.sweep import Cell, fit_cell
from graybox.data.dataset import Dataset
from graybox.data.states import StateSampler
from graybox.sim import Simulator
from graybox.spec import SystemSpec

N_TRAJECTORIES = 3
TRAJECTORY_STEPS = 300  # 3 s at dt = 0.01 s: several wall bounces
GRID = 60


def zero_input_trajectories(
    spec: SystemSpec, *, seed: int, n: int = N_TRAJECTORIES, steps: int = TRAJECTORY_STEPS
) -> tuple[np.ndarray, np.ndarray]:
    """Simulate ``n`` trajectories with u = 0 from uniformly drawn initial states.

    Returns:
        (states, modes): states shape (n, steps + 1, nx) including the initial state; modes
        shape (n, steps + 1), the contact mode of the step leaving each state (-1 at the end).
    """
    rng = np.random.default_rng(seed)
    sim = Simulator(spec)
    sampler = StateSampler(sim)
    states = np.empty((n, steps + 1, sim.nx))
    modes = np.full((n, steps + 1), -1, dtype=np.int64)
    u = np.zeros(sim.nu)
    for k in range(n):
        states[k, 0] = sampler.sample_state(rng)
        sim.set_state(states[k, 0])
        for t in range(steps):
            states[k, t + 1] = sim.step(u)
            modes[k, t] = sim.last_mode()
    return states, modes


def responsibilities_at_zero_input(model, x: np.ndarray, nu: int) -> np.ndarray:
    """Return the top gate's h(x, u = 0), shape (B, K), for states ``x`` of shape (B, nx)."""
    xt = torch.as_tensor(np.asarray(x, dtype=np.float64))
    with torch.no_grad():
        return model.responsibilities(xt, torch.zeros(xt.shape[0], nu, dtype=xt.dtype)).numpy()


def phase_grid(spec: SystemSpec, n: int = GRID, states: np.ndarray | None = None) -> np.ndarray:
    """Return an n x n grid over a 1-dof system's phase plane, shape (n * n, 2).

    It spans the sampling ranges and, if given, the states (shape (..., 2)) as well.
    """
    (joint,) = spec.sampling.q
    (q_lo, q_hi), (v_lo, v_hi) = spec.sampling.q[joint], spec.sampling.v[joint]
    if states is not None:
        flat = np.asarray(states).reshape(-1, 2)
        q_lo, v_lo = np.minimum([q_lo, v_lo], flat.min(0))
        q_hi, v_hi = np.maximum([q_hi, v_hi], flat.max(0))
    qq, vv = np.meshgrid(np.linspace(q_lo, q_hi, n), np.linspace(v_lo, v_hi, n))
    return np.stack([qq.ravel(), vv.ravel()], 1)


def phase_gating(
    cell: Cell, spec: SystemSpec, test: Dataset, *, trajectory_seed: int, grid: int = GRID
) -> dict:
    """Fit NMOE for ``cell`` and evaluate its top gate on the phase plane and trajectories.

    Returns:
        {"phase": {x, xdot, h1} arrays over the grid, "trajectories": {trajectory, step, x,
        xdot, h1, h2, mode} arrays (flattened), "report": the NMOE report entry}.
    """
    result = fit_cell(cell, spec, test)
    model, nu = result.models["nmoe"], len(spec.actuators)
    states, modes = zero_input_trajectories(spec, seed=trajectory_seed)
    pts = phase_grid(spec, grid, states)
    h_grid = responsibilities_at_zero_input(model, pts, nu)
    n, t, nx = states.shape
    h = responsibilities_at_zero_input(model, states.reshape(-1, nx), nu)
    entry = {k: v for k, v in result.report.models["nmoe"].to_dict().items() if k != "val_rmse"}
    return {
        "phase": {"x": pts[:, 0], "xdot": pts[:, 1], "h1": h_grid[:, 0]},
        "trajectories": {
            "trajectory": np.repeat(np.arange(n), t),
            "step": np.tile(np.arange(t), n),
            "x": states[..., 0].ravel(),
            "xdot": states[..., 1].ravel(),
            "h1": h[:, 0],
            "h2": h[:, 1],
            "mode": modes.ravel(),
        },
        "report": entry,
    }
