"""Redraw every figure of a results folder from its CSVs (``paper_figures.ipynb`` calls this).

Layout: ``<results>/data_efficiency/results.csv`` (and ``data_efficiency_paper/``, the
paper's white box), ``<results>/gating/`` (the phase studies'
``gating_<system>_trajectories.csv`` and the effects study's ``gating_effects.csv``; and
``gating_paper/``), ``<results>/mbrl/results.csv`` (and ``mbrl_paper_kt/``, the paper's K and
T, and ``mbrl_solo12/``); a missing CSV is skipped with a note. Written to one ``out_dir``,
the figures of the folders after the first of each group are prefixed with the folder's name.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from graybox.bench import figures, mbrl_figure
from graybox.bench.results import ResultsStore

# graybox's default white boxes, and the paper's configuration (``--whitebox paper``)
DATA_EFFICIENCY = ("data_efficiency", "data_efficiency_paper")
GATING = ("gating", "gating_paper")
MBRL = ("mbrl", "mbrl_paper_kt", "mbrl_solo12")  # the study; the paper's K, T; solo12's


def regenerate(
    results_dir: Path, out_dir: Path | None = None, log: Callable[[str], None] = lambda s: None
) -> dict[str, Path | None]:
    """Redraw every figure from the CSVs under ``results_dir``; return {"folder/png": path}.

    Args:
        out_dir: where the PNGs go (None: next to their CSVs).
        log: receives one line per figure (written or skipped).
    """
    results_dir = Path(results_dir)

    def target(folder: str, name: str) -> Path:
        if out_dir is None:
            return results_dir / folder / name
        primary = folder in (DATA_EFFICIENCY[0], GATING[0], MBRL[0]) or name.startswith(folder)
        return Path(out_dir) / (name if primary else f"{folder}-{name}")

    done: dict[str, Path | None] = {}
    for folder in DATA_EFFICIENCY:
        done[f"{folder}/{folder}.png"] = figures.data_efficiency(
            results_dir / folder / "results.csv", target(folder, f"{folder}.png")
        )
    for folder in GATING:
        figs = _gating(results_dir / folder, lambda name, f=folder: target(f, name))
        done.update({f"{folder}/{name}": path for name, path in figs.items()})
    for folder in MBRL:
        csv = results_dir / folder / "results.csv"
        if folder == MBRL[0] or csv.is_file():
            done[f"{folder}/mbrl.png"] = mbrl_figure.figure(csv, target(folder, "mbrl.png"))
    for name, path in done.items():
        log(f"{name}: {path}" if path else f"{name}: skipped (no rows under {results_dir})")
    return done


def _gating(gating: Path, target: Callable[[str], Path]) -> dict[str, Path | None]:
    done: dict[str, Path | None] = {}
    for traj in sorted(gating.glob("gating_*_trajectories.csv")):
        system = traj.name[len("gating_") : -len("_trajectories.csv")]
        names = figures.phase_files(system)
        png = target(names["png"])
        done[names["png"]] = figures.gating_phase(gating / names["phase"], traj, png, system)
    effects = gating / figures.EFFECTS_CSV
    if effects.is_file():
        for system in sorted({r["system"] for r in ResultsStore(effects).rows}):
            name = f"gating_{system}.png"
            done[name] = figures.gating_effects(effects, target(name), system)
    return done
