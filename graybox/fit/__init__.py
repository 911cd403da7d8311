"""Fitting experts to data and scoring them: the loop, its checkpoints, the metrics."""

from graybox.fit.checkpoint import load as load_checkpoint
from graybox.fit.checkpoint import save_atomic
from graybox.fit.config import FitConfig, FitResult, Plateau
from graybox.fit.evaluate import evaluate, model_device, model_dtype, predict
from graybox.fit.loop import FitWarning, dataset_tensors, fit

__all__ = ["fit", "FitConfig", "FitResult", "Plateau", "FitWarning", "evaluate", "predict",
           "model_dtype", "model_device", "dataset_tensors", "save_atomic", "load_checkpoint"]
