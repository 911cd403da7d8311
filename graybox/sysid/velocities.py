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


def refit_velocities(
    spec: SystemSpec, data: Dataset, backend: str = "c", max_seconds: float | None = None
) -> tuple[Dataset, OutputErrorRecord]:
    """Return ``data`` with its velocities from ``spec``'s white box fitted to its positions
    (windows of consecutive transitions; the module above), and the fit's record; the log's
    meta says ``velocities: "model"`` and holds the record as ``output_error``. With
    ``max_seconds``, a fit estimated to take longer is skipped, and a fit that did not converge
    is not used: ``data`` comes back as it was (``record.skipped``, ``record.converged``).

    Raises:
        UsageError: a white box with a step per contact mode (the paper's): the fit needs one
            step for every mode.
    """
    robot, params, steps = spec_steps(spec)
    if len(steps) != 1:
        raise UsageError(
            "--velocity model needs one white-box step for every contact mode (graybox's "
            f"white box); {spec.name}'s has {len(steps)} (the paper's per-mode steps)"
        )
    op, nx = to_torch(steps[0], backend=backend), data.x.shape[1]

    def step(x, u, theta):
        with torch.no_grad():
            rows = torch.as_tensor(theta, dtype=torch.float64).expand(len(x), -1)
            return op(torch.from_numpy(x), torch.from_numpy(u), rows).numpy()[:, :nx]

    u = np.asarray(data.u, dtype=float)
    x, x_next, _, record = fit_velocities(
        step, data.x, u, data.x_next, robot.nq, params.theta_nominal, max_seconds=max_seconds
    )
    if record.skipped or not record.converged:
        return data, record
    log = {**data.meta.get("log", {}), "velocities": MODEL, "output_error": record.to_dict()}
    meta = {**data.meta, "log": log}
    return dataclasses.replace(data, x=x, x_next=x_next, meta=meta), record
