"""The README's promises: its Python snippets run (at small sizes), its exit-code table
matches the CLI's, and the modules it lists exist."""

from __future__ import annotations

import importlib
import re
from pathlib import Path

from graybox.fit import FitConfig

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README, re.S)


def test_the_api_snippets_run():
    first, second = python_blocks()[:2]
    ns: dict = {}
    exec(first, ns)
    assert tuple(ns["x_next"].shape) == (8, 12)
    small = second.replace(
        "collect(spec, 256, seed=0), collect(spec, 4096, seed=1)",
        "collect(spec, 48, seed=0), collect(spec, 48, seed=1)",
    )
    small = small.replace("seed=0)\n", "seed=0, config=CONFIG, progress=False)\n", 1)
    assert "collect(spec, 48, seed=0)" in small and "config=CONFIG" in small
    ns = {"CONFIG": FitConfig(epochs=2)}
    exec(small, ns)
    assert ns["result"].report.models["nmoe"].test_rmse > 0
    assert callable(ns["nmoe"])


def test_the_exit_code_table_is_the_clis():
    from graybox.cli import verify

    table = dict(re.findall(r"^\| (\d+) \| (.*?) \|$", README, re.M))
    assert set(table) == {"0", "1", "2", "3", "130"}
    assert verify.TOLERANCE_EXCEEDED == 3 and "verify" in table["3"]


def test_the_module_table_names_existing_packages():
    rows = re.findall(r"^\| `graybox\..*$", README, re.M)  # the module table's rows
    names = [n for row in rows for n in re.findall(r"`(graybox(?:\.\w+)?)`", row.split("|")[1])]
    assert len(names) >= 12
    for name in names:
        importlib.import_module(name)
