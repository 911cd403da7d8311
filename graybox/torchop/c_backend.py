"""Backend "c": CasADi-generated C for the forward pass and a fused vector-Jacobian product.

The forward Function and its VJP ``(inputs, output cotangents) -> input cotangents`` are
generated into one C file with a small batch-loop wrapper, compiled with the system C compiler
into graybox's cache (keyed by a hash of the source and flags; a cached library is checked
against its manifest before it is loaded, see :mod:`graybox.cache`), and called through ctypes
on the tensors' raw buffers. Inputs are validated before any C code runs; float32 tensors are
evaluated in float64 and cast back. A batch is split over graybox's threads
(:mod:`graybox.torchop.threads`); every thread count gives the same bits.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
from pathlib import Path

import casadi as cs
import torch
from filelock import FileLock

from graybox.cache import cache_dir, cached_library, content_hash, install_library
from graybox.errors import CompilerError, DeviceError
from graybox.torchop.signature import Signature
from graybox.torchop.threads import get_threads, run_shares, shares

# -march=native: the kernels run on the machine that compiled them (27 % faster on the Hopper's
# compliant step than without); the cache key holds this CPU's signature, so a cache shared
# between machines of other CPUs compiles their own.
CFLAGS = ("-O2", "-march=native", "-fPIC", "-shared", "-fno-math-errno")
# A batch is split over graybox's threads in shares of at least this many SX instructions
# (about 70 us of one core): smaller shares cost more to hand out than they save. An MX
# Function (a looped step, above the unroll limit) counts as this much per row.
SHARE_WORK = 200_000


def cpu_signature() -> str:
    """Return what identifies this CPU's instruction set (model name and flags)."""
    import platform

    try:
        with open("/proc/cpuinfo") as fh:
            lines = [ln for ln in fh if ln.startswith(("model name", "flags"))][:2]
    except OSError:
        lines = []
    return platform.machine() + "".join(lines)


_WRAPPER = r"""
#include <stdlib.h>
#include <string.h>

static const long long gb_in_dim[] = {IN_DIMS};
static const long long gb_out_dim[] = {OUT_DIMS};

const char* gb_key(void) { return "KEY"; }

/* y_j[b] = f(x_0[b * s_0], ...) for b < B; stride s_i = 0 broadcasts input i. */
int gb_forward(long long B, const double** x, const long long* stride, double** y) {
  casadi_int n_arg, n_res, n_iw, n_w;
  gb_fwd_work(&n_arg, &n_res, &n_iw, &n_w);
  const double** arg = malloc(sizeof(double*) * (n_arg + 1));
  double** res = malloc(sizeof(double*) * (n_res + 1));
  casadi_int* iw = malloc(sizeof(casadi_int) * (n_iw + 1));
  double* w = malloc(sizeof(double) * (n_w + 1));
  int rc = 0;
  for (long long b = 0; b < B && !rc; ++b) {
    for (int i = 0; i < N_IN; ++i) arg[i] = x[i] + b * stride[i];
    for (int j = 0; j < N_OUT; ++j) res[j] = y[j] + b * gb_out_dim[j];
    rc = gb_fwd(arg, res, iw, w, 0);
  }
  free(arg); free(res); free(iw); free(w);
  return rc;
}

/* xbar_i[b] = (df/dx_i)^T ybar[b]; a broadcast input (stride 0) gets the sum over b. */
int gb_backward(long long B, const double** x, const long long* stride, const double** ybar,
                double** xbar) {
  casadi_int n_arg, n_res, n_iw, n_w;
  gb_vjp_work(&n_arg, &n_res, &n_iw, &n_w);
  const double** arg = malloc(sizeof(double*) * (n_arg + 1));
  double** res = malloc(sizeof(double*) * (n_res + 1));
  casadi_int* iw = malloc(sizeof(casadi_int) * (n_iw + 1));
  double* w = malloc(sizeof(double) * (n_w + 1));
  double* tmp[N_IN];
  for (int i = 0; i < N_IN; ++i) tmp[i] = malloc(sizeof(double) * (gb_in_dim[i] + 1));
  int rc = 0;
  for (long long b = 0; b < B && !rc; ++b) {
    for (int i = 0; i < N_IN; ++i) arg[i] = x[i] + b * stride[i];
    for (int j = 0; j < N_OUT; ++j) arg[N_IN + j] = ybar[j] + b * gb_out_dim[j];
    for (int i = 0; i < N_IN; ++i) res[i] = stride[i] ? xbar[i] + b * gb_in_dim[i] : tmp[i];
    rc = gb_vjp(arg, res, iw, w, 0);
    for (int i = 0; i < N_IN; ++i)
      if (!stride[i]) for (long long k = 0; k < gb_in_dim[i]; ++k) xbar[i][k] += tmp[i][k];
  }
  for (int i = 0; i < N_IN; ++i) free(tmp[i]);
  free(arg); free(res); free(iw); free(w);
  return rc;
}
"""


def vjp_function(fn: cs.Function) -> cs.Function:
    """Return ``vjp(inputs..., output cotangents...) -> input cotangents...``: on SX, or on MX
    for an MX Function (a looped step), whose reverse mode then calls the reverse of its inner
    functions instead of inlining them."""
    sym = cs.SX.sym if fn.is_a("SXFunction") else cs.MX.sym
    ins = [sym(f"x{i}", fn.size1_in(i)) for i in range(fn.n_in())]
    outs = fn.call(ins)
    bars = [sym(f"ybar{j}", fn.size1_out(j)) for j in range(fn.n_out())]
    total = sum(cs.dot(o, b) for o, b in zip(outs, bars))
    grads = [cs.densify(cs.gradient(total, x)) for x in ins]
    return cs.Function("gb_vjp", ins + bars, grads)


def generate_source(fn: cs.Function) -> str:
    """Return the C source of the forward, the VJP and the batch wrapper (without the key)."""
    sig = Signature.of(fn)
    fwd = cs.Function(
        "gb_fwd",
        fn.sx_in() if fn.is_a("SXFunction") else fn.mx_in(),
        [cs.densify(o) for o in fn.call(fn.sx_in() if fn.is_a("SXFunction") else fn.mx_in())],
    )
    gen = cs.CodeGenerator("gb_op.c", {"with_header": False, "casadi_real": "double"})
    gen.add(fwd)
    gen.add(vjp_function(fn))
    wrapper = (
        _WRAPPER.replace("IN_DIMS", ", ".join(map(str, sig.in_dims)) or "0")
        .replace("OUT_DIMS", ", ".join(map(str, sig.out_dims)) or "0")
        .replace("N_IN", str(len(sig.in_dims)))
        .replace("N_OUT", str(len(sig.out_dims)))
    )
    return gen.dump() + wrapper


def _compiler() -> str:
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise CompilerError(
            'no C compiler found (set CC or install gcc); use backend="torch", which needs none'
        )
    return cc


def compile_library(
    source: str,
    *,
    name: str = "op",
    flags: tuple[str, ...] = CFLAGS,
    links: tuple[tuple[str, ...], ...] = ((),),
    hint: str = 'backend="torch" needs no compiler',
) -> tuple[Path, str]:
    """Compile ``source`` into graybox's cache; return (library path, key).

    Reuses a cached library only if its manifest checks out (size and sha256, read before the
    library is loaded); a damaged or foreign one is rebuilt under a new, content-addressed name
    (``<name>-<sha16>.so``, see :mod:`graybox.cache`).

    Args:
        source: C source whose ``gb_key`` returns "KEY" (replaced by the key).
        name: the cache's folder and file stem ("op": white-box ops; "rollout": MPPI's).
        flags: compiler flags (part of the key).
        links: link variants tried in order, each (a define first, then libraries), e.g.
            ``(("-DGB_MVEC", "-lmvec"), ())``: glibc's vector maths where it links.
        hint: what a failed compile's message suggests.
    """
    cc = _compiler()
    salt = () if name == "op" else (name,)  # the ops' keys predate the name
    key = content_hash(source, *flags, cc, cpu_signature(), *salt)
    folder = cache_dir(f"{name}s", key)
    with FileLock(str(folder / "build.lock")):
        lib = cached_library(folder, key)
        if lib is None:
            built = _compile(folder, source, key, cc, name, flags, links, hint)
            lib = install_library(folder, built, name, key)
    return lib, key


def _compile(folder: Path, source: str, key: str, cc, name, flags, links, hint) -> Path:
    """Compile ``source`` into a temporary library in ``folder``; return its path."""
    src = folder / f"{name}.c"
    src.write_text(source.replace('"KEY"', f'"{key}"'))
    tmp = folder / f"{name}.tmp{os.getpid()}"
    errors = ""
    for extra in links:
        cmd = [cc, *flags, *extra[:1], str(src), "-o", str(tmp), *extra[1:], "-lm"]
        try:
            res = subprocess.run(cmd, capture_output=True, text=True)
        except OSError as err:  # e.g. $CC names no program
            raise CompilerError(f"cannot run the C compiler {cc!r}: {err}") from err
        if res.returncode == 0:
            return tmp
        errors = res.stderr[-3000:]
    tmp.unlink(missing_ok=True)
    raise CompilerError(f"compiling {src} failed:\n{errors}\n{hint}")


def load_checked(lib_path: Path, key: str) -> ctypes.CDLL:
    """Load a library that :func:`compile_library` returned and check that it carries
    ``key``."""
    lib = ctypes.CDLL(str(lib_path))
    lib.gb_key.restype = ctypes.c_char_p
    if lib.gb_key().decode() != key:
        raise CompilerError(
            f"{lib_path} carries key {lib.gb_key().decode()!r}, expected "
            f"{key!r}; delete the folder and retry"
        )
    return lib


def _load(lib_path: Path, key: str) -> ctypes.CDLL:
    """Load a library that :func:`compile_library` returned and check that it carries ``key``."""
    lib = load_checked(lib_path, key)
    pp = ctypes.POINTER(ctypes.c_void_p)
    lib.gb_forward.argtypes = [ctypes.c_longlong, pp, ctypes.POINTER(ctypes.c_longlong), pp]
    lib.gb_backward.argtypes = [ctypes.c_longlong, pp, ctypes.POINTER(ctypes.c_longlong), pp, pp]
    return lib


class COp:
    """A casadi Function compiled to C, callable on batched torch tensors with autograd."""

    backend = "c"

    def __init__(self, fn: cs.Function):
        self.signature = Signature.of(fn)
        self.fn = fn  # the casadi Function this op evaluates
        sx = fn.is_a("SXFunction")
        self.work = max(1, fn.n_instructions()) if sx else SHARE_WORK  # one row's
        self.library, self.key = compile_library(generate_source(fn))
        self._lib = _load(self.library, self.key)

    def __call__(self, *inputs: torch.Tensor):
        """Evaluate on (B, n) or (n,) CPU tensors; return one tensor per output."""
        batch, dtype, device = self.signature.check(inputs)
        if device.type != "cpu":
            raise DeviceError(
                f"{self.signature.name}: input device",
                'the CPU (backend "c"; backend="torch" runs on any device)',
                str(device),
            )
        if torch.is_grad_enabled() and any(t.requires_grad for t in inputs):
            outs = _CFunction.apply(self, batch, *inputs)
        else:  # no graph to record (e.g. planning under no_grad): skip autograd's bookkeeping
            xs = [x.to(torch.float64).contiguous() for x in inputs]
            outs = tuple(y.to(inputs[0].dtype) for y in self.forward_raw(batch, xs))
        return outs[0] if len(outs) == 1 else outs

    def forward_raw(self, batch: int | None, xs: list[torch.Tensor]) -> list[torch.Tensor]:
        rows = 1 if batch is None else batch
        ys = [torch.empty(rows, d, dtype=torch.float64) for d in self.signature.out_dims]
        strides = _strides(xs)

        def run(start: int, n: int) -> int:
            return self._lib.gb_forward(n, _ptrs(xs, start), strides, _ptrs(ys, start))

        codes = run_shares(run, self._shares(rows))
        if any(codes):
            raise CompilerError(f"{self.signature.name}: C evaluation failed (codes {codes})")
        return [y if batch is not None else y[0] for y in ys]

    def backward_raw(self, batch, xs, ybars) -> list[torch.Tensor]:
        """Return the input cotangents. A broadcast input's is the sum over the rows, in row
        order: split over threads, each row's is computed and the rows summed in order
        (``cumsum``'s last row), so that every thread count gives the same bits."""
        rows = 1 if batch is None else batch
        ybars = [(g.reshape(rows, -1)).to(torch.float64).contiguous() for g in ybars]
        parts = self._shares(rows)
        split = len(parts) > 1
        dims = self.signature.in_dims
        shared = [x.ndim != 2 for x in xs]  # broadcast inputs (stride 0)
        if split:  # each row's cotangent of a broadcast input, summed below
            xs = [x.expand(rows, d).contiguous() if b else x for x, d, b in zip(xs, dims, shared)]
        xbars = [
            torch.zeros((rows, d) if x.ndim == 2 else (d,), dtype=torch.float64)
            for x, d in zip(xs, dims)
        ]
        strides = _strides(xs)

        def run(start: int, n: int) -> int:
            return self._lib.gb_backward(
                n, _ptrs(xs, start), strides, _ptrs(ybars, start), _ptrs(xbars, start)
            )

        codes = run_shares(run, parts)
        if any(codes):
            raise CompilerError(f"{self.signature.name}: C VJP failed (codes {codes})")
        if split:
            xbars = [xb.cumsum(0)[-1] if b else xb for xb, b in zip(xbars, shared)]
        return xbars

    def _shares(self, rows: int) -> list[tuple[int, int]]:
        """Return the threads' shares of ``rows``: graybox's thread count, each share at
        least :data:`SHARE_WORK` SX instructions (one row's: the step's count)."""
        return shares(rows, get_threads(), least=-(-SHARE_WORK // self.work))


def _ptrs(tensors, row: int = 0) -> ctypes.Array:
    """Return the tensors' addresses at ``row`` (a broadcast tensor's at its start)."""
    at = [t.data_ptr() + (row * t.shape[1] * 8 if t.ndim == 2 else 0) for t in tensors]
    return (ctypes.c_void_p * max(len(tensors), 1))(*at)


def _strides(tensors) -> ctypes.Array:
    return (ctypes.c_longlong * max(len(tensors), 1))(
        *[t.shape[1] if t.ndim == 2 else 0 for t in tensors]
    )


class _CFunction(torch.autograd.Function):
    @staticmethod
    def forward(ctx, op: COp, batch, *inputs):
        xs = [x.detach().to(torch.float64).contiguous() for x in inputs]
        ys = op.forward_raw(batch, xs)
        ctx.op, ctx.batch, ctx.dtypes = op, batch, [x.dtype for x in inputs]
        ctx.save_for_backward(*xs)
        dtype = inputs[0].dtype
        return tuple(y.to(dtype) for y in ys)

    @staticmethod
    @torch.autograd.function.once_differentiable
    def backward(ctx, *grads):
        xs = ctx.saved_tensors
        ybars = [
            torch.zeros(
                ctx.op.signature.out_dims[j]
                if ctx.batch is None
                else (ctx.batch, ctx.op.signature.out_dims[j]),
                dtype=torch.float64,
            )
            if grads[j] is None
            else grads[j]
            for j in range(len(grads))
        ]
        xbars = ctx.op.backward_raw(ctx.batch, list(xs), ybars)
        return (None, None, *[xb.to(dt) for xb, dt in zip(xbars, ctx.dtypes)])
