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

__all__ = [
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
    "WallSpec",
    "load_spec",
    "resolve_spec",
    "spec_path",
    "system_names",
]
