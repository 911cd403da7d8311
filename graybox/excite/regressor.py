"""The stacked joint-torque regressor of an experiment, and the base parameters it determines.

Inverse dynamics is linear in the parameters: at one sample ``tau = Y(q, v, a) theta``, with
``Y = [Y_rb | Y_drive]``: Pinocchio's ``computeJointTorqueRegressor`` (10 dynamic parameters
per body: m, m c, the inertia about the joint frame's origin) and, for each actuated joint j,
the columns of its drive, ``a_j`` (armature), ``v_j`` (viscous damping) and ``tanh(v_j / v_s)``
(Coulomb friction smoothed as in the white box; the order of graybox's LS). Only the actuated
joints' rows are kept; joints that are not actuated are held at rest at their neutral position.

The regressor is rank deficient: some parameters never act (a fixed link's) and some act only
in combinations. Pivoted QR of the regressor at random states picks ``r`` independent columns;
their parameters plus ``K`` times the others' are the base parameters
``beta = theta_1 + K theta_2`` with ``Y theta = Y_1 beta`` at every state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import scipy.linalg

from graybox.errors import GrayboxError
from graybox.symbolic.physics import FRICTION_SMOOTHING
from graybox.vocabulary import DriveTerm

DRIVE_TERMS = (DriveTerm.ARMATURE, DriveTerm.DAMPING, DriveTerm.FRICTION)
INERTIA_NAMES = ("m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")
RANK_TOLERANCE = 1e-9  # |R_ii| / |R_00| below this: a dependent column
STEP = 1e-6  # forward-difference step of the configuration and velocity derivatives


@dataclass(frozen=True, eq=False)
class Layout:
    """Which joints an experiment moves, and where the others rest.

    Attributes:
        model: the nominal Pinocchio model (not modified).
        joints: the actuated joints' names, in the experiment's order.
        idx_q, idx_v: their position and velocity indices (one-dof joints only).
        q_rest: the full configuration the other joints keep, shape (nq,).
        circular: per joint, whether it is a continuous joint (no position limits; Pinocchio
            holds its angle as ``(cos, sin)`` at ``idx_q``); the experiment's positions are
            angles either way.
    """

    model: pin.Model
    joints: tuple[str, ...]
    idx_q: tuple[int, ...]
    idx_v: tuple[int, ...]
    q_rest: np.ndarray
    circular: tuple[bool, ...]

    @classmethod
    def of(cls, model: pin.Model, joints: tuple[str, ...]) -> Layout:
        """Return the layout of ``joints`` in ``model``.

        Raises:
            GrayboxError: a joint the model lacks, a repeated one, or one that is neither a
                one-dof joint with a scalar position nor a continuous joint (a free flyer, a
                spherical or planar joint).
        """
        names = list(model.names)[1:]
        idx_q, idx_v, circular = [], [], []
        if len(set(joints)) != len(joints) or not joints:
            raise GrayboxError(f"--actuated must name distinct joints, got {','.join(joints)}")
        for name in joints:
            if name not in names:
                raise GrayboxError(
                    f"--actuated: unknown joint {name!r}; the robot has: {', '.join(names)}"
                )
            joint = model.joints[model.getJointId(name)]
            continuous = joint.nq == 2 and joint.nv == 1  # RUB{X,Y,Z}, or unaligned axes
            if joint.nv != 1 or (joint.nq != 1 and not continuous):
                raise GrayboxError(
                    f"--actuated: joint {name!r} has nq={joint.nq}, nv={joint.nv}; excitation "
                    "designs one-dof joints (revolute, prismatic, continuous)"
                )
            idx_q.append(joint.idx_q)
            idx_v.append(joint.idx_v)
            circular.append(continuous)
        return cls(
            model.copy(),
            tuple(joints),
            tuple(idx_q),
            tuple(idx_v),
            pin.neutral(model),
            tuple(circular),
        )

    @property
    def n_bodies(self) -> int:
        return self.model.njoints - 1

    @property
    def n_columns(self) -> int:
        """Return the regressor's column count: 10 per body, 3 per actuated joint."""
        return 10 * self.n_bodies + 3 * len(self.joints)

    def parameter_names(self) -> tuple[str, ...]:
        """Return the name of each column's parameter (``pi:<body>:<name>``, ``<term>:<joint>``)."""
        bodies = list(self.model.names)[1:]  # the body a joint moves carries the joint's name
        rigid = [f"pi:{b}:{n}" for b in bodies for n in INERTIA_NAMES]
        return tuple(rigid + [f"{t}:{j}" for j in self.joints for t in DRIVE_TERMS])

    def parameters(
        self,
        model: pin.Model | None = None,
        armature: np.ndarray | None = None,
        damping: np.ndarray | None = None,
        friction: np.ndarray | None = None,
    ) -> np.ndarray:
        """Return theta of ``model`` (default: the nominal one) and the actuated joints' drive
        terms (default 0), shape (n_columns,)."""
        model = self.model if model is None else model
        n = len(self.joints)
        pi = [model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)]
        terms = [
            np.zeros(n) if x is None else np.asarray(x, float)
            for x in (armature, damping, friction)
        ]
        return np.concatenate([*pi, np.stack(terms, axis=1).ravel()])

    def configuration(self, q: np.ndarray) -> np.ndarray:
        """Return full configurations (N, nq) from the actuated joints' positions (N, n): a
        continuous joint's angle becomes Pinocchio's ``(cos, sin)``."""
        q = np.asarray(q, float)
        full = np.tile(self.q_rest, (len(q), 1))
        for j, (iq, round_) in enumerate(zip(self.idx_q, self.circular, strict=True)):
            if round_:
                full[:, iq], full[:, iq + 1] = np.cos(q[:, j]), np.sin(q[:, j])
            else:
                full[:, iq] = q[:, j]
        return full

    def velocity(self, v: np.ndarray) -> np.ndarray:
        """Return full velocities or accelerations (N, nv) from the actuated joints' (N, n)."""
        full = np.zeros((len(v), self.model.nv))
        full[:, list(self.idx_v)] = v
        return full


def regressor(layout: Layout, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Return ``Y`` at each sample, shape (N, n, n_columns), from the actuated joints'
    positions, velocities and accelerations, each shape (N, n)."""
    model, data = layout.model, layout.model.createData()
    qf, vf, af = layout.configuration(q), layout.velocity(v), layout.velocity(a)
    rows = list(layout.idx_v)
    out = np.zeros((len(q), len(rows), layout.n_columns))
    nr = 10 * layout.n_bodies
    for i in range(len(q)):
        out[i, :, :nr] = pin.computeJointTorqueRegressor(model, data, qf[i], vf[i], af[i])[rows]
    out[:, :, nr:] = _drive_columns(v, a)
    return out


def _drive_columns(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Return the drive columns (N, n, 3 n): joint j's row holds a_j, v_j, tanh(v_j / v_s)."""
    n_samples, n = v.shape
    out = np.zeros((n_samples, n, 3 * n))
    for j in range(n):
        out[:, j, 3 * j] = a[:, j]
        out[:, j, 3 * j + 1] = v[:, j]
        out[:, j, 3 * j + 2] = np.tanh(v[:, j] / FRICTION_SMOOTHING)
    return out


def regressor_derivatives(layout: Layout, q: np.ndarray, v: np.ndarray, a: np.ndarray):
    """Return ``Y`` (N, n, p) and its derivatives with respect to each actuated joint's q, v
    and a, each (N, n_wrt, n, p): forward differences in q and v, exact in a (Y is linear in
    a) and for the drive columns."""
    y = regressor(layout, q, v, a)
    n = q.shape[1]
    dq, dv, da = (np.zeros((len(q), n, n, layout.n_columns)) for _ in range(3))
    nr = 10 * layout.n_bodies
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1.0
        dq[:, j, :, :nr] = (regressor(layout, q + STEP * e, v, a) - y)[..., :nr] / STEP
        dv[:, j, :, :nr] = (regressor(layout, q, v + STEP * e, a) - y)[..., :nr] / STEP
        da[:, j, :, :nr] = (regressor(layout, q, v, a + e) - y)[..., :nr]
        da[:, j, j, nr + 3 * j] = 1.0
        dv[:, j, j, nr + 3 * j + 1] = 1.0
        dv[:, j, j, nr + 3 * j + 2] = (1.0 - np.tanh(v[:, j] / FRICTION_SMOOTHING) ** 2) / (
            FRICTION_SMOOTHING
        )
    return y, dq, dv, da


@dataclass(frozen=True)
class BaseParameters:
    """The columns a regressor determines: ``beta = theta[independent] + K theta[dependent]``.

    Attributes:
        independent: the base columns (their regressor columns are linearly independent).
        dependent: the other columns (each a combination of the base ones, or zero).
        combination: K, shape (len(independent), len(dependent)).
    """

    independent: tuple[int, ...]
    dependent: tuple[int, ...]
    combination: np.ndarray

    @property
    def rank(self) -> int:
        return len(self.independent)

    def of(self, theta: np.ndarray) -> np.ndarray:
        """Return the base parameters beta of full parameters theta."""
        theta = np.asarray(theta, float)
        return theta[list(self.independent)] + self.combination @ theta[list(self.dependent)]


def base_parameters(stacked: np.ndarray) -> BaseParameters:
    """Return the base parameters of a stacked regressor (rows, p) by QR with column pivoting;
    pass one at random states, so that no column depends on another by chance."""
    _, r, perm = scipy.linalg.qr(stacked, mode="economic", pivoting=True)
    diag = np.abs(np.diag(r))
    rank = int(np.sum(diag > RANK_TOLERANCE * diag[0])) if diag.size and diag[0] > 0 else 0
    k = scipy.linalg.solve_triangular(r[:rank, :rank], r[:rank, rank:])
    k[np.abs(k) < 1e-10] = 0.0
    return BaseParameters(tuple(int(c) for c in perm[:rank]), tuple(int(c) for c in perm[rank:]), k)


def random_states(
    layout: Layout, lower: np.ndarray, upper: np.ndarray, speed: np.ndarray, n: int, *, seed: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return n random (q, v, a) of the actuated joints, each (n, joints): q uniform within
    [lower, upper], v within +-speed, a within +-speed [1/s]."""
    rng = np.random.default_rng(seed)
    k = len(layout.joints)
    q = rng.uniform(lower, upper, size=(n, k))
    v = rng.uniform(-1, 1, size=(n, k)) * speed
    a = rng.uniform(-1, 1, size=(n, k)) * speed
    return q, v, a
