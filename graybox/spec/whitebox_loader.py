"""Parse a spec's ``[whitebox]`` table into a :class:`~graybox.spec.whitebox_schema.WhiteBoxSpec`.

A coefficient (a drive term, or the contact's and limits' stiffness, damping and friction) is

- a number: known, the same on every actuated joint (drives) or the one value (scalars);
- a table joint -> number (drives): known, per joint (the others 0);
- ``{ value = <number or joint table>, learn = true }``: learned, starting at the value;
- ``{ prior = [low, high] }``: unknown, learned, starting at 1 % of ``high`` (at least
  ``low``: :data:`~graybox.spec.whitebox_schema.PRIOR_START`); log-parameterized, so it moves
  by factors and stays positive.

Every value must be >= 0 (a rest position and an input offset may be any number); errors name
the dotted key and the valid values. A drive's ``gain`` and ``offset`` map the commanded effort
to the applied one, gain * u + offset; unsaid they are 1 and 0, and a gain's prior starts at 1
(within the prior).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from graybox.spec import toml_table as T
from graybox.spec.toml_table import Table
from graybox.spec.whitebox_schema import (
    PRIOR_START,
    VARIANT_DEFAULTS,
    TermSpec,
    WhiteBoxSpec,
)
from graybox.vocabulary import (
    DRIVE_NEUTRAL,
    DRIVE_TERMS,
    SIGNED_DRIVE_TERMS,
    ConstraintSolver,
    ContactModel,
    FrictionModel,
    Integrator,
    WhiteBoxVariant,
)


def parse_whitebox(t: Table, joints: tuple[str, ...]) -> WhiteBoxSpec:
    """Return the ``[whitebox]`` table's spec: the paper's white box if the table is empty;
    otherwise ``variant``'s defaults (graybox's if unsaid) with the table's settings."""
    if not t.data:
        return WhiteBoxSpec.paper()
    variant = WhiteBoxVariant(t.choice("variant", WhiteBoxVariant, WhiteBoxVariant.GRAYBOX))
    d = VARIANT_DEFAULTS[variant]
    contact_model = t.choice("contact_model", ContactModel, d["contact_model"])
    gate_default = d["gate_features"]
    if gate_default is None:
        gate_default = contact_model == ContactModel.COMPLIANT
    scalars = WhiteBoxSpec.paper()  # the scalar terms' defaults are every variant's
    spec = WhiteBoxSpec.of(
        variant,
        contact_model=contact_model,
        integrator=t.choice("integrator", Integrator, d["integrator"]),
        substeps=t.get("substeps", T.int_, "an integer >= 1", d["substeps"]),
        drives=_drives(t.table("drives"), joints),
        joint_limits=t.get("joint_limits", T.bool_, "a boolean", d["joint_limits"]),
        implicit_damping=t.get("implicit_damping", T.bool_, "a boolean", d["implicit_damping"]),
        friction_model=t.choice("friction_model", FrictionModel, d["friction_model"]),
        constraint_solver=t.choice("constraint_solver", ConstraintSolver, d["constraint_solver"]),
        gate_features=t.get("gate_features", T.bool_, "a boolean", gate_default),
        **_effort_limits(t, joints),
        **_limits(t.table("limits"), scalars),
        **_contact(t.table("contact"), scalars),
    )
    t.done()
    return spec


def _drives(t: Table, joints: tuple[str, ...]) -> Mapping[str, TermSpec]:
    out = {}
    for term in DRIVE_TERMS:
        if term in t.data:
            neutral = DRIVE_NEUTRAL.get(term, 0.0)
            out[term] = _term(t, term, joints, term in SIGNED_DRIVE_TERMS, neutral)
    t.done()
    return MappingProxyType(out)


def _effort_limits(t: Table, joints: tuple[str, ...]) -> dict:
    """``effort_limits``: "urdf" (each actuated joint's URDF ``<limit effort>``), a number
    (every actuated joint) or a table joint -> number [N m or N], each > 0."""
    expected = '"urdf", a limit > 0 [N m or N] or a table joint -> limit'
    raw = t.raw("effort_limits") if "effort_limits" in t.data else None
    if raw is None:
        return {}
    if raw == "urdf":
        return {"effort_limits_from_urdf": True}

    def limits(v: Any) -> MappingProxyType:
        table = v if isinstance(v, dict) else dict.fromkeys(joints, v)
        out = {T.str_(k): T.nonneg(x) for k, x in table.items()}
        unknown = [k for k in out if k not in joints]
        if unknown or any(x <= 0 for x in out.values()):
            raise ValueError("not an actuated joint" if unknown else "a limit must be > 0")
        return MappingProxyType(out)

    return {"effort_limits": t.get("effort_limits", limits, expected, MappingProxyType({}))}


def _limits(t: Table, d: WhiteBoxSpec) -> dict:
    spec = {
        "limit_joints": t.get("joints", T.list_(T.str_), "an array of joint names", None),
        "limit_ranges": t.get(
            "ranges", T.ranges, "a table joint -> [lower, upper]", MappingProxyType({})
        ),
        "limit_stiffness": _scalar(t, "stiffness", d.limit_stiffness),
        "limit_damping": _scalar(t, "damping", d.limit_damping),
    }
    t.done()
    return spec


def _contact(t: Table, d: WhiteBoxSpec) -> dict:
    spec = {
        "contact_stiffness": _scalar(t, "stiffness", d.contact_stiffness),
        "contact_damping": _scalar(t, "damping", d.contact_damping),
        "contact_friction": _scalar(t, "friction", d.contact_friction),
    }
    spec["contact_radius"], spec["contact_radius_learn"] = _radius(t)
    t.done()
    return spec


def _radius(t: Table) -> tuple[MappingProxyType, bool]:
    """The contact radius: a number or a table frame -> radius [m] (known), or ``{ value =
    <either>, learn = true }`` / ``{ learn = true }`` (learned from those values or the
    estimates of ``graybox.robot.contact_radius``)."""
    expected = "a radius [m] >= 0 or a table frame -> radius"
    raw = t.raw("radius") if "radius" in t.data else {}
    if isinstance(raw, dict) and ("learn" in raw or "value" in raw):
        sub = Table(t.path, raw, t.key("radius"))
        values = sub.get("value", _radii, expected, MappingProxyType({}))
        learn = sub.get("learn", T.bool_, "a boolean", True)
        sub.done()
        if learn and any(r <= 0 for r in values.values()):
            sub.fail("value", "a learned radius starts > 0 (it is log-parameterized)")
        return values, learn
    return t.get("radius", _radii, expected, MappingProxyType({})), False


def _radii(v: Any) -> MappingProxyType:
    """A table frame -> radius, or one radius for every frame (the key "")."""
    if not isinstance(v, dict):
        return MappingProxyType({"": T.nonneg(v)})
    return MappingProxyType({T.str_(k): T.nonneg(r) for k, r in v.items()})


def _scalar(t: Table, name: str, default: TermSpec) -> TermSpec:
    if name not in t.data:
        return default
    return _term(t, name, ("",), signed=False)


def _term(
    t: Table, name: str, joints: tuple[str, ...], signed: bool, neutral: float = 0.0
) -> TermSpec:
    """Parse one coefficient (see the module docstring); ``neutral`` is the value of a joint
    a per-joint table leaves out (a gain's 1)."""
    raw = t.raw(name)
    conv = T.num if signed else T.nonneg
    expected = ("a number" if signed else "a number >= 0") + (
        ", a table joint -> number" if joints != ("",) else ""
    )
    if isinstance(raw, dict) and ("prior" in raw or "value" in raw or "learn" in raw):
        return _learned(Table(t.path, raw, t.key(name)), joints, conv, expected, neutral)
    values = t.get(name, lambda v: _values(v, joints, conv, neutral), expected)
    return TermSpec(values, False)


def _learned(t: Table, joints, conv, expected: str, neutral: float = 0.0) -> TermSpec:
    prior = t.get("prior", T.range_, "[low, high] with 0 <= low <= high", None)
    if prior is not None:
        if prior[0] < 0 or not prior[1] > 0:
            t.fail(
                "prior",
                f"expected [low, high] with 0 <= low <= high and high > 0, got {list(prior)}",
            )
        if "value" in t.data:
            t.fail("value", "give either a value or a prior, not both")
        start = max(prior[0], PRIOR_START * prior[1])
        if neutral:  # a gain starts where commanded = applied, within its prior
            start = min(max(neutral, prior[0]), prior[1])
        t.done()
        return TermSpec(MappingProxyType(dict.fromkeys(joints, start)), True, prior)
    values = t.get("value", lambda v: _values(v, joints, conv, neutral), expected)
    learn = t.get("learn", T.bool_, "a boolean", True)
    t.done()
    if learn and any(v <= 0 for v in values.values()) and conv is T.nonneg:
        t.fail("value", "a learned coefficient starts > 0 (it is log-parameterized)")
    return TermSpec(values, learn)


def _values(v: Any, joints: tuple[str, ...], conv, neutral: float = 0.0) -> MappingProxyType:
    if isinstance(v, dict):
        if joints == ("",):
            raise TypeError
        unknown = sorted(set(v) - set(joints))
        if unknown:
            raise ValueError(f"not an actuated joint: {unknown[0]}")
        return MappingProxyType({j: conv(v.get(j, neutral)) for j in joints})
    return MappingProxyType(dict.fromkeys(joints, conv(v)))
