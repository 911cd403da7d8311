"""Losses: the competitive loss by hand, its M = 1 case, gate supervision, and each model's
own objective (its ``loss`` method)."""

from __future__ import annotations

import torch

from graybox.nn import (
    CompetitiveMixture,
    Expert,
    Gate,
    competitive_loss,
    gate_label_loss,
    mse_loss,
)


class Constant(Expert):
    """An expert that always predicts the same next state."""

    def __init__(self, value):
        super().__init__()
        self.nx, self.nu = 2, 1
        self.value = torch.tensor(value, dtype=torch.float64)

    def forward(self, x, u):
        return self.value.expand(x.shape[0], 2)


class FixedGate(Gate):
    """A gate returning given responsibilities regardless of the input."""

    def __init__(self, h):
        super().__init__(3, len(h[0]))
        self.h = torch.tensor(h, dtype=torch.float64)

    def forward(self, x, u):
        return self.h


def tiny():
    x = torch.zeros(2, 2, dtype=torch.float64)
    u = torch.zeros(2, 1, dtype=torch.float64)
    y = torch.tensor([[1.0, 2.0], [0.0, 4.0]], dtype=torch.float64)
    model = CompetitiveMixture(
        [Constant([1.0, 0.0]), Constant([0.0, 2.0])], FixedGate([[0.25, 0.75], [0.5, 0.5]])
    )
    return model, x, u, y


def test_competitive_loss_matches_hand_computation():
    """(1/M) mean_b sum_i h_i ||(y - o_i) / s||^2 on a 2-sample, 2-expert example."""
    model, x, u, y = tiny()
    scale = torch.tensor([1.0, 2.0], dtype=torch.float64)
    # sample 1: errors o1 -> (0, 2/2) = 1, o2 -> (1, 0) = 1: 0.25*1 + 0.75*1 = 1
    # sample 2: o1 -> (-1, 4/2) = 1 + 4 = 5, o2 -> (0, 2/2) = 1: 0.5*5 + 0.5*1 = 3
    expected = (1.0 + 3.0) / 2 / 2
    assert torch.isclose(competitive_loss(model, x, u, y, scale), torch.tensor(expected).double())
    # the prediction is the mixture, but the loss is not the mixture's error
    assert not torch.isclose(mse_loss(model, x, u, y, scale), torch.tensor(expected).double())
    assert torch.isclose(model.loss(x, u, y, scale=scale), torch.tensor(expected).double())


def test_competitive_loss_with_one_expert_is_mse():
    """With M = 1 (h = 1) the competitive loss equals the MSE of that expert."""
    expert = Constant([1.0, 0.0])
    model = CompetitiveMixture([expert], Gate(3, 1).double())
    _, x, u, y = tiny()
    assert torch.isclose(competitive_loss(model, x, u, y), mse_loss(expert, x, u, y))
    assert torch.isclose(expert.loss(x, u, y), torch.tensor((0 + 4 + 1 + 16) / 2).double())


def test_gate_label_loss_ignores_unlabelled_samples():
    """Cross-entropy of h against labels uses only mode >= 0; zero when none is labelled."""
    h = torch.tensor([[0.8, 0.2], [0.1, 0.9], [0.5, 0.5]], dtype=torch.float64)
    mode = torch.tensor([0, -1, 1])
    expected = -(torch.log(torch.tensor(0.8)) + torch.log(torch.tensor(0.5))) / 2
    assert torch.isclose(gate_label_loss(h, mode).float(), expected)
    assert gate_label_loss(h, torch.full((3,), -1)) == 0


def test_label_weight_adds_supervision_only_when_on():
    """loss() adds label_weight * cross-entropy(h, mode); label_weight 0 leaves it unchanged."""
    model, x, u, y = tiny()
    mode = torch.tensor([1, 0])
    base = model.loss(x, u, y, mode=mode)
    ce = gate_label_loss(model.responsibilities(x, u), mode)
    assert torch.isclose(model.loss(x, u, y, mode=mode, label_weight=0.5), base + 0.5 * ce)
