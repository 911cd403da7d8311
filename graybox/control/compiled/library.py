"""Compile a rollout's C source into graybox's cache, and call its ``gb_rollout`` on tensors.

The same toolchain as the white-box ops (:mod:`graybox.torchop.c_backend`: the system C
compiler and its flags, a content-addressed cache checked before loading), with two changes:
``-O1`` (the Hopper NMOE's rollout compiled in 5 s instead of 7 s and ran no slower than at
``-O2``), and glibc's vector math library where it links (``-DGB_MVEC -lmvec``; otherwise the
scalar libm on each lane).

``costs`` can split the K samples over threads (:mod:`graybox.torchop.threads`): each
runs ``gb_rollout`` on its own share of whole lane blocks. A sample's cost is computed on
its own SIMD lane whatever block it is in, so every thread count gives the same costs bit
for bit.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
import torch

from graybox.control.compiled.lanes import LANES
from graybox.errors import CompilerError
from graybox.torchop.c_backend import CFLAGS, compile_library, load_checked
from graybox.torchop.threads import check_threads, get_threads, run_shares, shares

FLAGS = (*CFLAGS, "-O1")  # the last -O wins
MVEC = ("-DGB_MVEC", "-lmvec")


def compile_rollout(source: str) -> tuple[Path, str]:
    """Compile ``source`` (its ``gb_key`` returning "KEY") into the cache; return (path, key).

    Raises:
        CompilerError: no C compiler, or the source does not compile.
    """
    return compile_library(
        source, name="rollout", flags=FLAGS, links=(MVEC, ()), hint="plan with compiled=False"
    )


class RolloutLibrary:
    """A compiled ``gb_rollout``: the summed running cost of K sampled input sequences.

    Args:
        source: the C source (:func:`graybox.control.compiled.lanes.generate`).
        ns, nu: sizes of the planning state [x; alive] and of the input.
        threads: threads that share the K samples of one call (None: graybox's setting at
            the call, :func:`graybox.torchop.threads.get_threads`; 1: the calling thread).
    """

    def __init__(self, source: str, ns: int, nu: int, threads: int | None = None):
        self.threads = None if threads is None else check_threads(threads, "rollout threads")
        self.path, self.key = compile_rollout(source)
        self.ns, self.nu = ns, nu
        self._lib = load_checked(self.path, self.key)
        p = ctypes.c_void_p
        self._lib.gb_rollout.argtypes = [ctypes.c_longlong, ctypes.c_longlong, p, p, p, p]

    def costs(self, x0: torch.Tensor, u: torch.Tensor, constants: np.ndarray) -> torch.Tensor:
        """Return each sample's summed cost (K,), float64.

        Args:
            x0: the start state, shape (nx,).
            u: the inputs, shape (K, T, nu), physical units.
            constants: the step's constants, in the source's order.
        """
        x0 = x0.detach().to("cpu", torch.float64).contiguous().reshape(-1)
        u = u.detach().to("cpu", torch.float64).contiguous()
        K, T, nu = u.shape
        if x0.numel() != self.ns - 1 or nu != self.nu:
            raise CompilerError(
                f"rollout of state {self.ns - 1} and input {self.nu}, given {x0.numel()} and {nu}"
            )
        out = torch.empty(K, dtype=torch.float64)
        k = np.ascontiguousarray(constants, dtype=float)
        parts = shares(K, self.threads or get_threads(), LANES)

        def run(start: int, n: int) -> int:
            u_at = u.data_ptr() + start * T * nu * 8
            return self._lib.gb_rollout(
                n, T, x0.data_ptr(), u_at, k.ctypes.data, out.data_ptr() + start * 8
            )

        codes = run_shares(run, parts)  # none when K = 0
        if any(codes):
            raise CompilerError(f"{self.path}: gb_rollout failed (codes {codes})")
        return out
