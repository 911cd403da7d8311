"""Excitation design: Fourier trajectories whose base regressor is well conditioned.

The path: :mod:`~graybox.excite.fourier` (the series and its derivatives, at rest at both
ends) → :mod:`~graybox.excite.regressor` (the stacked joint-torque regressor with drive
columns, base parameters) → :mod:`~graybox.excite.limits` (URDF limits and overrides) →
:mod:`~graybox.excite.problem` (criterion, gradient, constraints) →
:mod:`~graybox.excite.baseline` (random trajectories within the limits) →
:mod:`~graybox.excite.design` (the optimizer and the comparison).
"""

from graybox.excite.design import Design, DesignOptions, Trajectory, design_excitation
from graybox.excite.fourier import FourierBasis
from graybox.excite.limits import LimitError, Limits, limits_of
from graybox.excite.problem import Criterion
from graybox.excite.regressor import BaseParameters, Layout

__all__ = [
    "BaseParameters",
    "Criterion",
    "Design",
    "DesignOptions",
    "FourierBasis",
    "LimitError",
    "Layout",
    "Limits",
    "Trajectory",
    "design_excitation",
    "limits_of",
]
