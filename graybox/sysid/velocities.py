"""A log's velocities refitted by a spec's white box (:mod:`graybox.data.output_error`)."""

from __future__ import annotations

import dataclasses

import numpy as np
import torch

from graybox.data.dataset import Dataset
from graybox.data.output_error import OutputErrorRecord, fit_velocities
from graybox.errors import UsageError
from graybox.kinds.white_box import spec_steps
from graybox.spec import SystemSpec
from graybox.torchop import to_torch

MODEL = "model"  # the log's "velocities" entry once refitted
FINER = 4  # the refit's integration substeps per the white box's (below)


def refit_velocities(
    spec: SystemSpec,
    data: Dataset,
    backend: str = "c",
    max_seconds: float | None = None,
    finer: int | None = None,
) -> tuple[Dataset, OutputErrorRecord]:
    """Return ``data`` with its velocities from ``spec``'s white box fitted to its positions
    (windows of consecutive transitions; the module above), and the fit's record; the log's
    meta says ``velocities: "model"`` and holds the record as ``output_error``. With
    ``max_seconds``, a fit estimated to take longer is skipped, and a fit that did not converge
    is not used: ``data`` comes back as it was (``record.skipped``, ``record.converged``).

    The refit integrates ``finer`` (None: :data:`FINER`) times as finely as the spec's white
    box: velocities are the continuous trajectory's, and the white box's own step
    writes its integration error into them. On the UR5's noisy log (2 ms white-box steps, a
    0.5 ms truth) the velocities fitted at 2 ms were 0.0187 rad/s off the truth from exact
    positions, at 0.5 ms 0.0076, and MWB's one-step error on the clean test log went 0.003378
    -> 0.002005 (the clean log's: 0.00194), for 4x the refit's time (docs/noisy_log.md).

    Raises:
        UsageError: a white box with a step per contact mode (the paper's): the fit needs one
            step for every mode.
    """
    finer = FINER if finer is None else finer
    u, nx = np.asarray(data.u, dtype=float), data.x.shape[1]
    if finer > 1 and max_seconds is not None:  # the budget on the white box's own step first
        nq, theta0, step = _white_box_step(spec, backend, nx, 1)
        probe = fit_velocities(step, data.x, u, data.x_next, nq, theta0, max_seconds=0.0)[3]
        estimate = finer * probe.estimated_seconds
        if estimate > max_seconds:  # skipped before the finer step is compiled
            return data, dataclasses.replace(probe, estimated_seconds=estimate)
    nq, theta0, step = _white_box_step(spec, backend, nx, finer)
    x, x_next, _, record = fit_velocities(
        step, data.x, u, data.x_next, nq, theta0, max_seconds=max_seconds
    )
    if record.skipped or not record.converged:
        return data, record
    log = {**data.meta.get("log", {}), "velocities": MODEL, "output_error": record.to_dict()}
    meta = {**data.meta, "log": log}
    return dataclasses.replace(data, x=x, x_next=x_next, meta=meta), record


def _white_box_step(spec: SystemSpec, backend: str, nx: int, finer: int):
    """Return (nq, theta at the URDF's values, step on numpy batches) of ``spec``'s white box
    integrated with ``finer`` times its substeps.

    Raises:
        UsageError: a white box with a step per contact mode.
    """
    whitebox = dataclasses.replace(spec.whitebox, substeps=spec.whitebox.substeps * finer)
    robot, params, steps = spec_steps(dataclasses.replace(spec, whitebox=whitebox))
    if len(steps) != 1:
        raise UsageError(
            "--velocity model needs one white-box step for every contact mode (graybox's "
            f"white box); {spec.name}'s has {len(steps)} (the paper's per-mode steps)"
        )
    op = to_torch(steps[0], backend=backend)

    def step(x, u, theta):
        with torch.no_grad():
            rows = torch.as_tensor(theta, dtype=torch.float64).expand(len(x), -1)
            return op(torch.from_numpy(x), torch.from_numpy(u), rows).numpy()[:, :nx]

    return robot.nq, params.theta_nominal, step
