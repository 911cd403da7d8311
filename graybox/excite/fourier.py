"""Finite Fourier series joint trajectories (Swevers et al., 1997) that start and end at rest.

One joint's trajectory, with ``w = 2 pi f_base`` [rad/s] and H harmonics,

    q(t) = q0 + sum_k (a_k / (w k)) sin(w k t) - (b_k / (w k)) cos(w k t) + p(t),

so that ``v(t) = sum_k a_k cos(w k t) + b_k sin(w k t) + p'(t)``. The correction ``p`` makes
the joint start and end at rest, in closed form: ``p'`` is the cubic in ``s = t / T`` with
``p'(0) = -v_F(0)``, ``p''(0) = -a_F(0)``, ``p'(T) = -v_F(T)``, ``p''(T) = -a_F(T)`` (``F``: the
Fourier part), and ``p(0) = 0``. It is linear in the coefficients, so the whole trajectory is

    q(t) = B_q(t) x,   v(t) = B_v(t) x,   a(t) = B_a(t) x,   x = (q0, a_1..a_H, b_1..b_H),

with one basis shared by every joint. When T is a whole number of base periods and
``sum_k a_k = 0``, ``sum_k k b_k = 0``, the Fourier part is already at rest at both ends and
``p = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from graybox.errors import UsageError

NYQUIST_SAMPLES = 4  # samples per period of the highest harmonic, at least, on the output grid


@dataclass(frozen=True)
class FourierBasis:
    """The trajectory basis of H harmonics of ``f_base`` over ``[0, duration]``.

    Attributes:
        harmonics: H, the number of harmonics (>= 1).
        base_frequency: f_base [Hz]; the base period ``1 / f_base`` must fit in the duration.
        duration: T [s].
    """

    harmonics: int
    base_frequency: float
    duration: float

    def __post_init__(self):
        check_basis(self.harmonics, self.base_frequency, self.duration)

    @property
    def size(self) -> int:
        """Return the number of coefficients of one joint, ``2 H + 1``."""
        return 2 * self.harmonics + 1

    def matrices(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return ``(B_q, B_v, B_a)`` at times ``t`` [s], each of shape (len(t), 2 H + 1)."""
        t = np.asarray(t, dtype=float)
        fq, fv, fa = self._fourier(t)
        e0 = self._fourier(np.array([0.0, self.duration]))
        corr_q, corr_v, corr_a = self._correction(t, e0[1], e0[2])
        return fq + corr_q, fv + corr_v, fa + corr_a

    def _fourier(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return the Fourier part's basis (without the correction) at ``t``."""
        w = 2.0 * np.pi * self.base_frequency
        k = np.arange(1, self.harmonics + 1)
        wk = w * k  # [rad/s], shape (H,)
        s, c = np.sin(np.outer(t, wk)), np.cos(np.outer(t, wk))
        ones = np.ones((len(t), 1))
        zeros = np.zeros((len(t), 1))
        bq = np.hstack([ones, s / wk, -c / wk])
        bv = np.hstack([zeros, c, s])
        ba = np.hstack([zeros, -s * wk, c * wk])
        return bq, bv, ba

    def _correction(self, t: np.ndarray, v_ends: np.ndarray, a_ends: np.ndarray):
        """Return the basis of ``p`` at ``t``, given the Fourier part's v and a at 0 and T."""
        T = self.duration
        # p'(s) = c0 + c1 s + c2 s^2 + c3 s^3, p''(t) = (c1 + 2 c2 s + 3 c3 s^2) / T
        lhs = np.array(
            [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0 / T, 0.0, 0.0],
                [1.0, 1.0, 1.0, 1.0],
                [0, 1 / T, 2 / T, 3 / T],
            ]
        )
        rhs = -np.vstack([v_ends[0], a_ends[0], v_ends[1], a_ends[1]])  # (4, 2H+1)
        coef = np.linalg.solve(lhs, rhs)
        s = (t / T)[:, None]
        pq = T * (s * coef[0] + s**2 / 2 * coef[1] + s**3 / 3 * coef[2] + s**4 / 4 * coef[3])
        pv = coef[0] + s * coef[1] + s**2 * coef[2] + s**3 * coef[3]
        pa = (coef[1] + 2 * s * coef[2] + 3 * s**2 * coef[3]) / T
        return pq, pv, pa

    def rest_constraints(self) -> np.ndarray:
        """Return the rows ``R`` (2, 2 H + 1) with ``R x = 0`` iff the Fourier part starts at
        rest (``sum_k a_k = 0``, ``sum_k k b_k = 0``); then the correction only fixes the end."""
        k = np.arange(1, self.harmonics + 1, dtype=float)
        zero = np.zeros(1)
        return np.vstack(
            [
                np.concatenate([zero, np.ones_like(k), np.zeros_like(k)]),
                np.concatenate([zero, np.zeros_like(k), k]),
            ]
        )


def check_basis(harmonics: int, base_frequency: float, duration: float) -> None:
    """Raise UsageError for a basis that cannot be built.

    Raises:
        UsageError: ``harmonics`` < 1, a non-positive frequency or duration, or a duration
            shorter than the base period ``1 / base_frequency``.
    """
    if harmonics < 1:
        raise UsageError(f"--harmonics must be at least 1, got {harmonics}")
    if not base_frequency > 0:
        raise UsageError(f"--base-frequency must be positive, got {base_frequency} Hz")
    if not duration > 0:
        raise UsageError(f"--duration must be positive, got {duration} s")
    period = 1.0 / base_frequency
    if duration < period * (1 - 1e-9):
        raise UsageError(
            f"--duration {duration:g} s is shorter than the base period {period:g} s of "
            f"--base-frequency {base_frequency:g} Hz; give --duration >= {period:g} or a "
            "higher --base-frequency"
        )


def check_sampling(basis: FourierBasis, dt: float) -> None:
    """Raise UsageError when ``dt`` [s] cannot resolve the highest harmonic (fewer than
    :data:`NYQUIST_SAMPLES` samples per its period)."""
    if not dt > 0:
        raise UsageError(f"--dt must be positive, got {dt} s")
    top = basis.harmonics * basis.base_frequency
    if dt * top * NYQUIST_SAMPLES > 1.0:
        raise UsageError(
            f"--dt {dt:g} s is too coarse for the highest harmonic ({top:g} Hz = "
            f"{basis.harmonics} x {basis.base_frequency:g} Hz); give --dt <= "
            f"{1.0 / (NYQUIST_SAMPLES * top):g} or fewer --harmonics"
        )
