"""MuJoCo's soft constraints solved together: friction loss, joint limits and ground contact.

MuJoCo finds the constraint forces f of all active rows at once, from the convex problem

    min_f 1/2 f^T (A + R) f + f^T (J a0 - a_ref),   A = J M^-1 J^T,

each row's f within its bounds (a contact's pyramid edge and a limit: f >= 0; a friction
loss: |f| <= mu). graybox's ``constraint_solver = "coupled"`` builds MuJoCo's rows from the
rigid body's terms and solves that problem; ``"independent"`` (the older white box) solves
each row alone (:mod:`graybox.symbolic.physics`). Per row, as MuJoCo's engine makes it (checked
against ``mjData.efc_R`` and ``efc_aref`` to rounding, ``tests/test_soft_constraints.py``):

- the impedance ``d(pos)`` of solimp (d0, dmax, width, mid, power) = MuJoCo's default
  (0.9, 0.95, 0.001, 0.5, 2), from the row's violation ``pos`` (a friction row's is 0);
- the reference ``a_ref = -b J v + k (d / dmax) r`` (r the penetration; graybox's k and b are
  MuJoCo's K dmax and B, so the defaults 2632 and 105 are its default solref (0.02 s, 1));
- the regularizer ``R = (1 - d) / d w``, w the row's inertia at the reference configuration
  (MuJoCo's ``dof_invweight0``; a contact edge's is ``2 mu^2 (1 + mu^2)`` times its frame's
  translational ``body_invweight0``);
- a contact's rows are the four edges ``n +- mu t`` of MuJoCo's default pyramid (condim 3) at
  the contact point, the middle of the penetration; on a planar robot the out-of-plane pair
  has the normal's Jacobian, and is one normal row with R / 2 (the pair's optimum splits
  its force equally);
- the row acceleration is ``J a`` (no J-dot v: MuJoCo's constraints act on velocities).

The problem is solved by :data:`SCHEDULE`: projected Gauss-Seidel sweeps, each group followed
by an active-set step (the rows strictly inside their bounds, or on one with the gradient
pointing in, solved exactly with the others held; kept only where it lowers the objective).
Measured against MuJoCo's Newton solver on 400 uniform states each (its forces and
accelerations from ``mj_forward``): Hopper and HalfCheetah joint accelerations to 3e-11 at the
95th percentile and 3e-4 at most (MuJoCo's own tolerance). PGS alone needs about 200 sweeps
for that: 30 left 1.1 rad/s^2 at the 95th percentile and 6.6 at most; with one candidate per
active-set step instead of three, 4 of 366 HalfCheetah states kept errors of 20-120.
Without ground contact (a fixed-base arm: friction loss and limits) :data:`FIXED_BASE_SWEEPS`
sweeps alone are used, as the friction rows alone had been: the UR5 steps as MuJoCo to 1e-6
(``tests/test_physics.py``) at about half the operations of the active-set steps (whose
test RMSE on ur5_actuators was the same to 4 digits).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as cs

SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)  # MuJoCo's default d0, dmax, width, mid, power
SOLREF = (0.02, 1.0)  # MuJoCo's default solref: time constant [s], damping ratio
SCHEDULE = (5, 3)  # PGS sweeps, each group followed by one active-set step
STEP_LENGTHS = (1.0, 0.5, 0.25)  # an active-set step's candidates along its direction
FIXED_BASE_SWEEPS = (12,)  # without ground contact: 12 PGS sweeps, no active-set step


def gains(solref: Sequence[float] = SOLREF) -> tuple[float, float]:
    """Return graybox's (k, b) of MuJoCo's (time constant, damping ratio) at the default
    solimp: k = K dmax = 1 / (dmax tc^2 zeta^2) [1/s^2], b = B = 2 / (dmax tc) [1/s]."""
    tc, zeta = solref
    dmax = SOLIMP[1]
    return 1.0 / (dmax * tc**2 * zeta**2), 2.0 / (dmax * tc)


def solref_of(k: float, b: float) -> tuple[float, float]:
    """Return MuJoCo's (time constant, damping ratio) of graybox's (k, b): :func:`gains`'s
    inverse."""
    dmax = SOLIMP[1]
    tc = 2.0 / (dmax * b)
    return tc, 1.0 / (tc * (dmax * k) ** 0.5)


FRICTION_LOSS_DAMPING = gains()[1]  # a friction-loss row's B at MuJoCo's default solref [1/s]


def impedance(pos, solimp: Sequence[float] = SOLIMP):
    """MuJoCo's impedance d of a row whose violation is ``pos`` (SX or float)."""
    d0, dmax, width, mid, power = solimp
    x = cs.fmin(cs.fabs(pos) / width, 1.0)
    low = x**power / mid ** (power - 1)
    high = 1 - (1 - x) ** power / (1 - mid) ** (power - 1)
    return d0 + cs.if_else(x <= mid, low, high) * (dmax - d0)


@dataclass
class Rows:
    """Constraint rows: each a Jacobian row (1, nv), its M^-1 J^T column (nv, 1), reference
    acceleration, regularizer, bounds and whether it acts (SX or numbers)."""

    jac: list = field(default_factory=list)
    cols: list = field(default_factory=list)
    aref: list = field(default_factory=list)
    reg: list = field(default_factory=list)
    lo: list = field(default_factory=list)
    hi: list = field(default_factory=list)
    active: list = field(default_factory=list)

    def add(self, jac, col, aref, reg, lo, hi, active=1) -> None:
        for name, item in zip(
            ("jac", "cols", "aref", "reg", "lo", "hi", "active"),
            (jac, col, aref, reg, lo, hi, active),
        ):
            getattr(self, name).append(item)

    def __len__(self) -> int:
        return len(self.jac)


def solve(rows: Rows, a0, schedule: Sequence[int] = SCHEDULE, active_set: bool = True):
    """Return the rows' forces (n, 1) that minimize MuJoCo's dual problem (module docstring);
    ``a0`` (nv, 1) is the acceleration without them. An inactive row's force is 0.
    ``active_set`` False: the sweeps alone (no active-set step after each group)."""
    n = len(rows)
    h = _delassus(rows)
    c = cs.vertcat(*rows.jac) @ a0 - cs.vertcat(*rows.aref)
    act = [cs.SX(a) for a in rows.active]
    lo = [cs.if_else(a, lo, 0) for a, lo in zip(act, rows.lo)]
    hi = [cs.if_else(a, hi, 0) for a, hi in zip(act, rows.hi)]
    f = [cs.SX(0)] * n
    for sweeps in schedule:
        for _ in range(sweeps):
            for i in range(n):
                g = c[i] + sum(h[i, k] * f[k] for k in range(n))
                f[i] = cs.fmin(cs.fmax(f[i] - g / h[i, i], lo[i]), hi[i])
        if active_set:
            f = _active_set_step(h, c, f, lo, hi, act)
    return cs.vertcat(*f)


def _delassus(rows: Rows):
    """Return J M^-1 J^T + diag(R) (n, n): its upper triangle computed, mirrored below (the
    matrix is symmetric; half of the products of ``jac @ cols``)."""
    n = len(rows)
    h = cs.SX.zeros(n, n)
    for i in range(n):
        for k in range(i, n):
            h[i, k] = (rows.jac[i] @ rows.cols[k])[0, 0] + (rows.reg[i] if i == k else 0)
            h[k, i] = h[i, k]
    return h


def _active_set_step(h, c, f, lo, hi, act):
    """One safeguarded active-set step: solve exactly for the free rows (inside their bounds,
    or on one with the gradient pointing in) with the others held; of the points
    :data:`STEP_LENGTHS` along that direction, clipped to the bounds, keep the one with the
    lowest objective if it is below the current one."""
    n = len(f)
    fv = cs.vertcat(*f)
    g = h @ fv + c
    free = cs.vertcat(
        *[
            cs.logic_and(
                act[i],
                cs.logic_or(
                    cs.logic_and(f[i] > lo[i], f[i] < hi[i]),
                    cs.logic_or(
                        cs.logic_and(f[i] <= lo[i], g[i] < 0),
                        cs.logic_and(f[i] >= hi[i], g[i] > 0),
                    ),
                ),
            )
            for i in range(n)
        ]
    )
    held = 1 - free
    p = cs.diag(free)
    fixed = held * fv
    m = p @ h @ p + cs.diag(held)
    rhs = free * (-c - h @ fixed) + fixed
    r = cs.chol(m)  # m is symmetric positive definite: m = r^T r
    step = cs.solve(r, cs.solve(r.T, rhs)) - fv

    def objective(z):  # 1/2 z^T h z + c^T z with one product h z
        return cs.dot(z, 0.5 * (h @ z) + c)

    best, best_value = fv, cs.dot(fv, 0.5 * (g + c))  # the objective at fv, from g = h fv + c
    for alpha in STEP_LENGTHS:
        moved = fv + alpha * step
        cand = cs.vertcat(*[cs.fmin(cs.fmax(moved[i], lo[i]), hi[i]) for i in range(n)])
        value = objective(cand)
        better = value < best_value
        best = cs.if_else(better, cand, best)
        best_value = cs.if_else(better, value, best_value)
    return [best[i] for i in range(n)]


def skew(o):
    """The cross-product matrix of a 3-vector: skew(o) w = o x w."""
    return cs.vertcat(
        cs.horzcat(0, -o[2], o[1]),
        cs.horzcat(o[2], 0, -o[0]),
        cs.horzcat(-o[1], o[0], 0),
    )


def coupled_acceleration(physics, out, q, v, frame_ids, ground_ids, value, record, reference):
    """Return the acceleration (nv, 1) of every active row of ``physics`` (its drives'
    friction loss, joint limits and ground contact) solved together (module docstring).

    ``out``: the rigid body's outputs (M, ddq_chol, frame positions, J, M^-1 J^T);
    ``reference``: the same at the reference configuration (MuJoCo's qpos0), for the
    regularizers; ``record`` receives (ground frame index, normal force [N]) per frame."""
    mass, a0 = out["M"], out["ddq_chol"]
    nv = mass.shape[0]
    r = cs.chol(mass)  # M = r^T r
    r0 = cs.chol(reference["M"])
    rows = Rows()

    def unit_row(j):
        e = cs.DM.zeros(nv, 1)
        e[j] = 1.0
        w0 = cs.solve(r0, cs.solve(r0.T, e))[j]  # dof_invweight0
        return e, cs.solve(r, cs.solve(r.T, e)), w0

    d0, dmax = SOLIMP[0], SOLIMP[1]
    if physics.friction_constraint:
        for dr in physics.drives:
            if dr.friction != 0.0:
                e, col, w0 = unit_row(dr.idx_v)
                mu = value(dr.friction)
                aref = -FRICTION_LOSS_DAMPING * v[dr.idx_v]
                rows.add(e.T, col, aref, (1 - d0) / d0 * w0, -mu, mu)
    k, b = value(physics.limit_stiffness), value(physics.limit_damping)
    for lim in physics.limits:
        e, col, w0 = unit_row(lim.idx_v)
        lower = lim.lower > -float("inf")
        upper = lim.upper < float("inf")
        if not (lower or upper):
            continue
        to_lower = q[lim.idx_q] - lim.lower if lower else None
        to_upper = lim.upper - q[lim.idx_q] if upper else None
        if lower and upper:
            near_lower = to_lower < to_upper
            pos = cs.if_else(near_lower, to_lower, to_upper)
            sign = cs.if_else(near_lower, 1, -1)
        else:
            pos, sign = (to_lower, 1) if lower else (to_upper, -1)
        imp = impedance(pos)
        aref = -b * sign * v[lim.idx_v] - k * (imp / dmax) * pos
        rows.add(sign * e.T, sign * col, aref, (1 - imp) / imp * w0, 0, float("inf"), pos < 0)
    owners = []  # (row, ground frame index) of every contact row
    g = physics.ground
    if g is not None:
        owners = _contact_rows(rows, g, out, v, frame_ids, ground_ids, value, reference)
    if not len(rows):
        return cs.SX.zeros(nv, 1)
    if g is None:  # friction loss and limits only: sweeps suffice (docstring)
        f = solve(rows, a0, FIXED_BASE_SWEEPS, active_set=False)
    else:
        f = solve(rows, a0)
    if record is not None:  # a frame's normal force: its edges' sum (each edge is n +- mu t)
        for c in range(len(ground_ids)):
            record.append((c, sum(f[row] for row, owner in owners if owner == c)))
    return cs.horzcat(*rows.cols) @ f


def _contact_rows(rows, g, out, v, frame_ids, ground_ids, value, reference):
    """Append each ground frame's pyramid edges (MuJoCo's condim 3) to ``rows``; return
    (row index, ground frame index) of each."""
    k, b, mu = value(g.stiffness), value(g.damping), value(g.friction)
    dmax = SOLIMP[1]
    n = cs.DM(g.normal)
    moving = g.friction_directions()
    flat = 2 - len(moving)  # tangents with no Jacobian (a planar robot's out-of-plane one)
    owners = []
    for c, f_id in enumerate(ground_ids):
        i = list(frame_ids).index(f_id)
        p = out["frame_pos"][3 * i : 3 * i + 3]
        jl, ja = out["J"][6 * i : 6 * i + 3, :], out["J"][6 * i + 3 : 6 * i + 6, :]
        ml, ma = out["Minv_Jt"][:, 6 * i : 6 * i + 3], out["Minv_Jt"][:, 6 * i + 3 : 6 * i + 6]
        radius = value(g.radius[c])
        dist = n.T @ p - g.offset - radius
        offset = -n * (radius + dist / 2)  # the contact point: the middle of the penetration
        jac = jl - skew(offset) @ ja
        cols = ml + ma @ skew(offset)
        j0 = reference["J"][6 * i : 6 * i + 3, :]
        m0 = reference["Minv_Jt"][:, 6 * i : 6 * i + 3]
        tran = cs.trace(j0 @ m0) / 3  # body_invweight0's translational part
        imp = impedance(dist)
        reg = 2 * mu**2 * (1 + mu**2) * (1 - imp) / imp * tran
        edges = [(n + s * mu * cs.DM(t), reg) for t in moving for s in (1, -1)]
        edges += [(n, reg / 2)] * flat
        for e, r_e in edges:
            je = e.T @ jac
            aref = -b * (je @ v) - k * (imp / dmax) * dist
            rows.add(je, cols @ e, aref, r_e, 0, float("inf"), dist < 0)
            owners.append((len(rows) - 1, c))
    return owners
