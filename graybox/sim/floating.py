"""A floating base in MuJoCo and in Pinocchio: the same state, two conventions.

graybox's state is Pinocchio's ``[q; v]``. For a free-flyer root (MuJoCo's free joint, the
first joint):

============  ==========================================  ========================================
              Pinocchio (graybox)                          MuJoCo
============  ==========================================  ========================================
q[0:3]        base position in the world                   the same
q[3:7]        unit quaternion (x, y, z, w)                 unit quaternion (w, x, y, z)
v[0:3]        base linear velocity **in the base frame**   base linear velocity in the world frame
v[3:6]        base angular velocity in the base frame      the same
============  ==========================================  ========================================

:func:`to_mujoco` and :func:`from_mujoco` convert batches of states (rows); the rest of the
state (joints) is the same in both.
"""

from __future__ import annotations

import numpy as np

ROOT = "root_joint"  # the free joint's name, as Pinocchio's free-flyer root
Q_NAMES = ("x", "y", "z", "qx", "qy", "qz", "qw")
V_NAMES = ("vx", "vy", "vz", "wx", "wy", "wz")


def base_up(x, k: int = 3):
    """Return the vertical component of a floating base's z axis, ``1 - 2 (qx² + qy²)``, from
    states ``x`` (..., n) whose quaternion (x, y, z, w) starts at index ``k`` (numpy or torch;
    1 level, 0 on its side, -1 upside down)."""
    qx, qy = x[..., k], x[..., k + 1]
    return 1.0 - 2.0 * (qx * qx + qy * qy)


def rotate(quat_xyzw: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Rotate ``vec`` (..., 3) by the unit quaternions ``quat_xyzw`` (..., 4)."""
    u, w = quat_xyzw[..., :3], quat_xyzw[..., 3:4]
    t = 2.0 * np.cross(u, vec)
    return vec + w * t + np.cross(u, t)


def to_mujoco(x: np.ndarray, nq: int) -> np.ndarray:
    """Return MuJoCo's [qpos; qvel] for graybox states ``x`` (..., nq + nv)."""
    x = np.asarray(x, dtype=float)
    out = x.copy()
    quat = x[..., 3:7]
    out[..., 3] = quat[..., 3]
    out[..., 4:7] = quat[..., :3]
    out[..., nq : nq + 3] = rotate(quat, x[..., nq : nq + 3])
    return out


def from_mujoco(x_mj: np.ndarray, nq: int) -> np.ndarray:
    """Return graybox states for MuJoCo's [qpos; qvel] rows (the inverse of to_mujoco)."""
    x_mj = np.asarray(x_mj, dtype=float)
    out = x_mj.copy()
    quat = np.concatenate([x_mj[..., 4:7], x_mj[..., 3:4]], axis=-1)  # (x, y, z, w)
    out[..., 3:7] = quat
    conj = quat * np.array([-1.0, -1.0, -1.0, 1.0])
    out[..., nq : nq + 3] = rotate(conj, x_mj[..., nq : nq + 3])
    return out
