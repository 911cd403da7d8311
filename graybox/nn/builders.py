"""The model structures: the paper's NMOE and its BB, MBB and MWB baselines, and NMOE with
the force or actuator residual (graybox.nn.force, graybox.nn.actuator).

Every builder copies the given Normalizer once and shares the copy between all experts and
gates of the model it returns. Experts passed in (white-boxes) are used as they are, not
copied (torch module composition). Weights are initialised by torch's default initialisers
from ``seed`` when given (under ``torch.random.fork_rng``, leaving the global RNG untouched),
else from the global torch RNG.
"""

from __future__ import annotations

import contextlib
import copy
from collections.abc import Callable, Iterator, Sequence

import torch
from torch import nn

from graybox.errors import GrayboxError
from graybox.nn.actuator import HARMONICS, ActuatorNetwork, ActuatorResidual
from graybox.nn.force import ForceResidual, ForceWhiteBox, GeneralizedForce
from graybox.nn.gate import Gate
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture
from graybox.nn.mlp import MLPExpert
from graybox.nn.normalizer import Normalizer
from graybox.nn.white_box import WhiteBoxExpert


@contextlib.contextmanager
def seeded(seed: int | None) -> Iterator[None]:
    """Run the block with torch's CPU RNG seeded by ``seed`` (no-op for None), then restore it."""
    if seed is None:
        yield
        return
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        yield


def _check(white_boxes: Sequence[WhiteBoxExpert], nx: int, nu: int, normalizer: Normalizer):
    if not white_boxes:
        raise GrayboxError("need at least one white-box expert (one per contact mode)")
    for i, wb in enumerate(white_boxes):
        if (wb.nx, wb.nu) != (nx, nu):
            raise GrayboxError(
                f"white-box {i} has (nx, nu) = ({wb.nx}, {wb.nu}), expected ({nx}, {nu})"
            )
    if (normalizer.nx, normalizer.nu) != (nx, nu):
        raise GrayboxError(
            f"normalizer has (nx, nu) = ({normalizer.nx}, {normalizer.nu}), expected ({nx}, {nu})"
        )


def nmoe(
    white_boxes: Sequence[WhiteBoxExpert],
    nx: int,
    nu: int,
    normalizer: Normalizer,
    mlp_hidden: Sequence[int] = (32,),
    gate_hidden: int = 16,
    seed: int | None = None,
    white_box_prior: float | None = None,
    features: nn.Module | None = None,
    top_gate: Callable[[Normalizer], nn.Module] | None = None,
) -> CompetitiveMixture:
    """Return the NMOE: competitive over modes of cooperative(MLP, white-box) (paper sec. 3).

    Args:
        white_boxes: one white-box expert per contact mode, in mode order.
        nx, nu: state and input sizes.
        normalizer: training-data statistics (copied once, then shared).
        mlp_hidden: hidden widths of each black-box expert.
        gate_hidden: hidden width of every gate (g per mode and h).
        seed: initialisation seed.
        white_box_prior: if given, every g starts near [1 - p, p] (trust the physics first;
            see ``Gate(prior=...)``); None: the default initialisation (g ~ [0.5, 0.5]).
        features: what every gate (h and each g) sees beside [x; u] (``Gate(features=...)``).
        top_gate: ``top_gate(normalizer) -> gate`` instead of a Gate for h (e.g. the
            factorized ``ContactGate``).
    """
    _check(white_boxes, nx, nu, normalizer)
    norm = copy.deepcopy(normalizer)
    prior = None if white_box_prior is None else [1.0 - white_box_prior, white_box_prior]
    with seeded(seed):
        modes = [
            CooperativeMixture(
                [MLPExpert(nx, nu, mlp_hidden, normalizer=norm), wb],
                Gate(nx + nu, 2, gate_hidden, norm, prior=prior, features=features),
            )
            for wb in white_boxes
        ]
        top = (
            top_gate(norm)
            if top_gate is not None
            else Gate(nx + nu, len(modes), gate_hidden, norm, features=features)
        )
        return CompetitiveMixture(modes, top)


def actuator_nmoe(
    white_boxes: Sequence[WhiteBoxExpert],
    normalizer: Normalizer,
    q_index: Sequence[int],
    v_index: Sequence[int],
    hidden: Sequence[int] = (32, 32),
    gate_hidden: int = 16,
    seed: int | None = None,
    features: nn.Module | None = None,
    top_gate: Callable[[Normalizer], nn.Module] | None = None,
    harmonics: int = HARMONICS,
) -> ActuatorResidual:
    """Return NMOE with the actuator residual: the competitive mixture of the modes' white
    boxes (as :func:`mwb`), its inputs corrected by one :class:`ActuatorNetwork` shared by
    every mode (an actuator is the same in every contact mode), with ``harmonics`` position
    harmonics among its features."""
    nx, nu = normalizer.nx, normalizer.nu
    inner = mwb(white_boxes, nx, nu, normalizer, gate_hidden, seed, features, top_gate)
    with seeded(seed):
        net = ActuatorNetwork(
            q_index, v_index, copy.deepcopy(normalizer), hidden, harmonics=harmonics
        )
    return ActuatorResidual(inner, net)


def force_nmoe(
    white_boxes: Sequence[WhiteBoxExpert],
    normalizer: Normalizer,
    force_scale: torch.Tensor,
    hidden: Sequence[int] = (64, 64),
    gate_hidden: int = 16,
    seed: int | None = None,
    features: nn.Module | None = None,
    top_gate: Callable[[Normalizer], nn.Module] | None = None,
) -> ForceResidual:
    """Return NMOE with the force residual: the competitive mixture (as :func:`mwb`) of the
    modes' white boxes over u = [efforts; F], F one :class:`GeneralizedForce` shared by every
    mode (``white_boxes``: built with ``generalized_force=True``)."""
    nx, nu = normalizer.nx, normalizer.nu
    norm = copy.deepcopy(normalizer)
    with seeded(seed):
        force = GeneralizedForce(norm, force_scale, hidden)
    experts = [ForceWhiteBox(wb, force) for wb in white_boxes]
    inner = mwb(experts, nx, nu, normalizer, gate_hidden, seed, features, top_gate)
    return ForceResidual(inner, force)


def bb(
    nx: int, nu: int, normalizer: Normalizer, hidden: Sequence[int] = (32,), seed: int | None = None
) -> MLPExpert:
    """Return the BB baseline: a single MLP expert."""
    with seeded(seed):
        return MLPExpert(nx, nu, hidden, normalizer=copy.deepcopy(normalizer))


def mbb(
    n_modes: int,
    nx: int,
    nu: int,
    normalizer: Normalizer,
    hidden: Sequence[int] = (32,),
    gate_hidden: int = 16,
    seed: int | None = None,
    features: nn.Module | None = None,
    top_gate: Callable[[Normalizer], nn.Module] | None = None,
) -> CompetitiveMixture:
    """Return the MBB baseline: a competitive mixture of ``n_modes`` MLP experts (its gate
    sees ``features`` too, if given; ``top_gate`` replaces it, as for ``nmoe``)."""
    if n_modes < 1:
        raise GrayboxError(f"n_modes must be >= 1, got {n_modes}")
    norm = copy.deepcopy(normalizer)
    with seeded(seed):
        experts = [MLPExpert(nx, nu, hidden, normalizer=norm) for _ in range(n_modes)]
        gate = (
            top_gate(norm)
            if top_gate is not None
            else Gate(nx + nu, n_modes, gate_hidden, norm, features=features)
        )
        return CompetitiveMixture(experts, gate)


def mwb(
    white_boxes: Sequence[WhiteBoxExpert],
    nx: int,
    nu: int,
    normalizer: Normalizer,
    gate_hidden: int = 16,
    seed: int | None = None,
    features: nn.Module | None = None,
    top_gate: Callable[[Normalizer], nn.Module] | None = None,
) -> CompetitiveMixture:
    """Return the MWB baseline: a competitive mixture of the white-box experts (its gate
    sees ``features`` too, if given; ``top_gate`` replaces it, as for ``nmoe``)."""
    _check(white_boxes, nx, nu, normalizer)
    norm = copy.deepcopy(normalizer)
    with seeded(seed):
        gate = (
            top_gate(norm)
            if top_gate is not None
            else Gate(nx + nu, len(white_boxes), gate_hidden, norm, features=features)
        )
        return CompetitiveMixture(list(white_boxes), gate)
