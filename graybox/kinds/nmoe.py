"""NMOE, the paper's model: a competitive mixture over the contact modes of cooperative
mixtures [MLP, white box] (paper, section 3)."""

from __future__ import annotations

import dataclasses

import pinocchio as pin
import torch

from graybox.errors import SpecError
from graybox.fit import FitConfig
from graybox.fit.split import fit_split
from graybox.kinds.context import BuildContext, WarmStart, contact_top_gate
from graybox.kinds.registry import ModelKind, register
from graybox.nn import builders
from graybox.nn.actuator import HARMONICS
from graybox.nn.expert import Expert
from graybox.nn.losses import target_scale
from graybox.vocabulary import AUTO_RESIDUALS, Residual, choices


def build(ctx: BuildContext) -> Expert:
    """Return an untrained NMOE over the spec's modes. When the spec gives the gates
    features they see them; with the white box's contact forces h is the factorized
    ContactGate. Its ``residual`` option says where the network enters (:class:`Residual`);
    "auto" is no model of its own: the pipeline fits each of :func:`variants`."""
    if ctx.options["residual"] == Residual.AUTO:
        raise SpecError(
            ctx.spec.path or ctx.spec.name,
            "networks.nmoe.residual",
            "'auto' is chosen by fitting (graybox sysid, graybox bench data-efficiency); "
            f"build one of {', '.join(AUTO_RESIDUALS)} here",
        )
    experts = ctx.white.experts(len(ctx.spec.modes))
    features = ctx.features(experts[0])
    top_gate = contact_top_gate(ctx.spec, features, ctx.nx + ctx.nu)
    if ctx.options["residual"] == Residual.ACTUATOR:
        q_index, v_index = actuated_indices(ctx.white.robot, ctx.spec.actuated_joints)
        return builders.actuator_nmoe(
            experts,
            ctx.normalizer,
            q_index,
            v_index,
            ctx.options["actuator_hidden"],
            ctx.gate_hidden,
            seed=ctx.seed,
            features=features,
            top_gate=top_gate,
            harmonics=actuator_harmonics(ctx),
        ).double()
    if ctx.options["residual"] == Residual.FORCE:
        return _force_nmoe(ctx, experts, features, top_gate)
    return builders.nmoe(
        experts,
        ctx.nx,
        ctx.nu,
        ctx.normalizer,
        ctx.options["hidden"],
        ctx.gate_hidden,
        seed=ctx.seed,
        white_box_prior=white_box_prior(ctx),
        features=features,
        top_gate=top_gate,
    ).double()


def variants(options) -> tuple[dict, ...]:
    """Return the option sets ``residual = "auto"`` fits: one per residual of
    :data:`~graybox.vocabulary.AUTO_RESIDUALS` (the physics-consistent ones: the network's
    torque or generalized force integrated by the white box); none for a named residual."""
    if options["residual"] != Residual.AUTO:
        return ()
    return tuple({"residual": r.value} for r in AUTO_RESIDUALS)


def actuator_harmonics(ctx: BuildContext) -> int:
    """Return the option ``actuator_harmonics``: the actuator network's position harmonics
    (sin(k q), cos(k q) for k = 1..H; :mod:`graybox.nn.actuator`)."""
    h = ctx.options["actuator_harmonics"]
    if isinstance(h, bool) or not isinstance(h, int) or h < 1:
        raise SpecError(
            ctx.spec.path,
            "networks.nmoe.actuator_harmonics",
            f"expected an integer >= 1, got {h!r}",
        )
    return h


def white_box_prior(ctx: BuildContext) -> float | None:
    """Return the option ``white_box_prior``: NMOE's cooperative gates start trusting the
    white box (g_wb ~ 0.9 by default). Early in training the experts then differ by their
    physics, which is what lets h find the contact modes before the MLPs can absorb the
    difference. 0 gives the plain initialisation (None to the builder)."""
    p = ctx.options["white_box_prior"]
    if not 0.0 <= p < 1.0:
        raise SpecError(
            ctx.spec.path, "networks.nmoe.white_box_prior", f"expected 0 <= p < 1, got {p!r}"
        )
    return p or None


def _force_nmoe(ctx: BuildContext, experts, features, top_gate) -> Expert:
    """NMOE with the force residual: its white boxes take a generalized force too; they share
    theta with ``experts`` (whose step the gates' features evaluate)."""
    extended = ctx.force_white().experts(len(ctx.spec.modes))
    for wb in extended:
        wb.theta = experts[0].theta  # one robot, one set of physical parameters
    return builders.force_nmoe(
        extended,
        ctx.normalizer,
        force_scale(ctx.white.robot, ctx.normalizer, ctx.spec.simulation.dt),
        ctx.options["force_hidden"],
        ctx.gate_hidden,
        seed=ctx.seed,
        features=features,
        top_gate=top_gate,
    ).double()


def force_scale(robot, normalizer, dt: float) -> torch.Tensor:
    """Return per velocity coordinate the force that changes it by one training dv_std in one
    sample interval: the nominal mass matrix's diagonal (at the neutral configuration) times
    dv_std / dt, shape (nv,)."""
    model = robot.model
    mass = pin.crba(model, model.createData(), pin.neutral(model))
    dv_std = normalizer.dx_std[model.nq :].detach().cpu().double()
    return torch.as_tensor(mass.diagonal().copy()) * dv_std / dt


def actuated_indices(robot, actuated) -> tuple[list[int], list[int]]:
    """Return each actuated joint's position and velocity index in x = [q; v]."""
    model = robot.model
    joints = [model.joints[model.getJointId(name)] for name in actuated]
    return [j.idx_q for j in joints], [model.nq + j.idx_v for j in joints]


def warm_start_from_mwb(model: Expert, ws: WarmStart) -> float:
    """Start NMOE from a fitted MWB: its top gate h and its physical parameters theta.

    Trained from scratch, NMOE's top gate tends to collapse onto one expert: a cooperative
    expert's MLP can absorb another mode's physics, so nothing makes h split the modes. MWB's
    experts cannot, and its h does find the contact modes (measured: cart, 98 %). NMOE then
    trains everything, h included, from there. The MWB of the same run is reused when there
    is one (its fit time is returned, to be counted into NMOE's); otherwise one is fitted
    (its time is then the warm start's own) and left in ``ws.fitted`` for the next variant.
    """
    mwb, seconds = ws.fitted.get("mwb"), ws.fit_seconds.get("mwb", 0.0)
    epochs = ws.fit_epochs.get("mwb")
    if mwb is None:
        mwb, seconds = ws.build("mwb"), 0.0
        own = ws.fit(mwb, desc="fit mwb (nmoe's warm start)")
        epochs = len(own.history)
        ws.fitted["mwb"], ws.fit_seconds["mwb"], ws.fit_epochs["mwb"] = mwb, own.seconds, epochs
    model.gate.load_state_dict(mwb.gate.state_dict())
    source = next(iter(mwb.white_boxes().values()))
    with torch.no_grad():
        for wb in model.white_boxes().values():
            wb.theta.copy_(source.theta)
            # the directions MWB's data did not determine (graybox.fit.undetermined)
            wb.undetermined = source.undetermined
    _pretrain(model, ws)
    if ws.spec.whitebox.is_paper:  # the paper's configuration trains as the paper does
        ws.config = papers_training(ws.config)
    else:
        ws.config = refinement(ws.config, epochs)
    return seconds


def papers_training(config: FitConfig) -> FitConfig:
    """Return the fit settings of NMOE after its warm start in the paper's configuration
    (``--whitebox paper``): the paper's training, that is the fit's whole budget and patience
    and no fall-back to the white box (graybox's additions; see :func:`refinement` and
    :mod:`graybox.fit.fallback`). The fall-back needs a gain of two standard errors on the
    validation split; at 256 samples (51 rows) it reverted networks that the test set finds
    better (the paper's Cart, seed 0: 0.00416 reverted, 0.00241 kept; docs/residual.md)."""
    return dataclasses.replace(config, white_box_fallback=False)


def _pretrain(model: Expert, ws: WarmStart) -> None:
    """Start a force or actuator network by regression (graybox.nn.pretrain) on the fit's
    own training rows (its validation rows stay unseen, for the fall-back)."""
    pretrain = getattr(model, "pretrain", None)
    if pretrain is None:
        return
    x, u, x_next = ws.train[:3]
    seeded = torch.Generator().manual_seed(ws.config.seed)  # as the fit's (same split)
    rows, _ = fit_split(x, x_next, ws.config.val_fraction, seeded)
    dtype = next(p.dtype for p in model.parameters())
    x, u, x_next = (t[rows].to(dtype) for t in (x, u, x_next))
    pretrain(x, u, x_next, target_scale(model))


REFINE = 4  # NMOE after its warm start trains 1/REFINE of MWB's epochs (and patience)
MIN_REFINE_EPOCHS = 10  # however few epochs MWB ran


def refinement(config: FitConfig, mwb_epochs: int | None = None) -> FitConfig:
    """Return the fit settings of NMOE after its warm start in graybox's configuration (the
    paper's trains as the paper does, :func:`papers_training`: refined this way, the state
    network of the paper's Reacher at 512 samples was reverted before it passed MWB, 0.0556
    against 0.023 trained fully; docs/residual.md). It starts at MWB's optimum, so
    what is left to learn is the network's share, with a quarter of the patience (and of the
    plateau's patience) and a quarter of the epochs MWB ran (``mwb_epochs``; of MWB's budget
    when unknown), at least MIN_REFINE_EPOCHS. The cap is on the epochs MWB *ran*, not on
    its budget: with the budget's quarter the refinement kept finding small gains and ran
    half as many epochs as MWB (hopper_actuators, 2048 samples: 52-72 epochs after MWB's
    96-132, NMOE's fit 1.5-1.9 x MWB's); an epoch of it costs 1.2-1.5 x one of MWB's."""
    plateau = config.lr_schedule
    if plateau is not None:
        plateau = dataclasses.replace(plateau, patience=max(5, plateau.patience // REFINE))
    epochs = max(1, config.epochs // REFINE)
    if mwb_epochs is not None:
        epochs = min(epochs, max(MIN_REFINE_EPOCHS, -(-mwb_epochs // REFINE)))
    return dataclasses.replace(
        config,
        epochs=epochs,
        patience=None if config.patience is None else max(10, config.patience // REFINE),
        lr_schedule=plateau,
    )


KIND = register(
    ModelKind(
        name="nmoe",
        label="NMOE",
        uses_white_box=True,
        build=build,
        options={
            "hidden": (32,),
            "white_box_prior": 0.9,
            "residual": Residual.STATE.value,
            "actuator_hidden": (32, 32),
            "actuator_harmonics": HARMONICS,
            "force_hidden": (64, 64),
        },
        choices={"residual": choices(Residual)},
        warm_start=warm_start_from_mwb,
        reuses=("mwb",),
        color="C3",
        variants=variants,
    )
)
