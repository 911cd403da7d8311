"""Parse a system spec TOML file into a :class:`~graybox.spec.schema.SystemSpec`.

Every key is checked: an unknown key, a missing required key or a value of the wrong type
raises :class:`graybox.errors.SpecError` naming the file, the dotted key and the expected
type. This module is the file edge of the spec package; the dataclasses stay pure.
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Callable
from types import MappingProxyType
from typing import Any

import tomllib

from graybox.errors import SpecError
from graybox.spec.schema import (
    ActuatorSpec,
    EffectsSpec,
    ModeSpec,
    MPPISpec,
    NetworkSpec,
    ParametersSpec,
    RewardSpec,
    RewardTermSpec,
    SamplingSpec,
    SimulationSpec,
    SystemSpec,
    WallSpec,
)

_MISSING = object()


class _Table:
    """A TOML table being read: typed getters, then :meth:`done` rejects leftover keys."""

    def __init__(self, path: str, data: Any, prefix: str):
        self.path, self.prefix = path, prefix
        if not isinstance(data, dict):
            self.fail("", f"expected a table, got {type(data).__name__}")
        self.data, self.seen = data, set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def fail(self, name: str, message: str):
        raise SpecError(self.path, self.key(name) if name else self.prefix or "<root>", message)

    def raw(self, name: str, default: Any = _MISSING) -> Any:
        self.seen.add(name)
        if name not in self.data:
            if default is _MISSING:
                self.fail(name, "required key is missing")
            return default
        return self.data[name]

    def get(self, name: str, conv: Callable[[Any], Any], expected: str, default=_MISSING):
        value = self.raw(name, default)
        if value is default and default is not _MISSING:
            return default
        try:
            return conv(value)
        except (TypeError, ValueError) as exc:
            detail = f" ({exc})" if str(exc) else ""
            self.fail(name, f"expected {expected}, got {value!r}{detail}")

    def table(self, name: str, required: bool = False) -> _Table:
        value = self.raw(name, _MISSING if required else {})
        return _Table(self.path, value, self.key(name))

    def done(self):
        extra = sorted(set(self.data) - self.seen)
        if extra:
            self.fail(extra[0], f"unknown key (known: {', '.join(sorted(self.seen))})")


def _num(v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise TypeError
    return float(v)


def _pos(v: Any) -> float:
    f = _num(v)
    if not f > 0:
        raise ValueError("must be > 0")
    return f


def _fraction(v: Any) -> float:
    f = _num(v)
    if not 0 < f <= 1:
        raise ValueError("must be in (0, 1]")
    return f


def _nonneg(v: Any) -> float:
    f = _num(v)
    if not f >= 0:
        raise ValueError("must be >= 0")
    return f


def _int(v: Any, low: int = 1) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise TypeError
    if v < low:
        raise ValueError(f"must be >= {low}")
    return v


def _bool(v: Any) -> bool:
    if not isinstance(v, bool):
        raise TypeError
    return v


def _str(v: Any) -> str:
    if not isinstance(v, str) or not v:
        raise TypeError
    return v


def _list(conv: Callable[[Any], Any], length: int | None = None):
    def parse(v: Any) -> tuple:
        if not isinstance(v, list) or (length is not None and len(v) != length):
            raise TypeError
        return tuple(conv(x) for x in v)

    return parse


def _range(v: Any) -> tuple[float, float]:
    lo, hi = _list(_num, 2)(v)
    if math.isnan(lo) or math.isnan(hi) or lo > hi:
        raise ValueError("need low <= high")
    return lo, hi


def _ranges(v: Any) -> MappingProxyType:
    if not isinstance(v, dict):
        raise TypeError
    return MappingProxyType({_str(k): _range(r) for k, r in v.items()})


def _per_joint(joints: tuple[str, ...]):
    """A scalar (same value on every actuated joint) or a table joint -> value."""

    def parse(v: Any) -> MappingProxyType:
        if isinstance(v, dict):
            unknown = sorted(set(v) - set(joints))
            if unknown:
                raise ValueError(f"not an actuated joint: {unknown[0]}")
            return MappingProxyType({k: _nonneg(x) for k, x in v.items()})
        return MappingProxyType(dict.fromkeys(joints, _nonneg(v)))

    return parse


def _masses(v: Any) -> tuple[str, ...] | bool:
    return _bool(v) if isinstance(v, bool) else _list(_str)(v)


def _unit3(v: Any) -> tuple[float, float, float]:
    n = _list(_num, 3)(v)
    norm = math.sqrt(sum(x * x for x in n))
    if abs(norm - 1.0) > 1e-9:
        raise ValueError(f"must be a unit vector (norm {norm:.6g})")
    return n


def load_spec(path: str | os.PathLike) -> SystemSpec:
    """Load and validate a system spec.

    Args:
        path: the TOML file; its stem is the system's name.

    Returns:
        The spec, with ``urdf`` resolved to an absolute path and ``hash`` the first 16 hex
        digits of SHA-256 over the spec file's bytes followed by the URDF file's bytes.

    Raises:
        SpecError: unreadable file, bad TOML, unknown key, missing key or wrong type.
    """
    path = os.path.abspath(os.fspath(path))
    try:
        with open(path, "rb") as fh:
            raw_bytes = fh.read()
        data = tomllib.loads(raw_bytes.decode("utf-8"))
    except OSError as exc:
        raise SpecError(path, "<file>", f"cannot read: {exc.strerror}") from exc
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SpecError(path, "<file>", f"not valid TOML: {exc}") from exc
    root = _Table(path, data, "")
    urdf = os.path.normpath(os.path.join(os.path.dirname(path), root.get("urdf", _str, "a string")))
    if not os.path.isfile(urdf):
        root.fail("urdf", f"no such file: {urdf}")
    with open(urdf, "rb") as fh:
        digest = hashlib.sha256(raw_bytes + b"\0" + fh.read()).hexdigest()[:16]
    description = root.get("description", _str, "a string", "")

    t = root.table("simulation", required=True)
    simulation = SimulationSpec(
        dt=t.get("dt", _pos, "a number > 0"),
        substeps=t.get("substeps", _int, "an integer >= 1"),
        floor=t.get("floor", _bool, "a boolean"),
        contact_force_threshold=t.get("contact_force_threshold", _pos, "a number > 0 [N]", 1.0),
    )
    t.done()

    acts = root.raw("actuators")
    if not isinstance(acts, list) or not acts:
        root.fail("actuators", "expected a non-empty array of tables [[actuators]]")
    actuators = []
    for i, item in enumerate(acts):
        a = _Table(path, item, f"actuators[{i}]")
        actuators.append(
            ActuatorSpec(
                joint=a.get("joint", _str, "a joint name"),
                limit=a.get("limit", _pos, "a number > 0"),
                gear=a.get("gear", _pos, "a number > 0"),
                armature=a.get("armature", _nonneg, "a number >= 0 [kg m^2]", 0.0),
            )
        )
        a.done()
    joints = tuple(a.joint for a in actuators)
    if len(set(joints)) != len(joints):
        root.fail("actuators", "a joint is actuated twice")

    t = root.table("contacts")
    frames = t.get("frames", _list(_str), "an array of frame names", ())
    t.done()
    mode_items = root.raw("modes")
    if not isinstance(mode_items, list) or not mode_items:
        root.fail("modes", "expected a non-empty array of tables [[modes]]")
    modes = []
    for i, item in enumerate(mode_items):
        m = _Table(path, item, f"modes[{i}]")
        mode = ModeSpec(m.get("name", _str, "a string"), m.get("contacts", _list(_str), "frames"))
        for f in mode.contacts:
            if f not in frames:
                m.fail("contacts", f"{f!r} is not in contacts.frames {list(frames)}")
        m.done()
        modes.append(mode)
    if len({m.name for m in modes}) != len(modes):
        root.fail("modes", "mode names must be unique")
    if len({frozenset(m.contacts) for m in modes}) != len(modes):
        root.fail("modes", "two modes hold the same contact set")

    t = root.table("effects")
    per_joint = _per_joint(joints)
    zero = MappingProxyType(dict.fromkeys(joints, 0.0))
    effects = EffectsSpec(
        damping=t.get("damping", per_joint, "a number >= 0 or a table joint -> number", zero),
        frictionloss=t.get("frictionloss", per_joint, "a number >= 0 or a table", zero),
        armature=t.get("armature", per_joint, "a number >= 0 or a table", zero),
        contact_solref=t.get("contact_solref", _list(_num, 2), "2 numbers", (0.02, 1.0)),
        contact_solimp=t.get(
            "contact_solimp", _list(_num, 5), "5 numbers", (0.9, 0.95, 0.001, 0.5, 2.0)
        ),
        contact_friction=t.get("contact_friction", _nonneg, "a number >= 0", 1.0),
        actuator_gain=t.get("actuator_gain", _pos, "a number > 0", 1.0),
    )
    t.done()

    wall = None
    if "wall" in data:
        t = root.table("wall")
        wall = WallSpec(
            frame=t.get("frame", _str, "a frame name"),
            normal=t.get("normal", _unit3, "a unit 3-vector"),
            offset=t.get("offset", _num, "a number [m]"),
            stiffness=t.get("stiffness", _nonneg, "a number >= 0 [N/m]"),
            damping=t.get("damping", _nonneg, "a number >= 0 [N s/m]"),
        )
        if wall.frame not in frames:
            t.fail("frame", f"{wall.frame!r} is not in contacts.frames {list(frames)}")
        t.done()

    sampling = _sampling(root.table("sampling", required=True), actuators)
    t = root.table("parameters")
    parameters = ParametersSpec(
        masses=t.get("masses", _masses, "true/false or an array of link names", True),
        lengths=t.get("lengths", _list(_str), "an array of link names", ()),
        initial_error=t.get("initial_error", _nonneg, "a number >= 0", 0.5),
        wall_stiffness=t.get("wall_stiffness", _bool, "a boolean", False),
        wall_damping=t.get("wall_damping", _bool, "a boolean", False),
        rail_angle=t.get("rail_angle", _bool, "a boolean", False),
    )
    t.done()
    t = root.table("networks", required=True)
    widths = _list(lambda v: _int(v, 1))
    networks = NetworkSpec(
        activation=t.get("activation", _str, "a string", "elu"),
        nmoe_hidden=t.get("nmoe_hidden", widths, "an array of layer widths"),
        gate_hidden=t.get("gate_hidden", widths, "an array of layer widths"),
        bb_hidden=t.get("bb_hidden", widths, "an array of layer widths"),
        mbb_hidden=t.get("mbb_hidden", widths, "an array of layer widths"),
    )
    t.done()
    t = root.table("mppi", required=True)
    mppi = MPPISpec(
        horizon=t.get("horizon", _int, "an integer >= 1"),
        samples=t.get("samples", _int, "an integer >= 1"),
        temperature=t.get("temperature", _pos, "a number > 0"),
        noise=t.get("noise", _pos, "a number > 0"),
        speed_bound=t.get("speed_bound", _pos, "a number > 0 (inf: no bound)", 2.0),
        input_scale=t.get("input_scale", _fraction, "a number in (0, 1]", 1.0),
    )
    t.done()
    reward_table = root.table("reward", required=True)
    reward = _reward(reward_table)
    if reward.max_base_pitch is not None and sampling.placement != "ground":
        reward_table.fail("max_base_pitch", 'needs sampling.placement = "ground" (its '
                          "pitch_joint is the base's pitch)")
    root.done()
    return SystemSpec(
        name=os.path.splitext(os.path.basename(path))[0],
        path=path,
        hash=digest,
        urdf=urdf,
        description=description,
        simulation=simulation,
        actuators=tuple(actuators),
        contact_frames=frames,
        modes=tuple(modes),
        effects=effects,
        wall=wall,
        sampling=sampling,
        parameters=parameters,
        networks=networks,
        mppi=mppi,
        reward=reward,
    )


def _sampling(t: _Table, actuators: list[ActuatorSpec]) -> SamplingSpec:
    default_u = MappingProxyType({a.joint: (-a.limit, a.limit) for a in actuators})
    placement = t.get("placement", _str, '"none" or "ground"', "none")
    if placement not in ("none", "ground"):
        t.fail("placement", f'expected "none" or "ground", got {placement!r}')
    spec = SamplingSpec(
        q=t.get("q", _ranges, "a table joint -> [low, high]"),
        v=t.get("v", _ranges, "a table joint -> [low, high]"),
        u=t.get("u", _ranges, "a table joint -> [low, high]", default_u),
        placement=placement,
        height_joint=t.get("height_joint", _str, "a joint name", None),
        pitch_joint=t.get("pitch_joint", _str, "a joint name", None),
        clearance=t.get("clearance", _range, "[low, high] [m]", (0.0, 0.2)),
        penetration=t.get("penetration", _range, "[low, high] [m]", (0.0, 0.003)),
        rollout_length=t.get("rollout_length", _int, "an integer >= 1", 50),
        min_base_height=t.get("min_base_height", _num, "a number [m]", None),
    )
    if set(spec.u) != {a.joint for a in actuators}:
        t.fail("u", "needs exactly one range per actuated joint")
    if placement == "ground" and (spec.height_joint is None or spec.pitch_joint is None):
        t.fail("placement", '"ground" needs height_joint and pitch_joint')
    t.done()
    return spec


def _reward(t: _Table) -> RewardSpec:
    items = t.raw("terms")
    if not isinstance(items, list):
        t.fail("terms", "expected an array of tables")
    terms = []
    for i, item in enumerate(items):
        r = _Table(t.path, item, t.key(f"terms[{i}]"))
        terms.append(
            RewardTermSpec(
                signal=r.get("signal", _str, "a string"),
                bounds=r.get("bounds", _range, "[low, high]"),
                margin=r.get("margin", _nonneg, "a number >= 0"),
            )
        )
        r.done()
    target = t.get("target", _list(_num), "an array of numbers", ())
    max_pitch = t.get("max_base_pitch", _pos, "a number > 0 [rad]", None)
    t.done()
    return RewardSpec(tuple(terms), target, max_pitch)
