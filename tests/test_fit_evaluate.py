"""Evaluation metrics on hand-made models: RMSE, per-mode RMSE, gate accuracy up to permutation."""

from __future__ import annotations

import math

import pytest
import torch

from graybox.fit import evaluate
from graybox.nn import CompetitiveMixture, Expert, Gate


class Shift(Expert):
    """x_next = x + c (a fixed expert)."""

    def __init__(self, c):
        super().__init__()
        self.nx, self.nu = 2, 1
        self.c = c
        self.dummy = torch.nn.Parameter(torch.zeros((), dtype=torch.float64))

    def forward(self, x, u):
        return x + self.c + 0 * self.dummy


def sign_gate(flip: bool) -> Gate:
    """Linear gate choosing expert 1 when x_0 > 0 (expert 0 if flip)."""
    gate = Gate(3, 2, hidden=0).double()
    with torch.no_grad():
        w = torch.tensor([[-50.0, 0, 0], [50.0, 0, 0]], dtype=torch.float64)
        gate.net[0].weight.copy_(-w if flip else w)
        gate.net[0].bias.zero_()
    return gate


def data():
    x = torch.tensor([[1.0, 0.0], [2.0, 1.0], [-1.0, 0.0], [-3.0, 2.0]], dtype=torch.float64)
    u = torch.zeros(4, 1, dtype=torch.float64)
    mode = torch.tensor([0, 0, 1, 1])  # mode 0: x_0 > 0
    return x, u, mode


def test_rmse_and_per_mode_rmse_match_hand_values():
    """rmse = sqrt(mean over samples and dims of squared error), per mode over its samples."""
    x, u, mode = data()
    model = Shift(0.0)
    x_next = x.clone()
    x_next[0] += torch.tensor([3.0, 4.0], dtype=torch.float64)  # mode 0 only
    report = evaluate(model, x, u, x_next, mode=mode)
    assert report.rmse == pytest.approx(math.sqrt(25 / 8))
    assert report.rmse_per_mode == {0: pytest.approx(math.sqrt(25 / 4)), 1: 0.0}
    assert report.count_per_mode == {0: 2, 1: 2}
    assert report.parameters == {} and report.gate is None


def test_black_box_gate_accuracy_is_reported_up_to_permutation():
    """An MBB whose experts swap the modes has accuracy 0 but permuted accuracy 1."""
    x, u, mode = data()
    model = CompetitiveMixture([Shift(0.0), Shift(1.0)], sign_gate(flip=False))
    report = evaluate(model, x, u, x + 1.0, mode=mode)
    assert report.gate.accuracy == 0.0
    assert report.gate.accuracy_permuted == 1.0
    assert report.gate.assignment == {0: 1, 1: 0}
    tied = evaluate(
        CompetitiveMixture([Shift(0.0), Shift(1.0)], sign_gate(flip=True)), x, u, x + 1.0, mode=mode
    )
    assert tied.gate.accuracy == 1.0
