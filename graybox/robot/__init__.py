"""Robots: URDF loading, physical parameters and symbolic dynamics."""

from graybox.robot.parameters import ParameterSet
from graybox.robot.robot import Robot

__all__ = ["Robot", "ParameterSet"]
