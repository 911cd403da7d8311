"""Parse a system spec TOML file into a :class:`~graybox.spec.schema.SystemSpec`.

Every key is checked: an unknown key, a missing required key or a value of the wrong type
raises :class:`graybox.errors.SpecError` naming the file, the dotted key and the expected
type. This module is the file edge of the spec package; the dataclasses stay pure. Each
table has its own parser below; :func:`load_spec` reads the file and assembles them.
"""

from __future__ import annotations

import hashlib
import os
import tomllib
from types import MappingProxyType
from typing import Any

from graybox.errors import SpecError
from graybox.spec import toml_table as T
from graybox.spec.schema import (
    ActuatorSpec,
    EffectsSpec,
    EnvSpec,
    ModeSpec,
    MPPISpec,
    NetworkSpec,
    ParametersSpec,
    RewardSpec,
    RewardTermSpec,
    SamplingSpec,
    SimulationSpec,
    StudySpec,
    SystemSpec,
    WallSpec,
)
from graybox.spec.toml_table import Table
from graybox.spec.unmodelled_loader import parse_unmodelled
from graybox.spec.whitebox_loader import parse_whitebox
from graybox.vocabulary import InitialSampler, RootJoint, parse_root_joint

GATING_STUDIES = ("phase", "effects")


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
    raw_bytes, data = _read(path)
    root = Table(path, data, "")
    urdf = os.path.normpath(
        os.path.join(os.path.dirname(path), root.get("urdf", T.str_, "a string"))
    )
    if not os.path.isfile(urdf):
        root.fail("urdf", f"no such file: {urdf}")
    with open(urdf, "rb") as fh:
        digest = hashlib.sha256(raw_bytes + b"\0" + fh.read()).hexdigest()[:16]
    actuators = _actuators(root)
    joints = tuple(a.joint for a in actuators)
    frames, modes = _contacts(root)
    sampling = _sampling(root.table("sampling", required=True), actuators)
    reward_table = root.table("reward", required=True)
    reward = _reward(reward_table)
    if reward.max_base_pitch is not None and sampling.placement not in ("ground", "floating"):
        reward_table.fail(
            "max_base_pitch",
            'needs sampling.placement = "ground" (its pitch_joint is the base\'s pitch) '
            'or "floating" (the tilt of the base\'s z axis)',
        )
    root_joint = _root_joint(root)
    if (sampling.placement == "floating") != (root_joint == RootJoint.FREE_FLYER):
        root.table("sampling").fail(
            "placement", '"floating" is the placement of root_joint = "free_flyer", and only it'
        )
    spec = SystemSpec(
        name=os.path.splitext(os.path.basename(path))[0],
        path=path,
        hash=digest,
        urdf=urdf,
        description=root.get("description", T.str_, "a string", ""),
        simulation=_simulation(root.table("simulation", required=True)),
        actuators=actuators,
        contact_frames=frames,
        modes=modes,
        effects=_effects(root.table("effects"), joints),
        wall=_wall(root.table("wall"), frames) if "wall" in data else None,
        sampling=sampling,
        parameters=_parameters(root.table("parameters")),
        networks=_networks(root.table("networks", required=True)),
        mppi=_mppi(root.table("mppi", required=True)),
        reward=reward,
        env=_env(root.table("env")),
        study=_study(root.table("study")),
        whitebox=parse_whitebox(root.table("whitebox"), joints),
        root_joint=root_joint,
    )
    root.done()
    return spec


def _root_joint(t: Table) -> str | None:
    """Return the spec's root joint: None (fixed; "auto" for its URDF file) or "free_flyer"."""
    return parse_root_joint(t.choice("root_joint", RootJoint, RootJoint.FIXED), "root_joint")


def _read(path: str) -> tuple[bytes, dict]:
    try:
        with open(path, "rb") as fh:
            raw_bytes = fh.read()
        return raw_bytes, tomllib.loads(raw_bytes.decode("utf-8"))
    except OSError as exc:
        raise SpecError(path, "<file>", f"cannot read: {exc.strerror}") from exc
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SpecError(path, "<file>", f"not valid TOML: {exc}") from exc


def _simulation(t: Table) -> SimulationSpec:
    spec = SimulationSpec(
        dt=t.get("dt", T.pos, "a number > 0"),
        substeps=t.get("substeps", T.int_, "an integer >= 1"),
        floor=t.get("floor", T.bool_, "a boolean"),
        contact_force_threshold=t.get("contact_force_threshold", T.pos, "a number > 0 [N]", 1.0),
    )
    t.done()
    return spec


def _actuators(root: Table) -> tuple[ActuatorSpec, ...]:
    acts = root.raw("actuators")
    if not isinstance(acts, list) or not acts:
        root.fail("actuators", "expected a non-empty array of tables [[actuators]]")
    actuators = []
    for i, item in enumerate(acts):
        a = Table(root.path, item, f"actuators[{i}]")
        actuators.append(
            ActuatorSpec(
                joint=a.get("joint", T.str_, "a joint name"),
                limit=a.get("limit", T.pos, "a number > 0"),
                gear=a.get("gear", T.pos, "a number > 0"),
                armature=a.get("armature", T.nonneg, "a number >= 0 [kg m^2]", 0.0),
            )
        )
        a.done()
    joints = [a.joint for a in actuators]
    if len(set(joints)) != len(joints):
        root.fail("actuators", "a joint is actuated twice")
    return tuple(actuators)


def _contacts(root: Table) -> tuple[tuple[str, ...], tuple[ModeSpec, ...]]:
    t = root.table("contacts")
    frames = t.get("frames", T.list_(T.str_), "an array of frame names", ())
    t.done()
    items = root.raw("modes")
    if not isinstance(items, list) or not items:
        root.fail("modes", "expected a non-empty array of tables [[modes]]")
    modes = []
    for i, item in enumerate(items):
        m = Table(root.path, item, f"modes[{i}]")
        mode = ModeSpec(
            m.get("name", T.str_, "a string"), m.get("contacts", T.list_(T.str_), "frames")
        )
        for f in mode.contacts:
            if f not in frames:
                m.fail("contacts", f"{f!r} is not in contacts.frames {list(frames)}")
        m.done()
        modes.append(mode)
    if len({m.name for m in modes}) != len(modes):
        root.fail("modes", "mode names must be unique")
    if len({frozenset(m.contacts) for m in modes}) != len(modes):
        root.fail("modes", "two modes hold the same contact set")
    return frames, tuple(modes)


def _effects(t: Table, joints: tuple[str, ...]) -> EffectsSpec:
    per_joint = T.per_joint(joints)
    zero = MappingProxyType(dict.fromkeys(joints, 0.0))
    effects = EffectsSpec(
        damping=t.get("damping", per_joint, "a number >= 0 or a table joint -> number", zero),
        frictionloss=t.get("frictionloss", per_joint, "a number >= 0 or a table", zero),
        armature=t.get("armature", per_joint, "a number >= 0 or a table", zero),
        contact_solref=t.get("contact_solref", T.list_(T.num, 2), "2 numbers", (0.02, 1.0)),
        contact_solimp=t.get(
            "contact_solimp", T.list_(T.num, 5), "5 numbers", (0.9, 0.95, 0.001, 0.5, 2.0)
        ),
        contact_friction=t.get("contact_friction", T.nonneg, "a number >= 0", 1.0),
        actuator_gain=t.get("actuator_gain", T.pos, "a number > 0", 1.0),
        stiffness=t.get("stiffness", per_joint, "a number >= 0 or a table", zero),
        springref=t.get("springref", _signed_per_joint(joints), "a number or a table", zero),
        unmodelled=parse_unmodelled(t.table("unmodelled"), joints),
    )
    t.done()
    return effects


def _signed_per_joint(joints: tuple[str, ...]):
    def parse(v: Any) -> MappingProxyType:
        if isinstance(v, dict):
            unknown = sorted(set(v) - set(joints))
            if unknown:
                raise ValueError(f"not an actuated joint: {unknown[0]}")
            return MappingProxyType({j: T.num(v.get(j, 0.0)) for j in joints})
        return MappingProxyType(dict.fromkeys(joints, T.num(v)))

    return parse


def _wall(t: Table, frames: tuple[str, ...]) -> WallSpec:
    wall = WallSpec(
        frame=t.get("frame", T.str_, "a frame name"),
        normal=t.get("normal", T.unit3, "a unit 3-vector"),
        offset=t.get("offset", T.num, "a number [m]"),
        stiffness=t.get("stiffness", T.nonneg, "a number >= 0 [N/m]"),
        damping=t.get("damping", T.nonneg, "a number >= 0 [N s/m]"),
    )
    if wall.frame not in frames:
        t.fail("frame", f"{wall.frame!r} is not in contacts.frames {list(frames)}")
    t.done()
    return wall


def _parameters(t: Table) -> ParametersSpec:
    spec = ParametersSpec(
        masses=t.get("masses", T.masses, "true/false or an array of link names", True),
        lengths=t.get("lengths", T.list_(T.str_), "an array of link names", ()),
        initial_error=t.get("initial_error", T.nonneg, "a number >= 0", 0.5),
        wall_stiffness=t.get("wall_stiffness", T.bool_, "a boolean", False),
        wall_damping=t.get("wall_damping", T.bool_, "a boolean", False),
        rail_angle=t.get("rail_angle", T.bool_, "a boolean", False),
    )
    t.done()
    return spec


def _networks(t: Table) -> NetworkSpec:
    widths = T.list_(lambda v: T.int_(v, 1))
    activation = t.get("activation", T.str_, "a string", "elu")
    gate_hidden = t.get("gate_hidden", widths, "an array of layer widths", (16,))
    kinds = {}
    for name in sorted(set(t.data) - {"activation", "gate_hidden"}):
        table = t.table(name)  # [networks.<kind>]: options the kind itself checks
        kinds[name] = MappingProxyType({k: _plain(v) for k, v in table.data.items()})
    t.done()
    return NetworkSpec(activation, gate_hidden, MappingProxyType(kinds))


def _plain(value: Any) -> Any:
    """TOML arrays as tuples (hashable, immutable), nested tables as read-only mappings."""
    if isinstance(value, list):
        return tuple(_plain(v) for v in value)
    if isinstance(value, dict):
        return MappingProxyType({k: _plain(v) for k, v in value.items()})
    return value


def _mppi(t: Table) -> MPPISpec:
    spec = MPPISpec(
        horizon=t.get("horizon", T.int_, "an integer >= 1"),
        samples=t.get("samples", T.int_, "an integer >= 1"),
        temperature=t.get("temperature", T.pos, "a number > 0"),
        noise=t.get("noise", T.pos, "a number > 0"),
        speed_bound=t.get("speed_bound", T.pos, "a number > 0 (inf: no bound)", 2.0),
        input_scale=t.get("input_scale", T.fraction, "a number in (0, 1]", 1.0),
    )
    t.done()
    return spec


def _env(t: Table) -> EnvSpec:
    start = t.get("start", _joint_values, "a table joint -> position", MappingProxyType({}))
    spec = EnvSpec(
        id=t.get("id", T.str_, "a Gymnasium id string", None),
        episode_steps=t.get("episode_steps", T.int_, "an integer >= 1", EnvSpec().episode_steps),
        init_noise=t.get("init_noise", T.nonneg, "a number >= 0", EnvSpec().init_noise),
        start=start,
    )
    t.done()
    return spec


def _joint_values(v: Any) -> MappingProxyType:
    if not isinstance(v, dict):
        raise TypeError
    return MappingProxyType({T.str_(k): T.num(x) for k, x in v.items()})


def _study(t: Table) -> StudySpec:
    d = StudySpec()
    gating = t.get("gating", T.str_, f"one of {', '.join(GATING_STUDIES)}", None)
    if gating is not None and gating not in GATING_STUDIES:
        t.fail("gating", f"expected one of {', '.join(GATING_STUDIES)}, got {gating!r}")
    spec = StudySpec(
        episodes=t.get("episodes", T.int_, "an integer >= 1", d.episodes),
        episode_steps=t.get("episode_steps", T.int_, "an integer >= 1", d.episode_steps),
        horizon=t.get("horizon", T.int_, "an integer >= 1", None),
        samples=t.get("samples", T.int_, "an integer >= 1", None),
        initial_samples=t.get("initial_samples", T.int_, "an integer >= 1", d.initial_samples),
        refit_steps=t.get("refit_steps", T.int_, "an integer >= 1", d.refit_steps),
        initial_sampler=_initial_sampler(t, d.initial_sampler),
        refit_every=t.get("refit_every", lambda v: T.int_(v, 0), "an integer >= 0", d.refit_every),
        rollout_horizon=t.get("rollout_horizon", T.int_, "an integer >= 1", d.rollout_horizon),
        gating=gating,
        gating_levels=t.get(
            "gating_levels", T.list_(T.nonneg), "an array of numbers >= 0", d.gating_levels
        ),
        mbrl=t.get("mbrl", T.bool_, "true or false", d.mbrl),
    )
    t.done()
    return spec


def _initial_sampler(t: Table, default: str) -> str:
    return t.choice("initial_sampler", InitialSampler, default)


def _sampling(t: Table, actuators: tuple[ActuatorSpec, ...]) -> SamplingSpec:
    default_u = MappingProxyType({a.joint: (-a.limit, a.limit) for a in actuators})
    placement = t.get("placement", T.str_, '"none", "ground" or "floating"', "none")
    if placement not in ("none", "ground", "floating"):
        t.fail("placement", f'expected "none", "ground" or "floating", got {placement!r}')
    spec = SamplingSpec(
        q=t.get("q", T.ranges, "a table joint -> [low, high]"),
        v=t.get("v", T.ranges, "a table joint -> [low, high]"),
        u=t.get("u", T.ranges, "a table joint -> [low, high]", default_u),
        placement=placement,
        height_joint=t.get("height_joint", T.str_, "a joint name", None),
        pitch_joint=t.get("pitch_joint", T.str_, "a joint name", None),
        clearance=t.get("clearance", T.range_, "[low, high] [m]", (0.0, 0.2)),
        penetration=t.get("penetration", T.range_, "[low, high] [m]", (0.0, 0.003)),
        rollout_length=t.get("rollout_length", T.int_, "an integer >= 1", 50),
        min_base_height=t.get("min_base_height", T.num, "a number [m]", None),
        input_scale=t.get("input_scale", T.fraction, "a number in (0, 1]", 1.0),
        base_tilt=t.get("base_tilt", T.nonneg, "a number >= 0 [rad]", 0.0),
    )
    if set(spec.u) != {a.joint for a in actuators}:
        t.fail("u", "needs exactly one range per actuated joint")
    if placement == "ground" and (spec.height_joint is None or spec.pitch_joint is None):
        t.fail("placement", '"ground" needs height_joint and pitch_joint')
    t.done()
    return spec


def _reward(t: Table) -> RewardSpec:
    items = t.raw("terms")
    if not isinstance(items, list):
        t.fail("terms", "expected an array of tables")
    terms = []
    for i, item in enumerate(items):
        r = Table(t.path, item, t.key(f"terms[{i}]"))
        terms.append(
            RewardTermSpec(
                signal=r.get("signal", T.str_, "a string"),
                bounds=r.get("bounds", T.range_, "[low, high]"),
                margin=r.get("margin", T.nonneg, "a number >= 0"),
            )
        )
        r.done()
    target = t.get("target", T.list_(T.num), "an array of numbers", ())
    max_pitch = t.get("max_base_pitch", T.pos, "a number > 0 [rad]", None)
    t.done()
    return RewardSpec(tuple(terms), target, max_pitch)
