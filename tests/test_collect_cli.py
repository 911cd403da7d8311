"""`graybox collect --out/--n`: what it refuses to overwrite, and sizes it refuses to try."""

from __future__ import annotations

import pytest
from conftest import REPO

from graybox.cli import collect as collect_cli
from graybox.cli import main
from graybox.data.dataset import load_npz

CART = str(REPO / "models" / "cart_elastic_wall.toml")


@pytest.fixture(autouse=True)
def _temporary_cache(tmp_cache_with_extension):
    """Run in a temporary graybox cache (see conftest.tmp_cache_with_extension)."""
    return tmp_cache_with_extension


def _collect(out, *extra):
    return main(["collect", CART, "--n", "5", "--out", str(out), *extra])


def _one_error_line(capsys) -> str:
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


def test_an_existing_text_file_is_kept_without_overwrite(tmp_path, capsys):
    """--out naming a file that is not a graybox dataset: exit 2, one line, file untouched."""
    notes = tmp_path / "notes.txt"
    notes.write_text("my notes\n")
    assert _collect(notes) == 2
    line = _one_error_line(capsys)
    assert "not a graybox dataset" in line and "--overwrite" in line
    assert notes.read_text() == "my notes\n"


def test_overwrite_replaces_a_foreign_file(tmp_path, capsys):
    """With --overwrite the foreign file is replaced by the dataset."""
    notes = tmp_path / "notes.npz"
    notes.write_text("my notes\n")
    assert _collect(notes, "--overwrite") == 0
    assert len(load_npz(notes).x) == 5


def test_an_existing_graybox_dataset_is_replaced(tmp_path):
    """Re-collecting into a graybox dataset needs no flag (its meta names graybox_version)."""
    out = tmp_path / "data.npz"
    assert _collect(out) == 0
    assert collect_cli.is_graybox_dataset(str(out))
    assert main(["collect", CART, "--n", "6", "--out", str(out)]) == 0
    assert len(load_npz(out).x) == 6


def test_out_directory_is_named_as_such(tmp_path, capsys):
    """--out naming an existing directory says so (not "parent is not a writable folder")."""
    assert _collect(tmp_path) == 2
    line = _one_error_line(capsys)
    assert "is a directory" in line and "writable" not in line


@pytest.mark.parametrize("n", ["99999999999999999999", str(10**9 + 1)])
def test_absurd_n_is_a_usage_error(n, tmp_path, capsys):
    """A count far too large is bad input (exit 2, one line naming --n), not a crash."""
    out = tmp_path / "x.npz"
    assert main(["collect", CART, "--n", n, "--out", str(out)]) == 2
    assert "--n" in _one_error_line(capsys) and not out.exists()


def test_n_beyond_memory_is_a_usage_error(tmp_path, monkeypatch, capsys):
    """A count whose arrays cannot fit in memory is refused before any simulation."""
    monkeypatch.setattr(collect_cli, "physical_memory", lambda: 2**20)
    out = tmp_path / "x.npz"
    assert main(["collect", CART, "--n", "1000000", "--out", str(out)]) == 2
    line = _one_error_line(capsys)
    assert "--n 1000000" in line and "GiB" in line and not out.exists()
