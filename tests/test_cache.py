"""Cached libraries are checked before they are loaded, and rebuilt when damaged.

The kernels are tiny casadi Functions (their op library compiles in well under a second); the
Pinocchio extension is replaced by a fake: a four-function C library built by a monkeypatched
``native_build._build``. Every test runs in an empty temporary cache.
"""

from __future__ import annotations

import json
import logging
import os
import shutil
import subprocess

import casadi as cs
import pytest
import torch

from graybox.cache import MANIFEST, cached_library, file_sha256, install_library
from graybox.cli import main
from graybox.errors import CompilerError
from graybox.symbolic import extension, native_build
from graybox.torchop import c_backend, to_torch

FAKE_EXTENSION = r"""
const char* gb_abi(void) { return "ABI"; }
int gb_rigid_body(void) { return 1; }
int gb_integrate(void) { return 1; }
void gb_free(void* p) { (void)p; }
"""


def _scale(factor: float, name: str) -> cs.Function:
    """Return ``name(x[3]) -> factor * x``: ops of one signature that differ in their values."""
    x = cs.SX.sym("x", 3)
    return cs.Function(name, [x], [factor * x])


def _op_library(fn: cs.Function):
    """Compile ``fn``'s op library into the cache without loading it; return (path, key)."""
    return c_backend.compile_library(c_backend.generate_source(fn))


def test_truncated_op_library_is_rebuilt_not_loaded(tmp_cache):
    """A half-truncated cached op.so is rebuilt before anything maps it (it used to SIGBUS)."""
    fn = _scale(2.0, "double")
    lib, key = _op_library(fn)
    size = lib.stat().st_size
    os.truncate(lib, size // 2)
    op = to_torch(fn, "c")
    x = torch.ones(4, 3, dtype=torch.float64)
    torch.testing.assert_close(op(x), 2 * x)
    assert cached_library(op.library.parent, key) == op.library
    assert op.library.stat().st_size == size


def test_op_library_swapped_for_another_op_runs_the_right_code(tmp_cache):
    """An op library overwritten by another op's is rebuilt, and this process runs the rebuilt
    code: the damaged file is never loaded, so no stale library stays cached under its path."""
    double, triple = _scale(2.0, "double"), _scale(3.0, "triple")
    lib, _ = _op_library(double)
    other = to_torch(triple, "c")
    shutil.copyfile(other.library, lib)
    op = to_torch(double, "c")
    x = torch.ones(2, 3, dtype=torch.float64)
    torch.testing.assert_close(op(x), 2 * x)
    torch.testing.assert_close(other(x), 3 * x)


def test_op_library_without_manifest_is_rebuilt(tmp_cache, monkeypatch):
    """An entry whose manifest is missing (a crash mid-build, an older graybox) is rebuilt."""
    fn = _scale(2.0, "double")
    lib, key = _op_library(fn)
    (lib.parent / MANIFEST).unlink()
    calls = []
    compile_ = c_backend._compile
    monkeypatch.setattr(c_backend, "_compile", lambda *a: calls.append(a) or compile_(*a))
    again, _ = _op_library(fn)
    assert len(calls) == 1 and cached_library(again.parent, key) == again
    _op_library(fn)
    assert len(calls) == 1  # and an intact entry is reused


def test_manifest_rejects_any_mismatch(tmp_path):
    """cached_library accepts the recorded file only: same key, size, sha256, and folder."""
    src = tmp_path / "lib.tmp"
    src.write_bytes(b"\x7fELF" + bytes(100))
    lib = install_library(tmp_path, src, "op", "k1")
    assert lib.name == f"op-{file_sha256(lib)[:16]}.so" and not src.exists()
    assert cached_library(tmp_path, "k1") == lib
    assert cached_library(tmp_path, "k2") is None
    entry = json.loads((tmp_path / MANIFEST).read_text())
    for change in ({"size": 99}, {"sha256": "0" * 64}, {"library": "../" + lib.name}, {"key": 1}):
        (tmp_path / MANIFEST).write_text(json.dumps({**entry, **change}))
        assert cached_library(tmp_path, "k1") is None, change
    (tmp_path / MANIFEST).write_text("{not json")
    assert cached_library(tmp_path, "k1") is None


def test_install_refuses_a_build_that_is_not_a_library(tmp_path):
    """An empty build output is refused with CompilerError and leaves nothing behind."""
    src = tmp_path / "lib.tmp"
    src.write_bytes(b"")
    with pytest.raises(CompilerError, match="no shared library"):
        install_library(tmp_path, src, "op", "k1")
    assert list(tmp_path.iterdir()) == []


def _error_line(capsys) -> str:
    """Return build-ext's one error line; the other stderr lines are its progress log."""
    err = capsys.readouterr().err.strip().splitlines()
    errors = [line for line in err if line.startswith("graybox build-ext: error:")]
    assert len(errors) == 1 and err[-1] == errors[0], err
    assert all(line.startswith("graybox: ") for line in err[:-1]), err
    return errors[0]


@pytest.fixture
def fake_extension(tmp_cache, monkeypatch):
    """Replace the extension's 3-minute build by a tiny C library; return the build calls.

    Set ``calls.abi`` (the ABI string it reports) or ``calls.empty`` (an empty output) first.
    """
    cc = shutil.which("cc") or shutil.which("gcc")

    class Calls(list):
        abi, empty = native_build.ABI.decode(), False

    calls = Calls()

    def build(out_dir):
        calls.append(out_dir)
        tmp = out_dir / f"{native_build.STEM}.tmp{os.getpid()}"
        if calls.empty:
            tmp.write_bytes(b"")
            return tmp
        src = out_dir / "fake.c"
        src.write_text(FAKE_EXTENSION.replace("ABI", calls.abi))
        subprocess.run([cc, "-shared", "-fPIC", str(src), "-o", str(tmp)], check=True)
        return tmp

    monkeypatch.setattr(native_build, "build_key", lambda: "fake-key")
    monkeypatch.setattr(native_build, "_build", build)
    return calls


@pytest.mark.parametrize("damage", ["truncate", "empty", "no manifest"])
def test_damaged_extension_is_rebuilt(fake_extension, damage):
    """A truncated, emptied or unrecorded extension is rebuilt instead of being returned."""
    lib = native_build.library_path()
    assert native_build.library_path() == lib and len(fake_extension) == 1
    if damage == "no manifest":
        (lib.parent / MANIFEST).unlink()
    else:
        os.truncate(lib, lib.stat().st_size // 2 if damage == "truncate" else 0)
    again = native_build.library_path()
    assert len(fake_extension) == 2
    native_build.check_cached(again)
    assert extension.load_library(again).gb_abi() == native_build.ABI


def test_build_ext_leaves_no_empty_library_and_exits_2(fake_extension, capsys):
    """`graybox build-ext` whose build produces an empty file: one line, exit 2, nothing kept."""
    fake_extension.empty = True
    assert main(["build-ext"]) == 2
    assert "no shared library" in _error_line(capsys)
    folder = fake_extension[0]
    assert not list(folder.glob("*.so*")) and not (folder / MANIFEST).exists()


def test_build_ext_refuses_a_build_with_the_wrong_abi(fake_extension, capsys):
    """A build whose gb_abi() is not graybox's fails the fresh-process probe: exit 2, not cached."""
    fake_extension.abi = "graybox-rigid-body/0"
    assert main(["build-ext"]) == 2
    line = _error_line(capsys)
    assert "ABI" in line and "graybox-rigid-body/0" in line
    assert not (fake_extension[0] / MANIFEST).exists()


def test_build_ext_verifies_the_library_it_leaves(fake_extension, monkeypatch, capsys):
    """build-ext checks the returned library against its manifest (before loading it)."""
    real = native_build.library_path

    def damaged_after_return():
        lib = real()
        os.truncate(lib, 10)
        return lib

    monkeypatch.setattr(native_build, "library_path", damaged_after_return)
    assert main(["build-ext"]) == 2
    assert "does not match its manifest" in _error_line(capsys)


def test_build_progress_goes_through_logging_and_the_cli_prints_it(fake_extension, capsys, caplog):
    """The build announces itself on the "graybox" logger and prints nothing itself; the CLI
    prints those records to stderr."""
    caplog.set_level(logging.INFO, logger="graybox")
    native_build.library_path()
    assert capsys.readouterr().err == ""
    assert any(
        "building the Pinocchio-on-CasADi extension" in r.getMessage() for r in caplog.records
    )
    (fake_extension[0] / MANIFEST).unlink()  # force a second build, through the CLI
    assert main(["build-ext"]) == 0
    out, err = capsys.readouterr()
    assert "graybox: building the Pinocchio-on-CasADi extension" in err and "2 minutes" in err
    assert out.startswith("extension: ") and len(fake_extension) == 2
