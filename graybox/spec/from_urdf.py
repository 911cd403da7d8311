"""A system spec for a user's own robot: a URDF, contact frames, actuated joints and dt.

``graybox sysid --urdf robot.urdf --contacts a,b --actuated j1,j2 --data logs.npz`` has no
TOML; this builds the equivalent :class:`SystemSpec` with these defaults:

- modes: every subset of the contact frames (singles, pairs, ..., then free), as for the
  paper's Hopper, for up to :data:`MAX_DEFAULT_FRAMES` frames; more frames need ``--modes``;
- the root: a named robot's own (solo12 and go1 float), fixed for a file, or ``--root-joint``;
- trainable parameters: every link's mass (dummy links excluded), starting *at the URDF's
  values* (initial_error 0: the URDF is the user's best guess, not a perturbed truth);
- networks: gates [16] and every model kind's own default sizes (``graybox.kinds``: the
  paper's Hopper/HalfCheetah sizes, NMOE MLP [32], BB [256, 256], MBB [128]);
- the white box: graybox's (:func:`default_whitebox`): drives with unknown armature, damping
  and Coulomb friction on every actuated joint (learned from 1 % of their priors' tops), the
  URDF's joint limits, compliant ground contact at the contact frames (a floor at z = 0) with
  each frame's sphere radius learned, starting at ``--contact-radius`` or its estimate from the
  URDF's geometry (``graybox.robot.contact_radius``: a collision sphere, a fit to the meshes),
  semi-implicit integration in substeps of at most 2 ms, gates that see the contacts;
- no simulator: effects, sampling, MPPI and reward are empty placeholders.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import MappingProxyType

from graybox.cache import content_hash
from graybox.errors import GrayboxError
from graybox.spec.schema import (
    ActuatorSpec,
    EffectsSpec,
    ModeSpec,
    MPPISpec,
    NetworkSpec,
    ParametersSpec,
    RewardSpec,
    SamplingSpec,
    SimulationSpec,
    SystemSpec,
)
from graybox.spec.whitebox_schema import PRIOR_START, TermSpec, WhiteBoxSpec
from graybox.symbolic.modes import enumerate_modes
from graybox.vocabulary import DRIVE_NEUTRAL, DriveTerm, WhiteBoxVariant, parse_root_joint

_EMPTY = MappingProxyType({})
PRIORS = {"armature": (0.0, 0.1), "damping": (0.0, 1.0), "friction": (0.0, 1.0)}
MAX_SUBSTEP = 0.002  # [s]


def default_whitebox(
    actuated: Sequence[str],
    contacts: Sequence[str],
    dt: float,
    radius: Mapping[str, float] | None = None,
    input_gain: bool = False,
    saturate: bool = False,
) -> WhiteBoxSpec:
    """Return graybox's white box for a robot known only by its URDF (see the module doc);
    ``radius``: the user's contact radii by frame (the key "": every frame) [m];
    ``input_gain``: each actuated joint's applied effort is gain * commanded + offset, both
    learned from 1 and 0 (``--input-gain``); ``saturate``: each drive's applied effort is
    clipped at the URDF's effort limit (``--saturate``)."""
    drives = {
        term: TermSpec(MappingProxyType(dict.fromkeys(actuated, PRIOR_START * hi)), True, (lo, hi))
        for term, (lo, hi) in PRIORS.items()
    }
    if input_gain:
        for term in (DriveTerm.GAIN, DriveTerm.OFFSET):
            start = DRIVE_NEUTRAL[term.value]
            drives[term.value] = TermSpec(MappingProxyType(dict.fromkeys(actuated, start)), True)
    return WhiteBoxSpec.of(
        WhiteBoxVariant.GRAYBOX,
        substeps=max(1, math.ceil(dt / MAX_SUBSTEP - 1e-9)),
        drives=MappingProxyType(drives),
        gate_features=bool(contacts),
        contact_radius=MappingProxyType(dict(radius or {})),
        contact_radius_learn=True,
        effort_limits_from_urdf=saturate,
    )


def parse_contact_radius(text: str | None, contacts: Sequence[str]) -> dict[str, float]:
    """Return ``--contact-radius``'s radii [m]: "R" (every contact frame: the key "") or
    "frame=R,frame=R" (the others keep their estimates); {} without it.

    Raises:
        GrayboxError: a value that is not a number > 0, or a frame not among the contacts.
    """
    if not text:
        return {}
    out = {}
    for item in (i.strip() for i in text.split(",")):
        frame, sep, number = item.rpartition("=") if "=" in item else ("", "", item)
        frame = frame.strip()
        if sep and frame not in contacts:
            raise GrayboxError(
                f"--contact-radius: {frame!r} is not a contact frame "
                f"(--contacts: {', '.join(contacts) or 'none'})"
            )
        try:
            value = float(number)
        except ValueError:
            value = float("nan")
        if not (math.isfinite(value) and value > 0):
            raise GrayboxError(
                f"--contact-radius: {item!r}: expected a radius [m] > 0 (R or frame=R,...)"
            )
        if frame in out or (not sep and len(text.split(",")) > 1):
            raise GrayboxError(f"--contact-radius: {item!r}: one R, or each frame once")
        out[frame] = value
    return out


MAX_DEFAULT_FRAMES = 4  # every subset of up to this many contact frames is a default mode


def root_joint_of(value: str, natural: str | None) -> str | None:
    """Return the root joint for ``--root-joint`` (``auto``: the named robot's own, or fixed
    for a file)."""
    try:
        return parse_root_joint(value, "--root-joint", natural)
    except ValueError as exc:
        raise GrayboxError(str(exc)) from None


def parse_modes(text: str | None, contacts: Sequence[str]) -> tuple[ModeSpec, ...]:
    """Return the modes of ``--modes`` ("a+b,a,free": each a '+'-joined contact set, "free"
    the empty one), or by default every subset of up to :data:`MAX_DEFAULT_FRAMES` frames.

    Raises:
        GrayboxError: an unknown or repeated frame, a mode named twice, or more frames than
            the default covers without ``--modes``.
    """
    if not text:
        if len(contacts) > MAX_DEFAULT_FRAMES:
            raise GrayboxError(
                f"--contacts: {len(contacts)} frames make {2 ** len(contacts)} contact modes; "
                f"the default covers up to {MAX_DEFAULT_FRAMES} frames: choose the modes "
                "with --modes (e.g. --modes a+b,a,b,free)"
            )
        return tuple(
            ModeSpec("+".join(m) if m else "free", tuple(m))
            for m in enumerate_modes(tuple(contacts))
        )
    modes, seen = [], set()
    for item in (m.strip() for m in text.split(",")):
        frames = () if item == "free" else tuple(f.strip() for f in item.split("+"))
        unknown = [f for f in frames if f not in contacts]
        if unknown:
            raise GrayboxError(
                f"--modes: {item!r} names {', '.join(unknown)}, not among --contacts "
                f"({', '.join(contacts) or 'none'})"
            )
        key = frozenset(frames)
        if key in seen or len(key) != len(frames):
            raise GrayboxError(f"--modes: {item!r} repeats a frame or a mode")
        seen.add(key)
        modes.append(ModeSpec("+".join(frames) if frames else "free", frames))
    return tuple(modes)


def check_names(
    urdf: Path, contacts: Sequence[str], actuated: Sequence[str], root_joint: str | None = None
) -> None:
    """Raise GrayboxError unless the actuated joints and contact frames exist in the URDF,
    each named once, with at least one actuated joint of one degree of freedom."""
    from graybox.robot import Robot

    if not actuated:
        raise GrayboxError("--actuated: name at least one actuated joint")
    robot = Robot.from_urdf(urdf, root_joint=root_joint)
    for what, names, known in (
        ("--actuated", actuated, robot.joint_names),
        ("--contacts", contacts, robot.frame_names),
    ):
        twice = sorted({n for n in names if list(names).count(n) > 1})
        if twice:
            raise GrayboxError(f"{what}: {', '.join(twice)} named twice")
        unknown = [n for n in names if n not in known]
        if unknown:
            raise GrayboxError(
                f"{what}: unknown {', '.join(unknown)}; the robot has: {', '.join(known)}"
            )
    model = robot.model
    for joint in actuated:
        if model.joints[model.getJointId(joint)].nv != 1:
            raise GrayboxError(f"--actuated: joint {joint!r} must have one degree of freedom")


def spec_from_urdf(
    urdf: str | Path,
    contacts: Sequence[str],
    actuated: Sequence[str],
    dt: float,
    name: str | None = None,
    root_joint: str = "auto",
    modes: str | None = None,
    contact_radius: str | None = None,
    input_gain: bool = False,
    locked: Mapping[str, float | None] | None = None,
    saturate: bool = False,
) -> SystemSpec:
    """Return a SystemSpec with graybox's defaults for a URDF (see the module docstring).

    Args:
        urdf: a URDF file, a bundled URDF's or an example-robot-data name.
        root_joint: "auto" (a named robot's own: solo12 and go1 float; a file is fixed),
            "fixed" or "free_flyer".
        modes: the contact modes, as ``--modes`` takes them (:func:`parse_modes`).
        contact_radius: the contact frames' start radii, as ``--contact-radius`` takes them
            (:func:`parse_contact_radius`; default: estimated from the URDF). Not in the
            spec's hash: the radius is learned, and a model rebuilt without it (a saved
            run's recipe) gets it back from its theta.
        input_gain: learn a gain and an offset on each actuated joint's commanded effort
            (:func:`default_whitebox`).
        locked: joints held fixed, {name: position or None (0, or its limit nearest 0)}:
            the spec's URDF is then :func:`graybox.robot.locked_joints.lock_joints`'s copy.
        saturate: the drives saturate at the URDF's effort limits (:func:`default_whitebox`).
    """
    from graybox.robot.locked_joints import lock_joints
    from graybox.robot.sources import resolve

    path, natural = resolve(urdf)
    if locked:
        path = lock_joints(path, locked)
    root = root_joint_of(root_joint, natural)
    if dt <= 0:
        raise GrayboxError(f"dt must be positive, got {dt}")
    check_names(path, contacts, actuated, root)
    mode_specs = parse_modes(modes, contacts)
    radius = parse_contact_radius(contact_radius, contacts)
    return SystemSpec(
        name=name or path.stem,
        path="",
        hash=content_hash(
            path.read_bytes(),
            ",".join(contacts),
            ",".join(actuated),
            str(dt),
            str(root),
            ";".join(m.name for m in mode_specs),
            *(["saturate"] if saturate else []),  # unsaid: the hash of before
            length=16,
        ),
        urdf=str(path),
        description=f"{path.name} (no spec file: graybox defaults)",
        simulation=SimulationSpec(dt=dt, substeps=1, floor=False, contact_force_threshold=1.0),
        actuators=tuple(ActuatorSpec(j, float("inf"), 1.0) for j in actuated),
        contact_frames=tuple(contacts),
        modes=mode_specs,
        effects=EffectsSpec(
            _EMPTY, _EMPTY, _EMPTY, (0.02, 1.0), (0.9, 0.95, 0.001, 0.5, 2.0), 1.0, 1.0
        ),
        wall=None,
        sampling=SamplingSpec(
            _EMPTY, _EMPTY, _EMPTY, "none", None, None, (0.0, 0.0), (0.0, 0.0), 1, None
        ),
        parameters=ParametersSpec(True, (), 0.0, False, False, False),
        networks=NetworkSpec("elu", (16,), _EMPTY),
        mppi=MPPISpec(64, 64, 0.01, 0.1),
        reward=RewardSpec((), ()),
        whitebox=default_whitebox(actuated, contacts, dt, radius, input_gain, saturate),
        root_joint=root,
    )
