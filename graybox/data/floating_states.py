"""Start states of a floating-base robot on the ground (``sampling.placement = "floating"``).

A target contact mode is drawn first, uniformly over the spec's modes. Joint angles are uniform
in ``sampling.q``, the base roll and pitch uniform in ``±sampling.base_tilt``, the yaw uniform
in [-pi, pi), the base x, y zero; velocities are uniform in ``sampling.v`` (the base's six in
the range given for ``root_joint``, in the base frame, Pinocchio's convention). Then

- for a target with two or more feet, the target feet are levelled: a few Gauss-Newton steps
  on the base roll and pitch and the joint nearest each target foot (its knee) make their
  lowest points (frame height minus its collision sphere) equally high (least-change steps;
  a draw that does not level within 0.2 mm, or leaves the ranges, is redrawn);
- the base height is solved so that the target feet lie ``penetration`` below the floor, or,
  for the free mode, the lowest foot ``clearance`` above it;
- a draw in which another foot would touch the floor is redrawn.

As for the planar robots, the target only shapes the start state; the dataset's label is the
contact set MuJoCo's forces show during the step.
"""

from __future__ import annotations

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from graybox.data.sampling_box import bounds, check_ranges, input_box
from graybox.errors import SpecError
from graybox.sim import Simulator
from graybox.sim.floating import ROOT

_MAX_TRIES = 2000
_CLEAR = 1e-3  # [m] feet outside the target set stay at least this far above the floor
_LEVEL_TOL = 2e-4  # [m] spread of the target feet's heights after levelling
_STEPS = 8


class FloatingSampler:
    """Uniform draws of ground states and inputs for a floating-base simulator."""

    def __init__(self, sim: Simulator):
        spec, s = sim.spec, sim.spec.sampling
        self.spec, self.nq, self.nv = spec, sim.nq, sim.nv
        joints = sim.joint_names[1:]
        check_ranges(spec, s.q, "q", joints)
        check_ranges(spec, s.v, "v", (ROOT, *joints))
        self.q_lo, self.q_hi = bounds(s.q, joints)
        v_lo, v_hi = bounds(s.v, joints)
        base_lo, base_hi = s.v[ROOT]  # one range for the base's six velocities
        self.v_lo = np.concatenate([np.full(6, base_lo), v_lo])
        self.v_hi = np.concatenate([np.full(6, base_hi), v_hi])
        self.u_lo, self.u_hi = input_box(spec)
        self.ground, self.i_height = True, 2  # the base height is q[2]
        self.tilt = s.base_tilt
        m = sim.model
        self._model, self._kin = m, mujoco.MjData(m)
        self._bodies = list(sim.frame_bodies)
        self._radius = sim.frame_radii()
        # the joint nearest each foot: the first joint of the nearest ancestor body with one
        self._knee = [self._nearest_joint(b) for b in self._bodies]
        frames = spec.contact_frames
        self._targets = [[frames.index(f) for f in mode.contacts] for mode in spec.modes]
        self._others = [[i for i in range(len(frames)) if i not in t] for t in self._targets]

    def _nearest_joint(self, body: int) -> int:
        m = self._model
        while body > 0 and m.body_jntnum[body] == 0:
            body = m.body_parentid[body]
        joint = int(m.body_jntadr[body])
        return int(m.jnt_qposadr[joint]) - 7  # index into the joint angles (after the base)

    def sample_input(self, rng: np.random.Generator) -> np.ndarray:
        """Return an input uniform in the sampling ranges, shape (nu,)."""
        return rng.uniform(self.u_lo, self.u_hi)

    def sample_state(self, rng: np.random.Generator) -> np.ndarray:
        """Return a start state ``[q; v]`` (Pinocchio's convention), shape (nq + nv,)."""
        k = rng.integers(len(self._targets))
        target, others = self._targets[k], self._others[k]
        for _ in range(_MAX_TRIES):
            joints = rng.uniform(self.q_lo, self.q_hi)
            rpy = np.array([*rng.uniform(-self.tilt, self.tilt, 2), rng.uniform(-np.pi, np.pi)])
            if len(target) >= 2 and not self._level(joints, rpy, target):
                continue
            low = self._lows(joints, rpy)
            if target:
                height = -rng.uniform(*self.spec.sampling.penetration) - low[target].min()
            else:
                height = rng.uniform(*self.spec.sampling.clearance) - low.min()
            if others and (low[others] + height).min() < _CLEAR:
                continue
            quat = Rotation.from_euler("xyz", rpy).as_quat()  # (x, y, z, w)
            q = np.concatenate([[0.0, 0.0, height], quat, joints])
            return np.concatenate([q, rng.uniform(self.v_lo, self.v_hi)])
        raise SpecError(self.spec.path, "sampling", f"no valid start state in {_MAX_TRIES} draws")

    def _lows(self, joints: np.ndarray, rpy: np.ndarray) -> np.ndarray:
        """Heights of the feet's lowest points with the base at the origin, shape (n_feet,)."""
        w = Rotation.from_euler("xyz", rpy).as_quat()
        self._kin.qpos[:] = np.concatenate([[0.0, 0.0, 0.0, w[3], w[0], w[1], w[2]], joints])
        mujoco.mj_kinematics(self._model, self._kin)
        return self._kin.xpos[self._bodies][:, 2] - self._radius

    def _level(self, joints: np.ndarray, rpy: np.ndarray, target: list[int]) -> bool:
        """Level the target feet in place (roll, pitch and their knees); False if it fails."""
        knees = [self._knee[f] for f in target]

        def residual(z):
            j, r = joints.copy(), rpy.copy()
            r[:2] = z[:2]
            j[knees] = z[2:]
            h = self._lows(j, r)[target]
            return h - h.mean()

        z = np.concatenate([rpy[:2], joints[knees]])
        for _ in range(_STEPS):
            r = residual(z)
            if np.abs(r).max() < _LEVEL_TOL:
                break
            jac = np.stack([(residual(z + 1e-6 * e) - r) / 1e-6 for e in np.eye(len(z))], axis=1)
            z = z - np.linalg.pinv(jac) @ r
        else:
            if np.abs(residual(z)).max() >= _LEVEL_TOL:
                return False
        lo, hi = self.q_lo[knees], self.q_hi[knees]
        if (
            np.any(np.abs(z[:2]) > 1.5 * self.tilt + 1e-9)
            or np.any(z[2:] < lo)
            or np.any(z[2:] > hi)
        ):
            return False
        rpy[:2] = z[:2]
        joints[knees] = z[2:]
        return True
