"""A Gymnasium environment for one system spec, stepped by its MuJoCo ground truth.

Observation: the state ``x = [q; v]`` (``Simulator.state_names``), float64; the Box bounds are
float32's largest value, i.e. "any finite state" (Gymnasium's checker warns on infinite bounds).
Action: the input ``u`` [N·m or N] in the actuator limits ``[-limit, limit]`` (clipped there).
Reward: the spec's ``[reward]`` (:class:`graybox.envs.rewards.Reward`) of the next state.

Start states: the spec's ``[env] start`` joint positions (0 for the others), at rest, plus
uniform noise of ``±[env] init_noise`` on every coordinate (positions [rad or m] and
velocities), drawn with the env's ``np_random``; for a ground-placed system
(``sampling.placement = "ground"``) the height joint is then solved so that the lowest contact
point (frame minus its collision sphere) touches the floor. A floating base
(``root_joint = "free_flyer"``) starts level (the identity quaternion plus the noise,
renormalized) and its height ``q:root_joint:z`` is solved the same way.

Termination: a non-finite state, a velocity beyond ten times its sampling range (a blown-up
simulation, as in ``graybox.data.collect``'s rollouts), or, for systems with
``sampling.min_base_height``, the base height below it (fallen: only the contact frames collide,
so a fallen body would sink through the floor), and for those with ``reward.max_base_pitch``
the pitch beyond it, for a floating base the tilt of its z axis from the vertical
(:meth:`SystemEnv.fallen`). Truncation: after ``max_episode_steps``
(``[env] episode_steps`` by default).
"""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np

from graybox.envs.rewards import Reward
from graybox.errors import GrayboxError, SpecError
from graybox.robot import Robot
from graybox.sim import Simulator
from graybox.sim.floating import ROOT, base_up
from graybox.spec import SystemSpec, resolve_spec

Limit = tuple[int, float] | None


def coordinate_joint(name: str) -> str:
    """Return the joint of a state name: ``q:<joint>`` or ``q:root_joint:<coordinate>``."""
    return name.split(":")[1]


def velocity_span(spec: SystemSpec, state_names) -> np.ndarray:
    """Return the largest |v| of each velocity coordinate's sampling range (0 where its joint
    has none); a floating base's six share the ``root_joint`` range."""
    names = [n for n in state_names if n.startswith("v:")]
    return np.array(
        [max(map(abs, spec.sampling.v.get(coordinate_joint(n), (0.0, 0.0)))) for n in names],
        dtype=float,
    )


def height_index(spec: SystemSpec, state_names) -> int | None:
    """Return the index in ``x = [q; v]`` of a placed robot's base height: a floating base's
    ``z``, a ground-placed one's height joint (None for others)."""
    names = list(state_names)
    if f"q:{ROOT}:z" in names:
        return names.index(f"q:{ROOT}:z")
    name = f"q:{spec.sampling.height_joint}"
    return names.index(name) if spec.sampling.placement == "ground" and name in names else None


def fall_limits(spec: SystemSpec, state_names) -> tuple[Limit, Limit, Limit]:
    """Return the fallen-state limits, each (index into the state ``x = [q; v]``, value) or
    None: (height index, min height), (pitch joint index, max |pitch|) and, for a floating
    base, (index of its quaternion's ``qx``, max tilt [rad] of its z axis from the vertical);
    a floating base's height is its ``z``."""
    s, names = spec.sampling, list(state_names)
    floating = f"q:{ROOT}:z" in names
    i = height_index(spec, names)
    height = (i, s.min_base_height) if i is not None and s.min_base_height is not None else None
    p = spec.reward.max_base_pitch
    pitch_name = f"q:{s.pitch_joint}"
    pitch = (names.index(pitch_name), p) if p is not None and pitch_name in names else None
    tilted = (names.index(f"q:{ROOT}:qx"), p) if p is not None and floating else None
    return height, pitch, tilted


class SystemEnv(gym.Env):
    """The MBRL task of one system (see the module docstring).

    Args:
        spec: a SystemSpec, a spec TOML path, or the name of a bundled system.
        max_episode_steps: steps before truncation (default: ``[env] episode_steps``).
        init_noise: half-width of the uniform start-state noise (default ``[env] init_noise``).
        render_mode: unsupported; must be None.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        spec: SystemSpec | str | Path,
        *,
        max_episode_steps: int | None = None,
        init_noise: float | None = None,
        render_mode: str | None = None,
    ):
        if render_mode is not None:
            raise GrayboxError(f"render_mode {render_mode!r} is not supported")
        self.system = resolve_spec(spec)
        env = self.system.env
        self.sim = Simulator(self.system)
        names = self.sim.state_names
        robot = Robot.from_urdf(self.system.urdf, root_joint=self.system.root_joint)
        self.unit_blocks = robot.unit_blocks  # for graybox.nn.manifold.state_rmse
        self.reward_fn = Reward(self.system, self.sim.state_names, robot.model)
        self.max_episode_steps = int(max_episode_steps or env.episode_steps)
        self.init_noise = float(env.init_noise if init_noise is None else init_noise)
        self.u_limit = np.array([a.limit for a in self.system.actuators])
        self.action_space = gym.spaces.Box(-self.u_limit, self.u_limit, dtype=np.float64)
        big = float(np.finfo(np.float32).max)
        self.observation_space = gym.spaces.Box(-big, big, (self.sim.nx,), np.float64)
        joints = self.sim.joint_names
        self._v_bound = 10.0 * velocity_span(self.system, names) + 1e-9
        self._quat = names.index(f"q:{ROOT}:qx") if self.sim.floating else None
        self._height = height_index(self.system, names)
        self._fall = fall_limits(self.system, names)
        self._radius = self.sim.frame_radii()
        self._start = np.zeros(self.sim.nx)
        if self._quat is not None:
            self._start[self._quat + 3] = 1.0  # level: the identity quaternion (x, y, z, w)
        for joint, value in env.start.items():
            if f"q:{joint}" not in names:
                movable = [j for j in joints if f"q:{j}" in names]
                raise SpecError(
                    self.system.path,
                    f"env.start.{joint}",
                    f"not a one-coordinate joint of the URDF (joints: {', '.join(movable)})",
                )
            self._start[names.index(f"q:{joint}")] = value
        self._steps = 0

    def contact_clearance(self, q: np.ndarray) -> float:
        """Return the height [m] of the lowest contact point above the floor at positions q.

        The lowest point of a contact frame is its position minus its collision sphere's
        radius. Sets the simulator's state (call it before ``reset``, not during an episode).
        """
        self.sim.set_state(np.concatenate([q, np.zeros(self.sim.nv)]))
        return float((self.sim.frame_positions()[:, 2] - self._radius).min())

    def nominal_state(self) -> np.ndarray:
        """Return the noise-free start state, shape (nx,)."""
        return self._place(self._start.copy())

    def _place(self, x: np.ndarray) -> np.ndarray:
        if self._quat is not None:
            k = self._quat
            x[k : k + 4] /= np.linalg.norm(x[k : k + 4])
        if self._height is not None:
            q = x[: self.sim.nq].copy()
            q[self._height] = 0.0
            x[self._height] = -self.contact_clearance(q)
        return x

    def fallen(self, x: np.ndarray) -> bool:
        """Return whether the state x is a fallen one (base too low or pitched too far)."""
        height, pitch, tilted = self._fall
        return bool(
            (height is not None and x[height[0]] < height[1])
            or (pitch is not None and abs(x[pitch[0]]) > pitch[1])
            or (tilted is not None and base_up(x, tilted[0]) < np.cos(tilted[1]))
        )

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode; ``options={"state": x}`` starts from a given state instead."""
        super().reset(seed=seed)
        if options and "state" in options:
            x = np.array(options["state"], dtype=np.float64)
        else:
            noise = self.np_random.uniform(-self.init_noise, self.init_noise, self.sim.nx)
            x = self._place(self._start + noise)
        self.sim.set_state(x)
        self._steps = 0
        return self.sim.get_state(), {}

    def step(self, action):
        """Apply ``action`` (clipped to the limits) for one ``dt``."""
        u = np.clip(np.asarray(action, dtype=np.float64), -self.u_limit, self.u_limit)
        x = self.sim.step(u)
        self._steps += 1
        finite = bool(np.all(np.isfinite(x)))
        terminated = not finite or bool(np.any(np.abs(x[self.sim.nq :]) > self._v_bound))
        terminated = terminated or (finite and self.fallen(x))
        reward = float(self.reward_fn(x, u)) if finite else 0.0
        truncated = self._steps >= self.max_episode_steps and not terminated
        info = {"mode": self.sim.last_mode()}
        return x, reward, terminated, truncated, info
