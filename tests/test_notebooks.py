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


def machine_roots() -> tuple[str, ...]:
    """Return the folders of the machine running the tests that no output may name: the
    checkout, the home folder and the temporary folder."""
    import tempfile

    roots = (REPO, Path.home(), Path(tempfile.gettempdir()))
    return tuple(str(r).rstrip("/") + "/" for r in roots)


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


def test_notebooks_are_committed_executed():
    """Notebooks are committed executed at their full settings (a reader sees the tables and
    figures): every code cell ran, none failed, each shows a figure, and no output holds an
    absolute path of the machine that ran it."""
    nbformat = pytest.importorskip("nbformat")
    for path in NOTEBOOKS:
        cells = [c for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code"]
        assert all(c.execution_count is not None for c in cells), path.name
        outputs = [o for c in cells for o in c.get("outputs", [])]
        assert not [o for o in outputs if o.get("output_type") == "error"], path.name
        assert any("image/png" in o.get("data", {}) for o in outputs), path.name
        text = "".join(
            str(o.get("text", "")) + str(o.get("data", {}).get("text/plain", "")) for o in outputs
        )
        for root in machine_roots():
            assert root not in text, (path.name, root)
