"""Atomic writes: the whole new content or the old one, ordinary permissions, no leftovers."""

from __future__ import annotations

import pytest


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
