"""graybox's residual structures as CasADi: the actuator network's torque added to u before
the physics (``ActuatorResidual``, ``ActuatorNetwork``)."""

from __future__ import annotations

import casadi as cs

from graybox.export.context import ExportContext, constant
from graybox.export.registry import export, exporter
from graybox.nn.actuator import ActuatorNetwork, ActuatorResidual


@exporter(ActuatorNetwork)
def actuator_network(module: ActuatorNetwork, ctx: ExportContext, x, u):
    """Return du (nu,): the shared perceptron on each joint's [sin(k q), cos(k q) for
    k = 1..H, normalized q, v and u; one-hot joint], times u_std."""
    n = module.normalizer
    x_mean, x_std = constant(n.x_mean), constant(n.x_std)
    u_mean, u_std = constant(n.u_mean), constant(n.u_std)
    embedding = constant(module.embedding)
    orders = [float(k) for k in module.orders.tolist()]
    du = []
    for j, (iq, iv) in enumerate(zip(module.q_index.tolist(), module.v_index.tolist())):
        q = x[iq]
        own = cs.vertcat(
            *(cs.sin(k * q) for k in orders),
            *(cs.cos(k * q) for k in orders),
            (q - x_mean[iq]) / x_std[iq],
            (x[iv] - x_mean[iv]) / x_std[iv],
            (u[j] - u_mean[j]) / u_std[j],
        )
        z = cs.vertcat(own, embedding[j, :].T)
        du.append(export(module.mlp, ctx, z) * u_std[j])
    return cs.vertcat(*du)


@exporter(ActuatorResidual)
def actuator_residual(module: ActuatorResidual, ctx: ExportContext, x, u):
    """Return inner(x, u + gain * du(x, u)) (the inner model alone with the gain at 0)."""
    if float(module.gain) != 0.0:
        u = u + float(module.gain) * export(module.net, ctx, x, u)
    return export(module.inner, ctx, x, u)
