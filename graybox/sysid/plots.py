"""Figures of a sysid run (matplotlib, written to files; nothing is shown)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import torch

MAX_COORDINATES = 12  # subplots of heldout_trajectory.png


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def learning_curves(report, path: Path) -> None:
    """Plot each model's validation RMSE against the epoch (log scale); a dot marks the best
    epoch, whose weights the model keeps and the report evaluates."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind, e in report.models.items():
        (line,) = ax.plot(np.arange(1, len(e.val_rmse) + 1), e.val_rmse, label=kind)
        if 1 <= e.best_epoch <= len(e.val_rmse):
            ax.plot(
                e.best_epoch,
                e.val_rmse[e.best_epoch - 1],
                "o",
                color=line.get_color(),
                ms=6,
                mfc="none",
            )
    ax.set(
        xlabel="epoch (o: best, the one kept)",
        ylabel="validation RMSE (next state)",
        yscale="log",
        title=f"{report.system}, {report.n_train} training samples",
    )
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def parameter_trajectories(fits: dict, report, path: Path) -> bool:
    """Plot each white-box parameter against the epoch, one column per model; False if no
    model has any.

    A parameter with a known truth is drawn as value / true (top row, the dashed line is the
    truth); one without (a real robot's, or a tilt whose truth is 0) as value / nominal
    (bottom row), never on the truth's axis. Epoch 0 is where training began: after a warm
    start (NMOE begins at MWB's optimum) that is not the initial guess, which a hollow
    marker shows at epoch 0. The dotted line marks the best epoch, whose values are
    reported. Every parameter has its own colour and line style; the legend is outside.
    """
    plt = _pyplot()
    series = []
    for kind, fitted in fits.items():
        entry = report.models[kind].parameters
        if not entry or not fitted.theta_trajectory:
            continue
        traj = np.asarray(next(iter(fitted.theta_trajectory.values())))
        series.append((kind, entry, traj, fitted.best_epoch, report.models[kind].warm_start))
    if not series:
        return False
    rows = _parameter_rows(series)
    fig, axes = plt.subplots(
        len(rows), len(series), figsize=(7.5 * len(series), 3.6 * len(rows)), squeeze=False
    )
    for col, (kind, entry, traj, best, warm) in enumerate(series):
        styles = _styles(len(entry))
        for row, (ylabel, has_truth) in enumerate(rows):
            ax = axes[row][col]
            shown = 0
            for i, (name, r) in enumerate(entry.items()):
                if (r.true not in (None, 0)) != has_truth:
                    continue
                ref = r.true if has_truth else (r.nominal or 1.0)
                color, ls = styles[i]
                ax.plot(traj[:, i] / ref, color=color, ls=ls, lw=1.2, label=name)
                if warm:
                    ax.plot(0, r.initial / ref, "o", color=color, mfc="none", ms=5)
                shown += 1
            ax.axhline(1.0, color="k", lw=0.8, ls="--")
            ax.axvline(best, color="k", lw=0.8, ls=":", label=f"best epoch ({best})")
            start = f"0: after the warm start from {warm}; o: initial guess" if warm else "0: start"
            ax.set(xlabel=f"epoch ({start})", ylabel=ylabel, title=f"{kind}: {shown} parameters")
            ax.legend(
                fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1 + shown // 16
            )
    fig.tight_layout()
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return True


def _parameter_rows(series) -> list[tuple[str, bool]]:
    """The figure's rows: value / true for parameters with a truth, value / nominal for
    those without; only the rows some model needs."""
    truths = {r.true not in (None, 0) for _, entry, *_ in series for r in entry.values()}
    return [
        (label, has)
        for label, has in (("value / true", True), ("value / nominal (no truth)", False))
        if has in truths
    ]


def _styles(n: int) -> list[tuple[tuple, str]]:
    """``n`` distinct (colour, line style) pairs: tab20's colours, then a new style."""
    import matplotlib

    colors = matplotlib.colormaps["tab20"].colors
    dashes = ("-", "--", "-.", ":")
    return [(colors[i % 20], dashes[(i // 20) % len(dashes)]) for i in range(n)]


def gate_phase_plot(model, spec, path: Path, n: int = 120) -> None:
    """Plot h_1 (the first mode's responsibility) over the (q, v) phase plane at u = 0.

    For the cart this is the paper's gating figure (a): h_1 is the wall-contact mode.
    """
    plt = _pyplot()
    (joint,) = spec.sampling.q
    q_lo, q_hi = spec.sampling.q[joint]
    v_lo, v_hi = spec.sampling.v[joint]
    qq, vv = np.meshgrid(np.linspace(q_lo, q_hi, n), np.linspace(v_lo, v_hi, n))
    x = torch.tensor(np.stack([qq.ravel(), vv.ravel()], 1))
    u = torch.zeros(x.shape[0], len(spec.actuators), dtype=torch.float64)
    with torch.no_grad():
        h = model.responsibilities(x, u)[:, 0].reshape(n, n).numpy()
    fig, ax = plt.subplots(figsize=(5, 4))
    mesh = ax.pcolormesh(qq, vv, h, vmin=0, vmax=1, cmap="coolwarm", shading="auto")
    fig.colorbar(mesh, ax=ax, label=f"h_1 ({spec.modes[0].name})")
    ax.set(
        xlabel=f"{joint} position",
        ylabel=f"{joint} velocity",
        title=f"{spec.name}: top gate h at u = 0",
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def heldout_trajectory(
    models: dict, test, robot, dt: float, path: Path, *, title: str = ""
) -> bool:
    """Plot every model's open-loop rollout along the first held-out episode against the
    log; False (nothing written) when the test data are no trajectories (fewer than
    TRAJECTORY_SHARE of them linked, as for report.json's rollout_rmse).

    Each model starts at the episode's first logged state and is fed its own predictions
    and the logged inputs (``graybox.fit.rollout_metrics.model_episode_rollout``). One
    subplot per position coordinate (at most MAX_COORDINATES): each one-dof joint's, a
    floating base's x, y, z (not its quaternion); the log is black.

    Args:
        models: fitted models by kind.
        test: the test transitions (x, u, x_next) as tensors in log order, or None.
        robot: the :class:`graybox.robot.Robot` whose q the state begins with.
        dt: sample interval [s].
        path: the PNG file.
        title: the figure's title prefix (e.g. the system's name).
    """
    from graybox.data.chain import TRAJECTORY_SHARE, linked_share
    from graybox.fit.rollout_metrics import model_episode_rollout

    # as report.json's rollout_rmse: a random share of a log (few links) is no trajectory
    if test is None or not models or linked_share(test[0], test[2]) < TRAJECTORY_SHARE:
        return False
    rollouts = {kind: model_episode_rollout(m, *test[:3]) for kind, m in models.items()}
    if any(r is None for r in rollouts.values()):
        return False
    coords = position_coordinates(robot)[:MAX_COORDINATES]
    if not coords:
        return False
    logged = next(iter(rollouts.values()))[0]
    t = dt * np.arange(logged.shape[0])
    plt = _pyplot()
    ncols = min(3, len(coords))
    nrows = math.ceil(len(coords) / ncols)
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(4.2 * ncols, 2.8 * nrows), squeeze=False, sharex=True
    )
    for ax, (i, name) in zip(axes.flat, coords):
        ax.plot(t, logged[:, i], color="k", lw=1.6, label="log")
        for kind, (_, predicted) in rollouts.items():
            ax.plot(t, predicted[:, i], lw=1.1, label=kind)
        ax.set(ylabel=f"q: {name}")
    for ax in axes.flat[len(coords) :]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set(xlabel="time [s]")
    axes.flat[0].legend(fontsize=7)
    steps = logged.shape[0] - 1
    fig.suptitle(f"{title}: held-out episode, {steps} steps open loop from its first state")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def position_coordinates(robot) -> list[tuple[int, str]]:
    """Return (index in q, label) of each plotted position coordinate: every one-dof
    joint's, a floating base's x, y, z; quaternions and (cos, sin) pairs are left out."""
    model = robot.model
    out = []
    for joint, name in zip(model.joints[1:], model.names[1:]):
        if joint.nq == 7 and joint.nv == 6:  # free flyer: position, then the quaternion
            out += [(joint.idx_q + k, f"{name}:{c}") for k, c in enumerate("xyz")]
        elif joint.nq == joint.nv == 1:
            out.append((joint.idx_q, name))
    return out
