"""Start a residual network where the data say it should be: regression on the inputs that
would have closed the white box's error.

Trained only through the white box, a force or actuator network learns slowly: every step
costs a white-box evaluation and its VJP, and the signal it gets is the small share of the
next-state error that the physics did not explain. graybox first asks, per training sample,
which extra input e (the actuator torque du, or the generalized force F) would have made the
white box predict the logged next state, to first order:

    x_next - f(x, u, 0)  ~  J e,   J = df/de at e = 0   (nx x k, k inputs)
    e* = argmin || (x_next - f - J e) / dx_std ||^2 + ridge || e / e_scale ||^2

(one small batched solve; J from nx VJPs), then fits the network to e* by plain regression,
which needs no white-box call at all. End-to-end training (the fit that follows) then only
refines it. ``ridge`` keeps e* finite where J is weak or rank-deficient (a joint at rest in a
dead zone, a floating base's force without contact), but it also shrinks e* where J is weak
and the data hold a real effect. No single value served (measured, 256 samples: 1e-2 left the
Hopper's actuator network worse than MWB, 1.35 against 0.78 after pretraining, because its
contact errors turn into noisy torques; 1.0 shrank the UR5's wrist torques until nothing was
learnt). :func:`fit_inputs` therefore tries each of :data:`RIDGES` and keeps the network
whose white-box prediction is best on every HOLDOUT-th training row, which no regression saw.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Sequence

import torch
from torch import nn

RIDGES = (1e-2, 1e-1, 1.0)  # relative to the e-scale prior; the best on held-out rows is kept
STEPS = 2000  # regression steps (Adam; full batch up to BATCH samples and ROWS rows)
BATCH = 512  # samples per regression step of stacked_regress: more are drawn at random
ROWS = 2048  # and network rows (samples x the joints one network is shared over)
LR = 3e-3
HOLDOUT = 5  # every 5th training row is held out: it chooses the ridge

Step = Callable[[torch.Tensor], torch.Tensor]
RegressAll = Callable[[Sequence[torch.Tensor]], list[list[torch.Tensor]]]


def input_jacobian(
    step: Step, n_inputs: int, x_next: torch.Tensor, dx_std: torch.Tensor, e_scale: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """Return (J in units of dx_std per e_scale (B, nx, k), the error at e = 0 in dx_std
    units (B, nx, 1)) for ``step(e) -> x_next_pred`` (B, nx)."""
    b, nx = x_next.shape
    e = torch.zeros(b, n_inputs, dtype=x_next.dtype, requires_grad=True)
    with torch.enable_grad():
        pred = step(e)
        rows = []
        for i in range(nx):
            (g,) = torch.autograd.grad(pred[:, i].sum(), e, retain_graph=i < nx - 1)
            rows.append(g)
    dx_std = dx_std.to(x_next.dtype)
    jac = torch.stack(rows, dim=1).detach() / dx_std[:, None] * e_scale.to(x_next.dtype)
    return jac, ((x_next - pred.detach()) / dx_std).unsqueeze(-1)


def solve_inputs(jac: torch.Tensor, resid: torch.Tensor, e_scale, ridge: float) -> torch.Tensor:
    """Return e* (B, k) of the ridge problem in the module docstring."""
    k = jac.shape[-1]
    gram = jac.transpose(1, 2) @ jac + ridge * torch.eye(k, dtype=jac.dtype)
    solved = torch.linalg.solve(gram, jac.transpose(1, 2) @ resid).squeeze(-1)
    return solved * e_scale.to(jac.dtype)


def held_rows(n: int) -> torch.Tensor:
    """Return the mask of every HOLDOUT-th row (N,)."""
    held = torch.zeros(n, dtype=torch.bool)
    held[::HOLDOUT] = True
    return held


def fit_inputs(
    step: Step,
    predict: Callable[[], torch.Tensor],
    params: Sequence[nn.Parameter],
    x_next: torch.Tensor,
    dx_std: torch.Tensor,
    e_scale: torch.Tensor,
    ridges: Sequence[float] = RIDGES,
    regress_all: RegressAll | None = None,
) -> float:
    """Fit the network ``predict() -> e`` (B, k) to e* at each ridge (from the same start)
    and keep the one whose white-box prediction ``step(predict())`` is best on the held-out
    rows; return that held-out state error [dx_std units, mean square]. The start itself
    (for graybox's networks e = 0: the white box) competes too, so pretraining never makes
    the held-out rows worse. ``regress_all(targets) -> one list of values of params per
    target`` fits every ridge's network at once (:func:`stacked_regress`); by default they
    are fitted one after the other by :func:`regress`.
    """
    jac, resid = input_jacobian(step, e_scale.numel(), x_next, dx_std, e_scale)
    held = held_rows(x_next.shape[0])
    targets = [solve_inputs(jac, resid, e_scale, ridge) for ridge in ridges]

    def held_error() -> float:
        with torch.no_grad():
            err = (x_next - step(predict())) / dx_std.to(x_next.dtype)
        return float(err[held].pow(2).mean())

    def load(values) -> None:
        with torch.no_grad():
            for p, v in zip(params, values, strict=True):
                p.copy_(v)

    start = [p.detach().clone() for p in params]
    if regress_all is not None:
        candidates = regress_all(targets)
    else:
        candidates = []
        for target in targets:
            load(start)
            regress(predict, target, e_scale, list(params))
            candidates.append([p.detach().clone() for p in params])
    load(start)
    best_score, best = held_error(), start
    for values in candidates:
        load(values)
        score = held_error()
        if score < best_score:
            best_score, best = score, values
    load(best)
    return best_score


def pretrain_perceptron(
    mlp: nn.Sequential,
    features: torch.Tensor,
    out_scale: torch.Tensor,
    step: Step,
    x_next: torch.Tensor,
    dx_std: torch.Tensor,
) -> float:
    """:func:`fit_inputs` for a network e = ``mlp(features) * out_scale`` on fixed inputs
    (features (B, n_in), or (B, k, n_in) for one network shared over k inputs; everything
    after the sample axis flattened to e's k entries; ``out_scale`` is also e's scale in the
    ridge problem): the regressions run on a float32 copy of the perceptron (1.6x faster per
    Adam step at these sizes), every ridge at once (:func:`stacked_regress`), and the chosen
    weights go back into ``mlp``. Return the held-out state error."""
    features = features.detach().float()
    mlp32, out32 = copy.deepcopy(mlp).float(), out_scale.float()
    dtype = x_next.dtype
    e_scale = out_scale.to(dtype)

    def predict() -> torch.Tensor:
        return (mlp32(features).reshape(features.shape[0], -1) * out32).to(dtype)

    def regress_all(targets):  # every ridge's copy in one batched regression
        return stacked_regress(mlp32, features, out32, targets, e_scale)

    params = list(mlp32.parameters())
    score = fit_inputs(step, predict, params, x_next, dx_std, e_scale, regress_all=regress_all)
    with torch.no_grad():
        for mine, fitted in zip(mlp.parameters(), params, strict=True):
            mine.copy_(fitted)
    return score


def regress(
    predict: Callable[[], torch.Tensor],
    target: torch.Tensor,
    scale: torch.Tensor,
    params: list[nn.Parameter],
    steps: int = STEPS,
) -> float:
    """Fit ``predict()`` (B, k) to ``target`` in units of ``scale`` by full-batch Adam on all
    but every HOLDOUT-th row (those judge the ridge in :func:`fit_inputs`); return the
    held-out rows' mean squared error at the end. (Early stopping on the targets' held-out
    error was measured and dropped: on the UR5 it stopped at 0.039 after pretraining against
    0.031 without it.)"""
    opt = torch.optim.Adam(params, lr=LR)
    scale = scale.to(target.dtype)
    held = held_rows(target.shape[0])
    for _ in range(steps):
        opt.zero_grad()
        ((predict() - target) / scale)[~held].pow(2).mean().backward()
        opt.step()
    with torch.no_grad():
        return float(((predict() - target) / scale)[held].pow(2).mean())


def stacked_regress(
    mlp: nn.Sequential,
    features: torch.Tensor,
    out_scale: torch.Tensor,
    targets: Sequence[torch.Tensor],
    scale: torch.Tensor,
    steps: int = STEPS,
    batch: int = BATCH,
    max_rows: int = ROWS,
) -> list[list[torch.Tensor]]:
    """Fit one copy of the perceptron ``mlp`` (Linear layers and elementwise activations)
    per target at once, each from ``mlp``'s weights, as :func:`regress` would fit them one by
    one: copy r predicts ``copy_r(features) * out_scale``, everything after the sample axis
    flattened to the k outputs (features (B, n_in) for one output vector per sample, or
    (B, k, n_in) for one network shared over k joints; fixed), trained on all but every
    HOLDOUT-th row of ``targets[r]`` in units of ``scale``. The copies' weights are stacked
    and their layers run as one batched matmul, so R ridges cost about one regression's
    kernel launches (Adam is elementwise: each copy takes the steps it would take alone).
    Each step takes at most ``batch`` training samples and ``max_rows`` network rows (a sample
    of a network shared over k joints is k rows), drawn at random when there are more (a
    seeded generator: the result is reproducible), so the cost stops growing with the data
    (measured, hopper_actuators at 2048 samples: the regression took 14 of the refinement's
    46 s full-batch). The rows bound the step's cost: at 512 samples x 7 joints a step took
    2.9 x as long as at 292 x 7 (float32 tanh and its backward are half of it, and 3584
    rows of 32 hidden units leave the cache). Return each copy's values in
    ``mlp.parameters()`` order; ``mlp`` itself is left unchanged."""
    r = len(targets)
    linears = [m for m in mlp if isinstance(m, nn.Linear)]
    dtype = features.dtype
    weights = [nn.Parameter(m.weight.detach().to(dtype).expand(r, -1, -1).clone()) for m in linears]
    biases = [nn.Parameter(m.bias.detach().to(dtype).expand(r, -1).clone()) for m in linears]
    train = ~held_rows(features.shape[0])  # only these rows enter the loss: select them once
    inputs = features[train]  # (B_train, ..., n_in)
    target = torch.stack([t.to(dtype)[train] for t in targets], dim=1)  # (B_train, R, k)
    scale, out_scale = scale.to(dtype), out_scale.to(dtype)

    def predict(rows: torch.Tensor | None) -> torch.Tensor:  # (R, b, k) on inputs[rows]
        picked = inputs if rows is None else inputs[rows]
        h, k = picked.reshape(1, -1, picked.shape[-1]).expand(r, -1, -1), 0
        for m in mlp:
            if isinstance(m, nn.Linear):
                h = torch.baddbmm(biases[k].unsqueeze(1), h, weights[k].transpose(1, 2))
                k += 1
            else:
                h = m(h)
        return h.reshape(r, picked.shape[0], -1) * out_scale  # (R, b, k)

    n, per_sample = inputs.shape[0], math.prod(inputs.shape[1:-1])  # rows per sample
    batch = max(1, min(batch, max_rows // per_sample))  # samples per step
    draw = torch.Generator().manual_seed(0)
    whole = target.transpose(0, 1)  # (R, B_train, k): the full batch, taken as it is
    opt = torch.optim.Adam([*weights, *biases], lr=LR)
    for _ in range(steps):
        rows = None if n <= batch else torch.randperm(n, generator=draw)[:batch]
        opt.zero_grad()
        err = (predict(rows) - (whole if rows is None else target[rows].transpose(0, 1))) / scale
        err.pow(2).mean(dim=(1, 2)).sum().backward()
        opt.step()
    return [
        [
            t
            for pair in zip(weights, biases, strict=True)
            for t in (pair[0][i].detach(), pair[1][i].detach())
        ]
        for i in range(r)
    ]
