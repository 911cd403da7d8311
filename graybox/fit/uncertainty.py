"""Uncertainty of a fitted white box's physical parameters: the Gauss–Newton covariance.

At the fitted theta (p entries), the one-step residuals r_bi = x_next_bi - f_i(x_b, u_b; theta)
of B training rows (at most :data:`MAX_ROWS`, evenly spaced: the cost cap) and state
coordinates i = 1..nx are whitened by a per-coordinate noise scale estimated from them,

    sigma_i^2 = RSS_i / (B - p / nx),   RSS_i = sum_b r_bi^2

(Gauss–Newton's sigma^2 = RSS / (B nx - p), per coordinate block), so the whitened residuals
w = r / sigma have unit variance. With J_w = dw/dtheta (B nx x p; nx VJPs of the model's
output through a per-row copy of theta, as graybox.nn.pretrain's input Jacobian),

    cov(theta) = (J_w^T J_w)^+,

the pseudo-inverse taken on the column-scaled J_w (:mod:`graybox.fit.identifiability`) with
the near-null directions (s_k < RCOND s_max) dropped: the covariance of the identifiable
parameters with the undetermined combinations held where the fit left them. The delta method
maps it to physical values, cov(phys) = G cov(theta) G^T with G = dphysical/dtheta (diagonal:
exp(theta) for the log-parameterized kinds, 1 otherwise); ``std`` = sqrt(diag cov(phys)), and
``interval95`` = physical(theta -/+ 1.96 std_theta), exact through the monotone map (so
asymmetric, and positive, for the log kinds). A parameter the data do not determine gets no
std and no interval (None): its spread is not bounded by the data.

For a model with networks (NMOE), J runs through the whole model's output with the networks
held fixed: the white box's parameters given the networks (:attr:`scope` says so).

The residuals are those of a simulation or a log, not i.i.d. noise: q's error follows v's over
a step, and model mismatch is not noise, so these are local error bars. Along a trajectory
(rows linked by x_next[i] == x[i+1], as a log's are) a mismatch repeats for many periods, and
(J_w^T J_w)^+ would count each row as new information: there the covariance is the
Newey–West sandwich over the rows' trajectory pieces instead (:mod:`graybox.fit.correlated`;
results/so101 and docs/identifiability.md measure it against Gauss–Newton's on two logs).
A model mismatch also biases theta, which no covariance holds: on a log of a truth outside
the white box's class the intervals stay narrower than the errors.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import torch
from torch.func import functional_call

from graybox.data.chain import TRAJECTORY_SHARE, linked_share, piece_ids
from graybox.fit.correlated import sandwich
from graybox.fit.evaluate import model_device, model_dtype
from graybox.fit.identifiability import RCOND, Identifiability, identifiability, scaled_svd
from graybox.nn.contact_gate import ContactGate
from graybox.nn.expert import Expert
from graybox.nn.gate import Gate
from graybox.robot.parameters import LOG_KINDS, ParameterSet
from graybox.vocabulary import GAUSS_NEWTON_ROWS

MAX_ROWS = 1024  # training rows the Jacobian uses (evenly spaced): keeps it a few % of a fit
Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile
WHITE_BOX_ONLY = "white box parameters"
NETWORKS_FIXED = "white box parameters, networks held fixed"


@dataclass(frozen=True)
class ParameterUncertainty:
    """The uncertainty of one white box's physical parameters (see the module docstring).

    Attributes:
        names: parameter names, shape (p,).
        identified: physical values at the fit, shape (p,).
        std: standard deviations (NaN where not identifiable), shape (p,).
        interval95: [lo, hi] per parameter (NaN where not identifiable), shape (p, 2).
        covariance: of the physical values, shape (p, p).
        identifiability: rank, condition number, near-null combinations.
        noise_scale: sigma_i per state coordinate, shape (nx,).
        n_rows: training rows used.
        seconds: wall time [s].
        scope: what was varied ("white box parameters[, networks held fixed]").
        step_in_std: per parameter, |the Gauss–Newton step from the fit| / std (NaN where
            not identifiable), shape (p,): about 0 at the optimum the covariance assumes; a
            fit stopped short of it shows steps of several std.
        bandwidth: None for independent rows (Gauss–Newton's covariance); for trajectories, the
            Newey–West sandwich's bandwidth L (:mod:`graybox.fit.correlated`).
    """

    names: tuple[str, ...]
    identified: np.ndarray
    std: np.ndarray
    interval95: np.ndarray
    covariance: np.ndarray
    identifiability: Identifiability
    noise_scale: np.ndarray
    n_rows: int
    seconds: float
    scope: str
    step_in_std: np.ndarray
    bandwidth: float | None = None

    @property
    def estimator(self) -> str:
        """How the covariance was estimated, as the report prints it."""
        if self.bandwidth is None:
            return GAUSS_NEWTON_ROWS
        return f"Newey–West, bandwidth {self.bandwidth:.3g} rows (rows correlated in time)"

    @property
    def identifiable(self) -> np.ndarray:
        """Per parameter, whether the data determine it, shape (p,)."""
        return self.identifiability.identifiable

    @property
    def distance_to_optimum(self) -> float:
        """The largest step_in_std over the identifiable parameters (0 without any)."""
        steps = self.step_in_std[self.identifiable]
        return float(np.max(steps)) if steps.size else 0.0


def spaced_rows(n: int, cap: int = MAX_ROWS) -> np.ndarray:
    """Return at most ``cap`` row indices evenly spaced over ``n`` rows."""
    if n <= cap:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, cap).round().astype(int))


def trajectory_pieces(x: torch.Tensor, x_next: torch.Tensor, rows: np.ndarray):
    """Return the trajectory piece of each chosen row (len(rows),), or None where the data
    are not trajectories (fewer than TRAJECTORY_SHARE of them linked): rows share a piece
    when no break of the chain lies between them."""
    if linked_share(x, x_next) < TRAJECTORY_SHARE:
        return None
    return piece_ids(x, x_next).numpy()[rows]


def white_box_at(model: Expert, path: str) -> Expert:
    """Return the white-box expert at ``path`` of ``model.white_boxes()`` ("white_box": the
    model itself)."""
    return model if path == "white_box" else model.get_submodule(path)


def output_jacobian(
    model: Expert, path: str, x: torch.Tensor, u: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """Return the model's prediction (B, nx) and its Jacobian w.r.t. the white box's theta
    (B, nx, p), every other weight held fixed.

    Args:
        model: the fitted model.
        path: the white box's module path in ``model.white_boxes()`` ("white_box": the model).
        x, u: inputs, shapes (B, nx), (B, nu).
    """
    white = white_box_at(model, path)
    name = "theta" if path == "white_box" else f"{path}.theta"
    theta = white.theta.detach()
    rows = theta.expand(x.shape[0], -1).clone().requires_grad_(True)  # one copy per row
    was_training = model.training
    model.eval()
    try:
        with torch.enable_grad():
            pred = functional_call(model, {name: rows}, (x, u))
            grads = [
                torch.autograd.grad(pred[:, i].sum(), rows, retain_graph=i < pred.shape[1] - 1)[0]
                for i in range(pred.shape[1])
            ]
    finally:
        model.train(was_training)
    return pred.detach(), torch.stack(grads, dim=1)


def noise_scale(resid: np.ndarray, n_params: int) -> np.ndarray:
    """Return sigma_i (nx,) of residuals (B, nx) with ``n_params`` fitted (module docstring)."""
    b, nx = resid.shape
    dof = max(b - n_params / nx, 1.0)
    sigma = np.sqrt((resid**2).sum(axis=0) / dof)
    floor = np.finfo(float).eps * max(float(sigma.max(initial=0.0)), 1.0)
    return np.maximum(sigma, floor)  # a coordinate predicted exactly: no division by 0


def gauss_newton(
    jac: np.ndarray, resid: np.ndarray, names, rcond: float = RCOND, piece=None
) -> tuple[np.ndarray, Identifiability, np.ndarray, np.ndarray, float | None]:
    """Return (cov(theta) (p, p), identifiability, sigma (nx,), the Gauss–Newton step (p,),
    the Newey–West bandwidth or None) from the Jacobian of the model's output (B, nx, p) and the
    residuals (B, nx): the step cov(theta) J_w^T w is 0 at the optimum (over the kept
    directions). Given each row's trajectory piece (B,; rows in time order), cov is the
    Newey–West sandwich of :mod:`graybox.fit.correlated` instead of (J_w^T J_w)^+."""
    b, nx, p = jac.shape
    sigma = noise_scale(resid, p)
    white = (jac / sigma[None, :, None]).reshape(b * nx, p)
    svd = scaled_svd(white, rcond)
    keep = svd.kept & (svd.s > 0)
    v = svd.v[:, keep]
    cov_scaled = (v / svd.s[keep] ** 2) @ v.T
    gn = cov_scaled / np.outer(svd.scale, svd.scale)
    step = gn @ (white.T @ (resid / sigma).ravel())
    bandwidth = None
    if piece is not None:
        rows = white.reshape(b, nx, p) / svd.scale
        cov_scaled, bandwidth = sandwich(rows, resid / sigma, cov_scaled, np.asarray(piece), v)
    cov = cov_scaled / np.outer(svd.scale, svd.scale)
    return cov, identifiability(white, names, rcond, svd), sigma, step, bandwidth


def physical_gradient(params: ParameterSet | None, theta: np.ndarray) -> np.ndarray:
    """Return dphysical/dtheta (p,) (the map is elementwise; theta itself without a set)."""
    theta = np.asarray(theta, dtype=float)
    if params is None:
        return np.ones_like(theta)
    log = np.array([k in LOG_KINDS for k in params.kinds], dtype=bool)
    return np.where(log, np.exp(theta), 1.0)


def scope_of(model: Expert) -> str:
    """Return what the covariance varies: the white box alone (the model holds nothing else
    but gates), or the white box with networks held fixed."""
    own = set()
    for m in model.modules():
        if isinstance(m, (Gate, ContactGate)) or (isinstance(m, Expert) and m.is_white_box()):
            own.update(id(p) for p in m.parameters())
    networks = any(p.requires_grad and id(p) not in own for p in model.parameters())
    return NETWORKS_FIXED if networks else WHITE_BOX_ONLY


def parameter_uncertainty(
    model: Expert,
    path: str,
    x: torch.Tensor,
    u: torch.Tensor,
    x_next: torch.Tensor,
    max_rows: int = MAX_ROWS,
    rcond: float = RCOND,
    correlated: bool = True,
) -> ParameterUncertainty:
    """Return the uncertainty of the white box at ``path`` from training rows (x, u, x_next):
    on trajectories (and ``correlated``) the Newey–West sandwich, otherwise Gauss–Newton's."""
    t0 = time.perf_counter()
    white = white_box_at(model, path)
    rows = torch.as_tensor(spaced_rows(x.shape[0], max_rows))
    piece = trajectory_pieces(x, x_next, rows.numpy()) if correlated else None
    x, u, x_next = x[rows], u[rows], x_next[rows]
    dtype, device = model_dtype(model), model_device(model)
    pred, jac = output_jacobian(model, path, x.to(device, dtype), u.to(device, dtype))
    resid = (x_next.double().cpu() - pred.double().cpu()).numpy()
    names = tuple(getattr(white, "param_names", ()))
    jac = jac.double().cpu().numpy()
    cov_t, ident, sigma, step, bandwidth = gauss_newton(jac, resid, names, rcond, piece)
    theta = white.theta.detach().double().cpu().numpy()
    params = getattr(white, "params", None)
    grad = physical_gradient(params, theta)
    cov = cov_t * np.outer(grad, grad)
    std_t = np.sqrt(np.clip(np.diag(cov_t), 0.0, None))
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    to_physical = params.physical if params is not None else np.asarray
    with np.errstate(over="ignore"):  # exp of a huge log-spread: the interval is unbounded
        ends = np.stack([to_physical(theta - Z95 * std_t), to_physical(theta + Z95 * std_t)], 1)
    interval = np.minimum(np.sort(ends, axis=1), np.finfo(float).max)
    std[~ident.identifiable], interval[~ident.identifiable] = np.nan, np.nan
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.where(ident.identifiable, np.abs(step) / std_t, np.nan)
    return ParameterUncertainty(
        names=names,
        identified=np.asarray(to_physical(theta), dtype=float),
        std=std,
        interval95=interval,
        covariance=cov,
        identifiability=ident,
        noise_scale=sigma,
        n_rows=len(rows),
        seconds=time.perf_counter() - t0,
        scope=scope_of(model),
        step_in_std=steps,
        bandwidth=bandwidth,
    )
