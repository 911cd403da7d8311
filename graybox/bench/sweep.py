"""One cell of the paper's data-efficiency sweep: fit the model kinds on one training set.

A cell is (system, n_train, seed[, effects scale]); it fits every requested kind on the same
training set, so the kinds share data and the white-box compilation, and NMOE starts from the
cell's own MWB fit (see ``graybox.sysid.pipeline.warm_start_from_mwb``). The training set is
``collect(spec, n_train, seed=seed)``; every cell of a system is evaluated on the same test set
of ``TEST_SIZE`` samples drawn with ``TEST_SEED`` (the paper: 2^8..2^12 training samples,
a 2^12 test set, five runs).

This module does no file work: the runner (``graybox.bench.run``) reads and writes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from graybox.data import collect
from graybox.data.dataset import Dataset
from graybox.errors import UsageError
from graybox.spec import SystemSpec, load_spec
from graybox.sysid.kinds import check_kinds
from graybox.sysid.pipeline import default_fit_config, identify

SYSTEMS = ("reacher", "cart_elastic_wall", "hopper", "half_cheetah")
SIZES = (256, 512, 1024, 2048, 4096)
TEST_SIZE = 2**12
# Training sets use the seeds 0, 1, ...; the test set's seed is far from them.
TEST_SEED = 1_000_003
MODELS_DIR = Path(__file__).resolve().parents[2] / "models"


class UnknownSystem(UsageError):
    """A system name without a spec in ``models/``; lists the systems that exist."""

    def __init__(self, name: str, available: Iterable[str]):
        self.name, self.available = name, sorted(available)
        super().__init__(f"unknown system {name!r}; systems: {', '.join(self.available)}")


@dataclass(frozen=True)
class Cell:
    """One training set of the sweep and the model kinds to fit on it.

    Attributes:
        system: spec name (``models/<system>.toml``).
        n_train: training samples.
        seed: seeds the training data, the initial parameter error, the weights and the fit.
        kinds: model kinds, among nmoe, bb, mbb, mwb.
        epochs: cap on the epochs (None: graybox's default budget for ``n_train``).
        effects_scale: factor on the spec's joint damping and dry friction (1: as written).
    """

    system: str
    n_train: int
    seed: int
    kinds: tuple[str, ...]
    epochs: int | None = None
    effects_scale: float = 1.0


def spec_path(system: str, models_dir: Path = MODELS_DIR) -> Path:
    """Return ``models/<system>.toml``; an unknown name raises :class:`UnknownSystem`."""
    path = Path(models_dir) / f"{system}.toml"
    if not path.is_file():
        raise UnknownSystem(system, (p.stem for p in Path(models_dir).glob("*.toml")))
    return path


def load_system(system: str, effects_scale: float = 1.0) -> SystemSpec:
    """Return the spec of ``system`` with its joint damping and friction scaled."""
    return scaled_effects(load_spec(spec_path(system)), effects_scale)


def scaled_effects(spec: SystemSpec, factor: float) -> SystemSpec:
    """Return ``spec`` with its simulated joint damping and dry friction times ``factor``."""
    if factor == 1.0:
        return spec
    if factor < 0:
        raise UsageError(f"an effects scale must be >= 0, got {factor}")
    e = spec.effects
    effects = dataclasses.replace(
        e, damping={j: factor * v for j, v in e.damping.items()},
        frictionloss={j: factor * v for j, v in e.frictionloss.items()})
    return dataclasses.replace(spec, effects=effects)


def plan(systems: Sequence[str], sizes: Sequence[int], seeds: Sequence[int],
         kinds: Sequence[str], done: set[tuple], *, epochs: int | None = None,
         effects_scales: Sequence[float] = (1.0,)) -> list[Cell]:
    """Return the cells with runs still missing; each fits only its missing kinds.

    Args:
        done: keys (system, model, n_train, seed, effects_scale) of finished runs.
    """
    kinds = check_kinds(kinds)
    cells = []
    for system in systems:
        for scale in effects_scales:
            for n in sizes:
                for seed in seeds:
                    todo = tuple(k for k in kinds
                                 if (system, k, int(n), int(seed), float(scale)) not in done)
                    if todo:
                        cells.append(Cell(system, int(n), int(seed), todo, epochs, float(scale)))
    return cells


def fixed_test_set(spec: SystemSpec, n: int = TEST_SIZE, seed: int = TEST_SEED) -> Dataset:
    """Return the system's fixed test set (uniform samples)."""
    return collect(spec, n, seed=seed)


def fit_cell(cell: Cell, spec: SystemSpec, test: Dataset):
    """Fit ``cell``'s kinds on its training set; return the :class:`SysidResult`."""
    torch.set_num_threads(1)
    train = collect(spec, cell.n_train, seed=cell.seed)
    config = default_fit_config(cell.n_train, cell.seed)
    if cell.epochs is not None:
        config = dataclasses.replace(config, epochs=cell.epochs)
    return identify(spec, train, test, cell.kinds, seed=cell.seed, config=config,
                    progress=False, threads=1)


def run_cell(cell: Cell, spec: SystemSpec, test: Dataset) -> list[dict]:
    """Fit ``cell`` and return one results row per kind (see ``graybox.bench.results``)."""
    return rows_from_report(fit_cell(cell, spec, test).report, cell, spec)


def rows_from_report(report: dict, cell: Cell, spec: SystemSpec) -> list[dict]:
    """Return one results row per model of a sysid ``report``."""
    from graybox._version import __version__

    rows = []
    for kind, e in report["models"].items():
        share = e.get("white_box_share")
        params = e.get("parameters", {})
        rel = [p["relative_error_identified"] for p in params.values()
               if "relative_error_identified" in p]
        rel0 = [p["relative_error_initial"] for p in params.values()
                if "relative_error_initial" in p]
        rows.append({
            "system": cell.system, "model": kind, "n_train": cell.n_train, "seed": cell.seed,
            "effects_scale": cell.effects_scale, "n_test": report["n_test"],
            "test_rmse": float(e["test_rmse"]),
            "test_rmse_normalized": float(e["test_rmse_normalized"]),
            "fit_seconds": float(e["fit_seconds"]), "epochs": int(e["epochs"]),
            "stopped_reason": e["stopped_reason"], "n_params": int(e["n_params"]),
            "gate_accuracy": _float(e.get("gate_accuracy")),
            "white_box_share": float(np.mean(list(share.values()))) if share else None,
            "param_rel_error": float(np.median(rel)) if rel else None,
            "param_rel_error_initial": float(np.median(rel0)) if rel0 else None,
            "damping": max(spec.effects.damping.values(), default=0.0),
            "frictionloss": max(spec.effects.frictionloss.values(), default=0.0),
            "epoch_limit": cell.epochs, "graybox_version": __version__,
        })
    return rows


def _float(value) -> float | None:
    return None if value is None else float(value)
