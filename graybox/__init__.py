"""graybox: gray-box system identification of robots with Nested Mixtures of Experts.

The names below are imported on first use, so that ``import graybox`` (and the CLI) stays
light: ``graybox.Robot``, ``graybox.to_torch``, ``graybox.load_spec``, ``graybox.collect``,
``graybox.identify``, ``graybox.fit``, ``graybox.evaluate``, ``graybox.load``, and every
registered model kind by its label, ``graybox.NMOE``, ``graybox.BB``, ``graybox.MBB``,
``graybox.MWB``, ``graybox.LS`` (``.from_spec``), or by name, ``graybox.kind("nmoe")``.
"""

from importlib import import_module

from graybox._version import __version__
from graybox.errors import GrayboxError

_LAZY = {
    "Robot": "graybox.robot",
    "ParameterSet": "graybox.robot",
    "to_torch": "graybox.torchop",
    "load_spec": "graybox.spec",
    "collect": "graybox.data",
    "Dataset": "graybox.data.dataset",
    "load_npz": "graybox.data.dataset",
    "save_npz": "graybox.data.dataset",
    "identify": "graybox.sysid.pipeline",
    "fit": "graybox.fit",
    "FitConfig": "graybox.fit",
    "evaluate": "graybox.fit",
    "load": "graybox.sysid.load",
    "kind": "graybox.sysid.api",
}

__all__ = ["__version__", "GrayboxError", *_LAZY, "NMOE", "BB", "MBB", "MWB", "LS"]


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    if name.isupper():  # a model kind by its label: graybox.NMOE, graybox.BB, ...
        found = import_module("graybox.sysid.api").by_label(name)
        if found is not None:
            return found
    raise AttributeError(f"module 'graybox' has no attribute {name!r}")
