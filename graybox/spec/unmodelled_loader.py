"""Parse ``[effects.unmodelled]`` into an :class:`~graybox.spec.unmodelled_schema.UnmodelledSpec`.

Errors name the dotted key (``effects.unmodelled.<joint>.ripple``); a sub-table that is not an
actuated joint is refused naming its key and listing the actuated joints.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Any

from graybox.spec import toml_table as T
from graybox.spec.toml_table import Table
from graybox.spec.unmodelled_schema import (
    SIGN_VELOCITY,
    TABLE_KEYS,
    JointEffectsSpec,
    UnmodelledSpec,
)


def parse_unmodelled(t: Table, joints: tuple[str, ...]) -> UnmodelledSpec:
    """Read the ``[effects.unmodelled]`` table ``t`` of a spec whose actuated joints are
    ``joints``."""
    per_joint = {}
    for name in sorted(set(t.data) - set(TABLE_KEYS)):
        if name not in joints:
            t.fail(name, f"not an actuated joint (actuated: {', '.join(joints)})")
        per_joint[name] = _joint(t.table(name))
    spec = UnmodelledSpec(
        joints=MappingProxyType({j: per_joint[j] for j in joints if j in per_joint}),
        input_delay=t.get(
            "input_delay", lambda v: T.int_(v, 0), "an integer >= 0 [control periods]", 0
        ),
        sign_velocity=t.get("sign_velocity", T.pos, "a number > 0 [rad/s]", SIGN_VELOCITY),
    )
    t.done()
    return spec


def _joint(t: Table) -> JointEffectsSpec:
    d = JointEffectsSpec()
    amplitude, harmonic = t.get(
        "ripple", _ripple, "[amplitude >= 0, harmonic integer >= 1]", (0.0, 1)
    )
    excess, velocity = t.get(
        "stribeck", _pair(T.nonneg, T.pos), "[dF >= 0, v_s > 0]", (0.0, d.stribeck_velocity)
    )
    spec = JointEffectsSpec(
        ripple_amplitude=amplitude,
        ripple_harmonic=harmonic,
        stribeck_excess=excess,
        stribeck_velocity=velocity,
        droop=t.get("droop", T.nonneg, "a number >= 0 [s/rad]", 0.0),
        gear_loss=t.get("gear_loss", _below_one, "a number in [0, 1)", 0.0),
        dead_zone=t.get("dead_zone", T.nonneg, "a number >= 0 [N m]", 0.0),
    )
    t.done()
    return spec


def _pair(first, second):
    def parse(v: Any) -> tuple:
        a, b = T.list_(lambda x: x, 2)(v)
        return first(a), second(b)

    return parse


_ripple = _pair(T.nonneg, T.int_)


def _below_one(v: Any) -> float:
    f = T.nonneg(v)
    if not f < 1.0:
        raise ValueError("must be < 1 (the drive would lose all its torque)")
    return f
