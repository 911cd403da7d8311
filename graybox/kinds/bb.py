"""BB, the paper's single black-box baseline: one MLP."""

from __future__ import annotations

from graybox.kinds.context import BuildContext
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.expert import Expert


def build(ctx: BuildContext) -> Expert:
    """Return an untrained MLP of the spec's BB sizes."""
    return builders.bb(
        ctx.nx, ctx.nu, ctx.normalizer, ctx.options["hidden"], seed=ctx.seed
    ).double()


KIND = register(
    ModelKind(
        name="bb",
        label="BB",
        uses_white_box=False,
        build=build,
        options={"hidden": (256, 256)},
        color="C0",
    )
)
