"""C source of a whole MPPI rollout: a planning step's SX instructions on SIMD lanes, looped.

CasADi's own C code evaluates one sample at a time, one scalar per instruction. Here every
SX instruction of ``plan(s, u) -> (s_next, c)`` becomes one operation on a GCC vector of
:data:`LANES` doubles, so that one pass of the step advances that many of the K samples
(AVX2's four doubles on x86-64). ``gb_rollout`` loops over the K samples in blocks of lanes
and over the T steps, summing each sample's costs in step order, as pytorch_mppi does.

The numeric constants of the step (the weights, the normalizer, theta) are not written into
the source: ``gb_rollout`` reads them from an array, in the order :func:`generate` returns
them. A refit model of the same structure (every fitted value changed) then has the same
source and reuses the compiled library; only the array changes.

Elementary functions (exp, expm1, sin, cos, tanh, ...) call glibc's vector math library
(libmvec, AVX2, glibc >= 2.35) when ``GB_MVEC`` is defined, and the scalar libm on each lane
otherwise. ``fmin``, ``fmax`` and ``if_else_zero`` keep C's semantics (NaN dropped, a false
branch's NaN masked), as CasADi's own C code does.
"""

from __future__ import annotations

import re

import casadi as cs
import numpy as np

from graybox.errors import GrayboxError

LANES = 4  # doubles per vector: AVX2's 256 bits (8 measured 3.6x slower, compiling 4x longer)
CHUNK = 2000  # instructions per C function (one function of 24k compiled 1.4x longer)

_BINARY = {
    cs.OP_ADD: "{a} + {b}",
    cs.OP_SUB: "{a} - {b}",
    cs.OP_MUL: "{a} * {b}",
    cs.OP_DIV: "{a} / {b}",
    cs.OP_LT: "gb_bool({a} < {b})",
    cs.OP_LE: "gb_bool({a} <= {b})",
    cs.OP_EQ: "gb_bool({a} == {b})",
    cs.OP_NE: "gb_bool({a} != {b})",
    cs.OP_AND: "gb_bool(({a} != 0) & ({b} != 0))",
    cs.OP_OR: "gb_bool(({a} != 0) | ({b} != 0))",
    cs.OP_IF_ELSE_ZERO: "gb_mask({a} != 0, {b})",
    cs.OP_FMIN: "gb_fmin({a}, {b})",
    cs.OP_FMAX: "gb_fmax({a}, {b})",
    cs.OP_POW: "gb_pow({a}, {b})",
    cs.OP_CONSTPOW: "gb_pow({a}, {b})",
    cs.OP_ATAN2: "gb_atan2({a}, {b})",
    cs.OP_COPYSIGN: "gb_copysign({a}, {b})",
    cs.OP_FMOD: "gb_fmod({a}, {b})",
    cs.OP_HYPOT: "gb_hypot({a}, {b})",
}
_UNARY = {
    cs.OP_ASSIGN: "{a}",
    cs.OP_NEG: "-{a}",
    cs.OP_SQ: "{a} * {a}",
    cs.OP_TWICE: "{a} + {a}",
    cs.OP_INV: "gb_one() / {a}",
    cs.OP_NOT: "gb_bool({a} == 0)",
    cs.OP_FABS: "gb_fabs({a})",
    cs.OP_SQRT: "gb_sqrt({a})",
    cs.OP_SIGN: "gb_sign({a})",
    **{
        getattr(cs, f"OP_{name.upper()}"): f"gb_{name}({{a}})"
        for name in (
            "exp",
            "log",
            "sin",
            "cos",
            "tan",
            "asin",
            "acos",
            "atan",
            "sinh",
            "cosh",
            "tanh",
            "asinh",
            "acosh",
            "atanh",
            "floor",
            "ceil",
            "erf",
            "log1p",
            "expm1",
        )
    },
}
_MVEC = ("exp", "log", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh")
_MVEC += ("asinh", "acosh", "atanh", "erf", "log1p", "expm1")
_SCALAR = ("floor", "ceil")
_SCALAR2 = ("pow", "atan2", "copysign", "fmod", "hypot")

_PRELUDE = r"""
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GB_L LANES_VALUE
typedef double gbv __attribute__((vector_size(8 * GB_L)));
typedef long long gbm __attribute__((vector_size(8 * GB_L)));

const char* gb_key(void) { return "KEY"; }

#define gb_splat(a) ((gbv){SPLAT})
static inline gbv gb_one(void) { return gb_splat(1.0); }
static inline gbv gb_bool(gbm m) { return (gbv)(m & (gbm)gb_one()); }
static inline gbv gb_mask(gbm m, gbv a) { return (gbv)(m & (gbm)a); }
static inline gbv gb_select(gbm m, gbv a, gbv b) { return (gbv)((m & (gbm)a) | (~m & (gbm)b)); }
/* C's fmin/fmax: a NaN operand is dropped */
static inline gbv gb_fmax(gbv a, gbv b) { return gb_select((a < b) | (a != a), b, a); }
static inline gbv gb_fmin(gbv a, gbv b) { return gb_select((b < a) | (a != a), b, a); }
static inline gbv gb_fabs(gbv a) { return (gbv)((gbm)a & ~(gbm)gb_splat(-0.0)); }
static inline gbv gb_sign(gbv a) {
  gbv z = gb_splat(0.0);
  return gb_bool(a > z) - gb_bool(a < z) + gb_mask(a != a, a);
}
#define GB_SCALAR(f) \
  static inline gbv gb_##f(gbv a) { \
    gbv r; for (int l = 0; l < GB_L; ++l) r[l] = f(a[l]); return r; }
GB_SCALAR(sqrt)
#define GB_SCALAR2(f) \
  static inline gbv gb_##f(gbv a, gbv b) { \
    gbv r; for (int l = 0; l < GB_L; ++l) r[l] = f(a[l], b[l]); return r; }
#if defined(GB_MVEC) && GB_L == 4 && defined(__AVX2__)
#define GB_VECTOR(f) \
  gbv _ZGVdN4v_##f(gbv); \
  static inline gbv gb_##f(gbv a) { return _ZGVdN4v_##f(a); }
#else
#define GB_VECTOR(f) GB_SCALAR(f)
#endif
"""

_DRIVER = r"""
/* cost[k] = sum_t c(s_t+1) over the T steps of sample k from s_0 = [x0; 1], inputs
   U[(k T + t) nu + j]; constants k_[i] in generate()'s order. Returns 0. */
int gb_rollout(long long K, long long T, const double* x0, const double* U, const double* k_,
               double* cost) {
  for (long long kb = 0; kb < K; kb += GB_L) {
    gbv s[GB_NS], s_next[GB_NS], u[GB_NU], c, total = gb_splat(0.0);
    long long row[GB_L];
    for (int l = 0; l < GB_L; ++l) row[l] = kb + l < K ? kb + l : K - 1;
    for (int i = 0; i < GB_NS - 1; ++i) s[i] = gb_splat(x0[i]);
    s[GB_NS - 1] = gb_one();
    for (long long t = 0; t < T; ++t) {
      for (int j = 0; j < GB_NU; ++j)
        for (int l = 0; l < GB_L; ++l) u[j][l] = U[(row[l] * T + t) * GB_NU + j];
      gb_plan(s, u, s_next, &c, k_);
      total = total + c;
      memcpy(s, s_next, sizeof(s));
    }
    for (int l = 0; l < GB_L && kb + l < K; ++l) cost[kb + l] = total[l];
  }
  return 0;
}
"""


class NoLaneForm(GrayboxError):
    """A planning step with an instruction that the lane code generator has no form of."""


def generate(plan: cs.Function, lanes: int = LANES, chunk: int = CHUNK) -> tuple[str, np.ndarray]:
    """Return (C source, constants) of ``gb_rollout`` for ``plan(s, u) -> (s_next, c)``.

    Args:
        plan: an SX Function of s (ns) and u (nu) to s_next (ns) and c (1), dense outputs.
        lanes: doubles per vector.
        chunk: instructions per C function (0: one function, its work values in locals).

    Returns:
        The source (its ``gb_key`` returns the placeholder "KEY") and the constants it reads,
        float64, shape (n_constants,).

    Raises:
        NoLaneForm: ``plan`` is not an SX Function, or holds an operation without a lane form.
    """
    if not plan.is_a("SXFunction"):
        raise NoLaneForm(f"{plan.name()}: the lane code needs an SX Function")
    ns, nu = plan.size1_in(0), plan.size1_in(1)
    body, constants = [], []
    for k in range(plan.n_instructions()):
        op, ins, out = plan.instruction_id(k), plan.instruction_input(k), plan.instruction_output(k)
        if op == cs.OP_INPUT:
            body.append(f"w{out[0]} = {('s', 'u')[ins[0]]}[{ins[1]}];")
        elif op == cs.OP_OUTPUT:
            body.append(f"{('s_next', 'c')[out[0]]}[{out[1]}] = w{ins[0]};")
        elif op == cs.OP_CONST:
            body.append(f"w{out[0]} = gb_splat(k_[{len(constants)}]);")
            constants.append(float(plan.instruction_constant(k)))
        elif op in _BINARY:
            body.append(f"w{out[0]} = " + _BINARY[op].format(a=f"w{ins[0]}", b=f"w{ins[1]}") + ";")
        elif op in _UNARY:
            body.append(f"w{out[0]} = " + _UNARY[op].format(a=f"w{ins[0]}") + ";")
        else:
            raise NoLaneForm(f"{plan.name()}: casadi operation {op} has no lane form")
    if plan.nnz_out(0) != ns or plan.nnz_out(1) != 1:
        raise NoLaneForm(f"{plan.name()}: its outputs must be dense")
    step = _step_source(body, plan.sz_w(), chunk)
    functions = "\n".join(
        [f"GB_VECTOR({f})" for f in _MVEC]
        + [f"GB_SCALAR({f})" for f in _SCALAR]
        + [f"GB_SCALAR2({f})" for f in _SCALAR2]
    )
    sizes = f"#define GB_NS {ns}\n#define GB_NU {nu}\n"
    prelude = _PRELUDE.replace("LANES_VALUE", str(lanes))
    prelude = prelude.replace("SPLAT", ", ".join(["(a)"] * lanes))
    source = prelude + functions + "\n" + sizes + step + _DRIVER
    return source, np.array(constants, dtype=float)


def _step_source(body: list[str], n_work: int, chunk: int) -> str:
    """Return ``gb_plan``: the body in one function (work values in locals), or in functions
    of ``chunk`` instructions each that share the work values in an array."""
    args = "const gbv* s, const gbv* u, gbv* s_next, gbv* c, const double* k_"
    if not chunk:
        work = ", ".join(f"w{i}" for i in range(n_work)) or "w0"
        return f"static void gb_plan({args}) {{\n  gbv {work};\n  " + "\n  ".join(body) + "\n}\n"
    parts, calls = [], []
    for i in range(0, len(body), chunk):
        lines = [re.sub(r"\bw(\d+)\b", r"w[\1]", line) for line in body[i : i + chunk]]
        name = f"gb_plan{i // chunk}"
        parts.append(
            f"static __attribute__((noinline)) void {name}(gbv* restrict w, {args}) {{\n  "
            + "\n  ".join(lines)
            + "\n}\n"
        )
        calls.append(f"{name}(w, s, u, s_next, c, k_);")
    return "".join(parts) + (
        f"static void gb_plan({args}) {{\n  gbv w[{max(n_work, 1)}];\n  "
        + "\n  ".join(calls)
        + "\n}\n"
    )
