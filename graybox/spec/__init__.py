"""System specs: ``models/<system>.toml`` parsed into typed frozen dataclasses."""

from graybox.spec.loader import load_spec
from graybox.spec.schema import (
    ActuatorSpec,
    EffectsSpec,
    ModeSpec,
    MPPISpec,
    NetworkSpec,
    ParametersSpec,
    RewardSpec,
    RewardTermSpec,
    SamplingSpec,
    SimulationSpec,
    SystemSpec,
    WallSpec,
)

__all__ = [
    "ActuatorSpec",
    "EffectsSpec",
    "MPPISpec",
    "ModeSpec",
    "NetworkSpec",
    "ParametersSpec",
    "RewardSpec",
    "RewardTermSpec",
    "SamplingSpec",
    "SimulationSpec",
    "SystemSpec",
    "WallSpec",
    "load_spec",
]
