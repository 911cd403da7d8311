"""Build graybox's Pinocchio-on-casadi::SX extension against the installed pin and casadi wheels.

The extension (``native/*.cpp``) is compiled once per (source, pin version, casadi version,
compiler) into graybox's cache, under a file lock so that parallel test workers and processes
share one build. Its translation units compile in parallel; on this project's 2-core machines a
cold build takes about two minutes, a cache hit a few milliseconds.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

from filelock import FileLock

from graybox.cache import cache_dir, content_hash
from graybox.errors import CompilerError

SOURCES = ("dynamics.cpp", "cholesky.cpp", "frames.cpp", "api.cpp")
HEADERS = ("rigid_body.hpp",)
LIB_NAME = "libgraybox_rigid_body.so"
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


def library_path(verbose: bool = False) -> Path:
    """Return the path of the compiled extension, building it first if needed."""
    out_dir = cache_dir("native", build_key())
    lib = out_dir / LIB_NAME
    if lib.is_file():
        return lib
    with FileLock(str(out_dir / "build.lock")):
        if not lib.is_file():
            _build(out_dir, lib, verbose)
    return lib


def _build(out_dir: Path, lib: Path, verbose: bool) -> None:
    prefix, casadi_dir = _site_dirs()
    cxx = _compiler()
    includes = [f"-I{prefix / 'include'}", f"-I{casadi_dir / 'include'}",
                f"-I{casadi_dir / 'include' / 'eigen3'}"]
    common = [cxx, "-std=c++17", "-fPIC", *OPT, *DEFINES, *includes]
    src = _source_dir()
    t0 = time.perf_counter()
    if verbose:
        print(f"graybox: building the Pinocchio-on-CasADi extension in {out_dir} "
              "(once per pin/casadi version; about 2 minutes)", file=sys.stderr)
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
    tmp = lib.with_suffix(f".tmp{os.getpid()}")
    link = [cxx, "-shared", *map(str, objects), "-o", str(tmp),
            f"-L{prefix / 'lib'}", f"-L{casadi_dir}",
            "-lpinocchio_default", "-lboost_serialization", "-lcasadi",
            f"-Wl,-rpath,{prefix / 'lib'}", f"-Wl,-rpath,{casadi_dir}"]
    res = subprocess.run(link, capture_output=True, text=True)
    if res.returncode != 0:
        raise CompilerError(f"linking the extension failed: {' '.join(link)}\n{res.stderr[-4000:]}")
    os.replace(tmp, lib)
    for obj in objects:
        obj.unlink(missing_ok=True)
    if verbose:
        print(f"graybox: extension built in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
