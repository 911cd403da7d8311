"""Typed, frozen views of a system spec (``models/<system>.toml``).

A spec is data: which URDF, which joints are actuated, which contact frames and contact
modes exist, how the simulator is set up, which hard-to-model effects only the simulator
has, how states are sampled, what is trainable, and the paper's network, MPPI and reward
settings. Parsing and validation live in :mod:`graybox.spec.loader`; nothing here reads files.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from graybox.spec.unmodelled_schema import UnmodelledSpec
from graybox.spec.whitebox_schema import WhiteBoxSpec

Range = tuple[float, float]


@dataclass(frozen=True)
class SimulationSpec:
    """Ground-truth simulator settings.

    Attributes:
        dt: sample interval [s]; one dataset transition spans ``dt``.
        substeps: MuJoCo steps per sample; the MuJoCo timestep is ``dt / substeps`` [s].
        floor: whether a ground plane (z = 0) is added.
        contact_force_threshold: normal force [N] above which a contact counts for labels.
    """

    dt: float
    substeps: int
    floor: bool
    contact_force_threshold: float

    @property
    def timestep(self) -> float:
        """MuJoCo timestep [s]."""
        return self.dt / self.substeps


@dataclass(frozen=True)
class ActuatorSpec:
    """One actuated joint.

    Attributes:
        joint: URDF joint name.
        limit: symmetric torque [N·m] or force [N] limit; inputs lie in [-limit, limit].
        gear: MuJoCo motor gear; the simulator sets ``ctrl = u / gear``.
        armature: reflected rotor inertia [kg·m² or kg] of the drive, a known property of the
            robot: both the white box (Pinocchio's ``model.armature``) and the simulator have it.
    """

    joint: str
    limit: float
    gear: float
    armature: float = 0.0


@dataclass(frozen=True)
class ModeSpec:
    """One contact mode: a name and the contact frames held in contact (empty: free)."""

    name: str
    contacts: tuple[str, ...]


@dataclass(frozen=True)
class EffectsSpec:
    """Hard-to-model effects, applied in MuJoCo only (the white-box models lack them).

    Per-joint values map actuated joint names to a value; joints not listed get 0.

    Attributes:
        damping: viscous joint damping [N·m·s/rad or N·s/m].
        frictionloss: dry joint friction [N·m or N].
        armature: rotor inertia added to the joint [kg·m² or kg].
        stiffness: joint spring [N·m/rad or N/m] (MuJoCo's joint stiffness).
        springref: the springs' rest positions [rad or m].
        contact_solref: MuJoCo contact solref (timeconst [s], dampratio), or (-k, -b).
        contact_solimp: MuJoCo contact solimp (5 numbers).
        contact_friction: sliding friction coefficient of the contact geoms.
        actuator_gain: factor on the applied actuator force (1: exact).
        unmodelled: ``[effects.unmodelled]``, drive effects outside every white box's class
            (torque ripple, Stribeck friction, droop, gear loss, dead zone, input delay).
    """

    damping: Mapping[str, float]
    frictionloss: Mapping[str, float]
    armature: Mapping[str, float]
    contact_solref: tuple[float, float]
    contact_solimp: tuple[float, float, float, float, float]
    contact_friction: float
    actuator_gain: float
    stiffness: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    springref: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    unmodelled: UnmodelledSpec = field(default_factory=UnmodelledSpec)


@dataclass(frozen=True)
class WallSpec:
    """A compliant wall acting on one contact frame.

    The wall surface is the plane ``normal · p = offset`` (world frame, ``normal`` a unit
    vector pointing out of the wall). With the frame at ``p`` moving at ``pdot``, the
    penetration is ``offset - normal · p`` [m]; while it is positive the wall pushes along
    ``normal`` with ``F = stiffness * penetration - damping * (normal · pdot)`` [N].

    Attributes:
        frame: contact frame the wall acts on.
        normal: unit normal, shape (3,).
        offset: plane offset [m].
        stiffness: k [N/m].
        damping: b [N·s/m].
    """

    frame: str
    normal: tuple[float, float, float]
    offset: float
    stiffness: float
    damping: float


@dataclass(frozen=True)
class SamplingSpec:
    """State and input sampling ranges.

    Attributes:
        q: joint name -> (low, high) position range [rad or m].
        v: joint name -> (low, high) velocity range [rad/s or m/s].
        u: actuated joint name -> (low, high) input range; defaults to ±limit.
        placement: "none" (every coordinate from its range), "ground" (the height
            joint is solved so that the contact frames touch or clear the floor) or
            "floating" (a floating base placed on the floor: :mod:`graybox.data.floating_states`).
        height_joint: prismatic joint giving the base height ("ground" only).
        pitch_joint: revolute joint giving the base pitch about +y ("ground" only).
        clearance: (low, high) height [m] of the lowest contact point in free samples.
        penetration: (low, high) depth [m] of the touching contact points.
        rollout_length: steps per random-input rollout before a restart.
        min_base_height: a rollout restarts when the height joint drops below this [m].
        input_scale: inputs are drawn in this share of their ranges (1: all of them; the
            ``[mppi] input_scale`` of a task, for data like what control applies).
        base_tilt: largest |roll| and |pitch| [rad] of a floating base ("floating" only).
    """

    q: Mapping[str, Range]
    v: Mapping[str, Range]
    u: Mapping[str, Range]
    placement: str
    height_joint: str | None
    pitch_joint: str | None
    clearance: Range
    penetration: Range
    rollout_length: int
    min_base_height: float | None
    input_scale: float = 1.0
    base_tilt: float = 0.0


@dataclass(frozen=True)
class ParametersSpec:
    """Trainable white-box parameters and their initial relative error.

    Attributes:
        masses: link names whose masses are trainable, or True for every moving link.
        lengths: link names whose lengths are trainable.
        initial_error: relative error of the initial guess (0.5: within ±50 %). For an entry
            whose nominal value is 0 (the cart's rail tilt, in rad) it is the absolute
            half-width of the initial draw instead (0.5: within ±0.5 rad).
        wall_stiffness, wall_damping, rail_angle: cart-only trainable flags.
    """

    masses: tuple[str, ...] | bool
    lengths: tuple[str, ...]
    initial_error: float
    wall_stiffness: bool
    wall_damping: bool
    rail_angle: bool


@dataclass(frozen=True)
class NetworkSpec:
    """Network settings (paper, appendix A.1); the output layers are linear.

    Attributes:
        activation: hidden activation of every network ("elu", the paper's).
        gate_hidden: hidden widths of every gate (one layer: the paper's FC(16, softmax)).
        kinds: per model kind, its own option table (``[networks.<kind>]``), e.g.
            ``{"nmoe": {"hidden": (32,)}}``; each kind validates and defaults its options
            (:mod:`graybox.kinds`), so a new kind needs no change here.
    """

    activation: str
    gate_hidden: tuple[int, ...]
    kinds: Mapping[str, Mapping[str, Any]]


@dataclass(frozen=True)
class EnvSpec:
    """The system's control task as a Gymnasium environment (``graybox.envs``).

    Attributes:
        id: the registered Gymnasium id (e.g. ``"graybox/Hopper-v0"``), or None.
        episode_steps: steps before truncation.
        init_noise: half-width of the uniform noise on every start-state coordinate.
        start: nominal start joint positions other than 0 [rad or m].
    """

    id: str | None = None
    episode_steps: int = 200
    init_noise: float = 0.01
    start: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))


@dataclass(frozen=True)
class StudySpec:
    """The system's settings in the benchmark studies (``graybox bench``).

    MBRL (``graybox bench mbrl``, reduced from the paper's to fit two cores): ``episodes`` of
    ``episode_steps`` steps after ``initial_samples`` random-input transitions, MPPI with
    ``horizon`` and ``samples`` (None: the ``[mppi]`` table's), ``refit_steps`` Adam steps
    after each episode. The learning options (:class:`graybox.control.online.OnlineConfig`):
    ``initial_sampler`` ("uniform", the paper's, or "env": random-input episodes from the task's
    start), ``refit_every`` (also refit every so many steps within an episode; 0: off) and
    ``rollout_horizon`` (the multi-step loss; 1: off). Every model kind runs with the same.

    Gating (``graybox bench gating``): ``gating = "phase"`` draws the top gate h over the
    phase plane of a one-dof system (the paper's cart figure); ``gating = "effects"`` fits
    NMOE with the simulated joint damping and friction scaled by ``gating_levels`` (the
    paper's reacher figure); None takes no part.

    ``mbrl = false`` leaves a system with a task out of ``graybox bench mbrl``'s default systems
    (``--systems`` still takes it), e.g. one whose study would take too long.
    """

    episodes: int = 6
    episode_steps: int = 100
    horizon: int | None = None
    samples: int | None = None
    initial_samples: int = 32
    refit_steps: int = 500
    initial_sampler: str = "uniform"
    refit_every: int = 0
    rollout_horizon: int = 1
    gating: str | None = None
    gating_levels: tuple[float, ...] = (0.0, 1.0, 10.0, 30.0)
    mbrl: bool = True


@dataclass(frozen=True)
class MPPISpec:
    """MPPI settings (paper, table 2): horizon T, samples K, temperature λ, noise Σ.

    ``speed_bound`` (graybox's addition, not the paper's): planned states whose velocities leave
    ``speed_bound`` times the spec's sampling velocity range pay a penalty (see
    :func:`graybox.control.running_cost.running_cost`); ``inf`` disables it. ``input_scale`` (also
    graybox's): MPPI plans inputs in ``±input_scale · limit`` (1: the actuators' full range).
    """

    horizon: int
    samples: int
    temperature: float
    noise: float
    speed_bound: float = 2.0
    input_scale: float = 1.0


@dataclass(frozen=True)
class RewardTermSpec:
    """One ``tolerance(signal, bounds, margin)`` factor (paper, appendix C)."""

    signal: str
    bounds: Range
    margin: float


@dataclass(frozen=True)
class RewardSpec:
    """The reward: the product of its terms; ``target`` holds task constants.

    ``max_base_pitch`` [rad]: the episode ends as fallen when the base's pitch joint
    (``sampling.pitch_joint``) leaves ±this (gym's Hopper: 0.2), or a floating base's z axis
    tilts from the vertical by more than this, as it does below ``sampling.min_base_height``;
    None: no pitch limit.
    """

    terms: tuple[RewardTermSpec, ...]
    target: tuple[float, ...]
    max_base_pitch: float | None = None


@dataclass(frozen=True)
class SystemSpec:
    """A whole system spec; ``name`` is the file stem, ``hash`` a content hash.

    ``root_joint``: None (the URDF's root is fixed; planar robots are URDF chains) or
    "free_flyer" (a floating base: q starts with the base position and a unit quaternion
    (x, y, z, w), Pinocchio's convention, v with its 6 velocities in the base frame)."""

    name: str
    path: str
    hash: str
    urdf: str
    description: str
    simulation: SimulationSpec
    actuators: tuple[ActuatorSpec, ...]
    contact_frames: tuple[str, ...]
    modes: tuple[ModeSpec, ...]
    effects: EffectsSpec
    wall: WallSpec | None
    sampling: SamplingSpec
    parameters: ParametersSpec
    networks: NetworkSpec
    mppi: MPPISpec
    reward: RewardSpec
    env: EnvSpec = field(default_factory=EnvSpec)
    study: StudySpec = field(default_factory=StudySpec)
    whitebox: WhiteBoxSpec = field(default_factory=WhiteBoxSpec.paper)
    root_joint: str | None = None

    @property
    def mode_names(self) -> tuple[str, ...]:
        """Mode names in spec order."""
        return tuple(m.name for m in self.modes)

    @property
    def actuated_joints(self) -> tuple[str, ...]:
        """Actuated joint names in input order."""
        return tuple(a.joint for a in self.actuators)

    def mode_index(self, frames: frozenset[str] | set[str]) -> int:
        """Return the index of the mode whose contact set equals ``frames``, or -1."""
        for i, mode in enumerate(self.modes):
            if set(mode.contacts) == set(frames):
                return i
        return -1
