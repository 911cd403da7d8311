"""Velocities of a position-only log from the white box: output-error fit of its windows.

A Savitzky–Golay derivative of encoder positions is off by what 100 Hz positions cannot
resolve: each period's acceleration follows its own torque, and the logged torque is noisy.
Fitted to those velocities, a one-step model is an errors-in-variables regression, and its
parameters are biased (the UR5's noisy log: armature 24 % off, masses 10 %). Positions are
measured to 1e-4 rad; what the white box does with them is known. So:

1. Cut the log's transitions into consecutive windows of :data:`WINDOW` rows.
2. Fit the white box's theta and each window's initial velocity v0_w to the logged positions
   alone, the output-error problem

       min_{theta, v0}  sum_w sum_{k=1..K} || q^_{w,k}(theta, q_w, v0_w, u) - q_{w,k} ||^2,

   q^ the white box's open-loop rollout from (q_w, v0_w) under the logged inputs. A
   Levenberg–Marquardt step solves its normal equations through the Schur complement of
   the windows' blocks (each v0_w moves only its own window's residuals), with
   finite-difference Jacobians: one rollout of all windows per column of theta and of v0,
   p + nv rollouts per iteration. It starts from the Savitzky–Golay velocities and the given
   theta, and stops after :data:`ITERATIONS` steps or when the cost falls by less than
   :data:`TOLERANCE` (relative).

   The fit runs twice (:data:`SCHEDULE`): on windows of 2 transitions, then from its theta and
   velocities on windows of :data:`WINDOW`. Windows of 2 hold one position after the
   window's velocity fixes the first: the fit is close to the one-step regression on the
   positions' second differences and is not trapped far from the optimum. From the nominal
   theta alone, windows of 5 stalled on the Panda's noisy log (armature and damping 70 % low,
   position cost 1.3e-5 against 2.0e-8 when started at the true theta); after windows of 2
   the same fit reaches 2.06e-8, damping within 6 %, armature within 5 %.
3. Give every window's rows the fitted rollout's velocities (v0_w, then the rollout's);
   rows outside any window keep theirs.

Positions are not changed, and only the velocities of the returned transitions come from the
fit: the sysid that follows fits every model kind on them, from scratch. On the UR5's noisy log
(``benchmarks/noisy_arm.py``) MWB's one-step error on the clean test log fell from 0.01255 to
0.002005 (the clean log's: 0.00194), its worst damping error from 14.1 % to 3.9 %; on the
Panda's from 0.02359 to 0.01524 (clean: 0.01528), with the refit integrating 4x finer than
the white box (:mod:`graybox.sysid.velocities`; docs/noisy_log.md).
The estimate is the white box's, so effects it lacks could be written into the
velocities; on the out-of-class arm's noisy log the actuator residual's NMOE still did better
with them (0.0259 against 0.0417 with Savitzky–Golay's; docs/noisy_log.md).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np

WINDOW = 5  # rows per window (measured on the UR5 log: 3 gave 0.0043, 5 gave 0.0040)
SCHEDULE = (2, WINDOW)  # window lengths fitted in turn (module docstring, step 2)
ITERATIONS = 50  # per window length (30 discarded a --urdf ur5 fit that converged at 32)
TOLERANCE = 1e-4
TRIES = 10  # refused steps (lambda x4 each) before the fit stops
EPS = 1e-6  # finite-difference step (theta and velocity units)
DAMPING_FLOOR = 1e-6  # of a block's largest diagonal: the least Marquardt damping of an entry
MAX_STEP = 1.0  # the most one step moves any theta entry (an e-fold of a log-parameter)
STALLED, DIVERGED = "stalled", "diverged"  # why _lm_step found no step

Step = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``step(x (B, nx), u (B, nu), theta (p,)) -> x_next (B, nx)``, the white box on a batch."""


@dataclass(frozen=True)
class OutputErrorRecord:
    """What the fit did: windows, rows given velocities, LM steps, the cost (mean squared
    position residual over the windows) before and after, the velocity change (RMS), its
    wall time [s], the time its iterations were estimated to take from the first rollout,
    whether it was skipped for exceeding its budget (nothing changed then), and whether it
    converged (stopped by :data:`TOLERANCE` or at a point no step improves, not by the
    iteration cap)."""

    windows: int
    rows: int
    steps: int
    cost_before: float
    cost_after: float
    velocity_change: float
    seconds: float
    estimated_seconds: float = 0.0
    skipped: bool = False
    converged: bool = False

    def to_dict(self) -> dict:
        return asdict(self)


def window_rows(x: np.ndarray, x_next: np.ndarray, nq: int, length: int = WINDOW) -> np.ndarray:
    """Return the start rows of consecutive, non-overlapping windows of ``length`` linked
    transitions (row i and i+1 linked: x_next[i] holds the positions of x[i+1])."""
    n = len(x)
    if n < length:
        return np.zeros(0, dtype=int)
    linked = np.all(x_next[:-1, :nq] == x[1:, :nq], axis=1)
    starts, i = [], 0
    while i + length <= n:
        if linked[i : i + length - 1].all():
            starts.append(i)
            i += length
        else:
            i += 1 + int(np.argmin(linked[i : i + length - 1]))  # past the break
    return np.asarray(starts, dtype=int)


def fit_velocities(
    step: Step,
    x: np.ndarray,
    u: np.ndarray,
    x_next: np.ndarray,
    nq: int,
    theta0: np.ndarray,
    lengths: Sequence[int] = SCHEDULE,
    iterations: int = ITERATIONS,
    max_seconds: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, OutputErrorRecord]:
    """Return (x, x_next with the fitted velocities, theta, record) (module docstring).

    Args:
        step: the white box on a batch.
        x, u, x_next: the log's transitions in order, shapes (N, nq + nv), (N, nu).
        nq: position coordinates of the state.
        theta0: the white box's starting theta (p,).
        lengths: the window lengths, one fit each, each from the one before; the last gives
            the velocities and the record's costs (:data:`SCHEDULE`).
        iterations: the most LM steps of each fit.
        max_seconds: a budget: when the fits would take longer (estimated from the first
            rollout: ``iterations`` steps of p + nv + 2 rollouts per length), nothing is fitted
            and the record says ``skipped``; None: no budget.
    """
    t0 = time.perf_counter()
    theta = np.asarray(theta0, dtype=float).copy()
    final = window_rows(x, x_next, nq, lengths[-1])
    if not len(final):
        record = OutputErrorRecord(0, 0, 0, np.nan, np.nan, 0.0, time.perf_counter() - t0)
        return x, x_next, theta, record
    problem = _Windows(step, x, u, x_next, nq, final, lengths[-1])
    t_rollout = time.perf_counter()
    r = problem.residuals(theta, x[final, nq:].astype(float))
    t_rollout = time.perf_counter() - t_rollout
    estimate = len(lengths) * iterations * (len(theta) + x.shape[1] - nq + 2) * t_rollout
    if max_seconds is not None and estimate > max_seconds:
        record = OutputErrorRecord(
            len(final), 0, 0, np.nan, np.nan, 0.0, time.perf_counter() - t0, estimate, True
        )
        return x, x_next, theta, record
    with np.errstate(over="ignore"):
        cost0 = float((r**2).mean())
    fitted_x, fitted_next, steps, cost, converged = x, x_next, 0, np.inf, False
    for length in lengths:
        starts = window_rows(fitted_x, fitted_next, nq, length)
        if not len(starts):
            continue
        stage = _Windows(step, fitted_x, u, fitted_next, nq, starts, length)
        theta, v0, cost, taken, converged = _fit(stage, theta, fitted_x[starts, nq:], iterations)
        if np.isfinite(cost):  # else the white box diverges from the log's states: unchanged
            fitted_x, fitted_next = stage.velocities(theta, v0)
        steps += taken
    change = float(np.sqrt(np.mean((fitted_x[:, nq:] - x[:, nq:]) ** 2)))
    record = OutputErrorRecord(
        windows=len(final),
        rows=len(final) * lengths[-1] if np.isfinite(cost) else 0,
        steps=steps,
        cost_before=cost0,
        cost_after=cost,
        velocity_change=change,
        seconds=time.perf_counter() - t0,
        estimated_seconds=estimate,
        converged=converged,
    )
    return fitted_x, fitted_next, theta, record


def _fit(problem: _Windows, theta, v0, iterations: int):
    """Run the LM steps on one window length; return (theta, v0, cost (mean squared position
    residual; inf where the rollouts diverge from the start), steps, converged)."""
    v0 = np.asarray(v0, dtype=float).copy()
    r = problem.residuals(theta, v0)
    with np.errstate(over="ignore"):
        cost = float((r**2).sum())
    if not np.isfinite(cost):
        return theta, v0, np.inf, 0, False
    lam, steps, converged = 1e-3, 0, False
    for _ in range(iterations):
        found = _lm_step(problem, theta, v0, r, cost, lam)
        if found in (STALLED, DIVERGED):  # stalled: no step lowers the cost, a minimum
            converged = found == STALLED and steps > 0
            break
        theta, v0, r, new, lam = found
        steps += 1
        converged = cost - new < TOLERANCE * cost
        cost = new
        if converged:
            break
    return theta, v0, cost / r.size, steps, converged


class _Windows:
    """The windows' rollouts: residuals and the velocities they give."""

    def __init__(self, step, x, u, x_next, nq, starts, length):
        self.step, self.x, self.u, self.x_next, self.nq = step, x, u, x_next, nq
        self.starts, self.length = starts, length
        self.targets = np.stack([x_next[starts + k, :nq] for k in range(length)], 1)

    def rollout(self, theta, v0) -> list[np.ndarray]:
        """Return the states after each of the windows' steps, K arrays (W, nx)."""
        state = np.hstack([self.x[self.starts, : self.nq], v0])
        out = []
        for k in range(self.length):
            state = self.step(state, self.u[self.starts + k], theta)
            out.append(state)
        return out

    def residuals(self, theta, v0) -> np.ndarray:
        """Return the position residuals (W, K * nq) (inf where a trial rollout diverged)."""
        with np.errstate(over="ignore", invalid="ignore"):
            states = self.rollout(theta, v0)
            r = np.hstack([s[:, : self.nq] - self.targets[:, k] for k, s in enumerate(states)])
        return np.where(np.isfinite(r), r, np.inf)

    def velocities(self, theta, v0) -> tuple[np.ndarray, np.ndarray]:
        """Return copies of (x, x_next) whose windows' velocities are the rollout's; a window's
        last row's next velocity is the next window's v0 where the log goes on (linked)."""
        x, x_next, nq = self.x.copy(), self.x_next.copy(), self.nq
        states = self.rollout(theta, v0)
        for k in range(self.length):
            x[self.starts + k, nq:] = v0 if k == 0 else states[k - 1][:, nq:]
            x_next[self.starts + k, nq:] = states[k][:, nq:]
        # keep the chain: x_next[i] == x[i+1] wherever the log's rows are consecutive
        follows = np.all(x_next[:-1, :nq] == x[1:, :nq], axis=1)
        x_next[:-1][follows, nq:] = x[1:][follows, nq:]
        return x, x_next


def _lm_step(problem: _Windows, theta, v0, r, cost, lam):
    """One Levenberg–Marquardt step on (theta, v0) by the windows' Schur complement; return
    (theta, v0, residuals, cost, lambda) of a step that lowers the cost, :data:`STALLED` after
    TRIES refusals (a minimum), :data:`DIVERGED` when a rollout next to theta diverges.

    The damping is Marquardt's, lambda diag(J^T J), with each diagonal floored at
    :data:`DAMPING_FLOOR` of its block's largest (a parameter the positions stopped
    determining, e.g. a friction driven to 0 through its log, has a zero diagonal and would
    otherwise take an unbounded step), and a step moves theta by at most :data:`MAX_STEP` in
    any entry (an e-fold of a log-parameter)."""
    jt = np.stack(
        [(problem.residuals(theta + EPS * e, v0) - r) / EPS for e in np.eye(len(theta))], -1
    )
    jv = np.stack(
        [(problem.residuals(theta, v0 + EPS * e) - r) / EPS for e in np.eye(v0.shape[1])], -1
    )
    if not (np.isfinite(jt).all() and np.isfinite(jv).all()):
        return DIVERGED
    a = np.einsum("wri,wrj->wij", jv, jv)  # (W, nv, nv): each window's own block
    b = np.einsum("wri,wrj->wij", jv, jt)  # (W, nv, p)
    c = np.einsum("wri,wrj->ij", jt, jt)
    gv, gt = -np.einsum("wri,wr->wi", jv, r), -np.einsum("wri,wr->i", jt, r)
    eye = np.eye(v0.shape[1])
    diag_a = np.einsum("wii->wi", a)
    diag_a = np.maximum(diag_a, DAMPING_FLOOR * diag_a.max(axis=1, keepdims=True) + 1e-300)
    diag_c = np.diag(c)
    diag_c = np.maximum(diag_c, DAMPING_FLOOR * diag_c.max() + 1e-300)
    for _ in range(TRIES):
        try:
            inv = np.linalg.inv(a + lam * diag_a[:, :, None] * eye + 1e-12 * eye)
            s = c - np.einsum("wji,wjk,wkl->il", b, inv, b) + lam * np.diag(diag_c)
            g = gt - np.einsum("wji,wjk,wk->i", b, inv, gv)
            dtheta = np.linalg.lstsq(s, g, rcond=None)[0]
        except np.linalg.LinAlgError:
            lam *= 4.0
            continue
        dtheta *= min(1.0, MAX_STEP / max(float(np.abs(dtheta).max()), 1e-300))
        dv = np.einsum("wij,wj->wi", inv, gv - np.einsum("wij,j->wi", b, dtheta))
        new_r = problem.residuals(theta + dtheta, v0 + dv)
        with np.errstate(over="ignore"):
            new = float((new_r**2).sum())
        if np.isfinite(new) and new < cost:
            return theta + dtheta, v0 + dv, new_r, new, max(lam / 3.0, 1e-12)
        lam *= 4.0
    return STALLED
