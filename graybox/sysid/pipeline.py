"""System identification: fit NMOE and its baselines on one dataset and evaluate them.

Pure library code: it takes a spec and datasets, returns a report dict and, if given a folder,
writes checkpoints there. The CLI (``graybox sysid``) adds data collection, files and plots.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from graybox._version import __version__
from graybox.data.dataset import Dataset
from graybox.fit import FitConfig, FitResult, Plateau, evaluate, fit
from graybox.nn import CompetitiveMixture, Expert, Normalizer, WhiteBoxExpert, perturbed_theta
from graybox.spec.schema import SystemSpec
from graybox.sysid import data as D
from graybox.sysid.kinds import (
    WHITE_BOX_KINDS,
    build_model,
    check_kinds,
    n_trainable,
    white_box_ops,
)
from graybox.sysid.whitebox import RAIL_ANGLE, WhiteBoxModels, build_white_box, spec_robot

# NMOE starts from the fitted MWB's top gate and parameters (see warm_start_from_mwb).
NMOE_WARM_START = True


@dataclass
class SysidResult:
    """What :func:`identify` returns: the report, the fitted models and their fit records."""

    report: dict
    models: dict[str, Expert] = field(default_factory=dict)
    fits: dict[str, FitResult] = field(default_factory=dict)
    white: WhiteBoxModels | None = None
    interrupted: bool = False


def default_fit_config(n_train: int, seed: int) -> FitConfig:
    """Return graybox's default fit settings for ``n_train`` samples.

    Budgets are set in optimizer steps, not epochs, so that small datasets (a few minibatches
    per epoch) still train: at most ~20k steps, early stopping after ~1500 steps without
    validation improvement (at least 30 epochs), and the learning rate halved after a third of
    that. A 20 % validation split is held out.
    """
    batch = 64
    steps_per_epoch = max(1, -(-int(0.8 * n_train) // batch))
    patience = max(30, 1500 // steps_per_epoch)
    epochs = int(np.clip(20_000 // steps_per_epoch, 200, 2000))
    return FitConfig(
        epochs=epochs,
        batch_size=batch,
        lr=3e-3,
        theta_lr=1e-2,
        patience=patience,
        lr_schedule=Plateau(0.5, max(10, patience // 3), 1e-5),
        grad_clip=10.0,
        checkpoint_seconds=2.0,
        seed=seed,
    )


def identify(
    spec: SystemSpec,
    train: Dataset,
    test: Dataset,
    kinds: Sequence[str] = ("nmoe", "bb", "mbb", "mwb"),
    *,
    seed: int = 0,
    config: FitConfig | None = None,
    backend: str = "c",
    true_values: bool = True,
    out: Path | None = None,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    threads: int | None = 1,
    resume: bool = False,
) -> SysidResult:
    """Fit each model kind on ``train`` and evaluate it on ``test``.

    Args:
        spec: the system.
        train, test: datasets of the spec's widths (finite; see ``graybox.sysid.data``).
        kinds: among nmoe, bb, mbb, mwb.
        seed: seeds the initial parameter error, the weight initialisation and the fit.
        config: fit settings (``default_fit_config`` if None).
        backend: white-box op backend, "c" or "torch".
        true_values: whether the URDF's values are the truth (a simulated system: the
            white-box starts from a perturbed guess) or only the user's guess (start there).
        out: folder for checkpoints (``out/checkpoints/<kind>/``).
        log: receives one line per finished model.
        threads: torch intra-op threads during the fits (None: leave torch's setting). The
            networks are small: one thread is several times faster than two contending ones.
        resume: continue each kind's fit from ``out/checkpoints/<kind>/last.pt`` if present.
    """
    previous = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(threads)
    try:
        return _identify(
            spec, train, test, kinds, seed, config, backend, true_values, out, progress, log,
            resume,
        )
    finally:
        torch.set_num_threads(previous)


def _identify(
    spec, train, test, kinds, seed, config, backend, true_values, out, progress, log,
    resume=False,
) -> SysidResult:
    kinds = check_kinds(kinds)
    white = build_white_box(spec) if any(k in WHITE_BOX_KINDS for k in kinds) else None
    robot = white.robot if white is not None else spec_robot(spec)
    nx = robot.nq + robot.nv
    D.check_widths(train, spec, nx, "train")
    D.check_widths(test, spec, train.x.shape[1], "test")
    config = config or default_fit_config(len(train), seed)
    train_t, test_t = D.tensors(train), D.tensors(test)
    normalizer = Normalizer.fit(*train_t[:3])
    ops, params, theta0 = [], None, None
    if white is not None:
        ops = white_box_ops(white.steps, backend)
        params = white.params
        error = spec.parameters.initial_error if true_values else 0.0
        theta0 = perturbed_theta(params, error, torch.Generator().manual_seed(seed))
    report = {
        "system": spec.name,
        "graybox_version": __version__,
        "n_train": len(train),
        "n_test": len(test),
        "seed": seed,
        "backend": backend,
        "modes": list(spec.mode_names),
        "models": {},
    }
    result = SysidResult(report, white=white)
    truth = dict(zip(params.names, params.nominal)) if (params and true_values) else None
    # MWB first: NMOE starts from its fitted top gate and parameters (see warm_start_from_mwb).
    order = sorted(kinds, key=lambda k: (k != "mwb", kinds.index(k))) if NMOE_WARM_START else kinds
    for kind in order:
        model = build_model(
            kind, spec, normalizer, ops=ops, params=params, theta_init=theta0, seed=seed
        )
        ckpt = out / "checkpoints" / kind if out is not None else None
        t0 = time.perf_counter()
        warm = 0.0
        if kind == "nmoe" and NMOE_WARM_START:
            mwb, warm = (
                result.models.get("mwb"),
                result.report["models"].get("mwb", {}).get("fit_seconds", 0.0),
            )
            if mwb is None:
                mwb = build_model(
                    "mwb", spec, normalizer, ops=ops, params=params, theta_init=theta0, seed=seed
                )
                if fit(mwb, train_t, config, progress=progress).stopped_reason == "interrupted":
                    result.interrupted, report["interrupted"] = True, kind
                    break
            warm_start_from_mwb(model, mwb)
        fitted = fit(model, train_t, config, progress=progress, checkpoint_dir=ckpt,
                     resume=resume and ckpt is not None)
        seconds = time.perf_counter() - t0 + warm
        metrics = evaluate(
            model, *test_t[:3], test_t[3] if len(test_t) == 4 else None, true_params=truth
        )
        entry = model_entry(kind, model, fitted, metrics, spec, params, theta0, seconds)
        if kind == "nmoe" and NMOE_WARM_START:
            entry["warm_start"] = "mwb"
        report["models"][kind] = entry
        result.models[kind], result.fits[kind] = model, fitted
        log(
            f"{kind}: test RMSE {entry['test_rmse']:.4g} in {seconds:.1f} s "
            f"({fitted.stopped_reason}, best epoch {fitted.best_epoch})"
        )
        if fitted.stopped_reason == "interrupted":
            result.interrupted = True
            report["interrupted"] = kind
            break
    report["models"] = {k: report["models"][k] for k in kinds if k in report["models"]}
    return result


def warm_start_from_mwb(nmoe: CompetitiveMixture, mwb: CompetitiveMixture) -> None:
    """Start NMOE from a fitted MWB: its top gate h and its physical parameters theta.

    Trained from scratch, NMOE's top gate tends to collapse onto one expert: a cooperative
    expert's MLP can absorb another mode's physics, so nothing makes h split the modes. MWB's
    experts cannot, and its h does find the contact modes (measured: cart, 98 %). NMOE then
    trains everything, h included, from there; ``fit_seconds`` includes the MWB fit.
    """
    nmoe.gate.load_state_dict(mwb.gate.state_dict())
    theta = next(m.theta for m in mwb.modules() if isinstance(m, WhiteBoxExpert))
    with torch.no_grad():
        for m in nmoe.modules():
            if isinstance(m, WhiteBoxExpert):
                m.theta.copy_(theta)


def model_entry(
    kind, model, fitted: FitResult, metrics: dict, spec: SystemSpec, params, theta0, seconds: float
) -> dict:
    """Return the report entry of one fitted model (see the README's report schema)."""
    names = spec.mode_names
    entry = {
        "test_rmse": metrics["rmse"],
        "test_rmse_normalized": metrics["rmse_normalized"],
        "test_rmse_per_mode": {
            names[int(m)]: v for m, v in metrics.get("rmse_per_mode", {}).items()
        },
        "fit_seconds": seconds,
        "n_params": n_trainable(model),
        "epochs": len(fitted.history),
        "best_epoch": fitted.best_epoch,
        "stopped_reason": fitted.stopped_reason,
        "val_rmse": [h["val_rmse"] for h in fitted.history],
    }
    if "gate_accuracy" in metrics:
        entry["gate_accuracy"] = metrics["gate_accuracy"]
    if "gate_accuracy_permuted" in metrics:
        entry["gate_accuracy_permuted"] = metrics["gate_accuracy_permuted"]
    if "white_box_share_per_mode" in metrics:
        entry["white_box_share_per_mode"] = {
            names[int(m)]: v for m, v in metrics["white_box_share_per_mode"].items()
        }
        entry["white_box_share"] = {names[int(i)]: v for i, v in metrics["white_box_share"].items()}
    if kind in WHITE_BOX_KINDS and params is not None:
        entry["parameters"] = parameter_table(params, theta0, metrics)
    return entry


def parameter_table(params, theta0, metrics: dict) -> dict:
    """Return {name: {nominal, initial, identified, true, relative_error_initial/_identified}}."""
    first = next(iter(metrics["parameters"].values()))
    initial = params.physical(theta0.numpy())
    table = {}
    for i, name in enumerate(params.names):
        true = first["true"][i] if first["true"] is not None else None
        ident = first["identified"][i]
        row = {
            "nominal": float(params.nominal[i]),
            "initial": float(initial[i]),
            "identified": float(ident),
            "true": true,
        }
        if true is not None and true != 0:
            row["relative_error_initial"] = abs(initial[i] - true) / abs(true)
            row["relative_error_identified"] = abs(ident - true) / abs(true)
        elif true is not None:
            row["error_initial"], row["error_identified"] = (
                abs(initial[i] - true),
                abs(ident - true),
            )
        table[name] = row
    if RAIL_ANGLE in table:  # report the incline the tilt implies (see sysid.whitebox)
        table[RAIL_ANGLE]["unit"] = "rad (rail incline = nominal incline + this)"
    return table
