"""Model-based control: MPPI on graybox models, and the online model-based RL loop."""

from graybox.control.mppi import Controller, TruthDynamics, make_controller, model_dynamics

__all__ = ["Controller", "TruthDynamics", "make_controller", "model_dynamics"]
