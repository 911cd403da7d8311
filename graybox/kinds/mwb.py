"""MWB, the paper's mixture of white boxes: a competitive mixture of the modes' white boxes."""

from __future__ import annotations

from graybox.kinds.context import BuildContext
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.expert import Expert


def build(ctx: BuildContext) -> Expert:
    """Return an untrained competitive mixture of the spec's white-box experts."""
    return builders.mwb(
        ctx.white.experts(), ctx.nx, ctx.nu, ctx.normalizer, ctx.gate_hidden, seed=ctx.seed
    ).double()


KIND = register(ModelKind(name="mwb", label="MWB", uses_white_box=True, build=build, color="C2"))
