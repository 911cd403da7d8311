"""System specs: ``models/<system>.toml`` parsed into typed frozen dataclasses."""

from graybox.spec.catalog import UnknownSystem, resolve_spec, spec_path, system_names
from graybox.spec.loader import load_spec
from graybox.spec.schema import (
    ActuatorSpec,
    EffectsSpec,
    EnvSpec,
    ModeSpec,
    MPPISpec,
    NetworkSpec,
    ParametersSpec,
    RewardSpec,
    RewardTermSpec,
    SamplingSpec,
    SimulationSpec,
    StudySpec,
    SystemSpec,
    WallSpec,
)
from graybox.spec.variants import (
    RESIDUALS,
    WHITEBOX_VARIANTS,
    residual_of,
    with_residual,
    with_whitebox,
)
from graybox.spec.whitebox_schema import TermSpec, WhiteBoxSpec

__all__ = [
    "TermSpec",
    "WhiteBoxSpec",
    "ActuatorSpec",
    "EffectsSpec",
    "EnvSpec",
    "MPPISpec",
    "ModeSpec",
    "NetworkSpec",
    "ParametersSpec",
    "RewardSpec",
    "RewardTermSpec",
    "SamplingSpec",
    "SimulationSpec",
    "StudySpec",
    "SystemSpec",
    "UnknownSystem",
    "WHITEBOX_VARIANTS",
    "RESIDUALS",
    "residual_of",
    "with_residual",
    "WallSpec",
    "load_spec",
    "resolve_spec",
    "spec_path",
    "system_names",
    "with_whitebox",
]
