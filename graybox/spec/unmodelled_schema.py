"""Typed view of a spec's ``[effects.unmodelled]`` table: drive effects no white box holds.

The rigid body plus the drive terms (armature, viscous damping, Coulomb friction, springs) is
the white box's class. These effects lie outside it; the simulator applies them at every
MuJoCo substep (:mod:`graybox.sim.unmodelled` has the formulas), and only when a simulator is
built with ``effects=True``. A spec without the table has none of them.

TOML form (per actuated joint, every key optional; table-level keys beside the joints)::

    [effects.unmodelled]
    input_delay = 1          # control periods
    sign_velocity = 0.05     # [rad/s] width of the smoothed sign tanh(v / sign_velocity)

    [effects.unmodelled.elbow_joint]
    ripple = [4.5, 6]        # [N m], harmonic: tau += A sin(n q)
    stribeck = [7.5, 0.2]    # [N m], [rad/s]: friction dF exp(-(v / v_s)^2) against motion
    droop = 0.05             # [s/rad]: motor constant K / (1 + droop |v|)
    gear_loss = 0.05         # [-]: friction gear_loss |tau| against motion
    dead_zone = 1.5          # [N m]: commands below it give nothing, above it are shifted
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

JOINT_EFFECTS = ("ripple", "stribeck", "droop", "gear_loss", "dead_zone")  # per-joint keys
TABLE_KEYS = ("input_delay", "sign_velocity")  # keys of [effects.unmodelled] itself
SIGN_VELOCITY = 0.05  # [rad/s or m/s] default width of the smoothed sign


@dataclass(frozen=True)
class JointEffectsSpec:
    """The unmodelled effects of one actuated joint (all zero: none).

    With the joint at position ``q`` [rad or m] and velocity ``v``, and the drive's torque
    ``tau`` (the delayed command, clipped to the limit, times ``[effects] actuator_gain``),
    the joint receives (see :func:`graybox.sim.unmodelled.drive_torque`)::

        tau_dz = sign(tau) max(|tau| - dead_zone, 0)             # dead zone
        tau_m  = tau_dz / (1 + droop |v|)                         # torque-speed droop
        out    = tau_m + ripple_amplitude sin(ripple_harmonic q)  # torque ripple
                 - (stribeck_excess exp(-(v / stribeck_velocity)^2)
                    + gear_loss |tau_m|) s(v)                     # Stribeck, gear loss

    with ``s(v) = tanh(v / sign_velocity)`` the smoothed sign.

    Attributes:
        ripple_amplitude: A [N·m or N].
        ripple_harmonic: n, cycles per radian of joint travel (an integer >= 1).
        stribeck_excess: dF [N·m or N], the friction in excess of Coulomb's at rest.
        stribeck_velocity: v_s [rad/s or m/s], the speed over which the excess decays.
        droop: k [s/rad or s/m]; the motor constant falls as K / (1 + k |v|): it stays in
            (0, K] at any speed (a bounded, monotone torque-speed curve).
        gear_loss: c [-]; friction proportional to the motor torque (an efficiency 1 - c).
        dead_zone: d [N·m or N]; a command with |tau| < d gives no torque, others lose d.
    """

    ripple_amplitude: float = 0.0
    ripple_harmonic: int = 1
    stribeck_excess: float = 0.0
    stribeck_velocity: float = 1.0
    droop: float = 0.0
    gear_loss: float = 0.0
    dead_zone: float = 0.0

    @property
    def active(self) -> bool:
        """Whether any effect is non-zero."""
        return any(
            (
                self.ripple_amplitude,
                self.stribeck_excess,
                self.droop,
                self.gear_loss,
                self.dead_zone,
            )
        )


@dataclass(frozen=True)
class UnmodelledSpec:
    """The ``[effects.unmodelled]`` table.

    Attributes:
        joints: actuated joint -> its effects; joints not listed have none.
        input_delay: N >= 0 control periods: the drive applies the command of N sample
            intervals earlier. A trajectory (:meth:`graybox.sim.Simulator.set_state` starts one)
            begins with its first command held for the N periods before it, unless the
            caller passes the earlier commands; independently drawn transitions (the
            "uniform" sampler: one ``set_state`` and one ``step`` each) therefore see no delay,
            while rollouts, environments and logged trajectories do.
        sign_velocity: width [rad/s or m/s] of the smoothed sign of the velocity in the
            Stribeck and gear-loss friction. The friction is explicit: it stays stable while
            ``force · h / (sign_velocity · inertia) < 2`` (h the MuJoCo timestep).
    """

    joints: Mapping[str, JointEffectsSpec] = field(default_factory=lambda: MappingProxyType({}))
    input_delay: int = 0
    sign_velocity: float = SIGN_VELOCITY

    @property
    def active(self) -> bool:
        """Whether the table changes the simulation at all."""
        return self.input_delay > 0 or any(j.active for j in self.joints.values())

    def of(self, joint: str) -> JointEffectsSpec:
        """Return ``joint``'s effects (none when the table does not list it)."""
        return self.joints.get(joint, JointEffectsSpec())
