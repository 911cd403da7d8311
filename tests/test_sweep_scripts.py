"""The sweep scripts: `benchmarks/sweep_figure.py` joins folders (each run once), `sweep_table.py`
prints the fit-time target."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from graybox.bench.results import ResultsStore

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from sweep_figure import joined  # noqa: E402


def row(n: int, seed: int, rmse: float) -> dict:
    return {
        "system": "cart", "model": "mwb", "n_train": n, "seed": seed, "effects_scale": 1.0,
        "n_test": 64, "test_rmse": rmse, "spec_hash": "abc",
    }  # fmt: skip


def test_rows_of_every_folder_each_run_once(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    ResultsStore(a / "results.csv").append([row(256, 0, 0.5), row(256, 1, 0.6)])
    ResultsStore(b / "results.csv").append([row(256, 0, 9.0), row(512, 0, 0.4)])
    rows = joined([a, b])
    got = {(r["n_train"], r["seed"]): r["test_rmse"] for r in rows}
    assert got == {(256, 0): 0.5, (256, 1): 0.6, (512, 0): 0.4}  # the first folder's run kept


def test_a_folder_without_results_is_named(tmp_path):
    with pytest.raises(SystemExit, match="results.csv does not exist"):
        joined([tmp_path])


def test_sweep_table_prints_the_fit_time_target(tmp_path, capsys):
    from sweep_table import main

    runs = []
    for seed, (nmoe, mwb) in enumerate([(12.0, 10.0), (30.0, 10.0), (14.0, 10.0)]):
        for model, seconds in (("nmoe", nmoe), ("mwb", mwb)):
            runs.append({**row(256, seed, 0.1), "model": model, "fit_seconds": seconds})
    ResultsStore(tmp_path / "results.csv").append(runs)
    main(["--results", str(tmp_path), "--paper", str(tmp_path / "none")])
    out = capsys.readouterr().out
    # medians 14 / 10 = 1.40 (holds), per seed 1.2, 3.0, 1.4: two of three within 1.5
    assert "cart: fit NMOE / MWB 1.40 <= 1.5: holds; per seed 1.20-3.00, 2/3" in out
