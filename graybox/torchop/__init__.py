"""casadi.Function -> batched, differentiable torch callables ("c" and "torch" backends)."""

from __future__ import annotations

import casadi as cs

from graybox.errors import GrayboxError
from graybox.torchop.c_backend import COp
from graybox.torchop.signature import Signature
from graybox.torchop.torch_backend import TorchOp
from graybox.vocabulary import Backend

BACKENDS = {Backend.C.value: COp, Backend.TORCH.value: TorchOp}  # one op class per Backend


def to_torch(fn: cs.Function, backend: str = "c") -> COp | TorchOp:
    """Return a torch-callable of ``fn`` over batched float64/float32 tensors, with autograd.

    Args:
        fn: a casadi Function with vector inputs and outputs (an SX Function for "torch").
        backend: "c" (generated C on the CPU, cached by content hash; the fastest) or "torch"
            (translated torch ops; any device, no compiler needed).

    The callable takes one tensor per input, each (B, n_i) or (n_i,) (shared by the batch),
    and returns one tensor per output, (B, m_j) (or (m_j,) when no input is batched). Both
    backends compute in float64 and cast the outputs back to the inputs' dtype (float32 in,
    float32 out, accurate to float32's precision).

    Raises:
        GrayboxError: an unknown backend, or a Function the backend cannot translate.
        CompilerError: backend "c" without a working C compiler.
    """
    if backend not in BACKENDS:
        raise GrayboxError(f"backend: expected one of {', '.join(BACKENDS)}, got {backend!r}")
    return BACKENDS[backend](fn)


class LazyOp:
    """``to_torch(fn, backend)``, built (compiled) on its first call.

    Its signature and backend are known at once. graybox's white boxes hold one such op per
    contact mode: a model that evaluates every mode through the merged op (a StepBank) never
    calls them, so their C is never generated or compiled (16 modes of a quadruped: most of a
    cold build).
    """

    def __init__(self, fn: cs.Function, backend: str = "c"):
        if backend not in BACKENDS:
            raise GrayboxError(f"backend: expected one of {', '.join(BACKENDS)}, got {backend!r}")
        self.fn, self.backend = fn, backend
        self.signature = Signature.of(fn)
        self._op = None

    @property
    def built(self) -> bool:
        """Whether the op has been built."""
        return self._op is not None

    def __call__(self, *inputs):
        if self._op is None:
            self._op = to_torch(self.fn, self.backend)
        return self._op(*inputs)


__all__ = ["to_torch", "LazyOp", "COp", "TorchOp", "Signature"]
