"""Experts and mixtures: the mixture-as-expert interface, gate simplex, the paper's structures."""

from __future__ import annotations

import pytest
import torch

from graybox.errors import GrayboxError
from graybox.nn import (
    CompetitiveMixture,
    CooperativeMixture,
    Expert,
    Gate,
    MLPExpert,
    Normalizer,
    bb,
    competitive_loss,
    mbb,
    nmoe,
)

NX, NU = 4, 2


class LinearExpert(Expert):
    """A fixed linear map x_next = x + A x + B u (a stand-in white-box for structure tests)."""

    def __init__(self, a: float):
        super().__init__()
        self.nx, self.nu = NX, NU
        self.a = a

    def forward(self, x, u):
        return x + self.a * x + self.a * u.sum(-1, keepdim=True)


def batch(n=7, seed=0):
    g = torch.Generator().manual_seed(seed)
    x = torch.randn(n, NX, generator=g, dtype=torch.float64)
    u = torch.randn(n, NU, generator=g, dtype=torch.float64)
    return x, u, x + 0.1 * torch.randn(n, NX, generator=g, dtype=torch.float64)


def normalizer():
    x, u, xn = batch(50, seed=1)
    return Normalizer.fit(x, u, xn).double()


def test_mixture_nests_as_expert():
    """A mixture of mixtures runs with the Expert interface and keeps (B, nx) shapes."""
    torch.manual_seed(0)
    norm = normalizer()
    inner = CooperativeMixture(
        [MLPExpert(NX, NU, normalizer=norm), LinearExpert(0.1)], Gate(NX + NU, 2, normalizer=norm)
    )
    outer = CompetitiveMixture(
        [inner, LinearExpert(-0.2), MLPExpert(NX, NU, (8, 8))],
        Gate(NX + NU, 3, hidden=0, normalizer=norm),
    ).double()
    x, u, _ = batch()
    assert isinstance(outer, Expert)
    assert outer(x, u).shape == (7, NX)
    outputs, h = outer.mix(x, u)
    assert outputs.shape == (7, 3, NX) and h.shape == (7, 3)
    assert torch.allclose(h.sum(-1), torch.ones(7, dtype=h.dtype))
    assert torch.allclose(inner.responsibilities(x, u).sum(-1), torch.ones(7, dtype=h.dtype))
    # h is the softmax of the gate's own scores, and the output mixes the experts with it
    torch.testing.assert_close(h, torch.softmax(outer.gate.logits(x, u), dim=-1))
    torch.testing.assert_close(outer(x, u), (h.unsqueeze(-1) * outputs).sum(1))


def test_cooperative_output_is_gate_weighted_sum():
    """CooperativeMixture(x) == sum_j g_j(x) f_j(x) (paper eq. 1)."""
    torch.manual_seed(1)
    norm = normalizer()
    experts = [MLPExpert(NX, NU, normalizer=norm), LinearExpert(0.3)]
    coop = CooperativeMixture(experts, Gate(NX + NU, 2, normalizer=norm)).double()
    x, u, _ = batch()
    g = coop.gate(x, u)
    expected = g[:, :1] * experts[0](x, u) + g[:, 1:] * experts[1](x, u)
    assert torch.allclose(coop(x, u), expected)


def test_single_mode_gate_is_exactly_one():
    """With one expert the competitive gate h is exactly 1 and the mixture is the expert."""
    norm = normalizer()
    model = nmoe([_white_box_stand_in()], NX, NU, norm, seed=0).double()
    x, u, _ = batch()
    assert torch.equal(model.responsibilities(x, u), torch.ones(7, 1, dtype=torch.float64))
    assert torch.allclose(model(x, u), model.experts[0](x, u))


def _white_box_stand_in():
    # the builders only require (nx, nu); the engine-backed WhiteBoxExpert is tested elsewhere
    return LinearExpert(0.05)


def test_builders_match_the_papers_structures():
    """nmoe = competitive of cooperative(MLP, white-box); mbb = competitive of MLPs; bb = MLP."""
    norm = normalizer()
    model = nmoe([LinearExpert(0.1), LinearExpert(0.2)], NX, NU, norm, seed=0)
    assert isinstance(model, CompetitiveMixture) and len(model.experts) == 2
    for mode, wb in zip(model.experts, (0.1, 0.2), strict=True):
        assert isinstance(mode, CooperativeMixture)
        assert isinstance(mode.experts[0], MLPExpert) and mode.experts[1].a == wb
        assert [type(m) for m in mode.gate.net] == [torch.nn.Linear, torch.nn.ELU, torch.nn.Linear]
        assert mode.gate.net[0].out_features == 16 and mode.experts[0].mlp[0].out_features == 32
    baseline = mbb(3, NX, NU, norm, hidden=(8,), seed=0)
    assert [type(e) for e in baseline.experts] == [MLPExpert] * 3
    assert isinstance(bb(NX, NU, norm, hidden=(8, 8)), MLPExpert)
    # one Normalizer, copied from the caller's and shared by every part
    norms = {id(m) for m in model.modules() if isinstance(m, Normalizer)}
    assert len(norms) == 1 and id(norm) not in norms


def test_builder_seed_fixes_initialisation_without_touching_global_rng():
    """Same seed -> same weights; the global torch RNG is left as it was."""
    norm = normalizer()
    state = torch.random.get_rng_state()
    a, b = mbb(2, NX, NU, norm, seed=3), mbb(2, NX, NU, norm, seed=3)
    assert torch.equal(torch.random.get_rng_state(), state)
    for pa, pb in zip(a.parameters(), b.parameters(), strict=True):
        assert torch.equal(pa, pb)


def test_nmoe_with_black_box_only_gates_equals_mbb():
    """NMOE with every g forced to [1, 0] is the MBB of its MLPs and h (same output and loss)."""
    norm = normalizer()
    model = nmoe([LinearExpert(0.1), LinearExpert(-0.1)], NX, NU, norm, seed=0).double()
    with torch.no_grad():
        for mode in model.experts:
            last = mode.gate.net[-1]
            last.weight.zero_()
            last.bias.copy_(torch.tensor([200.0, -200.0]))
    mlps = [mode.experts[0] for mode in model.experts]
    baseline = CompetitiveMixture(mlps, model.gate)
    x, u, xn = batch()
    assert torch.allclose(model(x, u), baseline(x, u), atol=1e-12)
    assert torch.allclose(competitive_loss(model, x, u, xn), competitive_loss(baseline, x, u, xn))


def test_mixture_rejects_mismatched_parts():
    """Experts of different sizes, or a gate of the wrong width, raise GrayboxError."""
    with pytest.raises(GrayboxError, match="disagree"):
        CooperativeMixture([MLPExpert(NX, NU), MLPExpert(NX, NU + 1)], Gate(NX + NU, 2))
    with pytest.raises(GrayboxError, match="gate has 3"):
        CooperativeMixture([MLPExpert(NX, NU), MLPExpert(NX, NU)], Gate(NX + NU, 3))
