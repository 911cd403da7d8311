"""Call graybox's compiled Pinocchio-on-SX extension: a pinocchio.Model in, casadi.Function out."""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import casadi as cs
import pinocchio as pin

from graybox.errors import CompilerError, GrayboxError
from graybox.symbolic.native_build import ABI, library_path


@lru_cache(maxsize=1)
def _lib() -> ctypes.CDLL:
    return load_library(library_path())


def load_library(path: Path) -> ctypes.CDLL:
    """Load the extension at ``path`` and check its ABI string.

    ``path`` must come from :func:`library_path`, which checked it against its manifest: a
    damaged library is never mapped into this process.

    Raises:
        CompilerError: it does not load, lacks the extension's functions, or reports another
            ABI string than :data:`ABI`.
    """
    try:
        lib = ctypes.CDLL(str(path))
        lib.gb_abi.restype = ctypes.c_char_p
        abi = lib.gb_abi()
        ptr = ctypes.POINTER(ctypes.c_void_p)
        lib.gb_rigid_body.argtypes = [
            ctypes.c_char_p,
            ctypes.POINTER(ctypes.c_int),
            ctypes.c_int,
            ptr,
        ]
        lib.gb_integrate.argtypes = [ctypes.c_char_p, ptr]
        lib.gb_free.argtypes = [ctypes.c_void_p]
    except (OSError, AttributeError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise CompilerError(f"cannot load the extension {path}: {first}") from None
    if abi != ABI:
        raise CompilerError(
            f"the extension {path} has ABI {abi!r}, expected {ABI!r}; rerun graybox build-ext"
        )
    return lib


def _take(rc: int, out: ctypes.c_void_p) -> str:
    lib = _lib()
    text = ctypes.string_at(out.value).decode()
    lib.gb_free(out)
    if rc != 0:
        raise GrayboxError(f"Pinocchio-on-SX extension failed: {text}")
    return text


def rigid_body_function(model: pin.Model, frame_ids: Sequence[int]) -> cs.Function:
    """Return ``rigid_body(q, v, tau, p) -> (M, nle, ddq, Minv, J, Jdot_v, frame_pos, ddq_chol,
    Minv_Jt)``.

    See ``native/api.cpp`` for the layout of ``p``; frame quantities are LOCAL_WORLD_ALIGNED,
    six rows (linear, angular) per frame in ``J`` and ``Jdot_v``.
    """
    ids = (ctypes.c_int * max(len(frame_ids), 1))(*frame_ids)
    out = ctypes.c_void_p()
    rc = _lib().gb_rigid_body(model.saveToString().encode(), ids, len(frame_ids), ctypes.byref(out))
    return cs.Function.deserialize(_take(rc, out))


def integrate_function(model: pin.Model) -> cs.Function:
    """Return ``integrate(q, dq) -> q_next``: Pinocchio's configuration integration on SX."""
    out = ctypes.c_void_p()
    rc = _lib().gb_integrate(model.saveToString().encode(), ctypes.byref(out))
    return cs.Function.deserialize(_take(rc, out))
