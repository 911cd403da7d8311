"""The unmodelled drive effects of ``[effects.unmodelled]``: formulas and the input delay.

Pure numpy; :class:`graybox.sim.Simulator` calls :meth:`UnmodelledDrive.extra_torque` at every
MuJoCo substep (between ``mj_step1`` and ``mj_step2``, into ``qfrc_applied``) and keeps one
:class:`InputDelay` per trajectory. The formulas are in
:class:`~graybox.spec.unmodelled_schema.JointEffectsSpec`'s docstring.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from graybox.errors import ShapeError
from graybox.spec.unmodelled_schema import UnmodelledSpec


@dataclass(frozen=True)
class UnmodelledDrive:
    """The per-joint effect coefficients as arrays in input order, shape (nu,) each."""

    ripple_amplitude: np.ndarray
    ripple_harmonic: np.ndarray
    stribeck_excess: np.ndarray
    stribeck_velocity: np.ndarray
    droop: np.ndarray
    gear_loss: np.ndarray
    dead_zone: np.ndarray
    sign_velocity: float

    @classmethod
    def of(cls, table: UnmodelledSpec, joints: tuple[str, ...]) -> UnmodelledDrive:
        """Return the coefficients of ``table`` for the actuated ``joints`` (input order)."""
        rows = [table.of(j) for j in joints]

        def column(name: str) -> np.ndarray:
            return np.array([float(getattr(r, name)) for r in rows])

        return cls(
            ripple_amplitude=column("ripple_amplitude"),
            ripple_harmonic=column("ripple_harmonic"),
            stribeck_excess=column("stribeck_excess"),
            stribeck_velocity=column("stribeck_velocity"),
            droop=column("droop"),
            gear_loss=column("gear_loss"),
            dead_zone=column("dead_zone"),
            sign_velocity=float(table.sign_velocity),
        )

    def drive_torque(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Return the torque the joints receive from their drives.

        Args:
            q: actuated joint positions [rad or m], shape (..., nu).
            v: their velocities [rad/s or m/s], shape (..., nu).
            tau: the drives' commanded torques [N·m or N] (after delay, limit and gain),
                shape (..., nu).

        Returns:
            dead zone, droop, ripple, Stribeck and gear loss applied to ``tau``, shape (..., nu).
        """
        tau_dz = np.sign(tau) * np.maximum(np.abs(tau) - self.dead_zone, 0.0)
        tau_m = tau_dz / (1.0 + self.droop * np.abs(v))
        ripple = self.ripple_amplitude * np.sin(self.ripple_harmonic * q)
        friction = self.stribeck_excess * np.exp(-((v / self.stribeck_velocity) ** 2))
        friction = friction + self.gear_loss * np.abs(tau_m)
        return tau_m + ripple - friction * np.tanh(v / self.sign_velocity)

    def extra_torque(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Return ``drive_torque(q, v, tau) - tau``: what the effects add to the drive."""
        return self.drive_torque(q, v, tau) - tau


class InputDelay:
    """The commands of one trajectory, applied ``periods`` sample intervals late.

    Args:
        periods: the delay N >= 0 in control periods.
        nu: the input dimension.
    """

    def __init__(self, periods: int, nu: int):
        self.periods, self.nu = int(periods), int(nu)
        self._queue: deque | None = None

    def reset(self, past_inputs: np.ndarray | None = None) -> None:
        """Start a trajectory.

        Args:
            past_inputs: the N commands before it, oldest first, shape (N, nu); None: the
                trajectory's first command, held for the N periods before it.

        Raises:
            ShapeError: ``past_inputs`` is not (N, nu).
        """
        if past_inputs is None:
            self._queue = None
            return
        past = np.array(past_inputs, dtype=float)
        if past.shape != (self.periods, self.nu):
            raise ShapeError("past_inputs", f"({self.periods}, {self.nu})", str(past.shape))
        self._queue = deque(past)

    def push(self, u: np.ndarray) -> np.ndarray:
        """Record the command ``u`` (shape (nu,)); return the one the drive applies now."""
        u = np.array(u, dtype=float)
        if self.periods == 0:
            return u
        if self._queue is None:
            self._queue = deque(u.copy() for _ in range(self.periods))
        self._queue.append(u)
        return self._queue.popleft()
