"""Ground-truth simulation: MuJoCo models built from the same URDFs as the white boxes."""

from graybox.sim.build import BuiltModel, build_model
from graybox.sim.simulator import Simulator

__all__ = ["BuiltModel", "Simulator", "build_model"]
