"""MBB, the paper's mixture of black boxes: a competitive mixture of MLPs, one per mode."""

from __future__ import annotations

from graybox.kinds.context import BuildContext, contact_top_gate
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.expert import Expert


def build(ctx: BuildContext) -> Expert:
    """Return an untrained competitive mixture of one MLP per spec mode (its gate sees the
    nominal robot's contact geometry when the spec gives the gates features; with the white
    box's contact forces it is the factorized ContactGate, as NMOE's, unless the spec's
    ``[networks.mbb] gate = "learned"``: a plain gate on [x; u] and the features)."""
    features = ctx.features(None)
    return builders.mbb(
        len(ctx.spec.modes),
        ctx.nx,
        ctx.nu,
        ctx.normalizer,
        ctx.options["hidden"],
        ctx.gate_hidden,
        seed=ctx.seed,
        features=features,
        top_gate=(
            contact_top_gate(ctx.spec, features, ctx.nx + ctx.nu)
            if ctx.options["gate"] == "contact"
            else None
        ),
    ).double()


KIND = register(
    ModelKind(
        name="mbb",
        label="MBB",
        uses_white_box=False,
        build=build,
        options={"hidden": (128,), "gate": "contact"},
        choices={"gate": ("contact", "learned")},
        color="C1",
    )
)
