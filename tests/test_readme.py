"""The README's promises: its Python snippets run (at small sizes), its exit-code table
matches the CLI's, and the modules it lists exist."""

from __future__ import annotations

import argparse
import importlib
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
README = (REPO / "README.md").read_text()


def python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README, re.S)


def test_the_api_snippets_run(tmp_path):
    first, second = python_blocks()[:2]
    ns: dict = {}
    exec(first, ns)
    assert tuple(ns["x_next"].shape) == (8, 12)
    small = second.replace('"runs/hopper-seed0"', "OUT").replace(
        "seed=0, n_train=256)", "seed=0, n_train=48, n_test=48, epochs=2, plots=False)"
    )
    assert "n_train=48" in small and "OUT" in small
    ns = {"OUT": tmp_path / "run"}
    exec(small, ns)
    assert ns["done"].report.models["nmoe"].test_rmse > 0
    assert (tmp_path / "run" / "report.json").is_file()
    assert callable(ns["nmoe"])


def _handler_raising(exc: BaseException) -> argparse.Namespace:
    """Return parsed arguments whose handler raises ``exc``."""

    def handler(args):
        raise exc

    return argparse.Namespace(handler=handler, command="verify", debug=False)


def test_the_exit_code_table_is_the_clis(monkeypatch, capsys):
    """Each code of the README's table is what the CLI returns for a case of that meaning,
    and the CLI returns no code the table lacks."""
    import graybox.verify as verify
    from graybox.cli import _run, main

    table = dict(re.findall(r"^\| (\d+) \| (.*?) \|$", README, re.M))
    reacher = str(REPO / "urdf" / "reacher.urdf")
    produced = {  # code -> (what the table's row says, the code the CLI returned)
        "0": ("success", main(["verify", reacher, "--n", "2"])),
        "2": ("bad argument", main(["verify", reacher, "--n", "0"])),
        "1": ("internal error", _run(_handler_raising(RuntimeError("a bug")))),
        "130": ("Ctrl-C", _run(_handler_raising(KeyboardInterrupt()))),
    }
    assert main(["--version"]) == 0 and main(["verify", "--no-such-flag"]) == 2
    monkeypatch.setitem(verify.TOLERANCES, "aba", 0.0)  # every ABA error is now above it
    produced["3"] = (
        "`graybox verify`: an error above its tolerance",
        main(["verify", reacher, "--n", "2"]),
    )
    assert set(produced) == set(table)
    for code, (meaning, returned) in produced.items():
        assert returned == int(code) and meaning in table[code], (code, returned, table[code])
    err = capsys.readouterr().err
    assert "internal error: RuntimeError: a bug" in err and "interrupted" in err


def test_the_module_table_names_existing_packages():
    rows = re.findall(r"^\| `graybox\..*$", README, re.M)  # the module table's rows
    names = [n for row in rows for n in re.findall(r"`(graybox(?:\.\w+)?)`", row.split("|")[1])]
    assert len(names) >= 12
    for name in names:
        importlib.import_module(name)
