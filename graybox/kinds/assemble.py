"""One assembly of a spec's models: the white box (built once, on first need) and every kind's
model built on it, for every caller (identification, online MBRL, the API, loading).
"""

from __future__ import annotations

from functools import cached_property

import torch
from torch import nn

from graybox.fit import FitConfig, FitResult
from graybox.kinds import registry
from graybox.kinds.context import BuildContext, WarmStart
from graybox.kinds.options import check_networks, kind_options
from graybox.kinds.physics import uses_ground
from graybox.kinds.white_box import WhiteBox, geometry_op, spec_parameters, spec_robot
from graybox.nn import Normalizer, WhiteBoxExpert, perturbed_theta
from graybox.nn.expert import Expert
from graybox.nn.features import ContactForceFeatures, GeometricFeatures
from graybox.nn.manifold import set_unit_blocks
from graybox.robot import ParameterSet, Robot
from graybox.spec.schema import SystemSpec


class Assembly:
    """Builds a spec's models of any kind on one white box.

    Args:
        spec: the system.
        backend: the white-box op backend, "c" (CPU) or "torch" (any device).
        seed: seeds the initial parameter draw and every model's weights.
        initial_error: relative error of the initial physical parameters (None: the spec's
            ``parameters.initial_error``; 0: the URDF's values, e.g. a user's own robot).
    """

    def __init__(
        self,
        spec: SystemSpec,
        backend: str = "c",
        seed: int = 0,
        initial_error: float | None = None,
    ):
        self.spec, self.backend, self.seed = spec, backend, seed
        self.initial_error = (
            spec.parameters.initial_error if initial_error is None else initial_error
        )
        self.gate_hidden = check_networks(spec)

    @cached_property
    def robot(self) -> Robot:
        """The spec's nominal robot (URDF plus known drive armature)."""
        return spec_robot(self.spec)

    @property
    def nx(self) -> int:
        return self.robot.nq + self.robot.nv

    @cached_property
    def params(self) -> ParameterSet:
        """The white box's trainable parameters (theta's meaning)."""
        return spec_parameters(self.spec, self.robot)

    @cached_property
    def white(self) -> WhiteBox:
        """The spec's white box (compiled on first use), theta0 drawn with the seed."""
        white = WhiteBox.build(self.spec, self.robot, self.backend, params=self.params)
        white.theta0 = perturbed_theta(
            white.params, self.initial_error, torch.Generator().manual_seed(self.seed)
        )
        return white

    @cached_property
    def white_force(self) -> WhiteBox:
        """The white box over u = [efforts; generalized force] (the force residual's), with
        the same theta0 as :attr:`white`."""
        white = WhiteBox.build(
            self.spec, self.robot, self.backend, params=self.params, generalized_force=True
        )
        white.theta0 = self.white.theta0
        return white

    @cached_property
    def _geometry(self):
        return geometry_op(self.spec, self.robot, self.params, self.backend)

    def features(self, expert: WhiteBoxExpert | None = None) -> nn.Module | None:
        """Return the gates' features (None if the spec gives the gates none).

        With compliant contact they are the white box's own contact forces, evaluated with
        ``expert``'s theta through its StepBank (None: a white box at the nominal values);
        otherwise the contact frames' geometry (forward kinematics).
        """
        if not self.spec.whitebox.gate_features or not self.spec.contact_frames:
            return None
        if uses_ground(self.spec):
            if expert is None:
                source, theta = self.white.ops[0], torch.as_tensor(self.params.theta_nominal)
            else:
                source, theta = expert.bank or expert.op, expert.theta
            weight = 9.81 * sum(
                self.robot.model.inertias[j].mass for j in range(self.robot.model.njoints)
            )
            return ContactForceFeatures(
                source, theta, weight, self.nx, len(self.spec.contact_frames)
            )
        theta = expert.theta if expert is not None else torch.as_tensor(self.params.theta_nominal)
        return GeometricFeatures(self._geometry, theta, self.spec.simulation.dt)

    def build(self, kind: str, normalizer: Normalizer, overrides=None) -> Expert:
        """Return an untrained model of ``kind`` normalized by ``normalizer``; ``overrides``:
        options in place of the spec's (one of the kind's ``variants``)."""
        k = registry.get(kind)
        ctx = BuildContext(
            self.spec,
            normalizer,
            self.seed,
            kind_options(self.spec, kind, overrides),
            self.gate_hidden,
            self.white if k.uses_white_box else None,
            self.features,
            (lambda: self.white_force) if k.uses_white_box else None,
            self.robot,
            self.backend,
        )
        model = k.build(ctx)
        set_unit_blocks(model, self.robot.unit_blocks)  # e.g. a floating base's quaternion
        return model

    def warm_start(
        self,
        kind: str,
        model: Expert,
        normalizer: Normalizer,
        train: tuple,
        config: FitConfig,
        fitted: dict | None = None,
        fit_seconds: dict | None = None,
        progress: bool = False,
        fit_epochs: dict | None = None,
    ) -> WarmStart:
        """Run ``kind``'s warm start on ``model``; return the context with ``seconds`` set to
        the reused fits' time (0 without a warm start)."""
        ws = WarmStart(
            lambda other: self.build(other, normalizer),
            train,
            self.spec,
            config,
            dict(fitted or {}),
            dict(fit_seconds or {}),
            dict(fit_epochs or {}),
            progress,
        )
        hook = registry.get(kind).warm_start
        ws.seconds = hook(model, ws) if hook is not None else 0.0
        return ws

    def train(self, kind: str, model: Expert, ws: WarmStart, **fit_kwargs) -> FitResult:
        """Fit ``model``: its kind's closed-form ``train``, else gradient training."""
        from graybox.fit import fit

        custom = registry.get(kind).train
        if custom is not None:
            return custom(model, ws)
        return fit(
            model, ws.train, ws.config, progress=ws.progress, desc=f"fit {kind}", **fit_kwargs
        )


def assemble(
    spec: SystemSpec, backend: str = "c", seed: int = 0, *, initial_error: float | None = None
) -> Assembly:
    """Return the :class:`Assembly` of ``spec`` (see there)."""
    return Assembly(spec, backend, seed, initial_error)
