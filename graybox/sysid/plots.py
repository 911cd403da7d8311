"""Figures of a sysid run (matplotlib, written to files; nothing is shown)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch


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
    """Plot identified/true of each white-box parameter against the epoch (a dotted line at
    the best epoch, whose values are reported); False if there are none."""
    plt = _pyplot()
    series = []
    for kind, fitted in fits.items():
        entry = report.models[kind].parameters
        if not entry or not fitted.theta_trajectory:
            continue
        traj = next(iter(fitted.theta_trajectory.values()))
        series.append((kind, list(entry), np.asarray(traj), entry, fitted.best_epoch))
    if not series:
        return False
    fig, axes = plt.subplots(1, len(series), figsize=(6 * len(series), 4), squeeze=False)
    for ax, (kind, names, traj, entry, best) in zip(axes[0], series):
        for i, name in enumerate(names):
            true = entry[name].true
            ref = true if true not in (None, 0) else entry[name].nominal or 1.0
            ax.plot(traj[:, i] / ref, label=name)
        ax.axhline(1.0, color="k", lw=0.8, ls="--")
        ax.axvline(best, color="k", lw=0.8, ls=":", label=f"best epoch ({best})")
        ax.set(xlabel="epoch", ylabel="value / true", title=f"{kind}: parameters")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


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
