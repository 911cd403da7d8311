"""Fitting experts to data and scoring them: the trainer, its loop and checkpoints, the metrics."""

import sys as _sys
import types as _types

from graybox.fit.checkpoint import load as load_checkpoint
from graybox.fit.checkpoint import save_atomic
from graybox.fit.config import EpochRecord, FitConfig, FitResult, Plateau, default_fit_config
from graybox.fit.evaluate import (
    GateMetrics,
    Metrics,
    ParameterEstimate,
    evaluate,
    model_device,
    model_dtype,
    predict,
)
from graybox.fit.loop import FitWarning, dataset_tensors, fit, validation_error
from graybox.fit.trainer import Trainer, TrainState

__all__ = [
    "fit",
    "FitConfig",
    "FitResult",
    "EpochRecord",
    "Plateau",
    "default_fit_config",
    "FitWarning",
    "Trainer",
    "TrainState",
    "evaluate",
    "Metrics",
    "GateMetrics",
    "ParameterEstimate",
    "predict",
    "model_dtype",
    "model_device",
    "dataset_tensors",
    "validation_error",
    "save_atomic",
    "load_checkpoint",
]


class _CallableModule(_types.ModuleType):
    """Lets ``graybox.fit(model, data, ...)`` call :func:`graybox.fit.fit` (the package and the
    function share the name the paper's API uses)."""

    def __call__(self, *args, **kwargs):
        return fit(*args, **kwargs)


_sys.modules[__name__].__class__ = _CallableModule
