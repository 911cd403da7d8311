"""MWB, the paper's mixture of white boxes: a competitive mixture of the modes' white boxes."""

from __future__ import annotations

from graybox.kinds.context import BuildContext, contact_top_gate
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.expert import Expert


def build(ctx: BuildContext) -> Expert:
    """Return an untrained competitive mixture of the spec's white-box experts."""
    experts = ctx.white.experts(len(ctx.spec.modes))
    features = ctx.features(experts[0])
    return builders.mwb(
        experts,
        ctx.nx,
        ctx.nu,
        ctx.normalizer,
        ctx.gate_hidden,
        seed=ctx.seed,
        features=features,
        top_gate=contact_top_gate(ctx.spec, features, ctx.nx + ctx.nu),
    ).double()


KIND = register(ModelKind(name="mwb", label="MWB", uses_white_box=True, build=build, color="C2"))
