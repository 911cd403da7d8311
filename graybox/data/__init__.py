"""Transition datasets: sampling start states, collecting from MuJoCo, NPZ files."""

from graybox.data.collect import SAMPLERS, TEST_SEED, collect, holdout_seed
from graybox.data.dataset import Dataset, load_npz, save_npz
from graybox.data.states import StateSampler

__all__ = [
    "SAMPLERS",
    "TEST_SEED",
    "Dataset",
    "StateSampler",
    "collect",
    "load_npz",
    "save_npz",
    "holdout_seed",
]
