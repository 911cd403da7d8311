"""The torch functions graybox's modules use, written on CasADi column vectors.

Each works on ``casadi.SX`` and ``casadi.MX`` alike and computes what its torch counterpart
computes in float64 (to rounding).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as cs


def softmax(s):
    """Return exp(s - max s) / sum exp(s - max s) (``torch.softmax``, stable)."""
    e = cs.exp(s - cs.mmax(s))
    return e / cs.sum1(e)


def log_sigmoid(s):
    """Return log(sigmoid(s)) = min(s, 0) - log1p(exp(-|s|)) (``F.logsigmoid``, stable)."""
    return cs.fmin(s, 0) - cs.log1p(cs.exp(-cs.fabs(s)))


def elu(s, alpha: float = 1.0):
    """Return s for s > 0, alpha (exp(s) - 1) otherwise (``F.elu``), without branches."""
    return cs.fmax(s, 0) + alpha * cs.expm1(cs.fmin(s, 0))


def project_units(x, blocks: Sequence[tuple[int, int]]):
    """Return ``x`` with each unit block divided by max(its norm, 1e-12)
    (:func:`graybox.nn.manifold.project_units`, ``F.normalize``)."""
    if not blocks:
        return x
    parts, last = [], 0
    for start, n in blocks:
        block = x[start : start + n]
        parts += [x[last:start], block / cs.fmax(cs.norm_2(block), 1e-12)]
        last = start + n
    parts.append(x[last:])
    return cs.vertcat(*parts)


def mix(weights, outputs: Sequence):
    """Return sum_k weights[k] * outputs[k] (a mixture's prediction)."""
    total = weights[0] * outputs[0]
    for k in range(1, len(outputs)):
        total = total + weights[k] * outputs[k]
    return total
