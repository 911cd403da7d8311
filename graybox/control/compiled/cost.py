"""MPPI's running cost and one planning step as CasADi: ``(s, u) -> (s_next, c)``.

:func:`cost_expression` writes :func:`graybox.control.running_cost.running_cost` on a CasADi column
``x`` (one state), with the same constants in the same order of operations, so that it
computes what the torch cost computes (to rounding). :func:`planning_step` joins a model's
exported step and that cost into the one function a compiled rollout loops over.

A non-finite state costs :data:`~graybox.control.running_cost.NONFINITE_COST`. The torch path gets
there through NaN arithmetic; C comparisons and ``fmax`` drop NaN instead, so the planning
step carries the rollout's finiteness as one more state entry, ``alive``: 1 until the first
non-finite state (or one whose sum overflows, as in torch), then 0 for good, and every step
after it costs ``NONFINITE_COST``. graybox's models keep a non-finite state non-finite (NaN
reaches every output through the networks and gates), so both paths agree there too.
"""

from __future__ import annotations

import math

import casadi as cs
import numpy as np

from graybox.control.running_cost import FALL_COST, NONFINITE_COST, SPEED_PENALTY
from graybox.envs.rewards import Reward


class _Rows:
    """A CasADi column indexed like a torch batch, ``x[..., k]``, for the reward's signals."""

    def __init__(self, column):
        self.column = column

    def __getitem__(self, key):
        index = key[-1] if isinstance(key, tuple) else key
        part = self.column[index]
        return _Rows(part) if isinstance(index, slice) else part


class _Math:
    """The functions the reward's signals call on their ``xp`` namespace, in CasADi."""

    cos = staticmethod(cs.cos)
    sin = staticmethod(cs.sin)


def tolerance(s, bounds: tuple[float, float], margin: float):
    """Return :func:`graybox.envs.rewards.tolerance_torch` of a finite CasADi scalar."""
    lb, ub = bounds
    lower, upper = math.isfinite(lb), math.isfinite(ub)
    if margin == 0:
        if lower and upper:
            return cs.logic_and(s >= lb, s <= ub)
        if lower or upper:
            return s >= lb if lower else s <= ub
        return cs.SX(1.0) if isinstance(s, cs.SX) else 1.0
    if lower and upper:
        value = 1.0 - cs.fmax(lb - s, s - ub) / margin
    elif lower:
        value = s * (1.0 / margin) + (1.0 - lb / margin)
    elif upper:
        value = s * (-1.0 / margin) + (1.0 + ub / margin)
    else:
        return cs.SX(1.0)
    return cs.fmin(cs.fmax(value, 0.0), 1.0)


def reward_expression(reward: Reward, x):
    """Return the reward of one finite state x (nx, 1) as a CasADi scalar."""
    r = None
    for term, signal in zip(reward.terms, reward._signals):
        t = tolerance(signal(_Rows(x), _Math), term.bounds, term.margin)
        r = t if r is None else r * t
    return cs.SX(1.0) if r is None else r


def cost_expression(reward: Reward, v_max: np.ndarray, fall, x):
    """Return ``running_cost(reward, v_max, fall)`` of one finite state x (nx, 1), before
    the non-finite rule (see :func:`graybox.control.running_cost.running_cost`)."""
    c = -reward_expression(reward, x)
    height, pitch, tilted = fall
    if height is not None:
        c = c + FALL_COST * (x[height[0]] < height[1])
    if pitch is not None:
        c = c + FALL_COST * (cs.fabs(x[pitch[0]]) > pitch[1])
    if tilted is not None:
        k = tilted[0]
        up = 1.0 - 2.0 * (x[k] * x[k] + x[k + 1] * x[k + 1])
        c = c + FALL_COST * (up < float(np.cos(tilted[1])))
    v_max = np.asarray(v_max, dtype=float)
    nv = len(v_max)
    if nv:
        inverse = np.where(np.isfinite(v_max), 1.0 / np.where(np.isfinite(v_max), v_max, 1.0), 0.0)
        v = x[x.shape[0] - nv :]
        total = 0.0
        for j in range(nv):
            if inverse[j] != 0.0:  # relu(|v| * 0 - 1) = 0: an unbounded coordinate adds 0
                excess = cs.fmax(cs.fabs(v[j]) * float(inverse[j]) - 1.0, 0.0)
                total = total + excess * excess
        c = c + SPEED_PENALTY * total
    return cs.fmin(c, 0.5 * NONFINITE_COST)


def planning_step(step: cs.Function, reward: Reward, v_max, fall) -> cs.Function:
    """Return ``plan(s, u) -> (s_next, c)`` on SX: the model's step and its running cost.

    Args:
        step: the model's exported ``(x, u) -> x_next`` (SX, see :func:`graybox.export.to_casadi`).
        reward, v_max, fall: what :func:`graybox.control.running_cost.running_cost` takes.

    Returns:
        A Function of s = [x; alive] (nx + 1) and u (nu) to s_next (nx + 1) and the cost c (1)
        of the next state: the running cost while ``alive``, ``NONFINITE_COST`` after.
    """
    nx, nu = step.size1_in(0), step.size1_in(1)
    s, u = cs.SX.sym("s", nx + 1), cs.SX.sym("u", nu)
    x_next = step(s[:nx], u)
    finite = cs.fabs(cs.sum1(x_next)) < math.inf  # False for NaN and for an overflowing sum
    alive = cs.logic_and(s[nx] != 0, finite)
    c = cs.if_else(alive, cost_expression(reward, v_max, fall, x_next), NONFINITE_COST)
    # One evaluation of each repeated subexpression (the white box's terms at the reference
    # configuration, traced again in every substep): the same values, about 5 % fewer
    # instructions (the Hopper's NMOE: 72,091 -> 68,712).
    s_next, c = cs.vertsplit(cs.cse(cs.vertcat(x_next, alive, c)), [0, nx + 1, nx + 2])
    names = (["s", "u"], ["s_next", "c"])
    return cs.Function("gb_plan", [s, u], [s_next, c], *names)
