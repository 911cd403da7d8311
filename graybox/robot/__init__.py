"""Robots: URDF loading, physical parameters and symbolic dynamics."""

from graybox.robot.parameter_choice import build_parameter_set
from graybox.robot.parameters import ParameterSet
from graybox.robot.robot import Robot

__all__ = ["ParameterSet", "Robot", "build_parameter_set"]
