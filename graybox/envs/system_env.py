"""A Gymnasium environment for one system spec, stepped by its MuJoCo ground truth.

Observation: the state ``x = [q; v]`` (``Simulator.state_names``), float64; the Box bounds are
float32's largest value, i.e. "any finite state" (Gymnasium's checker warns on infinite bounds).
Action: the input ``u`` [N·m or N] in the actuator limits ``[-limit, limit]`` (clipped there).
Reward: the spec's ``[reward]`` (:class:`graybox.envs.rewards.Reward`) of the next state.

Start states: the spec's ``[env] start`` joint positions (0 for the others), at rest, plus
uniform noise of ``±[env] init_noise`` on every coordinate (positions [rad or m] and
velocities), drawn with the env's ``np_random``; for a ground-placed system
(``sampling.placement = "ground"``) the height joint is then solved so that the lowest contact
point (frame minus its collision sphere) touches the floor.

Termination: a non-finite state, a velocity beyond ten times its sampling range (a blown-up
simulation, as in ``graybox.data.collect``'s rollouts), or, for systems with
``sampling.min_base_height``, the base height below it (fallen: only the contact frames collide,
so a fallen body would sink through the floor), and for those with ``reward.max_base_pitch``
the pitch beyond it (:meth:`SystemEnv.fallen`). Truncation: after ``max_episode_steps``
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
from graybox.spec import SystemSpec, resolve_spec

Limit = tuple[int, float] | None


def velocity_span(spec: SystemSpec, joint_names) -> np.ndarray:
    """Return the largest |v| of each joint's sampling velocity range (0 where it has none)."""
    return np.array(
        [max(map(abs, spec.sampling.v.get(j, (0.0, 0.0)))) for j in joint_names], dtype=float
    )


def fall_limits(spec: SystemSpec, joint_names) -> tuple[Limit, Limit]:
    """Return the fallen-state limits: ((height index, min height) or None, (pitch index,
    max |pitch|) or None), indices into the state ``x = [q; v]``."""
    s, names = spec.sampling, list(joint_names)
    height = (
        (names.index(s.height_joint), s.min_base_height)
        if s.placement == "ground" and s.height_joint in names and s.min_base_height is not None
        else None
    )
    p = spec.reward.max_base_pitch
    pitch = (names.index(s.pitch_joint), p) if p is not None and s.pitch_joint in names else None
    return height, pitch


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
        if self.system.root_joint is not None:
            raise GrayboxError(
                f"{self.system.name}: graybox's environments start and place planar robots only; "
                "a floating-base spec has no MBRL task yet"
            )
        env = self.system.env
        self.sim = Simulator(self.system)
        self.reward_fn = Reward(
            self.system,
            self.sim.state_names,
            Robot.from_urdf(self.system.urdf, root_joint=self.system.root_joint).model,
        )
        self.max_episode_steps = int(max_episode_steps or env.episode_steps)
        self.init_noise = float(env.init_noise if init_noise is None else init_noise)
        self.u_limit = np.array([a.limit for a in self.system.actuators])
        self.action_space = gym.spaces.Box(-self.u_limit, self.u_limit, dtype=np.float64)
        big = float(np.finfo(np.float32).max)
        self.observation_space = gym.spaces.Box(-big, big, (self.sim.nx,), np.float64)
        s = self.system.sampling
        joints = self.sim.joint_names
        self._v_bound = 10.0 * velocity_span(self.system, joints) + 1e-9
        self._height = (
            joints.index(s.height_joint)
            if s.placement == "ground" and s.height_joint in joints
            else None
        )
        self._fall = fall_limits(self.system, joints)
        m = self.sim.model
        self._radius = np.array(
            [
                float(m.geom_size[g, 0].max())
                if (g := np.flatnonzero(m.geom_bodyid == m.body(frame).id)).size
                else 0.0
                for frame in self.system.contact_frames
            ]
        )
        self._start = np.zeros(self.sim.nx)
        for joint, value in env.start.items():
            if joint not in joints:
                raise SpecError(
                    self.system.path,
                    f"env.start.{joint}",
                    f"not a joint of the URDF (joints: {', '.join(joints)})",
                )
            self._start[joints.index(joint)] = value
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
        if self._height is not None:
            q = x[: self.sim.nq].copy()
            q[self._height] = 0.0
            x[self._height] = -self.contact_clearance(q)
        return x

    def fallen(self, x: np.ndarray) -> bool:
        """Return whether the state x is a fallen one (base too low or pitched too far)."""
        height, pitch = self._fall
        return bool(
            (height is not None and x[height[0]] < height[1])
            or (pitch is not None and abs(x[pitch[0]]) > pitch[1])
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
