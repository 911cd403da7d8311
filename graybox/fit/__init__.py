"""Fitting experts to data and scoring them: the loop, its checkpoints, the metrics."""

import sys as _sys
import types as _types

from graybox.fit.checkpoint import load as load_checkpoint
from graybox.fit.checkpoint import save_atomic
from graybox.fit.config import FitConfig, FitResult, Plateau
from graybox.fit.evaluate import evaluate, model_device, model_dtype, predict
from graybox.fit.loop import FitWarning, dataset_tensors, fit

__all__ = ["fit", "FitConfig", "FitResult", "Plateau", "FitWarning", "evaluate", "predict",
           "model_dtype", "model_device", "dataset_tensors", "save_atomic", "load_checkpoint"]


class _CallableModule(_types.ModuleType):
    """Lets ``graybox.fit(model, data, ...)`` call :func:`graybox.fit.fit` (the package and the
    function share the name the paper's API uses)."""

    def __call__(self, *args, **kwargs):
        return fit(*args, **kwargs)


_sys.modules[__name__].__class__ = _CallableModule
