"""Build graybox's Pinocchio-on-casadi::SX extension against the installed pin and casadi wheels.

The extension (``native/*.cpp``) is compiled once per (source, pin version, casadi version,
compiler) into graybox's cache, under a file lock so that parallel test workers and processes
share one build. Its translation units compile in parallel; on this project's 2-core machines a
cold build takes about two minutes. A new build is loaded once in a fresh process (checking its
ABI string) before it is cached; a cached one is checked against its manifest (size, sha256)
before it is loaded, and rebuilt if damaged (:mod:`graybox.cache`).
"""

from __future__ import annotations

import logging
import os
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

from filelock import FileLock

from graybox.cache import cache_dir, cached_library, content_hash, install_library
from graybox.errors import CompilerError

SOURCES = ("dynamics.cpp", "cholesky.cpp", "frames.cpp", "api.cpp")
HEADERS = ("rigid_body.hpp",)
STEM = "libgraybox_rigid_body"  # the library is STEM-<sha16>.so (see graybox.cache)
ABI = b"graybox-rigid-body/3"  # what the library's gb_abi() returns; bump with api.cpp's
_PROBE = (
    "import ctypes, sys; lib = ctypes.CDLL(sys.argv[1]); "
    "lib.gb_abi.restype = ctypes.c_char_p; sys.stdout.write(lib.gb_abi().decode())"
)
_log = logging.getLogger(__name__)
# The compile definitions that pinocchio's CMake config exports to its users.
DEFINES = (
    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
    "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
)
# The extension only builds expression graphs once per robot: compile speed beats run speed.
OPT = ("-O0",)


def _source_dir() -> Path:
    return Path(__file__).with_name("native")


def _site_dirs() -> tuple[Path, Path]:
    """Return (cmeel prefix, casadi package dir) of the running interpreter's wheels."""
    import casadi

    casadi_dir = Path(casadi.__file__).parent
    purelib = Path(sysconfig.get_paths()["purelib"])
    for base in (purelib, casadi_dir.parent):
        prefix = base / "cmeel.prefix"
        if (prefix / "include" / "pinocchio").is_dir():
            return prefix, casadi_dir
    raise CompilerError("cannot find Pinocchio's headers (cmeel.prefix) next to the pin wheel")


def _compiler() -> str:
    cxx = os.environ.get("CXX") or shutil.which("g++") or shutil.which("c++")
    if not cxx:
        raise CompilerError(
            "no C++ compiler found (set CXX or install g++): it is needed once, to build "
            "graybox's Pinocchio-on-CasADi extension"
        )
    return cxx


def build_key() -> str:
    """Return the cache key: sources, flags, and the pin/casadi/compiler versions."""
    import casadi
    import pinocchio

    src = _source_dir()
    cxx = _compiler()
    version = subprocess.run([cxx, "--version"], capture_output=True, text=True).stdout
    chunks = [(src / name).read_text() for name in SOURCES + HEADERS]
    return content_hash(*chunks, *DEFINES, *OPT, pinocchio.__version__, casadi.__version__, version)


def library_path() -> Path:
    """Return the path of the compiled extension, building it first if needed.

    A cached build is used only if its manifest checks out (see :mod:`graybox.cache`): a
    truncated, emptied or replaced library, or one without a manifest, is rebuilt. Progress
    is reported at INFO level on the "graybox" logger (the CLI prints it to stderr).
    """
    key = build_key()
    out_dir = cache_dir("native", key)
    lib = cached_library(out_dir, key)
    if lib is not None:
        return lib
    with FileLock(str(out_dir / "build.lock")):
        lib = cached_library(out_dir, key)
        if lib is None:
            t0 = time.perf_counter()
            _log.info(
                "building the Pinocchio-on-CasADi extension in %s (once per pin/casadi "
                "version; about 2 minutes)",
                out_dir,
            )
            lib = install_library(out_dir, _build(out_dir), STEM, key, check=probe_abi)
            _log.info("extension built in %.0f s", time.perf_counter() - t0)
    return lib


def check_cached(lib: Path) -> None:
    """Check that ``lib`` is the intact library its folder's manifest records.

    Raises:
        CompilerError: it is not (damaged or replaced since it was built).
    """
    if cached_library(lib.parent, build_key()) != lib:
        raise CompilerError(
            f"the extension {lib} does not match its manifest (damaged or "
            "replaced); rerun graybox build-ext"
        )


def probe_abi(lib: Path) -> None:
    """Load ``lib`` in a fresh Python process and check its ABI string.

    A fresh process, because a damaged library can kill the process that maps it (SIGBUS).

    Raises:
        CompilerError: it does not load there, or reports another ABI than :data:`ABI`.
    """
    res = subprocess.run(
        [sys.executable, "-I", "-c", _PROBE, str(lib)], capture_output=True, text=True, timeout=300
    )
    if res.returncode != 0:
        lines = res.stderr.strip().splitlines()
        why = lines[-1] if lines else f"exit code {res.returncode}"
        raise CompilerError(f"the built extension {lib.name} does not load: {why}")
    if res.stdout != ABI.decode():
        raise CompilerError(
            f"the built extension {lib.name} has ABI {res.stdout!r}, expected {ABI.decode()!r}"
        )


def _build(out_dir: Path) -> Path:
    """Compile and link the extension into a temporary file in ``out_dir``; return its path."""
    prefix, casadi_dir = _site_dirs()
    cxx = _compiler()
    objects = _compile_objects(out_dir, cxx, prefix, casadi_dir)
    tmp = out_dir / f"{STEM}.tmp{os.getpid()}"
    link = [
        cxx,
        "-shared",
        *map(str, objects),
        "-o",
        str(tmp),
        f"-L{prefix / 'lib'}",
        f"-L{casadi_dir}",
        "-lpinocchio_default",
        "-lboost_serialization",
        "-lcasadi",
        f"-Wl,-rpath,{prefix / 'lib'}",
        f"-Wl,-rpath,{casadi_dir}",
    ]
    res = subprocess.run(link, capture_output=True, text=True)
    for obj in objects:
        obj.unlink(missing_ok=True)
    if res.returncode != 0:
        tmp.unlink(missing_ok=True)
        raise CompilerError(f"linking the extension failed: {' '.join(link)}\n{res.stderr[-4000:]}")
    return tmp


def _compile_objects(out_dir: Path, cxx: str, prefix: Path, casadi_dir: Path) -> list[Path]:
    """Compile the translation units in parallel; return the object files."""
    includes = [
        f"-I{prefix / 'include'}",
        f"-I{casadi_dir / 'include'}",
        f"-I{casadi_dir / 'include' / 'eigen3'}",
    ]
    common = [cxx, "-std=c++17", "-fPIC", *OPT, *DEFINES, *includes]
    src = _source_dir()
    procs, objects = [], []
    for name in SOURCES:
        obj = out_dir / (name + ".o")
        objects.append(obj)
        cmd = [*common, "-c", str(src / name), "-o", str(obj)]
        procs.append((cmd, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)))
    try:
        for cmd, proc in procs:
            out, _ = proc.communicate()
            if proc.returncode != 0:
                tail = out.decode(errors="replace")[-4000:]
                raise CompilerError(f"compiling the extension failed: {' '.join(cmd)}\n{tail}")
    finally:
        for _, proc in procs:  # a failure (or Ctrl-C) leaves no compiler running
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    return objects
