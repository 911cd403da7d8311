"""All modes' white-box steps in one op: same values and gradients as the separate steps."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import torch

from graybox.kinds import assemble
from graybox.nn import Normalizer
from graybox.nn.step_bank import combined_step
from graybox.spec import load_spec, with_whitebox
from graybox.torchop import to_torch

REPO = Path(__file__).resolve().parents[1]


@cache
def hopper():
    """The Hopper's assembly at nominal theta, its white box and per-mode ops."""
    spec = with_whitebox(load_spec("models/hopper.toml"), "paper")  # one step per mode
    assembly = assemble(spec, "c", 0, initial_error=0.0)
    return assembly, assembly.white, assembly.white.ops


def _batch(seed: int, n: int = 5):
    gen = torch.Generator().manual_seed(seed)
    x = 0.3 * torch.randn(n, 12, generator=gen, dtype=torch.float64)
    x[:, 1] += 1.2
    return x, torch.randn(n, 3, generator=gen, dtype=torch.float64)


def _mwb(seed: int, n: int):
    """An MWB of the Hopper at nominal theta (its experts share one bank) and a batch."""
    assembly, _, ops = hopper()
    x, u = _batch(seed, n)
    norm = Normalizer.fit(x, u, x + 0.01)
    return ops, x, u, assembly.build("mwb", norm)


def test_combined_step_equals_each_mode():
    """The CSE'd all-modes function stacks exactly the per-mode next states."""
    _, white, ops = hopper()
    combined = to_torch(combined_step(white.steps), "c")
    x, u = _batch(0)
    theta = torch.tensor(white.params.theta_nominal)
    together = combined(x, u, theta).reshape(5, len(ops), 12)
    for i, op in enumerate(ops):  # FMA contraction (-march=native) rounds the orders apart
        torch.testing.assert_close(together[:, i], op(x, u, theta), rtol=1e-8, atol=1e-9)


def test_bank_in_a_model_matches_separate_ops_and_follows_theta():
    """Experts served by the bank return their own op's values, also after theta changes."""
    ops, x, u, model = _mwb(1, 64)
    experts = list(model.experts)
    assert all(e.bank is experts[0].bank for e in experts)
    for _ in range(2):
        for i, expert in enumerate(experts):
            torch.testing.assert_close(
                expert(x, u), ops[i](x, u, expert.theta.detach()), rtol=1e-8, atol=1e-9
            )
        with torch.no_grad():
            experts[0].theta.add_(0.1)  # in place: the cache must notice


def test_gradients_through_the_bank():
    """d(sum of outputs)/d theta through the shared, cached bank equals central differences."""
    _, x, u, model = _mwb(2, 3)
    param = model.experts[0].theta

    def out(t):
        with torch.no_grad():
            param.copy_(t)
        return model(x, u)

    t0 = param.detach().clone()
    y = model(x, u).sum()
    (grad,) = torch.autograd.grad(y, param)
    eps = 1e-4  # the heel+toe mode's damped solve is ill-conditioned: smaller steps are noise
    numeric = torch.zeros_like(t0)
    for k in range(t0.numel()):
        d = torch.zeros_like(t0)
        d[k] = eps
        numeric[k] = (out(t0 + d).sum() - out(t0 - d).sum()) / (2 * eps)
    with torch.no_grad():
        param.copy_(t0)
    torch.testing.assert_close(grad, numeric, rtol=1e-4, atol=1e-6)
    for e in model.experts:  # the separate per-mode ops give the same gradient
        e.bank = None
    (separate,) = torch.autograd.grad(model(x, u).sum(), param)
    torch.testing.assert_close(grad, separate, rtol=1e-8, atol=1e-10)  # CSE reorders ops


def test_per_mode_ops_are_not_compiled_when_the_merged_op_serves_the_modes():
    """A multi-mode model evaluates every mode through the merged op: the per-mode ops are
    lazy and stay unbuilt (a quadruped's 16 of them were most of a cold build)."""
    spec = with_whitebox(load_spec(REPO / "models" / "hopper.toml"), "paper")
    asm = assemble(spec, "c", 0)
    model = asm.build("mwb", Normalizer(12, 3))
    x, u = torch.zeros(4, 12, dtype=torch.float64), torch.zeros(4, 3, dtype=torch.float64)
    x[:, 1] = 1.3
    assert torch.isfinite(model(x, u)).all()
    assert len(asm.white.ops) == 4 and not any(op.built for op in asm.white.ops)


def test_the_bank_keeps_two_evaluations_and_never_serves_a_stale_one():
    """Two callers asking in turn with different theta objects (the contact features and the
    experts in an uncertainty Jacobian) cost two evaluations, not one per call; a modified
    or another tensor is evaluated afresh, and the values are each input's own."""
    from graybox.nn.step_bank import StepBank

    _, white, ops = hopper()
    combined = to_torch(combined_step(white.steps), "c")
    calls = []

    class Counting:
        signature = combined.signature

        def __call__(self, *args):
            calls.append(args)
            return combined(*args)

    bank = StepBank(Counting(), len(ops))
    x, u = _batch(3)
    fitted = torch.tensor(white.params.theta_nominal)
    per_row = fitted.expand(5, -1).clone()
    for _ in range(3):
        a, b = bank(x, u, fitted), bank(x, u, per_row)
    assert len(calls) == 2
    torch.testing.assert_close(a, b)  # the same theta, two objects
    per_row.add_(0.01)  # in place: noticed
    c = bank(x, u, per_row)
    assert len(calls) == 3 and not torch.allclose(c, b)
    bank(x.clone(), u, fitted)  # another tensor with the same values: evaluated
    assert len(calls) == 4
