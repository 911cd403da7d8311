"""The benchmark runs behind ``graybox bench``: plan, fit on Ray, store rows, draw figures.

Layout of an output folder:

    <out>/results.csv                 one row per finished run (graybox.bench.results)
    <out>/test_sets/<name>.npz        the fixed test sets, collected once and reused (keyed by
                                      the spec's hash, so an edited spec gets a new one)
    <out>/data_efficiency.png         (data-efficiency)
    <out>/gating_<system>_phase.csv, gating_<system>_trajectories.csv,
    <out>/gating_<system>_report.json, gating_effects.csv, gating_<system>.png   (gating)

Both runs resume: finished runs (rows of the current spec present) are skipped. The systems
are the bundled specs; the gating studies take the specs whose ``[study] gating`` names them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from graybox.bench import figures
from graybox.bench.gating import phase_gating
from graybox.bench.ray_pool import ray_session, run_tasks
from graybox.bench.results import ResultsStore
from graybox.bench.summary import RunSummary, applicable
from graybox.bench.sweep import (
    TEST_SEED,
    TEST_SIZE,
    Cell,
    fixed_test_set,
    load_system,
    plan,
    run_cell,
)
from graybox.data.dataset import load_npz, save_npz
from graybox.errors import DataError, UsageError
from graybox.kinds import check_kinds
from graybox.spec import load_spec, spec_path, system_names
from graybox.sysid.files import write_json_atomic

GATING_PARTS = ("phase", "effects")


def data_efficiency(
    out: Path,
    systems: Sequence[str] | None,
    sizes: Sequence[int],
    seeds: Sequence[int],
    kinds: Sequence[str],
    *,
    address: str | None = None,
    workers: int | None = None,
    epochs: int | None = None,
    n_test: int = TEST_SIZE,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    whitebox: str = "spec",
) -> RunSummary:
    """Fit every (system, kind, size, seed) run not yet in ``out/results.csv``; draw the figure.

    ``whitebox``: "spec" (graybox's white boxes) or "paper" (the paper's configuration; its
    rows carry the variant's own spec hash, so keep them in their own ``out``).

    One Ray task per (system, size, seed) cell fits all its missing kinds (see
    ``graybox.bench.sweep``); its rows are appended when it finishes. ``systems`` None: every
    bundled system.

    Raises:
        UnknownSystem, GrayboxError (unknown kind), UsageError: bad arguments.
        ResultsCorrupted: ``results.csv`` does not parse (nothing is run or written).
        ClusterUnavailable: Ray does not start or connect.
        TasksFailed: some cells raised (the others' rows are stored).
    """
    out = Path(out)
    _check_counts(sizes, seeds, epochs, n_test, workers)
    systems = list(systems) if systems is not None else list(system_names())
    specs = {s: load_system(s, whitebox=whitebox) for s in systems}
    kinds = check_kinds(kinds)
    store = ResultsStore(out / "results.csv")
    hashes = {s: spec.hash for s, spec in specs.items()}
    cells, total = [], 0
    applies = applicable(kinds, specs, log)  # each system fits the kinds that can model it
    for system in systems:
        mine = applies[system]
        if mine:
            cells += plan([system], sizes, seeds, mine, store.keys(), hashes=hashes, epochs=epochs)
        total += len(sizes) * len(seeds) * len(mine)
    summary = RunSummary(skipped=total - sum(len(c.kinds) for c in cells))
    if summary.skipped:
        log(f"{summary.skipped} of {total} runs already in {store.path}: skipped")
    if cells:
        with ray_session(address, workers):  # connect first: a bad address fails fast
            needed = {c.system for c in cells}
            tests = {s: _test_set(out, specs[s], s, 1.0, n_test, log) for s in needed}
            summary.fitted = _fit(cells, specs, tests, store, workers, progress, "data-efficiency")
    name = "data_efficiency.png" if whitebox == "spec" else f"data_efficiency_{whitebox}.png"
    png = figures.data_efficiency(store.path, out / name, hashes)
    summary.figures += [png] if png else []
    return summary


def gating_systems(part: str) -> list[str]:
    """Return the bundled systems whose ``[study] gating`` is ``part``."""
    return [s for s in system_names() if load_spec(spec_path(s)).study.gating == part]


def gating(
    out: Path,
    seeds: Sequence[int],
    *,
    n_train: int = 1024,
    levels: Sequence[float] | None = None,
    address: str | None = None,
    workers: int | None = None,
    epochs: int | None = None,
    n_test: int = TEST_SIZE,
    parts: Sequence[str] = GATING_PARTS,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    whitebox: str = "spec",
) -> RunSummary:
    """Run the gating studies not yet done under ``out``; draw their figures.

    A "phase" study fits NMOE once per system (the first seed); an "effects" study fits NMOE
    per level (``levels``, default the spec's ``[study] gating_levels``) and seed. All fits
    are Ray tasks. ``whitebox``: the specs' white boxes or the paper's ("paper"; use its own
    ``out``).
    """
    out = Path(out)
    _check_counts([n_train], seeds, epochs, n_test, workers)
    unknown = sorted(set(parts) - set(GATING_PARTS))
    if unknown or not parts:
        raise UsageError(
            f"unknown gating part(s) {', '.join(unknown) or '(none)'}; "
            f"parts: {', '.join(GATING_PARTS)}"
        )
    if levels is not None and any(level < 0 for level in levels):
        raise UsageError(f"effect levels must be >= 0, got {list(levels)}")
    store = ResultsStore(out / figures.EFFECTS_CSV)
    calls, summary = _gating_calls(out, store, seeds, n_train, levels, epochs, parts, log, whitebox)
    if calls:
        with ray_session(address, workers):  # connect first: a bad address fails fast
            tests = [
                _test_set(out, spec, cell.system, cell.effects_scale, n_test, log)
                for _, cell, spec in calls
            ]
            _run_gating(out, store, calls, tests, summary, workers, progress)
    summary.figures += _gating_figures(out, store)
    return summary


def _gating_calls(out, store, seeds, n_train, levels, epochs, parts, log, whitebox="spec"):
    """Return the gating tasks still to run [(kind, cell, spec)] and the summary."""
    calls, summary = [], RunSummary()
    for system in gating_systems("phase") if "phase" in parts else []:
        if (out / figures.phase_files(system)["trajectories"]).is_file():
            summary.skipped += 1
            continue
        spec = load_system(system, whitebox=whitebox)
        cell = Cell(system, n_train, int(seeds[0]), ("nmoe",), epochs)
        calls.append(("phase", cell, spec))
    for system in gating_systems("effects") if "effects" in parts else []:
        spec = load_system(system, whitebox=whitebox)
        scales = list(levels) if levels is not None else list(spec.study.gating_levels)
        cells = plan(
            [system],
            [n_train],
            seeds,
            ["nmoe"],
            store.keys(),
            hashes={system: spec.hash},
            epochs=epochs,
            effects_scales=scales,
        )
        summary.skipped += len(scales) * len(seeds) - len(cells)
        calls += [("effects", c, load_system(system, c.effects_scale, whitebox)) for c in cells]
    if summary.skipped:
        log(f"{summary.skipped} gating fits already under {out}: skipped")
    return calls, summary


def _run_gating(out, store, calls, tests, summary, workers, progress) -> None:
    import ray

    refs = [ray.put(test) for test in tests]
    tasks = [
        (run_cell if kind == "effects" else _phase_task, (cell, spec, ref))
        for (kind, cell, spec), ref in zip(calls, refs)
    ]
    bar = _bar(len(tasks), "gating", progress)

    def done(i, value):
        kind, cell = calls[i][:2]
        if kind == "effects":
            store.append(value)
        else:
            _write_phase(out, cell.system, value)
        summary.fitted += 1
        bar.update()

    try:
        run_tasks(tasks, done, max_in_flight=workers)
    finally:
        bar.close()


def _gating_figures(out: Path, store: ResultsStore) -> list[Path]:
    pngs = []
    for system in sorted(
        {
            p.name[len("gating_") : -len("_trajectories.csv")]
            for p in out.glob("gating_*_trajectories.csv")
        }
    ):
        names = figures.phase_files(system)
        pngs.append(
            figures.gating_phase(
                out / names["phase"], out / names["trajectories"], out / names["png"], system
            )
        )
    for system in sorted({r["system"] for r in store.rows}):
        pngs.append(figures.gating_effects(store.path, out / f"gating_{system}.png", system))
    return [p for p in pngs if p]


def _phase_task(cell: Cell, spec, test) -> dict:
    return phase_gating(cell, spec, test, trajectory_seed=cell.seed)


def _write_phase(out: Path, system: str, value: dict) -> None:
    names = figures.phase_files(system)
    out.mkdir(parents=True, exist_ok=True)
    figures.write_table(out / names["phase"], value["phase"])
    write_json_atomic(out / names["report"], value["report"])
    # The trajectories last: their file marks the study done.
    figures.write_table(out / names["trajectories"], value["trajectories"])


def _fit(cells, specs, tests, store, workers, progress, desc) -> int:
    """Run the cells as Ray tasks (in a session), appending each one's rows as it finishes."""
    import ray

    refs = {s: ray.put(t) for s, t in tests.items()}
    calls = [(run_cell, (c, specs[c.system], refs[c.system])) for c in cells]
    bar = _bar(sum(len(c.kinds) for c in cells), desc, progress)
    fitted = 0

    def done(i, rows):
        nonlocal fitted
        store.append(rows)
        fitted += len(rows)
        c = cells[i]
        bar.set_postfix_str(f"{c.system} n={c.n_train} seed={c.seed}", refresh=False)
        bar.update(len(rows))

    try:
        run_tasks(calls, done, max_in_flight=workers)
    finally:
        bar.close()
    return fitted


def _test_set(out: Path, spec, system: str, scale: float, n: int, log):
    """Load ``out/test_sets/<system>-<hash>[-x<scale>]-n<n>.npz``, collecting it once."""
    name = f"{system}-{spec.hash}" + (f"-x{scale:g}" if scale != 1.0 else "") + f"-n{n}.npz"
    path = out / "test_sets" / name
    if path.is_file():
        test = load_npz(path)
        if len(test) != n or test.meta.get("seed") != TEST_SEED:
            raise DataError(
                f"{path}: not the fixed test set ({len(test)} samples, seed "
                f"{test.meta.get('seed')}; expected {n}, seed {TEST_SEED})"
            )
        return test
    log(f"collecting the {system} test set ({n} samples, seed {TEST_SEED}) -> {path}")
    path.parent.mkdir(parents=True, exist_ok=True)
    test = fixed_test_set(spec, n)
    save_npz(path, test)
    return test


def _check_counts(sizes, seeds, epochs, n_test, workers) -> None:
    for what, values in (("training size", sizes), ("seed", seeds)):
        if not values:
            raise UsageError(f"no {what}s given")
        if what == "training size" and any(int(v) < 1 for v in values):
            raise UsageError(f"training sizes must be >= 1, got {list(values)}")
    for what, v in (("--epochs", epochs), ("--n-test", n_test), ("--workers", workers)):
        if v is not None and v < 1:
            raise UsageError(f"{what} must be >= 1, got {v}")


def _bar(total: int, desc: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="fit", disable=not enabled, mininterval=1.0)
