"""Every notebook under notebooks/ runs top to bottom with small settings (CI-sized)."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("*.ipynb"))
SMALL = {
    "GRAYBOX_NB_N_TRAIN": "64",
    "GRAYBOX_NB_N_TEST": "128",
    "GRAYBOX_NB_EPOCHS": "3",
    "GRAYBOX_RESULTS": str(REPO / "tests" / "data" / "bench_demo"),
}  # paper_figures


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path, tmp_path, monkeypatch):
    """The notebook executes without error in a python3 kernel, from its own folder."""
    nbclient = pytest.importorskip("nbclient")
    nbformat = pytest.importorskip("nbformat")
    for name, value in {
        **SMALL,
        "GRAYBOX_REPO": str(REPO),
        "GRAYBOX_NB_OUT": str(tmp_path / "out"),
    }.items():
        monkeypatch.setenv(name, value)  # the kernel inherits this environment
    notebook = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    errors = [
        out
        for cell in notebook.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
        if out.get("output_type") == "error"
    ]
    assert not errors


def test_notebooks_are_saved_without_outputs():
    """Notebooks are committed clean: no outputs, no execution counts."""
    nbformat = pytest.importorskip("nbformat")
    for path in NOTEBOOKS:
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "code":
                assert not cell.outputs and cell.execution_count is None, path.name
