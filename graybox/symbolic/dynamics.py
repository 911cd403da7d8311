"""Per-mode symbolic dynamics: forward dynamics ddq(q, v, tau, p) and the discrete step.

Everything here is pure: casadi expressions from the extension's ``rigid_body`` Function, its
physical parameter vector ``p`` (an expression of the trainable theta, which the caller,
:class:`graybox.robot.Robot`, builds) and the contact choice.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import casadi as cs
import numpy as np
import pinocchio as pin

from graybox.symbolic.contact import (
    DEFAULT_DAMPING,
    CompliantContact,
    compliant_acceleration,
    projected_acceleration,
)

# (frame id, surface, stiffness k, damping b): k and b numbers or expressions of theta
Surface = tuple[int, CompliantContact, object, object]


def frames_of(contact_ids: Sequence[int], compliant: Sequence[Surface]) -> list[int]:
    """Return the frames a mode's rigid_body Function needs: contacts, then surfaces."""
    return list(dict.fromkeys([*contact_ids, *(s[0] for s in compliant)]))


def forward_dynamics_expr(
    rigid_body: cs.Function,
    q,
    v,
    tau,
    p,
    contact_ids: Sequence[int],
    rows: Sequence[int],
    compliant: Sequence[Surface] = (),
    damping: float = DEFAULT_DAMPING,
    extra: Callable[[dict], object] | None = None,
    frame_ids: Sequence[int] | None = None,
    implicit: Callable[[dict, object], object] | None = None,
):
    """Return ddq (nv, 1) as an SX expression.

    Args:
        rigid_body: the extension's Function for the frames ``frames_of(contact_ids,
            compliant)``, in that order.
        p: its physical parameter vector (an expression of theta).
        contact_ids: frame ids held in (rigid) contact.
        rows: rows of each contact frame's 6-row LOCAL_WORLD_ALIGNED Jacobian to constrain.
        compliant: surfaces whose spring-damper force acts in this mode.
        extra: ``extra(outputs) -> (nv, 1)``: an acceleration from the rigid body's outputs
            (joint limits, compliant ground contact), added before any contact projection.
        frame_ids: the frames ``rigid_body`` was built for (default: ``frames_of(contact_ids,
            compliant)``).
        implicit: ``implicit(outputs, ddq) -> ddq``: the integrator's correction of the final
            acceleration (implicit damping, ``graybox.symbolic.physics.implicit_damping``).
    """
    frame_ids = list(frame_ids) if frame_ids is not None else frames_of(contact_ids, compliant)
    out = dict(zip(rigid_body.name_out(), rigid_body(q, v, tau, p)))
    jac, minv_jt = out["J"], out["Minv_Jt"]
    # A^-1 (tau - b - g) by Pinocchio's sparse Cholesky: the same value as ABA in fewer ops.
    ddq_free = out["ddq_chol"]
    if extra is not None:
        ddq_free = ddq_free + extra(out)
    for fid, surface, k, b in compliant:
        lin = slice(6 * frame_ids.index(fid), 6 * frame_ids.index(fid) + 3)
        ddq_free = ddq_free + compliant_acceleration(
            jac[lin, :],
            minv_jt[:, lin],
            out["frame_pos"][3 * frame_ids.index(fid) :][:3],
            v,
            surface.normal,
            surface.offset,
            k,
            b,
        )
    sel = [6 * frame_ids.index(f) + r for f in contact_ids for r in rows]
    ddq = ddq_free
    if sel:
        ddq = projected_acceleration(
            ddq_free, minv_jt[:, sel], jac[sel, :], out["Jdot_v"][sel], damping
        )
    return ddq if implicit is None else implicit(out, ddq)


def selection_matrix(model: pin.Model, actuated: Sequence[str]) -> np.ndarray:
    """Return S^T (nv, nu): column i puts actuated joint i's input on its velocity index."""
    st = np.zeros((model.nv, len(actuated)))
    for i, name in enumerate(actuated):
        joint = model.joints[model.getJointId(name)]
        st[joint.idx_v, i] = 1.0
    return st


def step_function(
    name: str,
    model: pin.Model,
    integrate: cs.Function,
    ddq_of: Callable,
    actuated_st: np.ndarray,
    n_theta: int,
    dt: float,
    substeps: int = 1,
    integrator: str = "euler",
    contact_frames: int = 0,
    unroll_limit: float = 40_000,
) -> cs.Function:
    """Return ``name(x, u, theta) -> x_next``: ``substeps`` steps of h = dt / substeps.

    Each step: v' = v + h ddq(q, v, S^T u, theta), then q' = q (+) h v ("euler", the paper's,
    with one step) or q' = q (+) h v' ("semi_implicit", MuJoCo's), (+) Pinocchio's integrate
    (on the manifold for free-flyers and continuous joints). The input is held over dt.
    With ``contact_frames`` > 0, ``ddq_of`` takes a fifth argument, a list receiving (frame,
    normal force) pairs, and the output is [x_next; the largest normal force of each ground
    frame over the substeps [N]] (the white box's own contact estimate, for the gates).
    Above ``unroll_limit`` SX operations the substeps are an MX loop over one substep
    (``graybox.symbolic.physics.Physics.unroll_limit``).
    """
    nq, nv = model.nq, model.nv
    x = cs.SX.sym("x", nq + nv)
    u = cs.SX.sym("u", actuated_st.shape[1])
    theta = cs.SX.sym("theta", n_theta)
    h = dt / substeps

    def substep(q, v, tau, forces):
        record = [] if contact_frames else None
        v_next = v + h * (
            ddq_of(q, v, tau, theta, record) if contact_frames else ddq_of(q, v, tau, theta)
        )
        forces = list(forces)
        for c, f in record or ():
            forces[c] = cs.fmax(forces[c], f)
        return integrate(q, h * (v_next if integrator == "semi_implicit" else v)), v_next, forces

    tau = cs.DM(actuated_st) @ u if actuated_st.shape[1] else cs.SX.zeros(nv)
    if substeps > 1:  # trace one substep once, then unroll or loop its function
        sub = _substep_function(name, nq, nv, contact_frames, u, theta, tau, substep)
        if sub.n_instructions() * substeps > unroll_limit:
            return _looped(name, sub, nq, nv, u, theta, substeps, contact_frames)
        q, v, f = x[:nq], x[nq:], cs.SX.zeros(contact_frames)
        for _ in range(substeps):
            q, v, f = sub(q, v, f, u, theta)  # an SX call inlines the substep's expression
        out = cs.vertcat(q, v, f)
    else:
        q, v, forces = substep(x[:nq], x[nq:], tau, [0] * contact_frames)
        out = cs.vertcat(q, v, *forces)
    return cs.Function(name, [x, u, theta], [cs.densify(out)], ["x", "u", "theta"], ["x_next"])


def _substep_function(name, nq, nv, n_forces, u, theta, tau, substep) -> cs.Function:
    """One substep ``(q, v, forces so far, u, theta) -> (q', v', forces')`` as SX."""
    q, v, f = cs.SX.sym("q", nq), cs.SX.sym("v", nv), cs.SX.sym("f", n_forces)
    q1, v1, forces = substep(q, v, tau, [f[c] for c in range(n_forces)])
    return cs.Function(
        f"{name}_substep",
        [q, v, f, u, theta],
        [cs.densify(q1), cs.densify(v1), cs.densify(cs.vertcat(*forces, cs.SX(0, 1)))],
    )


def _looped(name, sub, nq, nv, u, theta, substeps, n_forces) -> cs.Function:
    """The step as ``substeps`` calls of ``sub`` (an MX function)."""
    x = cs.MX.sym("x", nq + nv)
    uu, th = cs.MX.sym("u", u.shape[0]), cs.MX.sym("theta", theta.shape[0])
    q, v, f = x[:nq], x[nq:], cs.MX.zeros(n_forces)
    for _ in range(substeps):
        q, v, f = sub(q, v, f, uu, th)
    return cs.Function(name, [x, uu, th], [cs.vertcat(q, v, f)], ["x", "u", "theta"], ["x_next"])
