"""MBB, the paper's mixture of black boxes: a competitive mixture of MLPs, one per mode."""

from __future__ import annotations

from graybox.kinds.context import BuildContext
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.expert import Expert


def build(ctx: BuildContext) -> Expert:
    """Return an untrained competitive mixture of one MLP per spec mode."""
    return builders.mbb(
        len(ctx.spec.modes),
        ctx.nx,
        ctx.nu,
        ctx.normalizer,
        ctx.options["hidden"],
        ctx.gate_hidden,
        seed=ctx.seed,
    ).double()


KIND = register(
    ModelKind(
        name="mbb",
        label="MBB",
        uses_white_box=False,
        build=build,
        options={"hidden": (128,)},
        color="C1",
    )
)
