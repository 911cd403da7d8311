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
refines it. ``ridge`` keeps e* finite where J is rank-deficient (e.g. a joint at rest in a
dead zone, or a floating base's force without contact).
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import nn

RIDGE = 1.0  # relative to the e-scale prior (measured: 1e-2 left the Hopper worse than MWB)
STEPS = 2000  # regression steps (full batch, Adam)
LR = 3e-3
HOLDOUT = 5  # every 5th training row checks the regression (early stopping)
CHECK = 50  # steps between checks


def input_targets(
    step: Callable[[torch.Tensor], torch.Tensor],
    n_inputs: int,
    x_next: torch.Tensor,
    dx_std: torch.Tensor,
    e_scale: torch.Tensor,
    ridge: float = RIDGE,
) -> torch.Tensor:
    """Return e* (B, k) for ``step(e) -> x_next_pred`` (B, nx) (see the module docstring).

    Args:
        step: the white box as a function of the extra inputs e (B, k), at fixed (x, u).
        n_inputs: k.
        x_next: the logged next states (B, nx).
        dx_std: the error scale per state dimension (nx,).
        e_scale: the prior scale of each input (k,).
    """
    b, nx = x_next.shape
    e = torch.zeros(b, n_inputs, dtype=x_next.dtype, requires_grad=True)
    with torch.enable_grad():
        pred = step(e)
        rows = []
        for i in range(nx):
            (g,) = torch.autograd.grad(pred[:, i].sum(), e, retain_graph=i < nx - 1)
            rows.append(g)
    jac = torch.stack(rows, dim=1).detach() / dx_std[:, None].to(x_next.dtype)  # (B, nx, k)
    jac = jac * e_scale.to(x_next.dtype)  # in units of e_scale
    resid = ((x_next - pred.detach()) / dx_std.to(x_next.dtype)).unsqueeze(-1)  # (B, nx, 1)
    gram = jac.transpose(1, 2) @ jac + ridge * torch.eye(n_inputs, dtype=x_next.dtype)
    solved = torch.linalg.solve(gram, jac.transpose(1, 2) @ resid).squeeze(-1)
    return solved * e_scale.to(x_next.dtype)


def regress(
    predict: Callable[[], torch.Tensor],
    target: torch.Tensor,
    scale: torch.Tensor,
    params: list[nn.Parameter],
    steps: int = STEPS,
) -> float:
    """Fit ``predict()`` (B, k) to ``target`` in units of ``scale`` by full-batch Adam, with
    every HOLDOUT-th row held out: the parameters of the step with the lowest held-out error
    (checked every CHECK steps) are kept, so noisy targets are not memorised. Return that
    held-out mean squared error."""
    opt = torch.optim.Adam(params, lr=LR)
    scale = scale.to(target.dtype)
    held = torch.zeros(target.shape[0], dtype=torch.bool)
    held[::HOLDOUT] = True
    best, kept = float("inf"), [p.detach().clone() for p in params]
    for step in range(steps + 1):
        opt.zero_grad()
        err = ((predict() - target) / scale).pow(2)
        if step % CHECK == 0:
            value = float(err[held].mean().detach())
            if value < best:
                best, kept = value, [p.detach().clone() for p in params]
        if step == steps:
            break
        err[~held].mean().backward()
        opt.step()
    with torch.no_grad():
        for p, v in zip(params, kept, strict=True):
            p.copy_(v)
    return best
