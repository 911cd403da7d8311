"""One cell of the paper's data-efficiency sweep: fit the model kinds on one training set.

A cell is (system, n_train, seed[, effects scale]); it fits every requested kind on the same
training set, so the kinds share data and the white-box compilation, and a kind's warm start
reuses the cell's own fits (NMOE starts from the cell's MWB). The training set is
``collect(spec, n_train, seed=seed)``; every cell of a system is evaluated on the same test set
of ``TEST_SIZE`` samples drawn with ``TEST_SEED`` (the paper: 2^8..2^12 training samples,
a 2^12 test set, five runs). The systems are the bundled specs (:mod:`graybox.spec.catalog`).

This module does no file work: the runner (``graybox.bench.run``) reads and writes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import torch

from graybox._version import __version__
from graybox.data import TEST_SEED, collect
from graybox.data.dataset import Dataset
from graybox.errors import UsageError
from graybox.fit import default_fit_config
from graybox.kinds import check_kinds
from graybox.spec import SystemSpec, load_spec, spec_path, with_whitebox
from graybox.sysid.pipeline import SysidResult, identify
from graybox.sysid.report import SysidReport

SIZES = (256, 512, 1024, 2048, 4096)
TEST_SIZE = 2**12


@dataclass(frozen=True)
class Cell:
    """One training set of the sweep and the model kinds to fit on it.

    Attributes:
        system: bundled spec name.
        n_train: training samples.
        seed: seeds the training data, the initial parameter error, the weights and the fit.
        kinds: registered model kinds.
        epochs: cap on the epochs (None: graybox's default budget for ``n_train``).
        effects_scale: factor on the spec's joint damping and dry friction (1: as written).
    """

    system: str
    n_train: int
    seed: int
    kinds: tuple[str, ...]
    epochs: int | None = None
    effects_scale: float = 1.0


def load_system(system: str, effects_scale: float = 1.0, whitebox: str = "spec") -> SystemSpec:
    """Return the bundled spec of ``system`` with its joint damping and friction scaled and
    the named white box (``graybox.spec.with_whitebox``)."""
    return with_whitebox(scaled_effects(load_spec(spec_path(system)), effects_scale), whitebox)


def scaled_effects(spec: SystemSpec, factor: float) -> SystemSpec:
    """Return ``spec`` with its simulated joint damping and dry friction times ``factor``."""
    if factor == 1.0:
        return spec
    if factor < 0:
        raise UsageError(f"an effects scale must be >= 0, got {factor}")
    e = spec.effects
    effects = dataclasses.replace(
        e,
        damping={j: factor * v for j, v in e.damping.items()},
        frictionloss={j: factor * v for j, v in e.frictionloss.items()},
    )
    return dataclasses.replace(spec, effects=effects)


def plan(
    systems: Sequence[str],
    sizes: Sequence[int],
    seeds: Sequence[int],
    kinds: Sequence[str],
    done: set[tuple],
    *,
    hashes: Mapping[str, str] | None = None,
    epochs: int | None = None,
    effects_scales: Sequence[float] = (1.0,),
) -> list[Cell]:
    """Return the cells with runs still missing; each fits only its missing kinds.

    Args:
        done: keys (system, model, n_train, seed, effects_scale, spec_hash) of finished runs.
        hashes: each system's current spec hash (rows of other hashes are not done).
    """
    kinds = check_kinds(kinds)
    cells = []
    for system in systems:
        spec_hash = (hashes or {}).get(system)
        for scale in effects_scales:
            for n in sizes:
                for seed in seeds:
                    todo = tuple(
                        k
                        for k in kinds
                        if (system, k, int(n), int(seed), float(scale), spec_hash) not in done
                    )
                    if todo:
                        cells.append(Cell(system, int(n), int(seed), todo, epochs, float(scale)))
    return cells


def fixed_test_set(spec: SystemSpec, n: int = TEST_SIZE, seed: int = TEST_SEED) -> Dataset:
    """Return the system's fixed test set (uniform samples)."""
    return collect(spec, n, seed=seed)


def fit_cell(cell: Cell, spec: SystemSpec, test: Dataset) -> SysidResult:
    """Fit ``cell``'s kinds on its training set; return the identification result."""
    torch.set_num_threads(1)
    train = collect(spec, cell.n_train, seed=cell.seed)
    config = default_fit_config(cell.n_train, cell.seed)
    if cell.epochs is not None:
        config = dataclasses.replace(config, epochs=cell.epochs)
    return identify(
        spec, train, test, cell.kinds, seed=cell.seed, config=config, progress=False, threads=1
    )


def run_cell(cell: Cell, spec: SystemSpec, test: Dataset) -> list[dict]:
    """Fit ``cell`` and return one results row per kind (see ``graybox.bench.results``)."""
    return rows_from_report(fit_cell(cell, spec, test).report, cell, spec)


def rows_from_report(report: SysidReport, cell: Cell, spec: SystemSpec) -> list[dict]:
    """Return one results row per model of a sysid report."""
    rows = []
    for kind, e in report.models.items():
        params = (e.parameters or {}).values()
        rel = [
            p.relative_error_identified for p in params if p.relative_error_identified is not None
        ]
        rel0 = [p.relative_error_initial for p in params if p.relative_error_initial is not None]
        rows.append(
            {
                "system": cell.system,
                "model": kind,
                "n_train": cell.n_train,
                "seed": cell.seed,
                "effects_scale": cell.effects_scale,
                "n_test": report.n_test,
                "test_rmse": float(e.test_rmse),
                "test_rmse_normalized": float(e.test_rmse_normalized),
                "fit_seconds": float(e.fit_seconds),
                "epochs": int(e.epochs),
                "stopped_reason": e.stopped_reason,
                "n_params": int(e.n_params),
                "gate_accuracy": e.gate_accuracy,
                "white_box_share": (
                    float(np.mean(list(e.white_box_share.values()))) if e.white_box_share else None
                ),
                "param_rel_error": float(np.median(rel)) if rel else None,
                "param_rel_error_initial": float(np.median(rel0)) if rel0 else None,
                "damping": max(spec.effects.damping.values(), default=0.0),
                "frictionloss": max(spec.effects.frictionloss.values(), default=0.0),
                "epoch_limit": cell.epochs,
                "graybox_version": __version__,
                "spec_hash": spec.hash,
            }
        )
    return rows
