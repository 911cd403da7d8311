"""Never worse than its own white box: switch a model's residual off when validation says so.

A gray box's network can fit the training set and still hurt on held-out data, above all on
trajectories, whose neighbouring samples are nearly copies. After the fit (the epoch already
chosen on the validation split), the model is scored on that same split: as fitted; with
every residual switched off (its white boxes alone, with the theta and gates the fit
reached); and, when the fit's starting state is known, that state with the residual off (for
NMOE: its MWB warm start itself). The residual stays only if it lowers the validation errors
below both, by more than two standard errors of the paired per-sample differences;
otherwise the warm start is kept, unless the fitted white box alone beats it by the same
margin; the fit's record says which (``FitResult.residual``).

A module takes part by having ``set_residual(on)`` and ``residual_on()`` (the cooperative
mixture's g, the actuator network's gain); models without any are left as they are.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch
from torch import nn


def residual_modules(model: nn.Module) -> list[nn.Module]:
    """Return the modules of ``model`` whose residual can be switched (see module docstring)."""
    return [m for m in model.modules() if hasattr(m, "set_residual")]


def set_residual(model: nn.Module, on: bool) -> None:
    """Switch every residual of ``model`` on or off."""
    for m in residual_modules(model):
        m.set_residual(on)


Z = 2.0  # the residual stays when its validation gain is this many standard errors


def better(kept: torch.Tensor, other: torch.Tensor, z: float = Z) -> bool:
    """Return whether per-sample errors ``kept`` beat ``other`` (same samples) by more than
    ``z`` standard errors of their paired differences (plainly lower with one sample)."""
    d = (other - kept).double()
    if d.numel() < 2:
        return bool(d.sum() > 0)
    return bool(d.mean() > z * d.std() / math.sqrt(d.numel()))


def choose_residual(
    model: nn.Module, errors: Callable[[], torch.Tensor], start: dict | None = None
) -> str | None:
    """Keep the residual only if it lowers the validation errors significantly.

    ``errors()`` gives the model's per-sample validation errors (N,). The candidates: the
    model as fitted ("kept"); the same with every residual off ("off"); and, given ``start``
    (the state_dict the fit began from, i.e. the warm start), that state with every residual
    off ("reverted": for an NMOE, exactly its MWB warm start). The residual is kept only when
    its errors are lower than both others' by more than :data:`Z` standard errors of the
    paired differences: a small validation split (51 rows at 256 samples) otherwise lets a
    network through that the test set finds worse (measured on the in-class HalfCheetah).
    Otherwise the warm start ("reverted") stays unless the fitted theta alone ("off") beats
    it by the same margin (measured: the HalfCheetah's "off", chosen by the mean, was 4 %
    worse than MWB on the test set).

    Returns:
        None for a model without residuals; otherwise the candidate chosen, with the model
        left in that state.
    """
    if not residual_modules(model):
        return None
    fitted = {k: v.detach().clone() for k, v in model.state_dict().items()}
    set_residual(model, True)
    found = {"kept": errors()}
    set_residual(model, False)
    found["off"] = errors()
    if start is not None:
        model.load_state_dict(start)
        set_residual(model, False)
        found["reverted"] = errors()
    if all(better(found["kept"], v) for k, v in found.items() if k != "kept"):
        choice = "kept"
    elif "reverted" in found and not better(found["off"], found["reverted"]):
        choice = "reverted"  # the warm start unless the fitted theta is significantly better
    else:
        choice = "off"
    if choice != "reverted":
        model.load_state_dict(fitted)
    set_residual(model, choice == "kept")
    return choice
