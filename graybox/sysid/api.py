"""Model kinds as objects: ``graybox.NMOE.from_spec(spec, train, seed=0)`` and friends."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from graybox.data.dataset import Dataset
from graybox.nn import Expert, Normalizer, perturbed_theta
from graybox.spec import load_spec
from graybox.spec.schema import SystemSpec
from graybox.sysid import data as D
from graybox.sysid.kinds import WHITE_BOX_KINDS, build_model, white_box_ops
from graybox.sysid.whitebox import build_white_box


@dataclass(frozen=True)
class ModelKind:
    """One of the paper's model kinds ("nmoe", "bb", "mbb", "mwb")."""

    kind: str

    def from_spec(self, spec: SystemSpec | str | Path, train: Dataset, *, seed: int = 0,
                  backend: str = "c", initial_error: float | None = None) -> Expert:
        """Return an untrained model of this kind for ``spec``, normalized on ``train``.

        Args:
            spec: a SystemSpec or the path of its TOML.
            train: the training data (its statistics normalize inputs and outputs).
            seed: weight initialisation and the initial parameter draw.
            backend: white-box op backend ("c" CPU, "torch" any device).
            initial_error: relative error of the initial physical parameters (default: the
                spec's ``parameters.initial_error``; 0 starts at the URDF's values).
        """
        spec = spec if isinstance(spec, SystemSpec) else load_spec(spec)
        normalizer = Normalizer.fit(*D.tensors(train)[:3])
        if self.kind not in WHITE_BOX_KINDS:
            return build_model(self.kind, spec, normalizer, seed=seed)
        white = build_white_box(spec)
        error = spec.parameters.initial_error if initial_error is None else initial_error
        theta = perturbed_theta(white.params, error, torch.Generator().manual_seed(seed))
        return build_model(self.kind, spec, normalizer, ops=white_box_ops(white.steps, backend),
                           params=white.params, theta_init=theta, seed=seed)


NMOE, BB, MBB, MWB = ModelKind("nmoe"), ModelKind("bb"), ModelKind("mbb"), ModelKind("mwb")
