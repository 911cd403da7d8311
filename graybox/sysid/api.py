"""Model kinds as objects: ``graybox.NMOE.from_spec(spec, train, seed=0)`` and friends.

Every registered kind (``graybox.kinds.names()``) has one, by its label in upper case
(``graybox.NMOE``, ``graybox.BB``, ...) or through :func:`kind`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from graybox import kinds as K
from graybox.data import ops as D
from graybox.data.dataset import Dataset
from graybox.nn import Expert, Normalizer
from graybox.spec import resolve_spec
from graybox.spec.schema import SystemSpec


@dataclass(frozen=True)
class KindAPI:
    """A registered model kind, for building models from a spec."""

    kind: str

    def from_spec(
        self,
        spec: SystemSpec | str | Path,
        train: Dataset,
        *,
        seed: int = 0,
        backend: str = "c",
        initial_error: float | None = None,
    ) -> Expert:
        """Return an untrained model of this kind for ``spec``, normalized on ``train``.

        Args:
            spec: a SystemSpec, the path of its TOML, or a bundled system's name.
            train: the training data (its statistics normalize inputs and outputs).
            seed: weight initialisation and the initial parameter draw.
            backend: white-box op backend ("c" CPU, "torch" any device).
            initial_error: relative error of the initial physical parameters (default: the
                spec's ``parameters.initial_error``; 0 starts at the URDF's values).
        """
        spec = resolve_spec(spec)
        K.check_kinds([self.kind], spec)
        normalizer = Normalizer.fit(*D.tensors(train)[:3])
        return K.assemble(spec, backend, seed, initial_error=initial_error).build(
            self.kind, normalizer
        )


def kind(name: str) -> KindAPI:
    """Return the API object of a registered kind (an unknown name lists the kinds)."""
    K.get(name)
    return KindAPI(name)


def by_label(label: str) -> KindAPI | None:
    """Return the kind whose label is ``label`` in upper case (``"NMOE"``), else None."""
    for name in K.names():
        if K.get(name).label.upper() == label:
            return KindAPI(name)
    return None
