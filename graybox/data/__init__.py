"""Transition datasets: sampling start states, collecting from MuJoCo, NPZ files."""

from graybox.data.collect import SAMPLERS, collect
from graybox.data.dataset import Dataset, load_npz, save_npz
from graybox.data.states import StateSampler

__all__ = ["SAMPLERS", "Dataset", "StateSampler", "collect", "load_npz", "save_npz"]
