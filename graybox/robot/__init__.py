"""Robots: URDF loading, physical parameters and symbolic dynamics."""

from graybox.robot.contact_choice import Contact
from graybox.robot.parameter_choice import ParameterChoice, build_parameter_set
from graybox.robot.parameters import ParameterSet
from graybox.robot.robot import Robot

__all__ = ["Contact", "ParameterChoice", "ParameterSet", "Robot", "build_parameter_set"]
