"""The fused NMOE that MPPI plans with computes the NMOE module's function."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from graybox.data import collect
from graybox.data import ops as D
from graybox.kinds import assemble
from graybox.nn import FusedNMOE, Normalizer
from graybox.spec import load_spec

HOPPER = Path(__file__).resolve().parents[1] / "models" / "hopper.toml"


@pytest.fixture(scope="module")
def hopper():
    """The Hopper spec, 64 uniform transitions, their normalizer and an assembly."""
    spec = load_spec(HOPPER)
    data = collect(spec, 64, seed=0)
    return spec, data, Normalizer.fit(*D.tensors(data)[:3]), assemble(spec, "c", 0)


@pytest.mark.parametrize("blocks", [(), ((1, 3),)])
def test_nmoe_planner_is_fused_and_equals_the_module(hopper, blocks):
    """An NMOE's planner() is a FusedNMOE whose (x, u) -> x_next equals the module's, for a
    4-mode NMOE with non-trivial weights; also with a unit-norm block in the state (as a
    floating base's quaternion), which the module projects at every level."""
    from graybox.nn.manifold import set_unit_blocks

    spec, data, normalizer, assembly = hopper
    model = assembly.build("nmoe", normalizer).eval()
    set_unit_blocks(model, blocks)
    gen = torch.Generator().manual_seed(1)
    with torch.no_grad():  # move every gate off its prior so that all terms matter
        for p in model.parameters():
            if p.ndim == 2:
                p.add_(0.3 * torch.randn(p.shape, generator=gen, dtype=p.dtype))
    x, u = torch.tensor(data.x), torch.tensor(data.u)
    with torch.no_grad():
        expected = model(x, u)
    planner = model.planner()
    assert isinstance(planner, FusedNMOE)
    torch.testing.assert_close(planner(x, u), expected, rtol=1e-12, atol=1e-12)


def test_planner_is_a_snapshot(hopper):
    """The fused planner keeps the weights it was built with: later updates do not leak in."""
    _, data, normalizer, assembly = hopper
    model = assembly.build("nmoe", normalizer).eval()
    x, u = torch.tensor(data.x[:8]), torch.tensor(data.u[:8])
    planner = model.planner()
    before = planner(x, u)
    with torch.no_grad():
        next(iter(model.white_boxes().values())).theta.add_(0.5)
    torch.testing.assert_close(planner(x, u), before, rtol=0, atol=0)
    assert not torch.allclose(model.planner()(x, u), before)


@pytest.mark.parametrize("kind", ["mbb", "mwb", "bb"])
def test_other_models_plan_with_the_module(hopper, kind):
    """Models that are not NMOEs plan with the module itself, in eval mode, without grad."""
    _, data, normalizer, assembly = hopper
    model = assembly.build(kind, normalizer).train()
    planner = model.planner()
    assert not isinstance(planner, FusedNMOE) and not model.training
    x, u = torch.tensor(data.x[:8]), torch.tensor(data.u[:8])
    out = planner(x, u)
    assert not out.requires_grad
    with torch.no_grad():
        torch.testing.assert_close(out, model(x, u), rtol=0, atol=0)
