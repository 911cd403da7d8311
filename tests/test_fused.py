"""The fused NMOE that MPPI plans with computes the NMOE module's function."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from graybox.control.fused import FusedNMOE
from graybox.data import collect
from graybox.errors import GrayboxError
from graybox.nn import Normalizer, perturbed_theta
from graybox.spec import load_spec
from graybox.sysid import data as D
from graybox.sysid.kinds import build_model, white_box_ops
from graybox.sysid.whitebox import build_white_box

HOPPER = Path(__file__).resolve().parents[1] / "models" / "hopper.toml"


@pytest.fixture(scope="module")
def hopper():
    """The Hopper spec, 64 uniform transitions and their normalizer."""
    spec = load_spec(HOPPER)
    data = collect(spec, 64, seed=0)
    return spec, data, Normalizer.fit(*D.tensors(data)[:3])


def test_fused_nmoe_equals_the_module(hopper):
    """FusedNMOE(model)(x, u) equals model(x, u) for a 4-mode NMOE with non-trivial weights."""
    spec, data, normalizer = hopper
    white = build_white_box(spec)
    theta = perturbed_theta(white.params, 0.5, torch.Generator().manual_seed(0))
    model = build_model("nmoe", spec, normalizer, ops=white_box_ops(white.steps, "c"),
                        params=white.params, theta_init=theta, seed=0).eval()
    gen = torch.Generator().manual_seed(1)
    with torch.no_grad():  # move every gate off its prior so that all terms matter
        for p in model.parameters():
            if p.ndim == 2:
                p.add_(0.3 * torch.randn(p.shape, generator=gen, dtype=p.dtype))
    x, u = torch.tensor(data.x), torch.tensor(data.u)
    with torch.no_grad():
        expected = model(x, u)
    torch.testing.assert_close(FusedNMOE(model)(x, u), expected, rtol=1e-12, atol=1e-12)


def test_fused_nmoe_rejects_other_models(hopper):
    """A model that is not an NMOE (here MBB, a mixture of MLPs) cannot be fused."""
    spec, _, normalizer = hopper
    with pytest.raises(GrayboxError, match="not an NMOE"):
        FusedNMOE(build_model("mbb", spec, normalizer, seed=0))
