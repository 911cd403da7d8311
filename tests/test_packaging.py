"""The wheel carries everything graybox reads at run time: every module, the extension's C++
sources and header, and the bundled specs and URDFs. (`make wheel-check`, which CI runs,
installs it in a fresh virtual environment outside the checkout and runs the CLI.)"""

from __future__ import annotations

import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BUNDLED = {"graybox.bundled.models": "models", "graybox.bundled.urdf": "urdf"}


def test_pyproject_lists_every_package():
    """[tool.setuptools] packages are exactly the tree's packages plus the bundled folders."""
    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    tree = {
        ".".join(p.parent.relative_to(REPO).parts) for p in (REPO / "graybox").rglob("__init__.py")
    }
    assert set(config["packages"]) == tree | set(BUNDLED)
    assert config["package-dir"] == BUNDLED


def test_wheel_holds_sources_header_specs_and_urdfs(tmp_path):
    """A wheel built from the checkout holds every module, native source and bundled file."""
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            str(REPO),
            "-w",
            str(tmp_path),
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = tmp_path.glob("graybox-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    wanted = {
        str(p.relative_to(REPO))
        for p in (REPO / "graybox").rglob("*")
        if p.suffix in (".py", ".cpp", ".hpp")
    }
    wanted |= {
        f"graybox/bundled/{p.parent.name}/{p.name}"
        for p in [*(REPO / "models").glob("*.toml"), *(REPO / "urdf").glob("*.urdf")]
    }
    assert wanted - names == set()
