"""LS, the classical baseline: linear least squares on Pinocchio's joint-torque regressor.

Inverse dynamics is linear in the inertial parameters: ``tau = Y(q, v, a) pi`` with pi the 10
dynamic parameters of every body (``pinocchio.computeJointTorqueRegressor``). Each actuated
joint adds the columns of its drive: ``a_j`` (armature), ``v_j`` (viscous damping) and
``tanh(v_j / v_s)`` (Coulomb friction, smoothed as in the white box). From the data, at the
midpoint of each transition (q, v the means of its two states, a = (v' - v) / dt), one solve of

    min_w ||Phi w - S^T u||^2 + lambda ||w - w0||^2

identifies them; the ridge term (lambda = 1e-6 of the columns' mean squared norm, towards the
URDF's values w0 and zero drive terms) settles what the data do not determine (the regressor
is rank deficient: only base parameters are identifiable). Samples with a joint past its limit
are left out (limit forces are not in the regressor). The model then predicts with the spec's
white-box step and integrator, with these raw parameters (physically valid bodies unless
``consistent = false``, below) and its drives' armature, damping and friction floored at
1e-9 (they are positive, log-parameterized entries).

LS models only robots without contact modes (fixed base, or the free mode alone).

By default the same objective is then solved over physically valid bodies and positive drive
terms (:mod:`graybox.kinds.ls_consistent`); ``[networks.ls] consistent = false`` keeps the
plain solution. Measured on the UR5 at 2048 samples (benchmarks/identifiability.py): equal
test RMSE (0.0078757 both; 0.057691 against 0.057693 with unmodelled actuator effects), no
invalid body against 3 (5) of plain LS's 6, for 1 to 4 s more. Either way the fit records
the regression's base parameters (:mod:`graybox.kinds.ls_base`) for the report.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pinocchio as pin
import torch

from graybox.fit import FitResult
from graybox.kinds.context import BuildContext, WarmStart
from graybox.kinds.ls_base import base_parameters
from graybox.kinds.ls_consistent import solve_consistent
from graybox.kinds.options import kind_options
from graybox.kinds.physics import spec_physics
from graybox.kinds.registry import ModelKind, register
from graybox.kinds.white_box import step_name
from graybox.nn import WhiteBoxExpert
from graybox.nn.expert import Expert
from graybox.spec.schema import SystemSpec
from graybox.symbolic.physics import FRICTION_SMOOTHING, Drive
from graybox.torchop import to_torch
from graybox.vocabulary import StopReason

DRIVE_COLUMNS = ("armature", "damping", "friction")
RIDGE = 1e-6
FLOOR = 1e-9


def applies(spec: SystemSpec) -> str | None:
    """LS needs no contact: a robot whose only mode is the free one, without a wall."""
    if spec.wall is not None or any(m.contacts for m in spec.modes):
        return (
            "least squares on the joint-torque regressor cannot model contact modes "
            f"({', '.join(spec.mode_names)}); it needs a robot whose only mode is free"
        )
    return None


def build(ctx: BuildContext) -> Expert:
    """Return the LS model: the spec's white-box step over raw inertial parameters and drive
    terms of every actuated joint, at the URDF's values."""
    spec, robot = ctx.spec, ctx.robot
    starts = {t: dict.fromkeys(spec.actuated_joints, 1.0) for t in DRIVE_COLUMNS}
    params = robot.parameters(masses=False, raw_inertias=True, drives=starts)
    model = robot.model
    drives = tuple(
        Drive(
            j,
            model.joints[model.getJointId(j)].idx_q,
            model.joints[model.getJointId(j)].idx_v,
            damping=f"damping:{j}",
            friction=f"friction:{j}",
        )
        for j in spec.actuated_joints
    )
    physics = dataclasses.replace(
        spec_physics(spec, robot, params.names), drives=drives, ground=None
    )
    step = robot.step(
        spec.simulation.dt,
        spec.actuated_joints,
        params=params,
        physics=physics,
        name=step_name(spec, f"{spec.modes[0].name}_ls"),
    )
    op = to_torch(step, ctx.backend)
    return WhiteBoxExpert(op, params.theta_nominal, params=params).double()


def train(model: Expert, ws: WarmStart) -> FitResult:
    """Solve the least squares (see the module docstring) and set the model's theta."""
    return fit_least_squares(model, ws, consistent=kind_options(ws.spec, "ls")["consistent"])


def fit_least_squares(model: Expert, ws: WarmStart, consistent: bool) -> FitResult:
    """Solve the plain (or, ``consistent``, the physically consistent) least squares and set
    the model's theta; the result's ``details`` hold the base parameters."""
    t0 = time.perf_counter()
    (wb,) = model.white_boxes().values()
    params = wb.params
    phi, tau, w0, names = regression(params, ws.train, ws.spec, wb.nx)
    w = solve(phi, tau, w0)
    if consistent:
        w = solve_consistent(phi, tau, w0, params.model.njoints - 1, RIDGE, w)
    values = dict(zip(names, w))
    theta = params.theta_nominal.copy()
    for i, name in enumerate(params.names):
        kind = params.kinds[i]
        v = values.get(name, params.nominal[i])
        theta[i] = np.log(max(v, FLOOR)) if kind in DRIVE_COLUMNS else v
    with torch.no_grad():
        wb.theta.copy_(torch.as_tensor(theta))
    seconds = time.perf_counter() - t0
    return FitResult(
        history=[],
        best_epoch=0,
        best_val_loss=float("nan"),
        initial_val_loss=float("nan"),
        stopped_reason=StopReason.LEAST_SQUARES,
        seconds=seconds,
        theta_trajectory={},
        message=f"{'consistent ' if consistent else ''}least squares on "
        f"{len(tau) // wb.params.model.nv} samples",
        details={"base_parameters": base_parameters(phi, names).to_dict(w)},
    )


def regression(params, train, spec: SystemSpec, nx: int):
    """Return (Phi, tau, w0, column names) stacked over the usable samples."""
    model = params.model
    data = model.createData()
    nq, nv = model.nq, model.nv
    x, u, x_next = (t.detach().cpu().double().numpy() for t in train[:3])
    dt = spec.simulation.dt
    st = np.zeros((nv, len(spec.actuated_joints)))
    joints = [model.joints[model.getJointId(j)] for j in spec.actuated_joints]
    for i, jm in enumerate(joints):
        st[jm.idx_v, i] = 1.0
    scalar = [jm.idx_q for jm in model.joints[1:] if jm.nq == jm.nv == 1]  # limited kinds
    lo, hi = model.lowerPositionLimit[scalar], model.upperPositionLimit[scalar]
    rows, targets = [], []
    for k in range(len(x)):
        # the midpoint on the configuration manifold: a continuous joint's (cos, sin) and a
        # quaternion stay unit
        q = pin.interpolate(model, x[k, :nq], x_next[k, :nq], 0.5)
        v = 0.5 * (x[k, nq:] + x_next[k, nq:])
        if np.any(q[scalar] < lo) or np.any(q[scalar] > hi):
            continue  # a joint past its limit: limit forces are not in the regressor
        a = (x_next[k, nq:] - x[k, nq:]) / dt
        y = pin.computeJointTorqueRegressor(model, data, q, v, a)
        drive = np.zeros((nv, 3 * len(joints)))
        for i, jm in enumerate(joints):
            j = jm.idx_v
            drive[j, 3 * i : 3 * i + 3] = a[j], v[j], np.tanh(v[j] / FRICTION_SMOOTHING)
        rows.append(np.hstack([y, drive]))
        targets.append(st @ u[k])
    names = [f"pi:{params.body_names[j]}:{c}" for j in range(1, model.njoints) for c in range(10)]
    names += [f"{t}:{j}" for j in spec.actuated_joints for t in DRIVE_COLUMNS]
    w0 = np.concatenate(
        [
            np.concatenate(
                [model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)]
            ),
            np.zeros(3 * len(joints)),
        ]
    )
    return np.vstack(rows), np.concatenate(targets), w0, names


def solve(phi: np.ndarray, tau: np.ndarray, w0: np.ndarray) -> np.ndarray:
    """Return argmin ||phi w - tau||^2 + lambda ||w - w0||^2 (see the module docstring)."""
    gram = phi.T @ phi
    lam = RIDGE * np.trace(gram) / gram.shape[0]
    return np.linalg.solve(gram + lam * np.eye(len(w0)), phi.T @ tau + lam * w0)


KIND = register(
    ModelKind(
        name="ls",
        label="LS",
        uses_white_box=False,  # it builds its own step on the robot (ctx.robot)
        build=build,
        train=train,
        applies=applies,
        color="C4",
        options={"consistent": True},
    )
)
