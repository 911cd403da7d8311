"""graybox's vocabulary: every option with a few legal values, defined once.

Each is a :class:`enum.StrEnum`, so a member equals its string (``Integrator.EULER ==
"euler"``), a spec or a CLI argument parses by value, and the legal values of parsers, CLI
choices and error texts come from :func:`choices`; they cannot drift apart.
"""

from __future__ import annotations

from enum import StrEnum
from types import MappingProxyType


class WhiteBoxVariant(StrEnum):
    """Which white box's defaults a ``[whitebox]`` table starts from."""

    PAPER = "paper"  # Ahn & Sentis: projected contact, one explicit Euler step, nothing added
    GRAYBOX = "graybox"  # compliant contact, semi-implicit, the URDF's limits, contact features


class ContactModel(StrEnum):
    """How the white box treats contact."""

    PROJECTED = "projected"  # each mode's frames held rigidly (N_c, Lambda_c)
    COMPLIANT = "compliant"  # ground contact decided by geometry, one white box for all modes


class Integrator(StrEnum):
    """How the white box integrates over a substep."""

    EULER = "euler"  # explicit: q uses the old v (the paper's)
    SEMI_IMPLICIT = "semi_implicit"  # q uses the new v (MuJoCo's)


class ConstraintSolver(StrEnum):
    """How the white box solves its soft constraints (``[whitebox] constraint_solver``)."""

    COUPLED = "coupled"  # every row together, MuJoCo's problem (graybox.symbolic.soft_constraints)
    INDEPENDENT = "independent"  # each limit and contact row alone (a Jacobi step)


class FrictionModel(StrEnum):
    """How the white box models a drive's Coulomb friction mu (``[whitebox] friction_model``)."""

    SMOOTH = "smooth"  # a torque -mu tanh(v / v_s) of the current velocity
    CONSTRAINT = "constraint"  # MuJoCo's friction loss: a soft constraint row, |f| <= mu


class DriveTerm(StrEnum):
    """The drive coefficients of an actuated joint."""

    ARMATURE = "armature"
    DAMPING = "damping"
    FRICTION = "friction"
    STIFFNESS = "stiffness"
    REST = "rest"
    GAIN = "gain"  # applied effort = gain * commanded + offset (the command is rarely applied)
    OFFSET = "offset"


class Residual(StrEnum):
    """Where NMOE's network enters the white box (``[networks.nmoe] residual``, ``--residual``)."""

    STATE = "state"  # the paper's eq. 1: g f_MLP(x, u) + (1 - g) f_WB(x, u), whole states mixed
    FORCE = "force"  # a network's generalized force, integrated by the white box's step
    ACTUATOR = "actuator"  # a per-joint network's torque added to each actuated joint's input
    AUTO = "auto"  # each of AUTO_RESIDUALS fitted; the one with the lower validation error kept


AUTO_RESIDUALS = (Residual.ACTUATOR, Residual.FORCE)  # what ``residual = "auto"`` compares


class Symbolic(StrEnum):
    """CasADi's expression type of an exported model (``graybox export --symbolic``)."""

    SX = "sx"  # scalar expressions: fastest for small networks
    MX = "mx"  # matrix expressions: compact for large ones


class ExcitationCriterion(StrEnum):
    """What ``graybox excite``'s design minimizes."""

    CONDITION = "cond"  # log condition number of the stacked base regressor
    LOG_DET = "logdet"  # -log det of the information matrix W^T W / rows (D-optimal)
    MIN_EIGENVALUE = "eigmin"  # -log of its smallest eigenvalue (E-optimal)
    TRACE = "trace"  # log of the trace of its inverse (A-optimal: the mean parameter variance)


class RootJoint(StrEnum):
    """The root joint of a robot (``root_joint`` in a spec, ``--root-joint``)."""

    AUTO = "auto"  # a named robot's own (solo12, go1: free_flyer); fixed for a file
    FIXED = "fixed"  # the URDF's root link is welded to the world
    FREE_FLYER = "free_flyer"  # a floating base: q starts with its position and a unit quaternion


def parse_root_joint(value: object, what: str, natural: str | None = None) -> str | None:
    """Return Pinocchio's root joint for ``value``: None (fixed) or "free_flyer".

    Args:
        value: a :class:`RootJoint` value, or None (fixed).
        what: the argument or key named in the refusal.
        natural: what "auto" means (a named robot's own root; None for a file).

    Raises:
        ValueError: ``value`` is none of :class:`RootJoint`'s values; the text names ``what``
            and lists them.
    """
    if value is None:
        return None
    joint = parse(RootJoint, value, what)
    if joint == RootJoint.AUTO:
        joint = RootJoint(natural) if natural is not None else RootJoint.FIXED
    # a plain str: specs go into saved models' recipes, which torch loads with weights_only
    return None if joint == RootJoint.FIXED else RootJoint.FREE_FLYER.value


class Backend(StrEnum):
    """Where the white-box op runs (``--backend``)."""

    C = "c"  # the compiled CasADi extension: the CPU
    TORCH = "torch"  # the op written in torch: any device


class Sampler(StrEnum):
    """How ``graybox collect`` draws transitions (``--sampler``, graybox.data.collect)."""

    UNIFORM = "uniform"  # independent states and inputs from the spec's box (the paper's)
    ROLLOUT = "rollout"  # transitions along random-input trajectories


class InitialSampler(StrEnum):
    """MBRL's random-input dataset (``[study] initial_sampler``, ``--initial-sampler``)."""

    UNIFORM = "uniform"  # independent transitions from the spec's box
    ENV = "env"  # random-input episodes from the task's start states


class StopReason(StrEnum):
    """Why a fit stopped (``FitResult.stopped_reason``)."""

    CONVERGED = "converged"  # no validation improvement for ``patience`` epochs
    MAX_EPOCHS = "max_epochs"  # every epoch ran
    NAN = "nan"  # a non-finite loss
    INTERRUPTED = "interrupted"  # Ctrl-C
    LEAST_SQUARES = "least_squares"  # one linear least-squares solve (the LS kind): no epochs


def choices(enum: type[StrEnum]) -> tuple[str, ...]:
    """Return the legal values of ``enum`` as plain strings, in definition order."""
    return tuple(m.value for m in enum)


def parse(enum: type[StrEnum], value: object, what: str) -> StrEnum:
    """Return ``enum(value)``; raise ValueError naming ``what`` and the legal values."""
    try:
        return enum(value)
    except ValueError:
        raise ValueError(
            f"{what}: expected one of {', '.join(choices(enum))}, got {value!r}"
        ) from None


DRIVE_TERMS = choices(DriveTerm)  # as strings: Robot.parameters' drive terms, [whitebox.drives]
# A drive term's value where nothing is said (the others: 0); terms that may be negative.
DRIVE_NEUTRAL = MappingProxyType({DriveTerm.GAIN.value: 1.0, DriveTerm.OFFSET.value: 0.0})
SIGNED_DRIVE_TERMS = (DriveTerm.REST.value, DriveTerm.OFFSET.value)

# The uncertainty estimator of independent rows, as report.json's ``uncertainty_estimator``
# names it (graybox.fit.uncertainty; trajectories name the Newey–West sandwich instead).
GAUSS_NEWTON_ROWS = "Gauss–Newton, independent rows"
