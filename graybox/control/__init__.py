"""Model-based control: MPPI on graybox models, the online MBRL loop and its run folder."""

from graybox.control.mppi import Controller, TruthDynamics, make_controller, model_dynamics
from graybox.control.online import OnlineConfig, model_choices, run_loop
from graybox.control.run_folder import RunFolder, run_online

__all__ = [
    "Controller",
    "OnlineConfig",
    "RunFolder",
    "TruthDynamics",
    "make_controller",
    "model_choices",
    "model_dynamics",
    "run_loop",
    "run_online",
]
