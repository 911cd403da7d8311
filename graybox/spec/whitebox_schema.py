"""Typed view of a spec's ``[whitebox]`` table: the physics of the white box beyond the
paper's rigid body (drives, joint limits, compliant contact, integration, gate features)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from graybox.vocabulary import (
    ConstraintSolver,
    ContactModel,
    FrictionModel,
    Integrator,
    WhiteBoxVariant,
)


@dataclass(frozen=True)
class TermSpec:
    """One white-box coefficient: its value per actuated joint (or one value, key ""), and
    whether it is learned (then the value is where it starts).

    Attributes:
        values: joint -> value; a scalar term (contact, limits) has the one key "".
        learn: trainable (True) or known (False).
        prior: the (low, high) range an unknown term was given (None: a value was given);
            it starts at :data:`PRIOR_START` times ``high`` (at least ``low``).
    """

    values: Mapping[str, float]
    learn: bool = False
    prior: tuple[float, float] | None = None

    @property
    def value(self) -> float:
        """The single value of a scalar term."""
        return self.values[""]


PRIOR_START = 0.01  # an unknown term starts at 1 % of its prior's upper bound


# Each variant's defaults, written once: what a ``[whitebox]`` table (or
# :meth:`WhiteBoxSpec.of`) leaves unsaid. ``gate_features`` None: on with compliant contact.
VARIANT_DEFAULTS: Mapping[WhiteBoxVariant, Mapping] = MappingProxyType(
    {
        WhiteBoxVariant.PAPER: MappingProxyType(
            {
                "contact_model": ContactModel.PROJECTED,
                "integrator": Integrator.EULER,
                "substeps": 1,
                "joint_limits": False,
                "implicit_damping": False,
                "friction_model": FrictionModel.SMOOTH,
                "constraint_solver": ConstraintSolver.INDEPENDENT,
                "gate_features": False,
            }
        ),
        WhiteBoxVariant.GRAYBOX: MappingProxyType(
            {
                "contact_model": ContactModel.COMPLIANT,
                "integrator": Integrator.SEMI_IMPLICIT,
                "substeps": 1,
                "joint_limits": True,
                "implicit_damping": True,
                "friction_model": FrictionModel.CONSTRAINT,
                "constraint_solver": ConstraintSolver.COUPLED,
                "gate_features": None,
            }
        ),
    }
)


@dataclass(frozen=True)
class WhiteBoxSpec:
    """The white box (``[whitebox]``): what physics the model has beyond the rigid body.

    Build one with :meth:`of` (a variant's defaults plus overrides) or :meth:`paper`. Without
    the table a spec gets the paper's white box: the per-mode contact-projected dynamics, one
    explicit Euler step, no drives, no limits. A table without ``variant`` starts from
    graybox's (:data:`VARIANT_DEFAULTS`).

    Attributes:
        variant: the defaults it started from ("paper" or "graybox").
        contact_model: "projected" (the paper's: each mode's frames held rigidly, N_c and
            Lambda_c) or "compliant" (ground contact decided by geometry: one white box for
            every mode).
        integrator: "euler" (the paper's) or "semi_implicit" (MuJoCo's).
        substeps: integration steps per sample interval.
        drives: drive terms (armature, damping, friction, stiffness, rest) of the actuated
            joints.
        joint_limits: whether the URDF's joint limits act (compliant, one-sided).
        implicit_damping: whether the drives' viscous damping is integrated implicitly,
            (M + h D) dv = h f, as MuJoCo's Euler integrator does by default (its
            ``eulerdamp``); False: explicitly, dv = h M^-1 f.
        friction_model: a drive's Coulomb friction as "smooth" (the torque -mu tanh(v/v_s))
            or "constraint" (MuJoCo's friction loss: a soft constraint row per joint whose
            force stays within +-mu; graybox.symbolic.physics).
        constraint_solver: "coupled" (every friction-loss, limit and contact row solved
            together, as MuJoCo does; graybox.symbolic.soft_constraints) or "independent"
            (each limit and contact row alone, the friction rows among themselves).
        limit_joints: the joints whose limits act (None: every limited one-dof joint).
        limit_ranges: overrides of the URDF's ranges, joint -> (lower, upper).
        limit_stiffness, limit_damping: the limits' k [1/s^2] and b [1/s].
        contact_stiffness, contact_damping, contact_friction: the ground's k [1/s^2], b [1/s]
            and mu (compliant contact).
        contact_radius: frame -> sphere radius [m] (the key "": every frame; default:
            estimated from the URDF's geometry, ``graybox.robot.contact_radius``).
        contact_radius_learn: whether each frame's radius is a trainable entry
            ``contact:radius:<frame>`` starting at its value (or estimate).
        effort_limits: joint -> the largest applied effort |gain u + offset| [N m or N]:
            the drive saturates there, as MuJoCo's ``actuatorfrcrange`` clips it.
        effort_limits_from_urdf: the actuated joints not in ``effort_limits`` saturate at the
            URDF's ``<limit effort>`` (where it is > 0).
        gate_features: whether the gates see the contact frames' heights and normal
            velocities (computed by forward kinematics) beside (x, u).
    """

    variant: WhiteBoxVariant
    contact_model: ContactModel
    integrator: Integrator
    substeps: int
    joint_limits: bool
    implicit_damping: bool
    friction_model: FrictionModel
    gate_features: bool
    constraint_solver: ConstraintSolver = ConstraintSolver.INDEPENDENT
    drives: Mapping[str, TermSpec] = field(default_factory=lambda: MappingProxyType({}))
    limit_joints: tuple[str, ...] | None = None
    limit_ranges: Mapping[str, tuple[float, float]] = field(
        default_factory=lambda: MappingProxyType({})
    )
    limit_stiffness: TermSpec = field(
        default_factory=lambda: TermSpec(MappingProxyType({"": 2632.0}), True)
    )
    limit_damping: TermSpec = field(
        default_factory=lambda: TermSpec(MappingProxyType({"": 105.0}), True)
    )
    contact_stiffness: TermSpec = field(
        default_factory=lambda: TermSpec(MappingProxyType({"": 2632.0}), True)
    )
    contact_damping: TermSpec = field(
        default_factory=lambda: TermSpec(MappingProxyType({"": 105.0}), True)
    )
    contact_friction: TermSpec = field(
        default_factory=lambda: TermSpec(MappingProxyType({"": 1.0}), True)
    )
    contact_radius: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    contact_radius_learn: bool = False
    effort_limits: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    effort_limits_from_urdf: bool = False

    @classmethod
    def of(cls, variant: WhiteBoxVariant | str, **overrides) -> WhiteBoxSpec:
        """Return ``variant``'s white box (:data:`VARIANT_DEFAULTS`) with ``overrides``."""
        variant = WhiteBoxVariant(variant)
        settings = {**VARIANT_DEFAULTS[variant], **overrides}
        settings["contact_model"] = ContactModel(settings["contact_model"])
        settings["integrator"] = Integrator(settings["integrator"])
        settings["friction_model"] = FrictionModel(settings["friction_model"])
        settings["constraint_solver"] = ConstraintSolver(settings["constraint_solver"])
        if settings["gate_features"] is None:
            settings["gate_features"] = settings["contact_model"] is ContactModel.COMPLIANT
        return cls(variant=variant, **settings)

    @classmethod
    def paper(cls) -> WhiteBoxSpec:
        """The paper's white box: projected contact, one Euler step, nothing added."""
        return cls.of(WhiteBoxVariant.PAPER)

    def summary(self) -> dict:
        """Return the configuration as plain data (for reports): the variant it started from,
        whether it is exactly the paper's, and the settings."""
        return {
            "variant": str(self.variant),
            "is_paper": self.is_paper,
            "contact_model": str(self.contact_model),
            "integrator": str(self.integrator),
            "substeps": self.substeps,
            "joint_limits": self.joint_limits,
            "implicit_damping": self.implicit_damping,
            "friction_model": str(self.friction_model),
            "constraint_solver": str(self.constraint_solver),
            "gate_features": self.gate_features,
            "drives": {t: ("learned" if d.learn else "known") for t, d in self.drives.items()},
            "effort_limits": {
                **({"*": "urdf"} if self.effort_limits_from_urdf else {}),
                **dict(self.effort_limits),
            },
        }

    @property
    def is_paper(self) -> bool:
        """Whether this is exactly the paper's configuration (its variant, nothing changed)."""
        return self == WhiteBoxSpec.paper()
