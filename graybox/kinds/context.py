"""What a model kind's builder and warm start receive (see :mod:`graybox.kinds.registry`)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import torch

from graybox.fit import FitConfig, FitResult
from graybox.nn import Normalizer
from graybox.spec.schema import SystemSpec
from graybox.vocabulary import StopReason

if TYPE_CHECKING:
    from graybox.kinds.white_box import WhiteBox
    from graybox.nn.expert import Expert
    from graybox.robot import Robot


@dataclass(frozen=True)
class BuildContext:
    """Everything a kind's ``build`` needs.

    Attributes:
        spec: the system.
        normalizer: training-data statistics (builders copy it once per model).
        seed: weight-initialisation seed.
        options: the kind's options, defaults merged with the spec's ``[networks.<kind>]``.
        gate_hidden: the hidden width of every gate (0: a linear softmax gate).
        white: the spec's white box (None for kinds that do not use it).
        features: ``features(white-box expert or None) -> module or None``: the gates'
            features (the white box's contact forces, or the geometry) following that expert
            (None: the nominal robot), None for a spec without them.
        force_white: ``force_white()``: the white box whose steps also take a generalized
            force (compiled on first call; the force residual's), None for kinds without one.
        robot: the spec's robot (its URDF and the drives' known armature), for kinds that
            build their own steps (LS).
        backend: the white-box op backend, "c" or "torch".
    """

    spec: SystemSpec
    normalizer: Normalizer
    seed: int
    options: Mapping[str, Any]
    gate_hidden: int
    white: WhiteBox | None = None
    features: Callable[[torch.Tensor | None], Any] = lambda theta: None
    force_white: Callable[[], WhiteBox] | None = None
    robot: Robot | None = None
    backend: str = "c"

    @property
    def nx(self) -> int:
        return self.normalizer.nx

    @property
    def nu(self) -> int:
        return self.normalizer.nu


class FitInterrupted(Exception):  # noqa: N818 (a control-flow signal, not an error)
    """Ctrl-C stopped a fit that a warm start ran; the caller stops as after Ctrl-C."""


@dataclass
class WarmStart:
    """What a kind's ``warm_start`` (or closed-form ``train``) may use.

    Attributes:
        build: ``build(kind) -> Expert``: an untrained model of another kind, on the same
            spec, data statistics, white box and seed.
        train: the training tensors (x, u, x_next[, mode]).
        spec: the system.
        config: the fit settings.
        fitted: models already fitted in this run, by kind.
        fit_seconds: their fit times [s].
        fit_epochs: the epochs their fits ran.
        progress: whether fits show progress bars.
        seconds: the reused fits' time a warm start counts into the kind's fit time [s].
    """

    build: Callable[[str], Expert]
    train: tuple[torch.Tensor, ...]
    spec: SystemSpec
    config: FitConfig
    fitted: dict[str, Expert] = field(default_factory=dict)
    fit_seconds: dict[str, float] = field(default_factory=dict)
    fit_epochs: dict[str, int] = field(default_factory=dict)
    progress: bool = False
    seconds: float = 0.0

    def fit(self, model: Expert, desc: str = "fit") -> FitResult:
        """Fit ``model`` on the training tensors; raise FitInterrupted on Ctrl-C."""
        from graybox.fit import fit

        result = fit(model, self.train, self.config, progress=self.progress, desc=desc)
        if result.stopped_reason == StopReason.INTERRUPTED:
            raise FitInterrupted
        return result


def contact_top_gate(spec: SystemSpec, features, n_in: int):
    """Return ``top_gate(normalizer)``: the factorized ContactGate over the spec's modes when
    the gates' features are the white box's contact forces, else None (a plain Gate)."""
    from graybox.nn.contact_gate import ContactGate

    if not getattr(features, "per_frame_contact", False):
        return None
    modes = [[spec.contact_frames.index(f) for f in m.contacts] for m in spec.modes]
    return lambda normalizer: ContactGate(n_in, modes, features, normalizer)
