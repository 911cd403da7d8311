"""Never worse than its own white box: switch a model's residual off when validation says so.

A gray box's network can fit the training set and still hurt on held-out data, above all on
trajectories, whose neighbouring samples are nearly copies. After the fit (the epoch already
chosen on the validation split), the model is scored on that same split twice: as fitted,
and with every residual switched off (its white boxes alone, with the theta and gates the
fit reached). The residual stays only if it lowers the validation RMSE; otherwise it is off,
and the fit's record says so (``FitResult.residual``).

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


def choose_residual(model: nn.Module, score: Callable[[], float]) -> str | None:
    """Keep the residual only if ``score()`` (the validation RMSE) is lower with it.

    Returns:
        None for a model without residuals; otherwise "kept" or "off" (the white boxes alone,
        when they score at least as well), with the model left in that state.
    """
    if not residual_modules(model):
        return None
    set_residual(model, True)
    with_residual = score()
    set_residual(model, False)
    without = score()
    if with_residual < without:
        set_residual(model, True)
        return "kept"
    return "off"
