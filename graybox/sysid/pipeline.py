"""System identification: fit NMOE and its baselines on one dataset and evaluate them.

Pure library code: it takes a spec and datasets, returns a typed report and the fitted models
and, if given a folder, writes checkpoints there. The CLI (``graybox sysid``) adds data
collection, files and plots.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import torch

from graybox import kinds as K
from graybox._version import __version__
from graybox.data import ops as D
from graybox.data.chain import TRAJECTORY_SHARE, linked_share
from graybox.data.dataset import Dataset
from graybox.fit import (
    FitConfig,
    FitResult,
    Metrics,
    default_fit_config,
    evaluate,
)
from graybox.fit.rollout_metrics import model_rollout_rmse
from graybox.fit.uncertainty import parameter_uncertainty
from graybox.kinds.options import kind_options
from graybox.kinds.physics import true_values as simulator_truth
from graybox.nn import Expert, Normalizer
from graybox.spec.schema import SystemSpec
from graybox.sysid.report import ModelReport, ParameterRow, SysidReport
from graybox.sysid.variants import fit_kind
from graybox.torchop.threads import get_threads


@dataclass
class SysidResult:
    """What :func:`identify` returns: the report, the fitted models and their fit records;
    ``test``: the test transitions (x, u, x_next) as the models were evaluated on them."""

    report: SysidReport
    models: dict[str, Expert] = field(default_factory=dict)
    fits: dict[str, FitResult] = field(default_factory=dict)
    assembly: K.Assembly | None = None
    interrupted: bool = False
    test: tuple[torch.Tensor, ...] | None = None
    overrides: dict[str, dict] = field(default_factory=dict)


def identify(
    spec: SystemSpec,
    train: Dataset,
    test: Dataset,
    kinds: Sequence[str] | None = None,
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
    tests: dict[str, Dataset] | None = None,
) -> SysidResult:
    """Fit each model kind on ``train`` and evaluate it on ``test``.

    Args:
        spec: the system.
        train, test: datasets of the spec's widths (finite; see ``graybox.data.ops``).
        kinds: registered model kinds (None: ``graybox.kinds.default_kinds(spec)``).
        seed: seeds the initial parameter error, the weight initialisation and the fit.
        config: fit settings (``default_fit_config`` if None).
        backend: white-box op backend, "c" or "torch".
        true_values: whether the URDF's values are the truth (a simulated system: the
            white-box starts from a perturbed guess) or only the user's guess (start there).
        out: folder for checkpoints (``out/checkpoints/<kind>/``).
        log: receives one line per finished model.
        threads: torch intra-op threads during the fits (None: leave torch's setting). The
            networks are small: one thread is several times faster than two contending ones.
            The white box's C calls use graybox's own threads
            (:func:`graybox.torchop.threads.get_threads`), whatever torch's are.
        resume: continue each kind's fit from ``out/checkpoints/<kind>/last.pt`` if present.
        tests: further test sets by name (e.g. "onpolicy"); each model reports its RMSE on
            them as ``test_rmse_<name>``.
    """
    previous = torch.get_num_threads()
    if threads is not None:
        torch.set_num_threads(threads)
    try:
        kinds = K.check_kinds(kinds if kinds is not None else K.default_kinds(spec), spec)
        assembly = K.assemble(spec, backend, seed, initial_error=None if true_values else 0.0)
        result = _identify(
            assembly, train, test, kinds, config, true_values, out, progress, log, resume
        )
        for name, extra in (tests or {}).items():
            extra = D.align_modes(extra, assembly.spec, name)
            tensors = D.tensors(extra)
            for kind, model in result.models.items():
                rmse = evaluate(model, *tensors[:3]).rmse
                result.report.models[kind].other_tests[name] = rmse
        return result
    finally:
        torch.set_num_threads(previous)


def _identify(
    assembly: K.Assembly, train, test, kinds, config, true_values, out, progress, log, resume
) -> SysidResult:
    spec, seed = assembly.spec, assembly.seed
    train, test = D.align_modes(train, spec, "train"), D.align_modes(test, spec, "test")
    D.check_widths(train, spec, assembly.nx, "train")
    D.check_widths(test, spec, train.x.shape[1], "test")
    blocks = assembly.robot.unit_blocks
    train, fixed_train = D.normalize_units(train, blocks, "train", log)
    test, fixed_test = D.normalize_units(test, blocks, "test", log)
    config = config or default_fit_config(len(train), seed)
    train_t, test_t = D.tensors(train), D.tensors(test)
    normalizer = Normalizer.fit(*train_t[:3])
    report = _new_report(assembly, train, len(test), fixed_train + fixed_test)
    result = SysidResult(report, assembly=assembly, test=test_t[:3])
    seconds: dict[str, float] = {}
    for kind in K.fit_order(kinds):
        ckpt = out / "checkpoints" / kind if out is not None else None
        try:
            fit = fit_kind(
                assembly,
                kind,
                normalizer,
                train_t,
                config,
                result,
                seconds,
                log,
                progress,
                ckpt,
                resume,
            )
        except K.FitInterrupted:
            result.interrupted, report.interrupted = True, kind
            break
        model, fitted = fit.model, fit.fitted
        seconds[kind] = fit.seconds
        if fit.overrides:
            result.overrides[kind] = dict(fit.overrides)
        metrics = evaluate(
            model,
            *test_t[:3],
            test_t[3] if len(test_t) == 4 else None,
            true_params=_truth(assembly, model, true_values),
        )
        entry = model_report(
            kind,
            model,
            fitted,
            metrics,
            spec,
            assembly,
            seconds[kind],
            train=train_t,
            overrides=fit.overrides,
            candidates=fit.candidates,
        )
        if linked_share(test_t[0], test_t[2]) >= TRAJECTORY_SHARE:  # trajectories: roll out
            rollout = model_rollout_rmse(model, *test_t[:3])
            entry = dataclasses.replace(entry, rollout_rmse={str(h): v for h, v in rollout.items()})
        report.models[kind] = entry
        result.models[kind], result.fits[kind] = model, fitted
        log(
            f"{kind}: test RMSE {entry.test_rmse:.4g} in {seconds[kind]:.1f} s "
            f"({fitted.stopped_reason}, best epoch {fitted.best_epoch}{_polished(fitted)})"
        )
        if fit.interrupted:
            result.interrupted, report.interrupted = True, kind
            break
    report.models = {k: report.models[k] for k in kinds if k in report.models}
    return result


def _new_report(assembly: K.Assembly, train: Dataset, n_test: int, fixed: int) -> SysidReport:
    """The run's report before any fit: the system, data sizes, seed, white box, threads."""
    spec = assembly.spec
    return SysidReport(
        spec.name,
        __version__,
        len(train),
        n_test,
        assembly.seed,
        assembly.backend,
        spec.mode_names,
        whitebox=spec.whitebox.summary(),
        normalized_quaternions=fixed,
        input_delay_steps=train.meta.get("input_delay_steps"),
        threads={"torch": torch.get_num_threads(), "graybox": get_threads()},
    )


def _polished(fitted) -> str:
    """The fit line's note on the Levenberg–Marquardt polish of theta, if one ran."""
    p = fitted.details.get("polish")
    if not p:  # NMOE with its network kept: no polish, but its warm start's directions
        return _restored(fitted.details.get("restored"))
    change = f"validation loss {p['val_before']:.3g} -> {p['val_after']:.3g}"
    said = (
        f"; polish of theta refused: {change}"
        if not p["kept"]
        else f"; theta polished in {p['steps']} LM steps: {change}"
    )
    return said + _restored(p.get("restored"))


def _restored(r: dict | None) -> str:
    """The fit line's note on the undetermined combinations put back at the initial values
    (graybox.fit.undetermined), if any moved."""
    if not r:
        return ""
    moved = ", ".join(f"{n} {a:.4g} -> {b:.4g}" for n, (a, b) in list(r["moved"].items())[:4])
    more = f" and {len(r['moved']) - 4} more" if len(r["moved"]) > 4 else ""
    if not r["kept"]:
        return (
            f"; undetermined parameters left as fitted (moving them changed the fit: {moved}{more})"
        )
    return f"; undetermined parameters back at their initial values: {moved}{more}"


def _truth(assembly: K.Assembly, model: Expert, true_values: bool) -> dict[str, float] | None:
    """Return the true physical parameters (the URDF's, for simulated data) of a model with
    a white box, None when they are unknown."""
    if not (true_values and model.white_boxes()):
        return None
    model = assembly.robot.model  # the URDF's bodies are the truth of the raw parameters
    params = assembly.white.params
    names, nominal = list(params.names), list(params.nominal)
    for j in range(1, model.njoints):
        body = params.body_names[j]
        for k, value in enumerate(model.inertias[j].toDynamicParameters()):
            names.append(f"pi:{body}:{k}"), nominal.append(float(value))
    return simulator_truth(assembly.spec, names, nominal)


def model_report(
    kind: str,
    model: Expert,
    fitted: FitResult,
    metrics: Metrics,
    spec: SystemSpec,
    assembly: K.Assembly,
    seconds: float,
    train: tuple[torch.Tensor, ...] | None = None,
    overrides: dict | None = None,
    candidates: dict[str, dict] | None = None,
) -> ModelReport:
    """Return the report entry of one fitted model; given the training tensors (x, u,
    x_next, ...), a white-box kind's also holds its parameters' uncertainty and
    identifiability (graybox.fit.uncertainty, on at most MAX_ROWS of them). ``overrides``:
    the options the model was built with in place of the spec's; ``candidates``: the
    validation errors of each variant (:class:`graybox.sysid.variants.KindFit`)."""
    names = spec.mode_names
    gate = metrics.gate
    shares = gate.white_box_share if gate is not None and gate.white_box_share else None
    params, spread = None, None
    if metrics.parameters:  # a model with a white box (LS's own included)
        name, estimate = next(iter(metrics.parameters.items()))
        if train is not None:
            spread = parameter_uncertainty(model, name, *train[:3])
        params = parameter_table(model.white_boxes()[name], estimate, spread)
    return ModelReport(
        test_rmse=metrics.rmse,
        test_rmse_normalized=metrics.rmse_normalized,
        test_rmse_per_mode={names[m]: v for m, v in metrics.rmse_per_mode.items()},
        fit_seconds=seconds,
        n_params=n_trainable(model),
        epochs=len(fitted.history),
        best_epoch=fitted.best_epoch,
        stopped_reason=fitted.stopped_reason,
        val_rmse=tuple(r.val_rmse for r in fitted.history),
        gate_accuracy=gate.accuracy if gate is not None else None,
        gate_accuracy_permuted=gate.accuracy_permuted if gate is not None else None,
        white_box_share_per_mode=(
            {names[m]: v for m, v in gate.white_box_share_per_mode.items()} if shares else None
        ),
        white_box_share={names[i]: v for i, v in shares.items()} if shares else None,
        parameters=params,
        warm_start=", ".join(K.get(kind).reuses) if K.get(kind).warm_start else None,
        residual=_residual_entry(kind_options(spec, kind, overrides), fitted, candidates),
        identifiability=spread.identifiability.to_dict() if spread is not None else None,
        uncertainty=spread.scope if spread is not None else None,
        uncertainty_estimator=spread.estimator if spread is not None else None,
        uncertainty_seconds=spread.seconds if spread is not None else None,
        distance_to_optimum=spread.distance_to_optimum if spread is not None else None,
        base_parameters=fitted.details.get("base_parameters"),
        polish=fitted.details.get("polish"),
        restored=fitted.details.get("restored"),
    )


def _residual_entry(options, fitted: FitResult, candidates) -> dict | None:
    """The report's residual entry: the structure, what the fall-back chose (None: it did not
    run), and (``residual = "auto"``) each structure's validation errors."""
    if fitted.residual is None and not candidates:
        return None
    entry = {"structure": options.get("residual"), "network": fitted.residual}
    if candidates:
        entry["candidates"] = dict(candidates)
    return entry


def parameter_table(white_box, estimate, spread=None) -> dict[str, ParameterRow]:
    """Return a white-box expert's identified parameters with their nominal, initial (where
    the expert began) and true values, and, given its ParameterUncertainty ``spread``, their
    std, 95 % interval and identifiability."""
    params = white_box.params
    initial = params.physical(white_box.theta_init.cpu().numpy())
    table = {}
    for i, name in enumerate(params.names):
        true = estimate.true[i] if estimate.true is not None else None
        true = true if true is not None and math.isfinite(true) else None  # no counterpart
        ident, init = float(estimate.identified[i]), float(initial[i])
        errors = {}
        if true is not None and true != 0:
            errors = {
                "relative_error_initial": abs(init - true) / abs(true),
                "relative_error_identified": abs(ident - true) / abs(true),
            }
        elif true is not None:
            errors = {"error_initial": abs(init - true), "error_identified": abs(ident - true)}
        unit = GRAVITY_TILT.get(name)
        if spread is not None:
            known = bool(spread.identifiable[i])
            errors["identifiable"] = known
            errors["std"] = float(spread.std[i]) if known else None
            errors["interval95"] = tuple(map(float, spread.interval95[i])) if known else None
        table[name] = ParameterRow(float(params.nominal[i]), init, ident, true, unit=unit, **errors)
    return table


# A tilt of gravity is an angle added to the nominal one (graybox.robot.parameters): the
# Cart's rail incline, a base's mounting error; its truth may be 0 (errors are absolute).
GRAVITY_TILT = {
    "gravity:roll": "rad (gravity tilt about world x, added to the nominal)",
    "gravity:pitch": "rad (gravity tilt about world y, added to the nominal)",
}


def n_trainable(model: Expert) -> int:
    """Return the number of trainable scalars (shared tensors counted once)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
