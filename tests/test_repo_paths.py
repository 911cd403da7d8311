"""No tracked file names a path of the machine that wrote it (the repository's own absolute
path, or the Python environment's: e.g. a mesh resolved into site-packages)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def tracked_files() -> list[Path]:
    if shutil.which("git") is None or not (REPO / ".git").exists():
        pytest.skip("not a git checkout")
    out = subprocess.run(
        ["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True
    ).stdout
    return [REPO / p for p in out.decode().split("\0") if p]


def test_no_tracked_file_names_this_machines_paths():
    roots = {str(REPO) + "/", str(Path(sys.prefix).resolve()) + "/"}
    offenders = []
    for path in tracked_files():
        if not path.is_file() or path.stat().st_size > 5_000_000:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # binary (figures, archives)
        offenders += [f"{path.relative_to(REPO)}: {root}" for root in roots if root in text]
    assert not offenders, offenders
