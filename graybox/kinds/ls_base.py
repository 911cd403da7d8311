"""The base parameters of LS's regression: the combinations of its columns the data determine.

The stacked regressor Phi (rows: samples x joints; columns: 10 inertial parameters per body and
the drive terms, :func:`graybox.kinds.ls.regression`) is rank deficient: some columns are zero
(a body's mass that no torque sees), others are combinations of the rest (a first link's
inertia about its axis and the first joint's armature). QR with column pivoting on the
column-scaled Phi (scipy.linalg.qr(pivoting=True); scaled so that units do not decide),

    Phi_s P = Q [R11 R12],   rank r = #{k : |R_kk| >= RANK_RTOL |R_00|},

splits the columns into r independent ones (the first r of P) and the dependent rest, with
Phi_dep = Phi_indep K (K = R11^-1 R12, back in the columns' own units). Every w then gives
Phi w = Phi_indep beta with the base parameters

    beta = w_indep + K w_dep,

each named as its linear combination, e.g. "pi:shoulder_link:9 + 1 armature:shoulder_pan_joint".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg

RANK_RTOL = 1e-8  # |R_kk| below this times |R_00| (column-scaled Phi): a dependent column
COEF_MIN = 1e-6  # coefficients of smaller magnitude are left out of a base parameter's name


@dataclass(frozen=True)
class BaseParameters:
    """The base parameters of one regression (see the module docstring).

    Attributes:
        rank: r, the number of base parameters.
        independent: the independent columns' indices, shape (r,).
        dependent: the other columns' indices, shape (n - r,).
        combination: K, shape (r, n - r): beta = w[independent] + K w[dependent].
        names: each base parameter as the linear combination of the columns' names, (r,).
    """

    rank: int
    independent: np.ndarray
    dependent: np.ndarray
    combination: np.ndarray
    names: tuple[str, ...]

    def values(self, w: np.ndarray) -> np.ndarray:
        """Return beta (r,) of the column parameters w (n,)."""
        w = np.asarray(w, dtype=float)
        return w[self.independent] + self.combination @ w[self.dependent]

    def to_dict(self, w: np.ndarray) -> dict:
        """Return the report's record: rank and each base parameter's combination and value."""
        return {
            "rank": self.rank,
            "n_columns": int(len(self.independent) + len(self.dependent)),
            "parameters": [
                {"combination": n, "value": float(v)} for n, v in zip(self.names, self.values(w))
            ],
        }


def base_parameters(
    phi: np.ndarray, names: Sequence[str], rtol: float = RANK_RTOL
) -> BaseParameters:
    """Return the base parameters of the regressor ``phi`` (rows, n) with column ``names``."""
    phi = np.asarray(phi, dtype=float)
    norms = np.linalg.norm(phi, axis=0)
    scale = np.where(norms > 0, norms, 1.0)
    _, r_mat, perm = scipy.linalg.qr(phi / scale, mode="economic", pivoting=True)
    diag = np.abs(np.diag(r_mat))
    rank = int(np.sum(diag >= rtol * diag[0])) if diag.size and diag[0] > 0 else 0
    indep, dep = perm[:rank], perm[rank:]
    k_scaled = scipy.linalg.solve_triangular(r_mat[:rank, :rank], r_mat[:rank, rank:])
    combination = k_scaled * scale[dep][None, :] / scale[indep][:, None]
    labels = tuple(_name(names, i, dep, row) for i, row in zip(indep, combination))
    order = np.argsort(indep)  # report the base parameters in the columns' order
    return BaseParameters(
        rank, indep[order], dep, combination[order], tuple(labels[i] for i in order)
    )


def _name(names: Sequence[str], i: int, dep: np.ndarray, row: np.ndarray) -> str:
    text = names[i]
    for d, c in zip(dep, row):
        if abs(c) >= COEF_MIN:
            text += f" {'-' if c < 0 else '+'} {abs(c):.4g} {names[d]}"
    return text
