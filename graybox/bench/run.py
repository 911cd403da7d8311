"""The benchmark runs behind ``graybox bench``: plan, fit on Ray, store rows, draw figures.

Layout of an output folder:

    <out>/results.csv                 one row per finished run (graybox.bench.results)
    <out>/test_sets/<name>.npz        the fixed test sets, collected once and reused
    <out>/data_efficiency.png         (data-efficiency)
    <out>/gating_cart_phase.csv, gating_cart_trajectories.csv, gating_cart_report.json,
    <out>/gating_cart.png, gating_reacher.csv, gating_reacher.png   (gating)

Both runs resume: finished runs (rows present) are skipped.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from graybox.bench import figures
from graybox.bench.gating import CART, REACHER, REACHER_LEVELS, cart_gating
from graybox.bench.ray_pool import ray_session, run_tasks
from graybox.bench.results import ResultsStore
from graybox.bench.sweep import (
    TEST_SEED,
    TEST_SIZE,
    Cell,
    fixed_test_set,
    load_system,
    plan,
    run_cell,
    spec_path,
)
from graybox.data.dataset import load_npz, save_npz
from graybox.errors import DataError, UsageError
from graybox.sysid.kinds import check_kinds
from graybox.sysid.report import write_json_atomic


@dataclass
class RunSummary:
    """What a benchmark run did: runs fitted now, runs found done, figures written."""

    fitted: int = 0
    skipped: int = 0
    figures: list[Path] = field(default_factory=list)


def data_efficiency(out: Path, systems: Sequence[str], sizes: Sequence[int],
                    seeds: Sequence[int], kinds: Sequence[str], *, address: str | None = None,
                    workers: int | None = None, epochs: int | None = None,
                    n_test: int = TEST_SIZE, progress: bool = True,
                    log: Callable[[str], None] = lambda s: None) -> RunSummary:
    """Fit every (system, kind, size, seed) run not yet in ``out/results.csv``; draw the figure.

    One Ray task per (system, size, seed) cell fits all its missing kinds (see
    ``graybox.bench.sweep``); its rows are appended when it finishes.

    Raises:
        UnknownSystem, GrayboxError (unknown kind), UsageError: bad arguments.
        ResultsCorrupted: ``results.csv`` does not parse (nothing is run or written).
        ClusterUnavailable: Ray does not start or connect.
        TasksFailed: some cells raised (the others' rows are stored).
    """
    out = Path(out)
    _check_counts(sizes, seeds, epochs, n_test, workers)
    for system in systems:
        spec_path(system)
    kinds = check_kinds(kinds)
    store = ResultsStore(out / "results.csv")
    cells = plan(systems, sizes, seeds, kinds, store.keys(), epochs=epochs)
    total = len(systems) * len(sizes) * len(seeds) * len(kinds)
    summary = RunSummary(skipped=total - sum(len(c.kinds) for c in cells))
    if summary.skipped:
        log(f"{summary.skipped} of {total} runs already in {store.path}: skipped")
    if cells:
        with ray_session(address, workers):  # connect first: a bad address fails fast
            specs = {s: load_system(s) for s in {c.system for c in cells}}
            tests = {s: _test_set(out, spec, s, 1.0, n_test, log) for s, spec in specs.items()}
            summary.fitted = _fit(cells, specs, tests, store, workers, progress,
                                  "data-efficiency")
    png = figures.data_efficiency(store.path, out / "data_efficiency.png")
    summary.figures += [png] if png else []
    return summary


def gating(out: Path, seeds: Sequence[int], *, n_train: int = 1024,
           levels: Sequence[float] = REACHER_LEVELS, address: str | None = None,
           workers: int | None = None, epochs: int | None = None, n_test: int = TEST_SIZE,
           parts: Sequence[str] = ("cart", "reacher"), progress: bool = True,
           log: Callable[[str], None] = lambda s: None) -> RunSummary:
    """Run the gating studies not yet done under ``out``; draw their figures.

    The cart study fits NMOE once (the first seed); the reacher study fits NMOE per level and
    seed. All fits are Ray tasks.
    """
    out = Path(out)
    _check_counts([n_train], seeds, epochs, n_test, workers)
    unknown = sorted(set(parts) - {"cart", "reacher"})
    if unknown or not parts:
        raise UsageError(f"unknown gating part(s) {', '.join(unknown) or '(none)'}; "
                         "parts: cart, reacher")
    if any(level < 0 for level in levels):
        raise UsageError(f"effect levels must be >= 0, got {list(levels)}")
    store = ResultsStore(out / "gating_reacher.csv")
    cells = plan([REACHER], [n_train], seeds, ["nmoe"], store.keys(), epochs=epochs,
                 effects_scales=levels) if "reacher" in parts else []
    traj_csv = out / figures.GATING_CART_TRAJ[1]
    cart = "cart" in parts and not traj_csv.is_file()
    summary = RunSummary(skipped=(len(levels) * len(seeds) if "reacher" in parts else 0)
                         - len(cells) + ("cart" in parts and not cart))
    if summary.skipped:
        log(f"{summary.skipped} gating fits already under {out}: skipped")
    if cells or cart:
        with ray_session(address, workers):  # connect first: a bad address fails fast
            import ray

            specs, tests = {}, {}
            for c in cells:
                key = (c.system, c.effects_scale)
                if key not in specs:
                    specs[key] = load_system(c.system, c.effects_scale)
                    tests[key] = _test_set(out, specs[key], c.system, c.effects_scale, n_test,
                                           log)
            if cart:
                cart_cell = Cell(CART, n_train, int(seeds[0]), ("nmoe",), epochs)
                specs["cart"] = load_system(CART)
                tests["cart"] = _test_set(out, specs["cart"], CART, 1.0, n_test, log)
            refs = {k: ray.put(t) for k, t in tests.items()}
            calls = [(run_cell, (c, specs[c.system, c.effects_scale],
                                 refs[c.system, c.effects_scale])) for c in cells]
            if cart:
                calls.append((_cart_task, (cart_cell, specs["cart"], refs["cart"])))
            bar = _bar(len(calls), "gating", progress)

            def done(i, value):
                if calls[i][0] is run_cell:
                    store.append(value)
                else:
                    _write_cart(out, value)
                summary.fitted += 1
                bar.update()

            try:
                run_tasks(calls, done, max_in_flight=workers)
            finally:
                bar.close()
    for png in (figures.gating_cart(out / figures.GATING_CART_PHASE[1], traj_csv,
                                    out / "gating_cart.png"),
                figures.gating_reacher(store.path, out / "gating_reacher.png")):
        summary.figures += [png] if png else []
    return summary


def _cart_task(cell: Cell, spec, test) -> dict:
    return cart_gating(cell, spec, test, trajectory_seed=cell.seed)


def _write_cart(out: Path, value: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    figures.write_table(out / figures.GATING_CART_PHASE[1], value["phase"])
    write_json_atomic(out / "gating_cart_report.json", value["report"])
    # The trajectories last: their file marks the cart study done.
    figures.write_table(out / figures.GATING_CART_TRAJ[1], value["trajectories"])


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
    """Load ``out/test_sets/<system>[-x<scale>]-n<n>.npz``, collecting it the first time."""
    name = system + (f"-x{scale:g}" if scale != 1.0 else "") + f"-n{n}.npz"
    path = out / "test_sets" / name
    if path.is_file():
        test = load_npz(path)
        if len(test) != n or test.meta.get("seed") != TEST_SEED:
            raise DataError(f"{path}: not the fixed test set ({len(test)} samples, seed "
                            f"{test.meta.get('seed')}; expected {n}, seed {TEST_SEED})")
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


def load_cart_report(out: Path) -> dict | None:
    """Return the cart gating study's NMOE report entry, if it was run."""
    path = Path(out) / "gating_cart_report.json"
    return json.loads(path.read_text()) if path.is_file() else None
