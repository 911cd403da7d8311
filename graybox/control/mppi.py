"""MPPI (Williams et al. 2017, ``pytorch_mppi.MPPI``) on any graybox dynamics model.

Dynamics: a callable ``(x (K, nx), u (K, nu)) -> x_next (K, nx)`` on tensors: an ``Expert``
module (planned through its :meth:`~graybox.nn.expert.Expert.planner`, a fused snapshot for
an NMOE), a :class:`~graybox.sysid.load.FittedModel`, or :class:`TruthDynamics` (MuJoCo
itself, the K rows in one ``mujoco.rollout``). Running cost: minus the spec's reward of the
next state (:class:`graybox.envs.rewards.Reward`), plus graybox's speed and fall terms
(:func:`running_cost`).

Settings come from ``spec.mppi`` (the paper's table 2): horizon T, samples K, temperature λ and
noise Σ. MPPI samples in the normalized input ``a = u / limit`` in [-1, 1]: Σ is the covariance
``noise · I`` of ``a`` (one value for every system, whatever its torque units), and the sampled
``a`` are clamped to [-1, 1] before the dynamics see ``u = limit · a``, where ``limit`` is
``spec.mppi.input_scale`` times the actuator limits.

Randomness: each ``act`` draws MPPI's noise from torch's global RNG re-seeded, inside
``torch.random.fork_rng``, from the controller's own numpy Generator (seeded with ``seed``),
so that a controller is reproducible and leaves the caller's RNG alone.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np
import torch
from mujoco import rollout
from pytorch_mppi import MPPI

from graybox.control.compiled.rollout import RolloutMPPI
from graybox.control.compiled.rollout import rollout_of as compiled_rollout
from graybox.control.running_cost import (  # noqa: F401 (re-exported)
    FALL_COST,
    NONFINITE_COST,
    SPEED_PENALTY,
    running_cost,
    speed_limits,
)
from graybox.envs.rewards import Reward
from graybox.envs.system_env import fall_limits
from graybox.errors import GrayboxError
from graybox.nn.expert import Expert
from graybox.robot import Robot
from graybox.sim import Simulator
from graybox.sim.floating import from_mujoco, to_mujoco
from graybox.sim.simulator import spec_state_names
from graybox.spec.schema import SystemSpec
from graybox.torchop.threads import check_threads

Dynamics = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


class TruthDynamics:
    """The ground truth as an MPPI model: a Simulator stepped from each of the K rows.

    Rows whose state or input is not finite give NaN without stepping MuJoCo. Systems without
    a wall or unmodelled drive effects step all K rows in one ``mujoco.rollout`` call (one
    thread; the same physics as ``Simulator.step``, 1.5x faster than a Python loop on the
    Hopper); the wall's force and the unmodelled effects are applied between ``mj_step1`` and
    ``mj_step2`` by ``Simulator.step``, so the cart and the ``*_actuators`` variants loop.

    Args:
        spec: the system spec.
        effects: simulate its hard-to-model effects (True: the environment's own physics).
    """

    def __init__(self, spec: SystemSpec, *, effects: bool = True):
        self.sim = Simulator(spec, effects=effects)
        self._batched = self.sim.steps_as_mujoco  # else only Simulator.step has the physics

    def __call__(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        xs, us = x.detach().cpu().double().numpy(), u.detach().cpu().double().numpy()
        out = np.full_like(xs, np.nan)
        ok = np.isfinite(xs).all(-1) & np.isfinite(us).all(-1)
        if self._batched and ok.any():
            out[ok] = self._rollout(xs[ok], us[ok])
        else:
            for k in np.flatnonzero(ok):
                self.sim.set_state(xs[k])
                out[k] = self.sim.step(us[k])
        return torch.from_numpy(out).to(device=x.device, dtype=x.dtype)

    def _rollout(self, xs: np.ndarray, us: np.ndarray) -> np.ndarray:
        """Step every row for ``dt`` with ``mujoco.rollout``; return the next states."""
        sim = self.sim
        m, nq, nv = sim.model, sim.nq, sim.nv
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        state0 = np.zeros((len(xs), mujoco.mj_stateSize(m, spec)))
        if sim.floating:
            xs = to_mujoco(xs, nq)
        state0[:, 1 : 1 + nq + nv] = xs  # [time, qpos, qvel, act, ...]; time 0, no act
        ctrl = np.repeat((us / sim._gear)[:, None, :], sim.spec.simulation.substeps, axis=1)
        states, _ = rollout.rollout(
            m,
            sim.data,
            state0,
            ctrl,
            nstep=sim.spec.simulation.substeps,
            initial_warmstart=np.zeros((len(xs), nv)),
        )
        out = states[:, -1, 1 : 1 + nq + nv]
        return from_mujoco(out, nq) if sim.floating else out


def model_dynamics(model, fuse: bool = True) -> Dynamics:
    """Return ``model`` as a batched tensor callable for planning: an Expert's ``planner()``
    (``fuse=False``: the module itself, in eval mode), or any other callable as it is."""
    if isinstance(model, Expert):
        return model.planner() if fuse else Expert.planner(model)
    return model


class PlanDynamics:
    """The dynamics MPPI plans with, replaceable mid-episode (after a refit) without losing
    MPPI's nominal input sequence."""

    def __init__(self, fn: Dynamics):
        self.fn = fn

    def __call__(self, x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        return self.fn(x, u)


class Controller:
    """An MPPI controller in physical inputs: ``act(x) -> u``.

    Args:
        mppi: the pytorch_mppi.MPPI instance (in normalized inputs), planning with ``plan``.
        u_limit: the planned inputs' limits [N·m or N], shape (nu,): ``input_scale`` times the
            actuator limits.
        seed: seed of the noise draws.
        plan: the dynamics the MPPI instance was given (replaceable: :meth:`set_dynamics`).
        fuse: whether a model plans with its ``planner()`` (see :func:`make_controller`).
        rollout_of: builds the compiled rollout of new dynamics (``mppi.rollout``, a
            :class:`~graybox.control.compiled.rollout.RolloutMPPI`), None without one.
    """

    def __init__(
        self,
        mppi: MPPI,
        u_limit: np.ndarray,
        *,
        seed: int,
        plan: PlanDynamics,
        fuse: bool,
        rollout_of: Callable | None = None,
    ):
        self.mppi = mppi
        self.u_limit = np.array(u_limit, dtype=float)
        self._rng = np.random.default_rng(seed)
        self._plan, self._fuse, self._rollout_of = plan, fuse, rollout_of

    def set_dynamics(self, dynamics) -> None:
        """Plan with ``dynamics`` from the next step on (e.g. the model after a refit: a fused
        planner and a compiled rollout are snapshots and are rebuilt), as the controller was
        built."""
        self._plan.fn = model_dynamics(dynamics, self._fuse)
        if self._rollout_of is not None:
            self.mppi.rollout = self._rollout_of(dynamics)

    def reset(self) -> None:
        """Forget the nominal input sequence (start of an episode): all zeros."""
        self.mppi.U = torch.zeros_like(self.mppi.U)

    def act(self, x: np.ndarray) -> np.ndarray:
        """Return the input u, shape (nu,), for the state x, shape (nx,); may be non-finite."""
        state = torch.as_tensor(np.asarray(x, dtype=float), dtype=self.mppi.dtype)
        device = self.mppi.U.device
        devices = [device] if device.type == "cuda" else []  # restore the GPU's RNG too
        with torch.random.fork_rng(devices=devices), torch.no_grad():
            torch.manual_seed(int(self._rng.integers(2**63 - 1)))
            a = self.mppi.command(state)
        return a.detach().cpu().double().numpy().reshape(-1) * self.u_limit


def make_controller(
    spec: SystemSpec,
    dynamics,
    *,
    reward: Reward | None = None,
    device: str | torch.device = "cpu",
    seed: int = 0,
    horizon: int | None = None,
    samples: int | None = None,
    fuse: bool = True,
    compiled: bool = True,
    threads: int | None = None,
) -> Controller:
    """Return an MPPI controller of ``spec`` planning with ``dynamics``.

    Args:
        spec: the system; ``spec.mppi`` gives T, K, λ and Σ.
        dynamics: an Expert, a FittedModel, TruthDynamics, or any batched tensor callable.
        reward: the task reward (default: built from the spec and its URDF).
        device: where MPPI's tensors live (the model must be there too).
        seed: seed of MPPI's noise.
        horizon, samples: override T and K (tests, quick runs).
        fuse: plan with the model's own ``planner()`` (an NMOE's is a fused snapshot, the same
            function about twice as fast: rebuild the controller after a refit); False plans
            with the module itself.
        compiled: on the CPU, a graybox model's K x T rollout runs as one compiled call
            (:class:`~graybox.control.compiled.rollout.RolloutMPPI`; the same commands to
            rounding); False, or a model without a compiled form (a one-line notice), loops
            over T in torch.
        threads: threads sharing the compiled rollout's K samples (the same commands on
            any count); None: :func:`graybox.torchop.threads.get_threads` at each command.

    Raises:
        GrayboxError: the spec has no usable MPPI settings.
    """
    threads = None if threads is None else check_threads(threads, "controller threads")
    m = spec.mppi
    if m is None or not (m.horizon >= 1 and m.samples >= 1 and m.temperature > 0 and m.noise > 0):
        raise GrayboxError(
            f"{spec.name}: the spec has no usable [mppi] settings (horizon, "
            "samples, temperature, noise)"
        )
    state_names = spec_state_names(spec)
    if reward is None:
        reward = Reward(
            spec, state_names, Robot.from_urdf(spec.urdf, root_joint=spec.root_joint).model
        )
    limit = m.input_scale * np.array([a.limit for a in spec.actuators])
    nu = len(limit)
    device = torch.device(device)
    dtype = torch.float64
    scale = torch.tensor(limit, dtype=dtype, device=device)
    plan = PlanDynamics(model_dynamics(dynamics, fuse))
    T = int(horizon or m.horizon)
    K = int(samples or m.samples)
    sigma = m.noise * torch.eye(nu, dtype=dtype)
    fall = fall_limits(spec, state_names)
    v_max = speed_limits(spec, state_names)
    rollout_of = None
    if compiled and device.type == "cpu":

        def rollout_of(model):
            return compiled_rollout(model, reward, v_max, fall, threads)

    mppi = RolloutMPPI(
        plan,
        running_cost(reward, v_max, fall),
        len(state_names),
        noise_sigma=sigma,
        num_samples=K,
        horizon=T,
        device=device,
        lambda_=m.temperature,
        u_min=-torch.ones(nu, dtype=dtype),
        u_max=torch.ones(nu, dtype=dtype),
        u_scale=scale,
        U_init=torch.zeros(T, nu, dtype=dtype, device=device),
        rollout=None if rollout_of is None else rollout_of(dynamics),
    )
    return Controller(mppi, limit, seed=seed, plan=plan, fuse=fuse, rollout_of=rollout_of)
