"""Draw physically meaningful start states and inputs from a spec's sampling ranges.

``placement = "none"`` (Reacher, cart): every joint position and velocity is uniform in
its range, every input uniform in its range.

``placement = "ground"`` (Hopper, HalfCheetah): a target contact mode is drawn first,
uniformly over the spec's modes, so that every mode is represented. Joint angles, base x,
base pitch and all velocities are uniform in their ranges; then

- for a mode with two or more contact frames, the base pitch is replaced by the one that
  levels the first two of them (their heights become equal: with the frames at
  ``(x_i, z_i)`` in the base frame, ``tan(pitch) = (z_a - z_b) / (x_a - x_b)``);
- the base height is solved so that the target frames' lowest points (frame height minus
  its collision sphere's radius) lie ``penetration`` below the floor (uniform in
  ``sampling.penetration``, a few mm at most), or, for the free mode, so that the lowest
  of all contact points lies ``clearance`` above it (uniform in ``sampling.clearance``);
- a draw in which a frame outside the target set would touch or pierce the floor is
  rejected: for a single-contact target the pitch is redrawn (up to 8 times, no new
  kinematics needed), then the whole configuration.

The drawn target only shapes the start state: the dataset's mode label is what MuJoCo's
contact forces say during the step (:mod:`graybox.sim.simulator`).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from graybox.data.sampling_box import bounds, check_ranges, input_box
from graybox.errors import SpecError
from graybox.sim import Simulator

_MAX_TRIES = 1000
_PITCH_TRIES = 8
_CLEAR = 1e-3  # [m] frames outside the target set stay at least this far above the floor


class StateSampler:
    """Uniform state and input draws for one simulator.

    Args:
        sim: the simulator whose model gives joint order and contact geometry.
    """

    def __init__(self, sim: Simulator):
        spec, s = sim.spec, sim.spec.sampling
        self.spec, self.nq, self.nv = spec, sim.nq, sim.nv
        joints = sim.joint_names
        solved = s.height_joint if s.placement == "ground" else None
        check_ranges(spec, s.q, "q", joints, solved)
        check_ranges(spec, s.v, "v", joints)
        self.q_lo, self.q_hi = bounds(s.q, joints)
        self.v_lo, self.v_hi = bounds(s.v, joints)
        self.u_lo, self.u_hi = input_box(spec)
        self.ground = s.placement == "ground"
        if self.ground:
            for key in ("height_joint", "pitch_joint"):
                if getattr(s, key) not in joints:
                    raise SpecError(spec.path, f"sampling.{key}", "not a joint of the URDF")
            self.i_height = joints.index(s.height_joint)
            self.i_pitch = joints.index(s.pitch_joint)
            m = sim.model
            self._model, self._kin = m, mujoco.MjData(m)
            self._bodies = list(sim.frame_bodies)
            self._radius = sim.frame_radii()
            self._targets = [
                [spec.contact_frames.index(f) for f in mode.contacts] for mode in spec.modes
            ]
            n_frames = len(spec.contact_frames)
            self._others = [[i for i in range(n_frames) if i not in t] for t in self._targets]
            self._pitch_range = (self.q_lo[self.i_pitch], self.q_hi[self.i_pitch])

    def sample_input(self, rng: np.random.Generator) -> np.ndarray:
        """Return an input uniform in the sampling ranges, shape (nu,)."""
        return rng.uniform(self.u_lo, self.u_hi)

    def sample_state(self, rng: np.random.Generator) -> np.ndarray:
        """Return a start state ``[q; v]``, shape (nq + nv,)."""
        if not self.ground:
            return np.concatenate(
                [rng.uniform(self.q_lo, self.q_hi), rng.uniform(self.v_lo, self.v_hi)]
            )
        k = rng.integers(len(self._targets))
        target, others = self._targets[k], self._others[k]
        for _ in range(_MAX_TRIES):
            q = rng.uniform(self.q_lo, self.q_hi)
            if self._place(q, target, others, rng):
                return np.concatenate([q, rng.uniform(self.v_lo, self.v_hi)])
        raise SpecError(self.spec.path, "sampling", f"no valid start state in {_MAX_TRIES} draws")

    def _base_frame_points(self, q: np.ndarray) -> np.ndarray:
        """Contact frame (x, z) in the base frame for joint angles q, shape (n_frames, 2)."""
        qb = q.copy()
        # The planar root chain (rootx, rootz, rooty) precedes the pitch joint; zeroing it
        # makes the base frame the world frame.
        qb[: max(self.i_height, self.i_pitch) + 1] = 0.0
        self._kin.qpos[:] = qb
        mujoco.mj_kinematics(self._model, self._kin)
        return self._kin.xpos[self._bodies][:, [0, 2]]

    def _place(self, q: np.ndarray, target: list[int], others: list[int], rng) -> bool:
        """Set q's pitch and height in place; False: no valid placement for these joints.

        A rejected single-contact placement first redraws only the pitch (a few times),
        which needs no new forward kinematics.
        """
        p = self._base_frame_points(q)
        if len(target) >= 2:
            a, b = p[target[0]], p[target[1]]
            dx = a[0] - b[0]
            q[self.i_pitch] = math.atan((a[1] - b[1]) / dx) if abs(dx) > 1e-9 else 0.0
        for attempt in range(_PITCH_TRIES):
            if attempt:
                q[self.i_pitch] = rng.uniform(*self._pitch_range)
            pitch = q[self.i_pitch]
            # Height of each frame's lowest point above the base height (rotation about +y).
            low = -math.sin(pitch) * p[:, 0] + math.cos(pitch) * p[:, 1] - self._radius
            if not target:
                q[self.i_height] = rng.uniform(*self.spec.sampling.clearance) - low.min()
                return True
            height = -rng.uniform(*self.spec.sampling.penetration) - low[target].min()
            if not others or (low[others] + height).min() >= _CLEAR:
                q[self.i_height] = height
                return True
            if len(target) >= 2:
                return False
        return False
