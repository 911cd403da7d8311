"""One identification run, as ``graybox sysid`` does it: simulate what data are missing,
fit the model kinds, write the run folder. The CLI only parses and checks its arguments and
calls :func:`run`; notebooks and scripts call it too.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from graybox.data.dataset import Dataset
from graybox.spec.schema import SystemSpec
from graybox.vocabulary import Sampler

N_TRAIN = 256  # simulated training transitions when none are given
N_TEST = 4096  # simulated test transitions
VAL_SHARE = 0.2  # a real robot's data without a test set: this share is held out


@dataclass
class RunResult:
    """What :func:`run` returns: the fit (``result``: report, models, fits) and the files
    written into the run folder."""

    result: object  # graybox.sysid.pipeline.SysidResult
    written: list[str]

    @property
    def report(self):
        """The run's report (``report.json``'s content)."""
        return self.result.report

    @property
    def models(self) -> dict:
        """The fitted models by kind (torch modules: ``model(x, u) -> x_next``)."""
        return self.result.models


TRAIN_SET = Path("data") / "train.npz"  # simulated training data (read back on --resume)
TEST_SET = Path("data") / "test.npz"  # a simulated test set (read back on --resume)
HELDOUT_SET = Path("data") / "heldout.npz"  # the test transitions of a run given its data


def simulate_missing(
    spec: SystemSpec,
    train: Dataset | None,
    test: Dataset | None,
    *,
    simulated: bool,
    seed: int,
    n_train: int | None = None,
    n_test: int = N_TEST,
    sampler: str = Sampler.UNIFORM.value,
    out: Path | None = None,
    progress: bool = False,
    log: Callable[[str], None] = lambda s: None,
) -> tuple[Dataset, Dataset]:
    """Return (train, test): missing training data are simulated with ``sampler`` and seed
    ``seed``, a missing test set uniformly with ``holdout_seed(seed)`` (the same test set for
    every run of that seed); without a simulator (``simulated`` False), a missing test set
    is VAL_SHARE of the training data. Given training data are then drawn down to ``n_train``
    (:func:`graybox.data.ops.take`), after the test set is held out of them, so every
    ``n_train`` is tested on the same transitions. Simulated sets are saved under
    ``out/data/``, a given or split test set as HELDOUT_SET (which ``graybox export`` checks
    against)."""
    from graybox.data import collect, holdout_seed
    from graybox.data import ops as D
    from graybox.data.dataset import save_npz

    given = train is not None
    if train is None:
        n = n_train if n_train is not None else N_TRAIN
        log(f"simulating {n} training transitions of {spec.name} ({sampler} sampler)")
        train = collect(spec, n, seed=seed, sampler=sampler, progress=progress)
        if out is not None:
            save_npz(out / TRAIN_SET, train)
    if test is None and simulated:
        log(f"simulating {n_test} test transitions")
        test = collect(
            spec, n_test, seed=holdout_seed(seed), sampler=Sampler.UNIFORM, progress=progress
        )
        if out is not None:
            save_npz(out / TEST_SET, test)
    else:
        if test is None:
            train, test = hold_out(train, seed, log)
        if out is not None and not (out / TEST_SET).is_file():  # given, or split from the data
            save_npz(out / HELDOUT_SET, test)
    return (D.take(train, n_train, seed, log=log) if given else train), test


def hold_out(data: Dataset, seed: int, log: Callable[[str], None]) -> tuple[Dataset, Dataset]:
    """Return (train, test): VAL_SHARE of ``data`` held out with ``seed``, as whole windows
    where the data are trajectories (:func:`graybox.fit.split.holdout_split`)."""
    from graybox.data import ops as D
    from graybox.fit.split import holdout_split, holdout_window

    train_rows, test_rows, windows = holdout_split(data.x, data.x_next, VAL_SHARE, seed)
    if windows:
        log(
            f"no test set given: {len(test_rows)} transitions held out as {windows} windows of "
            f"up to {holdout_window(len(data), VAL_SHARE)} consecutive ones"
        )
    return D.subset(data, train_rows), D.subset(data, test_rows)


def run(
    spec: SystemSpec,
    out: Path | str,
    kinds: Sequence[str] | None = None,
    *,
    train: Dataset | None = None,
    test: Dataset | None = None,
    simulated: bool = True,
    seed: int = 0,
    n_train: int | None = None,
    n_test: int = N_TEST,
    sampler: str = Sampler.UNIFORM.value,
    epochs: int | None = None,
    rollout_horizon: int = 1,
    label_weight: float = 0.0,
    backend: str = "c",
    resume: bool = False,
    plots: bool = True,
    dropped_nonfinite: int = 0,
    progress: bool = False,
    log: Callable[[str], None] = lambda s: None,
) -> RunResult:
    """Identify ``spec`` as ``graybox sysid`` does and write the run folder ``out``.

    Args:
        spec: the system (``graybox.spec.load_spec``; ``with_whitebox``/``with_residual``
            for the CLI's ``--whitebox``/``--residual``).
        out: the run folder (created if missing; see the README for what it holds).
        kinds: model kinds (None: ``graybox.kinds.default_kinds(spec)``).
        train, test: given data; what is None is simulated (:func:`simulate_missing`).
        simulated: whether the spec's simulator is the truth (the URDF's values are then
            the true parameters and the white box starts from a perturbed guess); False
            for a real robot's data.
        seed: the training data's, the initial guess's, the weights' and the fit's seed.
        n_train, n_test, sampler: sizes and sampler of simulated data (n_train also draws
            given training data down, :func:`simulate_missing`).
        epochs: override the default fit's epochs.
        rollout_horizon: the multi-step loss's window on trajectory data (1: off;
            ``FitConfig.rollout_horizon``).
        label_weight: weight of the mode-label term of the loss (0: the paper's).
        backend: white-box op backend, "c" or "torch".
        resume: continue each kind from ``out/checkpoints``.
        plots: write the figures.
        dropped_nonfinite: rows the caller dropped from the data (recorded in the report).
        progress, log: progress bars; one line per step of the run.
    """
    from graybox import kinds as K
    from graybox.fit import default_fit_config
    from graybox.sysid.outputs import write_outputs
    from graybox.sysid.pipeline import identify

    out = Path(out)
    (out / "models").mkdir(parents=True, exist_ok=True)
    (out / "data").mkdir(exist_ok=True)
    kinds = K.check_kinds(kinds if kinds is not None else K.default_kinds(spec), spec)
    sizes = {"n_train": n_train, "n_test": n_test, "sampler": sampler}
    train, test = simulate_missing(
        spec, train, test, simulated=simulated, seed=seed, out=out, progress=progress, log=log,
        **sizes,
    )  # fmt: skip
    config = dataclasses.replace(
        default_fit_config(len(train), seed), label_weight=label_weight,
        rollout_horizon=rollout_horizon, **({"epochs": epochs} if epochs else {}),
    )  # fmt: skip
    result = identify(
        spec, train, test, kinds, seed=seed, config=config, backend=backend,
        true_values=simulated, out=out, progress=progress, log=log, resume=resume,
    )  # fmt: skip
    result.report.dropped_nonfinite = dropped_nonfinite
    result.report.label_weight = label_weight
    return RunResult(result, write_outputs(spec, result, out, plots=plots, log=log))
