"""The trajectory CSV: ``t``, then ``q:<joint>``, ``v:<joint>``, ``a:<joint>``, ``u:<joint>``
for every actuated joint (positions [rad or m], velocities, accelerations, the nominal
feedforward torque [N m or N]); one row per sample, a header row, comma-separated."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from graybox.atomic import atomic_write
from graybox.errors import DataError
from graybox.excite.design import Trajectory

SIGNALS = ("q", "v", "a", "u")


def columns(joints: Sequence[str]) -> list[str]:
    """Return the CSV's column names for these joints."""
    return ["t", *(f"{s}:{j}" for s in SIGNALS for j in joints)]


def write_csv(path: str | Path, joints: Sequence[str], traj: Trajectory) -> Path:
    """Write the trajectory to ``path`` (atomically); return the path."""
    table = np.column_stack([traj.t, traj.q, traj.v, traj.a, traj.u])
    buffer = io.StringIO()
    np.savetxt(
        buffer, table, delimiter=",", fmt="%.10g", header=",".join(columns(joints)), comments=""
    )
    return atomic_write(path, lambda fh: fh.write(buffer.getvalue()), text=True)


def read_csv(path: str | Path) -> tuple[list[str], dict[str, np.ndarray]]:
    """Return (joints, {signal: array (N, n)} with "t" of shape (N,)) of a trajectory CSV.

    Raises:
        DataError: the header is not ``t`` and the four signals of the same joints.
    """
    with open(path) as fh:
        header = fh.readline().strip().split(",")
    joints = [c.split(":", 1)[1] for c in header if c.startswith("q:")]
    if header != columns(joints):
        raise DataError(f"{path}: the header is not {','.join(columns(joints))}")
    table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    n = len(joints)
    out = {"t": table[:, 0]}
    for k, s in enumerate(SIGNALS):
        out[s] = table[:, 1 + k * n : 1 + (k + 1) * n]
    return joints, out
