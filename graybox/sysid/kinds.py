"""The four model kinds of the paper, built for a system spec: NMOE and the BB/MBB/MWB baselines.

Sizes come from the spec's ``[networks]`` table (the paper's appendix A.1). White-box experts of
one model share a single theta: the modes are the same robot, so they identify one set of
physical parameters. Models are float64 (the white-box ops compute in float64 anyway).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

from graybox.errors import GrayboxError
from graybox.nn import Expert, Normalizer, WhiteBoxExpert, builders
from graybox.nn.step_bank import StepBank, combined_step
from graybox.robot import ParameterSet
from graybox.spec.schema import SystemSpec
from graybox.torchop import to_torch

KINDS = ("nmoe", "bb", "mbb", "mwb")
WHITE_BOX_KINDS = ("nmoe", "mwb")
# NMOE's cooperative gates start trusting the white box (g_wb ~ 0.9): early in training the
# experts then differ by their physics, which is what lets h find the contact modes before
# the MLPs can absorb the difference. None gives the plain initialisation.
NMOE_WHITE_BOX_PRIOR: float | None = 0.9


def check_kinds(kinds: Sequence[str]) -> tuple[str, ...]:
    """Return the kinds as a tuple; an unknown kind raises an error listing the kinds."""
    unknown = [k for k in kinds if k not in KINDS]
    if unknown:
        raise GrayboxError(f"unknown model kind(s) {', '.join(unknown)}; kinds: {', '.join(KINDS)}")
    if not kinds:
        raise GrayboxError(f"no model kinds given; kinds: {', '.join(KINDS)}")
    return tuple(dict.fromkeys(kinds))


def white_box_ops(steps, backend: str) -> list:
    """Return one torch op per mode step (compiled once; shared by the models using them)."""
    return [to_torch(step, backend) for step in steps]


def build_model(kind: str, spec: SystemSpec, normalizer: Normalizer, *, ops: Sequence = (),
                params: ParameterSet | None = None, theta_init: torch.Tensor | None = None,
                seed: int = 0) -> Expert:
    """Return an untrained model of ``kind`` for ``spec``.

    Args:
        normalizer: training-data statistics.
        ops: the per-mode white-box torch ops (needed by nmoe and mwb).
        params: their ParameterSet.
        theta_init: initial theta of the white-box experts, shape (n_theta,).
        seed: weight-initialisation seed.
    """
    check_kinds([kind])
    nx, nu = normalizer.nx, normalizer.nu
    net = spec.networks
    if net.activation != "elu":
        raise GrayboxError(f"{spec.name}: networks.activation {net.activation!r} is not "
                           "supported; the paper's networks use 'elu'")
    if len(net.gate_hidden) > 1:
        raise GrayboxError(f"{spec.name}: networks.gate_hidden has {len(net.gate_hidden)} "
                           "layers; gates have one hidden layer (the paper's FC(16, softmax))")
    gate = net.gate_hidden[0] if net.gate_hidden else 0
    if kind in WHITE_BOX_KINDS:
        if not ops or theta_init is None:
            raise GrayboxError(f"{kind} needs the white-box ops and an initial theta")
        experts = [WhiteBoxExpert(op, theta_init, params=params) for op in ops]
        for wb in experts[1:]:
            wb.theta = experts[0].theta  # one robot, one set of physical parameters
        if len(ops) > 1 and all(getattr(op, "fn", None) is not None for op in ops):
            bank = StepBank(_combined_op(tuple(ops)), len(ops))
            for i, wb in enumerate(experts):
                wb.share(bank, i)
        if kind == "nmoe":
            model = builders.nmoe(experts, nx, nu, normalizer, net.nmoe_hidden, gate, seed=seed,
                                  white_box_prior=NMOE_WHITE_BOX_PRIOR)
        else:
            model = builders.mwb(experts, nx, nu, normalizer, gate, seed=seed)
    elif kind == "bb":
        model = builders.bb(nx, nu, normalizer, net.bb_hidden, seed=seed)
    else:
        model = builders.mbb(len(spec.modes), nx, nu, normalizer, net.mbb_hidden, gate, seed=seed)
    return model.double()


_COMBINED: dict[tuple[int, ...], object] = {}


def _combined_op(ops: tuple) -> object:
    """Return the torch op of all modes' steps in one function (built once per set of ops)."""
    key = tuple(id(op) for op in ops)
    if key not in _COMBINED:
        backend = ops[0].backend
        _COMBINED[key] = (ops, to_torch(combined_step([op.fn for op in ops]), backend))
    return _COMBINED[key][1]


def n_trainable(model: Expert) -> int:
    """Return the number of trainable scalars (shared tensors counted once)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
