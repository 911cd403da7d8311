"""Redraw every figure of a results folder from its CSVs (``paper_figures.ipynb`` calls this).

Layout: ``<results>/data_efficiency/results.csv`` (and ``data_efficiency_paper/``, the
paper's white box), ``<results>/gating/`` (the phase studies'
``gating_<system>_trajectories.csv`` and the effects study's ``gating_effects.csv``),
``<results>/mbrl/results.csv``; a missing CSV is skipped with a note.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from graybox.bench import figures, mbrl_figure
from graybox.bench.results import ResultsStore

# graybox's default white boxes, and the paper's configuration (``--whitebox paper``)
DATA_EFFICIENCY = ("data_efficiency", "data_efficiency_paper")


def regenerate(
    results_dir: Path, out_dir: Path | None = None, log: Callable[[str], None] = lambda s: None
) -> dict[str, Path | None]:
    """Redraw every figure from the CSVs under ``results_dir``; return {png name: path}.

    Args:
        out_dir: where the PNGs go (None: next to their CSVs).
        log: receives one line per figure (written or skipped).
    """
    results_dir = Path(results_dir)

    def target(folder: str, name: str) -> Path:
        base = Path(out_dir) if out_dir is not None else results_dir / folder
        return base / name

    done: dict[str, Path | None] = {}
    for folder in DATA_EFFICIENCY:
        done[f"{folder}.png"] = figures.data_efficiency(
            results_dir / folder / "results.csv", target(folder, f"{folder}.png")
        )
    gating = results_dir / "gating"
    for traj in sorted(gating.glob("gating_*_trajectories.csv")):
        system = traj.name[len("gating_") : -len("_trajectories.csv")]
        names = figures.phase_files(system)
        done[names["png"]] = figures.gating_phase(
            gating / names["phase"], traj, target("gating", names["png"]), system
        )
    effects = gating / figures.EFFECTS_CSV
    if effects.is_file():
        for system in sorted({r["system"] for r in ResultsStore(effects).rows}):
            png = f"gating_{system}.png"
            done[png] = figures.gating_effects(effects, target("gating", png), system)
    mbrl = results_dir / "mbrl" / "results.csv"
    done["mbrl.png"] = mbrl_figure.figure(mbrl, target("mbrl", "mbrl.png"))
    for name, path in done.items():
        log(f"{name}: {path}" if path else f"{name}: skipped (no rows under {results_dir})")
    return done
