"""graybox.sysid.run: the CLI's run as a function (data it simulates, files it writes)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from graybox.data import collect, holdout_seed
from graybox.spec import load_spec
from graybox.sysid.run import simulate_missing

REPO = Path(__file__).resolve().parents[1]
SPEC = load_spec(REPO / "models" / "reacher.toml")


def test_missing_data_are_simulated_with_the_cli_seeds(tmp_path):
    """Training data use the run's seed, the test set holdout_seed(seed), both saved in out/data."""
    (tmp_path / "data").mkdir()
    train, test = simulate_missing(
        SPEC, None, None, simulated=True, seed=3, n_train=16, n_test=8, out=tmp_path
    )
    assert np.array_equal(train.x, collect(SPEC, 16, seed=3).x)
    assert np.array_equal(test.x, collect(SPEC, 8, seed=holdout_seed(3)).x)
    assert {p.name for p in (tmp_path / "data").iterdir()} == {"train.npz", "test.npz"}


def test_without_a_simulator_a_fifth_of_the_data_is_held_out():
    """A real robot's data without a test set: 20 % of the rows become the test set, none
    simulated."""
    data = collect(SPEC, 50, seed=0)
    train, test = simulate_missing(SPEC, data, None, simulated=False, seed=0)
    assert (len(train), len(test)) == (40, 10)
    rows = {tuple(r) for r in data.x}
    assert {tuple(r) for r in np.vstack([train.x, test.x])} == rows
