"""Transition datasets and their NPZ files: what is not a dataset is a DataError."""

from __future__ import annotations

import numpy as np
import pytest

from graybox.data.dataset import load_npz
from graybox.errors import DataError


def test_non_npz_data_is_a_data_error(tmp_path):
    """A .npy file or a corrupt archive raises DataError, not a raw numpy/zip error."""
    npy = tmp_path / "x.npy"
    np.save(npy, np.zeros(3))
    with pytest.raises(DataError):
        load_npz(npy)
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"PK\x03\x04 not a zip")
    with pytest.raises(DataError):
        load_npz(bad)
