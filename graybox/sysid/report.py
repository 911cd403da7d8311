"""The report of an identification run, as typed records, and its text table.

Pure: :meth:`SysidReport.to_dict` gives the ``report.json`` schema (see the README), which the
file edge (:mod:`graybox.sysid.files`) writes:

    {"system": str, "graybox_version": str, "n_train": int, "n_test": int, "seed": int,
     "backend": "c" | "torch", "modes": [mode names], "models": {kind: {...}},
     "interrupted": kind (only if Ctrl-C stopped a fit), "dropped_nonfinite": int,
     "normalized_quaternions": int (train and test rows whose quaternion was normalized),
     "input_delay_steps": int (a log's input delay, when one was read or found),
     "label_weight": float, "whitebox": {variant: "paper" | "graybox", is_paper: bool,
     contact_model, integrator, substeps, joint_limits, gate_features,
     drives: {term: learned | known}}}

with per kind: test_rmse, test_rmse_normalized, test_rmse_per_mode {mode: float},
fit_seconds, n_params, epochs, best_epoch, stopped_reason, val_rmse [per epoch], and where
they apply gate_accuracy, gate_accuracy_permuted, white_box_share_per_mode, white_box_share,
parameters {name: {nominal, initial, identified, true, relative_error_initial, ...,
std, interval95 [lo, hi], identifiable}} (std and interval95 null where the data do not
determine the parameter; graybox.fit.uncertainty), identifiability {rank, condition_number,
unidentifiable [names], combinations [{singular_value, loadings {name: weight}}]}
(graybox.fit.identifiability), uncertainty (what the covariance varies: "white box
parameters" or "white box parameters, networks held fixed"), uncertainty_estimator
("Gauss–Newton, independent rows", or for trajectories the Newey–West sandwich and its bandwidth:
graybox.fit.correlated), uncertainty_seconds,
distance_to_optimum (the largest Gauss–Newton step from the fit, in std: about 0 where the
fit reached the optimum its covariance assumes), polish {steps, train_before, train_after,
val_before, val_after, kept, seconds, restored} (MWB: the Levenberg–Marquardt steps on theta
after its gradient fit, graybox.fit.polish; restored {moved {name: [before, after]},
directions, train_before, train_after, val_before, val_after, kept}: the undetermined
combinations put back at the initial values, graybox.fit.undetermined), restored (the same
for an NMOE whose network was kept, along its MWB warm start's directions),
base_parameters {rank, n_columns, parameters [{combination, value}]} (LS:
graybox.kinds.ls_base), warm_start, residual {structure: "state" | "force" | "actuator",
network: "kept" | "off" | "reverted"} (a model with a network beside its white box: "off"
when validation said the network does not help and the white box alone was kept,
"reverted" when its warm start, network off, scored best; see graybox.fit.fallback;
candidates {structure: {start, race, fitted, screened}} when ``residual = "auto"`` chose
the structure: the mean squared next-state error on the validation split after each one's
warm start, after the race (the first quarter of its fit; null: no race ran) and after its
fit (screened: not fitted to the end, its start or its race above 2 x the lowest; NaN:
it diverged; fitted null without screened: Ctrl-C stopped the run first;
graybox.sysid.variants)), and
test_rmse_<name> for each further test set (e.g. test_rmse_onpolicy), and, when the test
set holds trajectories, rollout_rmse {"1", "10", "50": the open-loop RMSE after that many
steps from logged states, graybox.fit.rollout_metrics}.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from graybox.vocabulary import GAUSS_NEWTON_ROWS


@dataclass(frozen=True)
class ParameterRow:
    """One identified physical parameter.

    ``relative_error_*`` are |value - true| / |true| when the truth is known and non-zero;
    ``error_*`` the absolute errors when the truth is 0 (a gravity tilt).
    """

    nominal: float
    initial: float
    identified: float
    true: float | None = None
    relative_error_initial: float | None = None
    relative_error_identified: float | None = None
    error_initial: float | None = None
    error_identified: float | None = None
    unit: str | None = None
    std: float | None = None
    interval95: tuple[float, float] | None = None
    identifiable: bool | None = None

    def to_dict(self) -> dict:
        out = {
            "nominal": self.nominal,
            "initial": self.initial,
            "identified": self.identified,
            "true": self.true,
        }
        for key in (
            "relative_error_initial",
            "relative_error_identified",
            "error_initial",
            "error_identified",
            "unit",
        ):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        if self.identifiable is not None:
            out["std"] = self.std
            out["interval95"] = list(self.interval95) if self.interval95 is not None else None
            out["identifiable"] = self.identifiable
        return out


@dataclass(frozen=True)
class ModelReport:
    """The test metrics and fit record of one model kind (see the module docstring)."""

    test_rmse: float
    test_rmse_normalized: float
    test_rmse_per_mode: dict[str, float]
    fit_seconds: float
    n_params: int
    epochs: int
    best_epoch: int
    stopped_reason: str
    val_rmse: tuple[float, ...]
    gate_accuracy: float | None = None
    gate_accuracy_permuted: float | None = None
    white_box_share_per_mode: dict[str, float] | None = None
    white_box_share: dict[str, float] | None = None
    parameters: dict[str, ParameterRow] | None = None
    warm_start: str | None = None
    other_tests: dict[str, float] = field(default_factory=dict)
    residual: dict | None = None
    rollout_rmse: dict[str, float] | None = None
    identifiability: dict | None = None
    uncertainty: str | None = None
    uncertainty_estimator: str | None = None
    uncertainty_seconds: float | None = None
    base_parameters: dict | None = None
    distance_to_optimum: float | None = None
    polish: dict | None = None
    restored: dict | None = None

    def to_dict(self) -> dict:
        out = {
            "test_rmse": self.test_rmse,
            "test_rmse_normalized": self.test_rmse_normalized,
            "test_rmse_per_mode": dict(self.test_rmse_per_mode),
            "fit_seconds": self.fit_seconds,
            "n_params": self.n_params,
            "epochs": self.epochs,
            "best_epoch": self.best_epoch,
            "stopped_reason": self.stopped_reason,
            "val_rmse": list(self.val_rmse),
        }
        for key in (
            "gate_accuracy",
            "gate_accuracy_permuted",
            "white_box_share_per_mode",
            "white_box_share",
        ):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        if self.parameters is not None:
            out["parameters"] = {k: row.to_dict() for k, row in self.parameters.items()}
        if self.warm_start is not None:
            out["warm_start"] = self.warm_start
        if self.residual is not None:
            out["residual"] = dict(self.residual)
        if self.rollout_rmse is not None:
            out["rollout_rmse"] = dict(self.rollout_rmse)
        for key in (
            "identifiability",
            "uncertainty",
            "uncertainty_estimator",
            "uncertainty_seconds",
            "distance_to_optimum",
            "base_parameters",
            "polish",
            "restored",
        ):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        for name, value in self.other_tests.items():
            out[f"test_rmse_{name}"] = value
        return out


@dataclass
class SysidReport:
    """The report of one identification run (see the module docstring)."""

    system: str
    graybox_version: str
    n_train: int
    n_test: int
    seed: int
    backend: str
    modes: tuple[str, ...]
    models: dict[str, ModelReport] = field(default_factory=dict)
    interrupted: str | None = None
    dropped_nonfinite: int = 0
    label_weight: float = 0.0
    whitebox: dict = field(default_factory=dict)
    normalized_quaternions: int = 0
    input_delay_steps: int | None = None
    threads: dict = field(default_factory=dict)  # {"torch": n, "graybox": n} during the fits

    def to_dict(self) -> dict:
        out = {
            "system": self.system,
            "graybox_version": self.graybox_version,
            "n_train": self.n_train,
            "n_test": self.n_test,
            "seed": self.seed,
            "backend": self.backend,
            "modes": list(self.modes),
            "models": {k: m.to_dict() for k, m in self.models.items()},
        }
        if self.interrupted is not None:
            out["interrupted"] = self.interrupted
        out["dropped_nonfinite"] = self.dropped_nonfinite
        out["label_weight"] = self.label_weight
        out["whitebox"] = dict(self.whitebox)
        out["normalized_quaternions"] = self.normalized_quaternions
        if self.input_delay_steps is not None:
            out["input_delay_steps"] = self.input_delay_steps
        if self.threads:
            out["threads"] = dict(self.threads)
        return out


MAX_MODE_COLUMNS = 8
MAX_COMBINATIONS = 6  # near-null combinations printed per model (all are in report.json)
MAX_LOADINGS = 5  # parameters printed per combination


def _residual_line(kind: str, residual: dict) -> str:
    """Say where the model's network entered and whether validation kept it (and, for a
    structure chosen by fitting, each candidate's validation error)."""
    where = residual.get("structure")
    candidates = residual.get("candidates")
    if candidates:
        where = f"{where} (chosen by the validation error: {candidate_scores(candidates)})"
    # the paper's residual fell back: the physics-consistent ones may still find something
    hint = "; --residual auto tries the actuator and force networks" if where == "state" else ""
    if residual.get("network") == "reverted":
        return (
            f"{kind}: its {where} network did not lower the validation RMSE: reverted to its "
            f"warm start (the white box alone, as MWB fitted it){hint}"
        )
    if residual.get("network") == "off":
        return (
            f"{kind}: its {where} network did not lower the validation RMSE: switched off, "
            f"the white box alone is the model{hint}"
        )
    if residual.get("network") is None:
        return f"{kind}: {where} residual (its fit stopped before validation could judge it)"
    return f"{kind}: {where} residual, kept (it lowered the validation RMSE)"


def candidate_scores(candidates: dict) -> str:
    """Each candidate's validation error: fitted, or where a screen stopped it (after its
    race, or unfitted after its warm start)."""

    def one(name: str, c: dict) -> str:
        if c.get("fitted") is not None:
            return f"{name} {c['fitted']:.3g}"
        if c.get("race") is not None:
            return f"{name} {c['race']:.3g} part-fitted"
        if c.get("screened"):
            return f"{name} {c['start']:.3g} unfitted"
        return f"{name} nan"

    return ", ".join(one(k, c) for k, c in candidates.items())


def format_table(report: SysidReport) -> str:
    """Return the per-model results as an aligned text table.

    A robot of several modes gets a column per mode that has labelled test samples (at most
    :data:`MAX_MODE_COLUMNS`, each headed by the mode's whole name) and the gate accuracy; a
    one-mode robot gets neither (its gate has nothing to choose).
    """
    several = len(report.modes) > 1
    labelled = [
        m for m in report.modes if any(m in e.test_rmse_per_mode for e in report.models.values())
    ]
    modes = labelled if several and len(labelled) <= MAX_MODE_COLUMNS else []
    widths = [max(9, len(m)) for m in modes]
    head = f"{'model':<6} {'test RMSE':>10} {'params':>8} {'fit [s]':>8} {'epochs':>6}"
    if modes:
        head += "  " + " ".join(f"{m:>{w}}" for m, w in zip(modes, widths))
    if several:
        head += "  gate acc."
    lines = [
        f"{report.system}: {report.n_train} training samples, {report.n_test} test "
        f"samples, seed {report.seed}" + (" (per-mode: test RMSE)" if modes else ""),
        head,
    ]
    for kind, e in report.models.items():
        line = f"{kind:<6} {e.test_rmse:>10.4g} {e.n_params:>8} {e.fit_seconds:>8.1f} {e.epochs:>6}"
        if modes:
            rmse = [e.test_rmse_per_mode.get(m, float("nan")) for m in modes]
            line += "  " + " ".join(f"{r:>{w}.4g}" for r, w in zip(rmse, widths))
        if several:
            gate = f"{e.gate_accuracy:.3f}" if e.gate_accuracy is not None else "-"
            line += f"  {gate:>9}"
        lines.append(line)
    for kind, e in report.models.items():
        if e.residual is not None:
            lines.append(_residual_line(kind, e.residual))
    for kind, e in report.models.items():
        if e.identifiability is not None:
            lines += _identifiability_lines(kind, e)
        for name, row in (e.parameters or {}).items():
            extra = (
                f"  true {row.true:.4g}  rel. error {row.relative_error_initial:.1%} -> "
                f"{row.relative_error_identified:.1%}"
                if row.true is not None and row.relative_error_initial is not None
                else ""
            )
            lines.append(
                f"  {kind} {name:<22} initial {row.initial:.4g} -> identified "
                f"{row.identified:.4g}{_spread(row)}{extra}"
            )
    return "\n".join(lines)


def _spread(row: ParameterRow) -> str:
    """Say the parameter's ± std, or that the data do not determine it."""
    if row.identifiable is None:
        return ""
    return f" ± {row.std:.2g}" if row.identifiable else " (not identifiable)"


def _identifiability_lines(kind: str, e: ModelReport) -> list[str]:
    """The model's rank, condition number and near-null combinations (one line each)."""
    ident = e.identifiability
    n = len(e.parameters or {})
    lines = [
        f"{kind}: identifiability rank {ident['rank']}/{n}, condition number "
        f"{ident['condition_number']:.3g} ({e.uncertainty}; "
        f"{e.uncertainty_seconds:.2g} s)"
    ]
    if e.uncertainty_estimator not in (None, GAUSS_NEWTON_ROWS):  # only the sandwich is said
        lines.append(f"  {kind}: std and intervals by {e.uncertainty_estimator}")
    if e.distance_to_optimum is not None and e.distance_to_optimum > 1:
        lines.append(
            f"  {kind}: a Gauss–Newton step from the fit moves a parameter by "
            f"{e.distance_to_optimum:.3g} std: the fit stopped short of its optimum, the ± "
            "below are those of that optimum"
        )
    combos = ident["combinations"]
    for combo in combos[:MAX_COMBINATIONS]:
        loadings = list(combo["loadings"].items())
        terms = " ".join(f"{w:+.2f} {name}" for name, w in loadings[:MAX_LOADINGS])
        more = f" (+{len(loadings) - MAX_LOADINGS} more)" if len(loadings) > MAX_LOADINGS else ""
        lines.append(f"  {kind} not determined (s = {combo['singular_value']:.2g}): {terms}{more}")
    if len(combos) > MAX_COMBINATIONS:
        lines.append(f"  {kind} ... {len(combos) - MAX_COMBINATIONS} more in report.json")
    if e.base_parameters is not None:
        lines.append(
            f"  {kind} base parameters: {e.base_parameters['rank']} of "
            f"{e.base_parameters['n_columns']} regressor columns (see report.json)"
        )
    return lines
