"""Candidate rollout: CasADi's own loops around the planning step, code-generated to C.

``plan.mapaccum(T)`` carries the state over the T steps of one sample, ``map(K, "serial")``
repeats that for the K samples, and CasADi's code generator writes the whole K x T rollout as
one C function (one sample at a time, one scalar per instruction, the constants in the
source). The wrapper gives it the ``gb_rollout`` entry point of
:mod:`~graybox.control.compiled.lanes`, for fixed K and T. ``benchmarks/mppi.py`` times it
against the lane code, which MPPI uses (see docs/realtime.md).
"""

from __future__ import annotations

import casadi as cs

_WRAPPER = r"""
#include <stdlib.h>

const char* gb_key(void) { return "KEY"; }

int gb_rollout(long long K, long long T, const double* x0, const double* U, const double* k_,
               double* cost) {
  if (K != GB_K || T != GB_T) return 2;
  double s0[GB_NS];
  for (int i = 0; i < GB_NS - 1; ++i) s0[i] = x0[i];
  s0[GB_NS - 1] = 1.0;
  casadi_int n_arg, n_res, n_iw, n_w;
  gb_roll_work(&n_arg, &n_res, &n_iw, &n_w);
  const double** arg = malloc(sizeof(double*) * (n_arg + 2));
  double** res = malloc(sizeof(double*) * (n_res + 1));
  casadi_int* iw = malloc(sizeof(casadi_int) * (n_iw + 1));
  double* w = malloc(sizeof(double) * (n_w + 1));
  int rc = !arg || !res || !iw || !w;
  if (!rc) {
    arg[0] = s0;
    arg[1] = U;
    res[0] = cost;
    rc = gb_roll(arg, res, iw, w, 0);
  }
  free(arg); free(res); free(iw); free(w);
  return rc;
}
"""


def rollout_function(plan: cs.Function, samples: int, horizon: int) -> cs.Function:
    """Return ``gb_roll(s0 (ns), U (nu, T K)) -> cost (1, K)``: K rollouts of T steps."""
    ns, nu = plan.size1_in(0), plan.size1_in(1)
    accumulated = plan.mapaccum("gb_accumulate", horizon)  # (s0, U_k) -> (S, C (1, T))
    s, u = cs.MX.sym("s", ns), cs.MX.sym("u", nu, horizon)
    one = cs.Function("gb_one", [s, u], [cs.sum2(accumulated(s, u)[1])])
    s0, inputs = cs.MX.sym("s0", ns), cs.MX.sym("U", nu, horizon * samples)
    cost = one.map(samples, "serial")(cs.repmat(s0, 1, samples), inputs)
    return cs.Function("gb_roll", [s0, inputs], [cost])


def generate(plan: cs.Function, samples: int, horizon: int) -> str:
    """Return the C source of ``gb_rollout`` for K = ``samples``, T = ``horizon`` (its
    ``gb_key`` returning the placeholder "KEY"; it reads no constants array)."""
    gen = cs.CodeGenerator("gb_roll.c", {"with_header": False, "casadi_real": "double"})
    gen.add(rollout_function(plan, samples, horizon))
    sizes = f"#define GB_K {samples}\n#define GB_T {horizon}\n#define GB_NS {plan.size1_in(0)}\n"
    return gen.dump() + sizes + _WRAPPER
