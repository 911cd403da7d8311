"""Backend "torch": a casadi SX Function's instruction list translated to vectorized torch ops.

Each SX instruction becomes one elementwise torch operation over the batch, so the op runs on
any device torch supports and autograd differentiates it like any other torch code. The
translation is Python source compiled once per Function. Like the "c" backend it computes in
float64 and casts the outputs back to the inputs' dtype.
"""

from __future__ import annotations

import functools
import math

import casadi as cs
import torch

from graybox.errors import GrayboxError
from graybox.torchop.signature import Signature

_BINARY = {
    cs.OP_ADD: "({a} + {b})",
    cs.OP_SUB: "({a} - {b})",
    cs.OP_MUL: "({a} * {b})",
    cs.OP_DIV: "({a} / {b})",
    cs.OP_POW: "_pow({a}, {b})",
    cs.OP_CONSTPOW: "_pow({a}, {b})",
    cs.OP_ATAN2: "_atan2({a}, {b})",
    cs.OP_FMIN: "_fmin({a}, {b})",
    cs.OP_FMAX: "_fmax({a}, {b})",
    cs.OP_LT: "_cmp('lt', {a}, {b})",
    cs.OP_LE: "_cmp('le', {a}, {b})",
    cs.OP_EQ: "_cmp('eq', {a}, {b})",
    cs.OP_NE: "_cmp('ne', {a}, {b})",
    cs.OP_AND: "_cmp('logical_and', {a}, {b})",
    cs.OP_OR: "_cmp('logical_or', {a}, {b})",
    cs.OP_IF_ELSE_ZERO: "_ifz({a}, {b})",
    cs.OP_COPYSIGN: "_copysign({a}, {b})",
    cs.OP_FMOD: "_fmod({a}, {b})",
    cs.OP_HYPOT: "_hypot({a}, {b})",
}
_UNARY = {
    cs.OP_ASSIGN: "{a}",
    cs.OP_NEG: "(-{a})",
    cs.OP_SQ: "({a} * {a})",
    cs.OP_TWICE: "(2.0 * {a})",
    cs.OP_INV: "(1.0 / {a})",
    cs.OP_NOT: "_cmp('eq', {a}, 0.0)",
    **{
        op: f"_u('{name}', {{a}})"
        for op, name in [
            (cs.OP_EXP, "exp"),
            (cs.OP_LOG, "log"),
            (cs.OP_SQRT, "sqrt"),
            (cs.OP_SIN, "sin"),
            (cs.OP_COS, "cos"),
            (cs.OP_TAN, "tan"),
            (cs.OP_ASIN, "asin"),
            (cs.OP_ACOS, "acos"),
            (cs.OP_ATAN, "atan"),
            (cs.OP_SINH, "sinh"),
            (cs.OP_COSH, "cosh"),
            (cs.OP_TANH, "tanh"),
            (cs.OP_ASINH, "asinh"),
            (cs.OP_ACOSH, "acosh"),
            (cs.OP_ATANH, "atanh"),
            (cs.OP_FABS, "abs"),
            (cs.OP_FLOOR, "floor"),
            (cs.OP_CEIL, "ceil"),
            (cs.OP_ERF, "erf"),
            (cs.OP_SIGN, "sign"),
            (cs.OP_LOG1P, "log1p"),
            (cs.OP_EXPM1, "expm1"),
        ]
    },
}
_MATH = {"abs": abs, "sign": lambda a: float((a > 0) - (a < 0))}


def _u(name, a):
    if isinstance(a, torch.Tensor):
        return getattr(torch, name)(a)
    return float(_MATH.get(name, getattr(math, name, None))(a))


def _t(a, like):
    return (
        a
        if isinstance(a, torch.Tensor)
        else torch.as_tensor(a, dtype=like.dtype, device=like.device)
    )


def _like(a, b):
    return a if isinstance(a, torch.Tensor) else b


def _pair(fn, a, b):
    ref = _like(a, b)
    if not isinstance(ref, torch.Tensor):
        return float(fn(torch.tensor(a, dtype=torch.float64), torch.tensor(b, dtype=torch.float64)))
    return fn(_t(a, ref), _t(b, ref))


# Binary functions of mixed tensor/float operands, by the names the generated code uses.
_PAIRS = {
    "_pow": torch.pow,
    "_atan2": torch.atan2,
    "_fmin": torch.minimum,
    "_fmax": torch.maximum,
    "_copysign": torch.copysign,
    "_fmod": torch.fmod,
    "_hypot": torch.hypot,
}


def _cmp(name, a, b):
    ref = _like(a, b)
    if not isinstance(ref, torch.Tensor):
        return float(getattr(torch, name)(torch.tensor(a), torch.tensor(b)))
    return getattr(torch, name)(_t(a, ref), _t(b, ref)).to(ref.dtype)


def _ifz(cond, value):
    if not isinstance(cond, torch.Tensor):
        return value if cond != 0 else 0.0
    return torch.where(
        cond != 0, _t(value, cond), torch.zeros((), dtype=cond.dtype, device=cond.device)
    )


_RUNTIME = {n: g for n, g in globals().items() if n.startswith("_") and callable(g)}
_RUNTIME.update({name: functools.partial(_pair, fn) for name, fn in _PAIRS.items()})


def translate(fn: cs.Function) -> str:
    """Return Python source of ``def run(inputs) -> list of output column lists``."""
    if not fn.is_a("SXFunction"):
        raise GrayboxError(
            f"{fn.name()}: the torch backend needs an SX Function; use fn.expand() first"
        )
    sig = Signature.of(fn)
    lines = ["def run(inputs):"]
    outs = [[None] * d for d in sig.out_dims]
    for k in range(fn.n_instructions()):
        op, ins, o = fn.instruction_id(k), fn.instruction_input(k), fn.instruction_output(k)
        if op == cs.OP_INPUT:
            lines.append(f"    w{o[0]} = inputs[{ins[0]}][:, {ins[1]}]")
        elif op == cs.OP_OUTPUT:
            lines.append(f"    o{o[0]}_{o[1]} = w{ins[0]}")
            outs[o[0]][o[1]] = f"o{o[0]}_{o[1]}"
        elif op == cs.OP_CONST:
            lines.append(f"    w{o[0]} = {_literal(fn.instruction_constant(k))}")
        elif op == cs.OP_PARAMETER:
            raise GrayboxError(f"{fn.name()}: free parameters are not supported")
        elif op in _BINARY:
            lines.append(f"    w{o[0]} = " + _BINARY[op].format(a=f"w{ins[0]}", b=f"w{ins[1]}"))
        elif op in _UNARY:
            lines.append(f"    w{o[0]} = " + _UNARY[op].format(a=f"w{ins[0]}"))
        else:
            raise GrayboxError(f"{fn.name()}: casadi operation {op} has no torch translation")
    cols = ", ".join("[" + ", ".join(c or "0.0" for c in col) + "]" for col in outs)
    lines.append(f"    return [{cols}]")
    return "\n".join(lines)


def _literal(value: float) -> str:
    value = float(value)
    return repr(value) if math.isfinite(value) else f"float({str(value)!r})"


class TorchOp:
    """A casadi SX Function evaluated with torch operations (any device, autograd included)."""

    backend = "torch"

    def __init__(self, fn: cs.Function):
        self.signature = Signature.of(fn)
        self.fn = fn  # the casadi Function this op evaluates
        if not fn.is_a("SXFunction"):  # e.g. a looped step (MX): inline it as SX
            fn = fn.expand()
        if fn.is_a("SXFunction"):  # outputs by row, not by nonzero: densify them
            ins = fn.sx_in()
            fn = cs.Function(
                fn.name(), ins, [cs.densify(o) for o in fn.call(ins)], fn.name_in(), fn.name_out()
            )
        namespace = dict(_RUNTIME, torch=torch, float=float)
        exec(compile(translate(fn), f"<graybox-torch:{fn.name()}>", "exec"), namespace)
        self._run = namespace["run"]

    def __call__(self, *inputs: torch.Tensor):
        """Evaluate on (B, n) or (n,) tensors; return one tensor per output, (B, m) or (m,).

        The instructions run in float64 (where the device has it) and the outputs are cast
        back to the inputs' dtype: rigid-body dynamics in float32 loses whole digits (the
        contact-space inertia of two contacts on one foot is nearly singular) or gives NaN.
        The casts are differentiable, so gradients reach float32 inputs as float32.
        """
        batch, dtype, device = self.signature.check(inputs)
        work = compute_dtype(device)
        rows = 1 if batch is None else batch
        cols = [(t.reshape(1, -1) if t.ndim == 1 else t).to(work) for t in inputs]
        results = []
        for columns, dim in zip(self._run(cols), self.signature.out_dims):
            full = [
                c.expand(rows) if isinstance(c, torch.Tensor) and c.shape[0] != rows else c
                for c in columns
            ]
            full = [
                c
                if isinstance(c, torch.Tensor)
                else torch.full((rows,), c, dtype=work, device=device)
                for c in full
            ]
            out = (
                torch.stack(full, dim=1) if dim else torch.zeros(rows, 0, dtype=work, device=device)
            ).to(dtype)
            results.append(out if batch is not None else out[0])
        return results[0] if len(results) == 1 else tuple(results)


def compute_dtype(device: torch.device) -> torch.dtype:
    """Return the dtype the torch backend computes in on ``device``: float64 where supported.

    Apple's MPS has no float64; there the backend computes in float32.
    """
    return torch.float32 if device.type == "mps" else torch.float64
