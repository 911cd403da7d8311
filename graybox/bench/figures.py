"""The paper's supervised figures, drawn from the benchmark CSVs alone (matplotlib, to files).

Every function reads whatever its CSV holds (a partial sweep draws the runs present) and
returns the PNG path, or None when the CSV is missing or has no usable rows. File names under a
results folder: :func:`phase_files` and :data:`EFFECTS_CSV` (gating), ``results.csv`` and
``data_efficiency.png`` (the sweep).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from graybox.bench.results import ResultsStore
from graybox.bench.style import model_order, model_style, pyplot, save, system_order

EFFECTS_CSV = "gating_effects.csv"  # the "effects" gating study's rows, every system


def phase_files(system: str) -> dict[str, str]:
    """Return the file names of a system's "phase" gating study."""
    return {
        "phase": f"gating_{system}_phase.csv",
        "trajectories": f"gating_{system}_trajectories.csv",
        "report": f"gating_{system}_report.json",
        "png": f"gating_{system}.png",
    }


def _finite(v) -> bool:
    return v is not None and math.isfinite(v)


def read_table(path: Path) -> dict[str, np.ndarray] | None:
    """Return a numeric CSV (header row, then numbers) as columns; None if missing or empty."""
    path = Path(path)
    if not path.is_file():
        return None
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        return None
    return {
        k: np.array([float(r[k]) if r[k] not in ("", None) else np.nan for r in rows])
        for k in rows[0]
    }


def write_table(path: Path, columns: dict[str, np.ndarray]) -> None:
    """Write equal-length columns as a CSV with a header row (floats to 6 digits)."""
    names = list(columns)

    def cells(values):
        values = np.asarray(values)
        if values.dtype.kind == "f":
            return [f"{v:.6g}" for v in values]
        return [str(v) for v in values.tolist()]

    with Path(path).open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(names)
        w.writerows(zip(*(cells(columns[n]) for n in names)))


def current_rows(rows: list[dict], hashes: dict[str, str] | None = None) -> list[dict]:
    """Return the rows of each system's current spec: the hash in ``hashes``, else the hash
    of the system's last row (rows of an edited spec are stale)."""
    latest = dict(hashes or {})
    for r in rows:
        if hashes is None or r["system"] not in hashes:
            latest[r["system"]] = r.get("spec_hash")
    return [r for r in rows if r.get("spec_hash") == latest.get(r["system"])]


def data_efficiency(
    results_csv: Path, png: Path, hashes: dict[str, str] | None = None
) -> Path | None:
    """Plot median and interquartile range over seeds of test RMSE against training size.

    One log-log panel per system, one line per model (the paper's validation-error figure),
    from each system's current rows (:func:`current_rows`); None without the CSV.
    """
    results_csv = Path(results_csv)
    if not results_csv.is_file():
        return None
    return data_efficiency_rows(ResultsStore(results_csv).rows, png, hashes)


def data_efficiency_rows(
    rows: list[dict], png: Path, hashes: dict[str, str] | None = None
) -> Path | None:
    """:func:`data_efficiency` of result rows already read (e.g. several sweeps' joined);
    None without a finite row."""
    rows = [r for r in current_rows(rows, hashes) if _finite(r["test_rmse"])]
    if not rows:
        return None
    systems = system_order({r["system"] for r in rows})
    plt = pyplot()
    cols = min(len(systems), 3)
    rows_n = -(-len(systems) // cols)
    fig, grid = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.6 * rows_n), squeeze=False)
    axes = grid.ravel()
    for ax in axes[len(systems) :]:
        ax.set_visible(False)
    for ax, system in zip(axes, systems):
        mine = [r for r in rows if r["system"] == system]
        for model in model_order({r["model"] for r in mine}):
            label, color = model_style(model)
            sizes = sorted({r["n_train"] for r in mine if r["model"] == model})
            q = np.array(
                [
                    np.percentile(
                        [r["test_rmse"] for r in mine if r["model"] == model and r["n_train"] == n],
                        [25, 50, 75],
                    )
                    for n in sizes
                ]
            )
            ax.plot(sizes, q[:, 1], "o-", color=color, label=label, ms=4)
            ax.fill_between(sizes, q[:, 0], q[:, 2], color=color, alpha=0.2, lw=0)
        ax.set(xscale="log", yscale="log", title=system, xlabel="training samples")
        ax.set_xscale("log", base=2)
        ax.grid(True, which="both", alpha=0.3)
    for row in grid:
        row[0].set_ylabel("test RMSE (next state)")
    legend_of_every_model(axes[: len(systems)])
    seeds = len({r["seed"] for r in rows})
    fig.suptitle(f"median and interquartile range over {seeds} seed(s)", fontsize=9)
    fig.tight_layout()
    return save(fig, plt, png)


def legend_of_every_model(axes) -> None:
    """Put one legend on the last panel listing every model drawn on any panel (a model that
    only some systems have, such as LS, is still named)."""
    handles: dict[str, object] = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, handle)
    axes[-1].legend(list(handles.values()), list(handles), fontsize=8)


def gating_phase(
    phase_csv: Path, trajectories_csv: Path, png: Path, system: str = ""
) -> Path | None:
    """Plot h_1 over the phase plane with the zero-input trajectories on it, and h(t).

    Left: background h_1(x, xdot, u = 0), trajectory states coloured by h_1 (the paper's
    figure a). Right: h_1 and h_2 along each trajectory.
    """
    phase, traj = read_table(phase_csv), read_table(trajectories_csv)
    if traj is None:
        return None
    plt = pyplot()
    fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    style = dict(vmin=0.0, vmax=1.0, cmap="coolwarm")
    if phase is not None:
        n = int(round(np.sqrt(len(phase["x"]))))
        if n * n == len(phase["x"]):
            ax.pcolormesh(
                phase["x"].reshape(n, n),
                phase["xdot"].reshape(n, n),
                phase["h1"].reshape(n, n),
                shading="auto",
                alpha=0.6,
                **style,
            )
    ids = np.unique(traj["trajectory"])
    for k in ids:
        sel = traj["trajectory"] == k
        ax.plot(traj["x"][sel], traj["xdot"][sel], color="k", lw=0.5, alpha=0.6)
        points = ax.scatter(
            traj["x"][sel],
            traj["xdot"][sel],
            c=traj["h1"][sel],
            s=9,
            edgecolors="k",
            linewidths=0.2,
            **style,
        )
        ax_t.plot(traj["step"][sel], traj["h1"][sel], label=f"h_1, trajectory {int(k) + 1}")
        ax_t.plot(
            traj["step"][sel],
            traj["h2"][sel],
            ls="--",
            color=ax_t.lines[-1].get_color(),
            label=f"h_2, trajectory {int(k) + 1}",
        )
    fig.colorbar(points, ax=ax, label="h_1 (first mode: contact)")
    ax.axvline(0.0, color="k", lw=0.8, ls=":")
    ax.set(xlabel="q", ylabel="qdot", title=f"{system}: top gate h on zero-input trajectories")
    ax_t.set(
        xlabel="step",
        ylabel="responsibility",
        ylim=(-0.05, 1.05),
        title="h_1 (contact) and h_2 (free) along the trajectories",
    )
    ax_t.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, plt, png)


def gating_effects(results_csv: Path, png: Path, system: str) -> Path | None:
    """Plot NMOE's mean white-box responsibility E[g_wb] against the joint damping/friction
    of one system.

    One bar per level (median over seeds), the seeds as dots (the paper's figure b).
    """
    results_csv = Path(results_csv)
    if not results_csv.is_file():
        return None
    rows = [
        r
        for r in current_rows(ResultsStore(results_csv).rows)
        if r["system"] == system and r["model"] == "nmoe" and _finite(r["white_box_share"])
    ]
    if not rows:
        return None
    levels = sorted({r["effects_scale"] for r in rows})
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for i, level in enumerate(levels):
        mine = [r for r in rows if r["effects_scale"] == level]
        shares = [r["white_box_share"] for r in mine]
        ax.bar(i, np.median(shares), color="C2", alpha=0.6)
        ax.plot(np.full(len(shares), i), shares, "k.", ms=5)
    labels = []
    for level in levels:
        r = next(r for r in rows if r["effects_scale"] == level)
        labels.append(f"x{level:g}\nb={r['damping']:.2g}\nmu={r['frictionloss']:.2g}")
    ax.set_xticks(range(len(levels)), labels, fontsize=8)
    ax.set(
        ylim=(0, 1),
        ylabel="E[g_wb] (white-box responsibility)",
        title=f"{rows[0]['system']}: NMOE's trust in the white box",
    )
    fig.tight_layout()
    return save(fig, plt, png)
