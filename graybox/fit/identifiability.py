"""Which parameters the data determine: the singular values of a column-scaled Jacobian.

The Jacobian J (R rows of whitened residuals x p parameters) is first scaled by column,
J_s = J D^-1 with D the columns' norms, so that a parameter's units (or its log) do not decide
what counts as small. Its SVD J_s = U S V^T then says:

- ``rank``: the number of singular values s_k >= :data:`RCOND` x s_max;
- ``condition_number``: s_max / s_min over all p values (capped at 1 / machine epsilon);
- ``combinations``: each near-null direction (s_k < RCOND x s_max, and every all-zero
  column as a direction of its own) with its relative singular value s_k / s_max and the
  parameters it loads on (|V_ik| >= :data:`LOADING_MIN`, signed), e.g. a link's mass and a
  joint's armature that enter the dynamics only through their sum: (0.71, -0.71);
- ``unidentifiable``: the parameters whose squared loadings on the near-null directions sum
  to at least :data:`NULL_SHARE` (a parameter the data do not determine, alone or in a
  combination); every other parameter is ``identifiable``.

A zero column (a parameter the residuals do not depend on at all: a joint limit never
touched) is unidentifiable with loading 1.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from graybox.errors import ShapeError

RCOND = 1e-3  # a direction is near-null when s_k < RCOND * s_max (column-scaled J)
LOADING_MIN = 0.1  # loadings |V_ik| below this are left out of a combination's list
NULL_SHARE = 0.1  # sum_k V_ik^2 over near-null k at or above this: parameter i not identifiable
ZERO_COLUMN = 1e-12  # a column of norm below this times the largest is zero


@dataclass(frozen=True)
class Combination:
    """One near-null direction of the column-scaled Jacobian.

    Attributes:
        singular_value: s_k / s_max (0 for an all-zero column).
        loadings: parameter name -> its weight V_ik in the direction (unit norm overall;
            only |V_ik| >= LOADING_MIN), largest first.
    """

    singular_value: float
    loadings: dict[str, float]

    def to_dict(self) -> dict:
        return {"singular_value": self.singular_value, "loadings": dict(self.loadings)}


@dataclass(frozen=True)
class Identifiability:
    """What the data determine (see the module docstring).

    Attributes:
        rank: numerical rank of the column-scaled Jacobian.
        condition_number: s_max / s_min.
        unidentifiable: names of the parameters the data do not determine.
        combinations: the near-null directions.
        identifiable: per parameter, in the Jacobian's column order, shape (p,).
        singular_values: s_k / s_max, descending, shape (p,).
    """

    rank: int
    condition_number: float
    unidentifiable: tuple[str, ...]
    combinations: tuple[Combination, ...]
    identifiable: np.ndarray
    singular_values: np.ndarray

    def to_dict(self) -> dict:
        return {
            "rank": self.rank,
            "condition_number": self.condition_number,
            "unidentifiable": list(self.unidentifiable),
            "combinations": [c.to_dict() for c in self.combinations],
        }


@dataclass(frozen=True)
class ScaledSVD:
    """The SVD of a column-scaled Jacobian: J = U diag(s) V^T diag(scale).

    Attributes:
        s: singular values, descending, shape (p,).
        v: right singular vectors as columns, shape (p, p).
        scale: the column norms D (1 for a zero column), shape (p,).
        zero: which columns are zero, shape (p,).
        kept: which singular directions are kept (s_k >= rcond * s_max), shape (p,).
    """

    s: np.ndarray
    v: np.ndarray
    scale: np.ndarray
    zero: np.ndarray
    kept: np.ndarray


def scaled_svd(jac: np.ndarray, rcond: float = RCOND) -> ScaledSVD:
    """Return the SVD of ``jac`` (R, p) scaled by column, with the directions kept at ``rcond``."""
    jac = np.asarray(jac, dtype=float)
    if jac.ndim != 2:
        raise ShapeError("identifiability: Jacobian", "(rows, parameters)", str(jac.shape))
    norms = np.linalg.norm(jac, axis=0)
    zero = norms <= ZERO_COLUMN * max(float(norms.max(initial=0.0)), np.finfo(float).tiny)
    scale = np.where(zero, 1.0, norms)
    # the SVD of the non-zero columns, each zero column appended as a direction of s = 0
    p, nz = jac.shape[1], int((~zero).sum())
    s_nz, vt = np.zeros(0), np.zeros((0, 0))
    if nz:
        # a square V needs full matrices only with fewer rows than columns (U is then small)
        wide = jac.shape[0] < nz
        _, s_nz, vt = np.linalg.svd(jac[:, ~zero] / scale[~zero], full_matrices=wide)
    s = np.zeros(p)
    s[: len(s_nz)] = s_nz  # fewer rows than parameters: the rest are 0
    v = np.zeros((p, p))
    v[np.ix_(~zero, np.arange(nz))] = vt.T
    v[np.flatnonzero(zero), np.arange(nz, p)] = 1.0
    s_max = float(s[0]) if p and s[0] > 0 else 1.0
    return ScaledSVD(s, v, scale, zero, s >= rcond * s_max)


def identifiability(
    jac: np.ndarray, names: Sequence[str], rcond: float = RCOND, svd: ScaledSVD | None = None
) -> Identifiability:
    """Return what ``jac`` (R, p), a Jacobian of whitened residuals, determines of ``names``."""
    svd = svd if svd is not None else scaled_svd(jac, rcond)
    names = tuple(names)
    if len(names) != svd.v.shape[0]:
        raise ShapeError("identifiability: names", f"{svd.v.shape[0]} names", str(len(names)))
    s_max = float(svd.s[0]) if svd.s[0] > 0 else 1.0
    combos, null_share = [], np.zeros(len(names))
    for i in np.flatnonzero(svd.zero):
        combos.append(Combination(0.0, {names[i]: 1.0}))
        null_share[i] = 1.0
    for k in np.flatnonzero(~svd.kept):
        weights = svd.v[:, k]
        if np.any(weights[svd.zero]):  # a zero column's own direction, listed above
            continue
        null_share += weights**2
        order = np.argsort(-np.abs(weights))
        loadings = {names[i]: float(weights[i]) for i in order if abs(weights[i]) >= LOADING_MIN}
        combos.append(Combination(float(svd.s[k]) / s_max, loadings))
    identifiable = null_share < NULL_SHARE
    s_min = float(svd.s[-1])
    cond = s_max / max(s_min, s_max * np.finfo(float).eps)
    return Identifiability(
        rank=int(svd.kept.sum()),
        condition_number=float(cond),
        unidentifiable=tuple(n for n, ok in zip(names, identifiable) if not ok),
        combinations=tuple(combos),
        identifiable=identifiable,
        singular_values=svd.s / s_max,
    )
