"""Regression tests for bugs found in review: each names the property it protects."""

from __future__ import annotations

import casadi as cs
import numpy as np
import pytest
import torch

from graybox.cli import main
from graybox.data.dataset import load_npz
from graybox.errors import DataError, GrayboxError
from graybox.fit import FitConfig, fit
from graybox.nn import MLPExpert, Normalizer
from graybox.symbolic.modes import check_mode
from graybox.torchop import to_torch

CART = "models/cart_elastic_wall.toml"


def test_torch_backend_places_sparse_outputs_by_row():
    """A structurally sparse output lands in its rows, as CasADi and the C backend put it."""
    x = cs.SX.sym("x", 2)
    y = cs.SX(3, 1)
    y[2] = 2 * x[1]
    fn = cs.Function("sparse", [x], [y])
    t = torch.tensor([[1.0, 2.0]], dtype=torch.float64)
    expected = torch.tensor([[0.0, 0.0, 4.0]], dtype=torch.float64)
    for backend in ("torch", "c"):
        torch.testing.assert_close(to_torch(fn, backend)(t), expected)


def test_resuming_a_converged_fit_trains_no_more(tmp_path):
    """fit(resume=True) on a converged checkpoint returns at once with the same history."""
    gen = torch.Generator().manual_seed(0)
    x, u = torch.randn(64, 2, generator=gen), torch.randn(64, 1, generator=gen)
    x_next = x + 0.1 * u
    model = MLPExpert(2, 1, (8,), normalizer=Normalizer.fit(x, u, x_next))
    config = FitConfig(epochs=400, patience=3, seed=0, lr=1e-2)
    first = fit(model, (x, u, x_next), config, progress=False, checkpoint_dir=tmp_path)
    assert first.stopped_reason == "converged"
    again = fit(model, (x, u, x_next), config, progress=False, checkpoint_dir=tmp_path, resume=True)
    assert again.stopped_reason == "converged"
    assert len(again.history) == len(first.history)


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


def test_out_that_is_a_file_or_a_foreign_folder_is_refused(tmp_path, capsys):
    """--out naming a file, or --overwrite on a folder that is no run, exits 2."""
    a_file = tmp_path / "f"
    a_file.write_text("x")
    assert main(["sysid", CART, "--out", str(a_file), "--no-progress"]) == 2
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("precious")
    assert main(["sysid", CART, "--out", str(foreign), "--overwrite", "--no-progress"]) == 2
    assert (foreign / "thesis.tex").is_file()
    assert "not a graybox run folder" in capsys.readouterr().err


def test_out_of_range_mode_labels_are_refused(tmp_path, capsys):
    """Mode labels beyond the spec's modes exit 2 before any fit."""
    from graybox.data import collect
    from graybox.spec import load_spec

    data = collect(load_spec(CART), 16, seed=0)
    path = tmp_path / "d.npz"
    np.savez(path, x=data.x, u=data.u, x_next=data.x_next, mode=np.full(16, 5))
    code = main(
        [
            "sysid",
            CART,
            "--data",
            str(path),
            "--test",
            str(path),
            "--out",
            str(tmp_path / "o"),
            "--no-progress",
            "--models",
            "bb",
        ]
    )
    assert code == 2
    assert "mode labels" in capsys.readouterr().err


def test_a_string_mode_is_refused_with_advice():
    """check_mode('toe') says to pass a tuple instead of reading the frame 't'."""
    with pytest.raises(GrayboxError, match=r"\('toe',\)"):
        check_mode("toe", ["toe", "heel"])


def test_atomic_write_gives_ordinary_permissions_and_no_leftovers(tmp_path):
    """Atomic writes get 0666 & ~umask (not mkstemp's 0600) and leave no temporary file."""
    import os

    from graybox.atomic import atomic_write

    mask = os.umask(0o022)
    try:
        path = atomic_write(tmp_path / "r.json", lambda fh: fh.write("{}"), text=True)
        assert path.stat().st_mode & 0o777 == 0o644
        with pytest.raises(RuntimeError):
            atomic_write(tmp_path / "x.bin", lambda fh: (_ for _ in ()).throw(RuntimeError()))
    finally:
        os.umask(mask)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]


def test_internal_errors_are_one_line_with_exit_1(monkeypatch, capsys):
    """An unexpected exception prints one line (no traceback) and exits 1; --debug re-raises."""
    import graybox.verify as verify

    def boom(*args, **kwargs):
        raise RuntimeError("kaput\nsecond line")

    monkeypatch.setattr(verify, "verify_robot", boom)
    assert main(["verify", "double_pendulum", "--n", "1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "RuntimeError: kaput" in err[0] and "--debug" in err[0]
    with pytest.raises(RuntimeError):
        main(["--debug", "verify", "double_pendulum", "--n", "1"])
