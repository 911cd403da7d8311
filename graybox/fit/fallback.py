"""Never worse than its own white box: switch a model's residual off when validation says so.

A gray box's network can fit the training set and still hurt on held-out data, above all on
trajectories, whose neighbouring samples are nearly copies. After the fit (the epoch already
chosen on the validation split), the model is scored on that same split: as fitted; with
every residual switched off (its white boxes alone, with the theta and gates the fit
reached); and, when the fit's starting state is known, that state with the residual off (for
NMOE: its MWB warm start itself). The residual stays only if it lowers the validation RMSE
below both; otherwise the better of the other two is kept, and the fit's record says which
(``FitResult.residual``).

A module takes part by having ``set_residual(on)`` and ``residual_on()`` (the cooperative
mixture's g, the actuator network's gain); models without any are left as they are.
"""

from __future__ import annotations

from collections.abc import Callable

from torch import nn


def residual_modules(model: nn.Module) -> list[nn.Module]:
    """Return the modules of ``model`` whose residual can be switched (see module docstring)."""
    return [m for m in model.modules() if hasattr(m, "set_residual")]


def set_residual(model: nn.Module, on: bool) -> None:
    """Switch every residual of ``model`` on or off."""
    for m in residual_modules(model):
        m.set_residual(on)


def choose_residual(
    model: nn.Module, score: Callable[[], float], start: dict | None = None
) -> str | None:
    """Keep the residual only if ``score()`` (the validation RMSE) is lowest with it.

    The candidates: the model as fitted ("kept"); the same with every residual off ("off");
    and, given ``start`` (the state_dict the fit began from, i.e. the warm start), that
    state with every residual off ("reverted": for an NMOE, exactly its MWB warm start). The
    residual is kept only when it scores strictly lower than both others.

    Returns:
        None for a model without residuals; otherwise the candidate chosen, with the model
        left in that state.
    """
    if not residual_modules(model):
        return None
    fitted = {k: v.detach().clone() for k, v in model.state_dict().items()}
    set_residual(model, True)
    scores = {"kept": score()}
    set_residual(model, False)
    scores["off"] = score()
    if start is not None:
        model.load_state_dict(start)
        set_residual(model, False)
        scores["reverted"] = score()
    others = [v for k, v in scores.items() if k != "kept"]
    if scores["kept"] < min(others):
        choice = "kept"
    else:
        choice = "reverted" if scores.get("reverted", float("inf")) < scores["off"] else "off"
    if choice != "reverted":
        model.load_state_dict(fitted)
    set_residual(model, choice == "kept")
    return choice
