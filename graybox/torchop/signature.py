"""The shape contract shared by both backends, checked before any kernel runs."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as cs
import torch

from graybox.errors import DeviceError, GrayboxError, ShapeError

DTYPES = (torch.float32, torch.float64)


@dataclass(frozen=True)
class Signature:
    """Names and sizes of a casadi.Function's (dense, vector) inputs and outputs."""

    name: str
    in_names: tuple[str, ...]
    in_dims: tuple[int, ...]
    out_names: tuple[str, ...]
    out_dims: tuple[int, ...]

    @classmethod
    def of(cls, fn: cs.Function) -> Signature:
        """Return the signature of ``fn``; every input and output must be a vector."""
        for kind, n, sp in [("input", i, fn.sparsity_in(i)) for i in range(fn.n_in())] + [
            ("output", i, fn.sparsity_out(i)) for i in range(fn.n_out())
        ]:
            if kind == "input" and sp.nnz() != sp.numel():
                raise GrayboxError(f"{fn.name()}: input {n} is sparse; use dense inputs")
            if sp.size2() != 1 and sp.size1() * sp.size2() != 0:
                raise GrayboxError(
                    f"{fn.name()}: {kind} {n} must be a column vector, "
                    f"got {sp.size1()}x{sp.size2()}"
                )
        return cls(
            fn.name(),
            tuple(fn.name_in()),
            tuple(fn.size1_in(i) for i in range(fn.n_in())),
            tuple(fn.name_out()),
            tuple(fn.size1_out(i) for i in range(fn.n_out())),
        )

    def check(self, inputs: Sequence[torch.Tensor]) -> tuple[int | None, torch.dtype, torch.device]:
        """Validate inputs; return (batch size or None if no input is batched, dtype, device).

        Each input is (B, n) or (n,) (shared by the whole batch). All must share one floating
        dtype (float32 or float64), one device and one B.

        Raises:
            ShapeError: naming the input, the expected and the actual shape or dtype.
            DeviceError: (a ShapeError) inputs on different devices, naming both.
        """
        if len(inputs) != len(self.in_dims):
            raise ShapeError(
                f"{self.name}: inputs",
                f"{len(self.in_dims)} tensors ({', '.join(self.in_names)})",
                f"{len(inputs)}",
            )
        batch, dtype, device = None, None, None
        for name, dim, t in zip(self.in_names, self.in_dims, inputs):
            if not isinstance(t, torch.Tensor):
                raise ShapeError(f"{self.name}: input {name!r}", "a torch.Tensor", type(t).__name__)
            if t.dtype not in DTYPES:
                raise ShapeError(
                    f"{self.name}: input {name!r} dtype", "float32 or float64", str(t.dtype)
                )
            if dtype is not None and t.dtype != dtype:
                raise ShapeError(f"{self.name}: input {name!r} dtype", str(dtype), str(t.dtype))
            if device is not None and t.device != device:
                raise DeviceError(f"{self.name}: input {name!r} device", str(device), str(t.device))
            dtype, device = t.dtype, t.device
            if t.ndim == 1 and t.shape[0] == dim:
                continue
            if t.ndim != 2 or t.shape[1] != dim or (batch is not None and t.shape[0] != batch):
                expected = f"({'B' if batch is None else batch}, {dim}) or ({dim},)"
                raise ShapeError(
                    f"{self.name}: input {name!r} shape", expected, str(tuple(t.shape))
                )
            batch = t.shape[0]
        return batch, dtype, device
