"""Model kinds: the registry, the white box of a spec, and the assembly of models on it.

``graybox.kinds.names()`` lists the kinds; ``assemble(spec, backend, seed).build(kind,
normalizer)`` builds one. Every kind registers here, one module each: the paper's four (NMOE,
BB, MBB, MWB) and LS, the classical least-squares baseline.
"""

# Each module registers its kind; the import order is the kinds' order in reports and CLIs.
# isort: off
from graybox.kinds import nmoe, bb, mbb, mwb, ls  # noqa: F401

# isort: on
from graybox.kinds.assemble import Assembly, assemble
from graybox.kinds.context import BuildContext, FitInterrupted, WarmStart
from graybox.kinds.options import kind_options
from graybox.kinds.registry import (
    ModelKind,
    check_kinds,
    default_kinds,
    fit_order,
    get,
    names,
    register,
    registered,
    unregister,
)
from graybox.kinds.white_box import WhiteBox, spec_parameters, spec_robot

__all__ = [
    "Assembly",
    "BuildContext",
    "FitInterrupted",
    "ModelKind",
    "WarmStart",
    "WhiteBox",
    "assemble",
    "check_kinds",
    "default_kinds",
    "fit_order",
    "get",
    "kind_options",
    "names",
    "register",
    "registered",
    "spec_parameters",
    "spec_robot",
    "unregister",
]
