"""``benchmarks/sweep_figure.py``: the rows of several sweep folders, each run once."""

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
