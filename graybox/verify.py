"""Check a robot's symbolic model against Pinocchio's numeric algorithms at random states.

This is the engine's oracle, exposed to users as ``graybox verify``: for every quantity (mass
matrix, nonlinear effects, ABA, the sparse-Cholesky M^-1 (tau - b - g), M^-1, frame Jacobians,
Jdot v, M^-1 J^T, contact-projected ddq per mode) it
reports the largest relative error max|symbolic - numeric| / max(1, max|numeric|).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from graybox.errors import GrayboxError
from graybox.robot.contact_choice import Contact
from graybox.robot.parameter_choice import body_names
from graybox.robot.robot import Robot, _random_configuration
from graybox.symbolic.contact import DEFAULT_DAMPING
from graybox.symbolic.modes import enumerate_modes

TOLERANCES = {
    "M": 1e-9,
    "nle": 1e-9,
    "aba": 1e-9,
    "cholesky": 1e-9,
    "Minv": 1e-9,
    "J": 1e-9,
    "Jdot_v": 1e-9,
    "Minv_Jt": 1e-9,
    "contact": 1e-7,
}

NO_INERTIA = 1e-12  # a mass-matrix diagonal below this fraction of the largest: no inertia


class UnphysicalRobot(GrayboxError):
    """A robot whose dynamics are undefined (no joints, a negative mass or inertia, a joint
    that moves nothing): there is nothing to verify. Names the URDF and the link."""

    def __init__(self, source: str, message: str):
        self.source = source
        super().__init__(f"{source}: {message}")


def check_inertias(robot: Robot) -> None:
    """Raise UnphysicalRobot unless every link's inertia is physical and every joint moves some.

    A URDF without ``<inertial>`` elements gives M = 0 and ABA NaN on both sides of every
    comparison, which would otherwise pass with "0.000" errors.
    """
    model, source = robot.model, str(robot.urdf_path or robot.name)
    if model.nv == 0:
        raise UnphysicalRobot(source, "the robot has no joints: it has no dynamics to verify")
    links = body_names(model)
    for j in range(1, model.njoints):
        inertia = model.inertias[j]
        if inertia.mass < 0:
            raise UnphysicalRobot(
                source, f"link {links[j]!r} has a negative mass, {inertia.mass:g}"
            )
        smallest = float(np.linalg.eigvalsh(inertia.inertia)[0])
        if smallest < -NO_INERTIA * max(1.0, float(np.abs(inertia.inertia).max())):
            raise UnphysicalRobot(
                source,
                f"link {links[j]!r} has a rotational inertia that is not positive "
                f"semi-definite (smallest eigenvalue {smallest:g})",
            )
    diagonal = np.diag(pin.crba(model, model.createData(), pin.neutral(model)))
    for j in range(1, model.njoints):
        dofs = diagonal[model.joints[j].idx_v : model.joints[j].idx_v + model.joints[j].nv]
        if np.any(dofs <= NO_INERTIA * diagonal.max()):
            raise UnphysicalRobot(
                source,
                f"joint {model.names[j]!r} moves no mass: link {links[j]!r} and the links it "
                "carries have no inertia (no <inertial> in the URDF?)",
            )


@dataclass(frozen=True)
class Check:
    """One verified quantity: its name, mode (or ""), worst relative error and tolerance."""

    quantity: str
    mode: str
    error: float
    tolerance: float

    @property
    def ok(self) -> bool:
        return bool(np.isfinite(self.error) and self.error <= self.tolerance)


def relative_error(a: np.ndarray, b: np.ndarray) -> float:
    """Return max|a - b| / max(1, max|b|)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def random_state(model: pin.Model, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    """Return (q, v, tau): a bounded random configuration, N(0, 1) velocities and torques."""
    return (
        _random_configuration(model, rng),
        rng.standard_normal(model.nv),
        rng.standard_normal(model.nv),
    )


def kkt_reference(model, data, q, v, tau, frame_ids, rows, damping=DEFAULT_DAMPING):
    """Return Pinocchio's KKT contact dynamics ddq for point contacts on ``rows``."""
    pin.computeJointJacobians(model, data, q)
    pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
    pin.updateFramePlacements(model, data)
    jac = np.vstack(
        [
            pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED)[list(rows)]
            for f in frame_ids
        ]
    )
    gamma = np.concatenate(
        [
            pin.getFrameClassicalAcceleration(model, data, f, pin.LOCAL_WORLD_ALIGNED).vector[
                list(rows)
            ]
            for f in frame_ids
        ]
    )
    return pin.forwardDynamics(model, data, q, v, tau, jac, gamma, damping)


def verify_robot(
    robot: Robot, contacts: Sequence[str] = (), n: int = 20, seed: int = 0
) -> list[Check]:
    """Return one Check per quantity (and per contact mode) over ``n`` random states.

    Raises:
        UnphysicalRobot: no joints, or a link's inertia that leaves the dynamics undefined.
    """
    check_inertias(robot)
    model, data = robot.model, robot.model.createData()
    ids = [robot.frame_id(c) for c in contacts]
    fn = robot.rigid_body(ids)
    p = _nominal_p(robot, ids)
    modes = enumerate_modes(contacts)[:-1] if contacts else []
    ddq_fns = {m: robot.forward_dynamics(contact=Contact(frames=m)) for m in modes}
    errors: dict[tuple[str, str], float] = {}
    rng = np.random.default_rng(seed)

    def record(quantity, mode, err):  # a NaN is kept: it fails the check
        old = errors.get((quantity, mode), 0.0)
        errors[(quantity, mode)] = err if np.isnan(err) or err > old else old

    for _ in range(n):
        q, v, tau = random_state(model, rng)
        out = {k: np.array(o) for k, o in zip(fn.name_out(), fn(q, v, tau, p))}
        m_s, nle_s, aba_s, jac_s, jdv_s = (out[k] for k in ("M", "nle", "ddq", "J", "Jdot_v"))
        m_ref = pin.crba(model, data, q)
        m_ref = np.triu(m_ref) + np.triu(m_ref, 1).T
        record("M", "", relative_error(m_s, m_ref))
        record("nle", "", relative_error(nle_s.ravel(), pin.nonLinearEffects(model, data, q, v)))
        aba_ref = pin.aba(model, data, q, v, tau)
        record("aba", "", relative_error(aba_s.ravel(), aba_ref))
        record("cholesky", "", relative_error(out["ddq_chol"].ravel(), aba_ref))
        minv_ref = pin.computeMinverse(model, data, q)
        minv_ref = np.triu(minv_ref) + np.triu(minv_ref, 1).T
        record("Minv", "", relative_error(out["Minv"], minv_ref))
        pin.computeJointJacobians(model, data, q)
        pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
        pin.updateFramePlacements(model, data)
        for a, (name, f) in enumerate(zip(contacts, ids)):
            j_ref = pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED)
            a_ref = pin.getFrameClassicalAcceleration(model, data, f, pin.LOCAL_WORLD_ALIGNED)
            record("J", name, relative_error(jac_s[6 * a : 6 * a + 6], j_ref))
            record("Jdot_v", name, relative_error(jdv_s[6 * a : 6 * a + 6].ravel(), a_ref.vector))
            record(
                "Minv_Jt",
                name,
                relative_error(out["Minv_Jt"][:, 6 * a : 6 * a + 6], minv_ref @ j_ref.T),
            )
        for mode, ddq_fn in ddq_fns.items():
            rows = robot.contact_rows(mode)
            ref = kkt_reference(model, data, q, v, tau, [robot.frame_id(c) for c in mode], rows)
            got = np.array(ddq_fn(q, v, tau, np.zeros(0))).ravel()
            record("contact", "+".join(mode), relative_error(got, ref))
    return [Check(k, m, e, TOLERANCES[k]) for (k, m), e in errors.items()]


def _nominal_p(robot: Robot, ids: Sequence[int]) -> np.ndarray:
    import casadi as cs

    ps = robot.parameters(masses=False)
    return np.array(cs.evalf(ps.full_vector(cs.SX(0, 1), ids))).ravel()


def format_checks(checks: Sequence[Check]) -> str:
    """Return the checks as an aligned text table."""
    lines = [f"{'quantity':<10} {'mode/frame':<28} {'max rel. error':>14} {'tolerance':>10}  ok"]
    for c in checks:
        lines.append(
            f"{c.quantity:<10} {c.mode or '-':<28} {c.error:>14.3e} {c.tolerance:>10.0e}"
            f"  {'yes' if c.ok else 'NO'}"
        )
    return "\n".join(lines)
