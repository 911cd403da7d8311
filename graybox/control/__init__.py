"""Model-based control: MPPI on graybox models, the online MBRL loop and its run folder.

The names below are imported on first use, so that :mod:`graybox.control.config` (the
loop's settings, which the CLI reads to build its flags) imports neither torch nor MuJoCo.
"""

from importlib import import_module

_LAZY = {
    "Controller": "graybox.control.mppi",
    "TruthDynamics": "graybox.control.mppi",
    "make_controller": "graybox.control.mppi",
    "model_dynamics": "graybox.control.mppi",
    "OnlineConfig": "graybox.control.config",
    "model_choices": "graybox.control.online",
    "run_loop": "graybox.control.online",
    "RunFolder": "graybox.control.run_folder",
    "run_online": "graybox.control.run_folder",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    """Import ``name`` from its module on first access."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(_LAZY[name]), name)
    globals()[name] = value
    return value
