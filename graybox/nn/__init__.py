"""Experts and mixtures of experts (torch modules) and their training objectives.

Data path: Normalizer -> experts (WhiteBoxExpert, MLPExpert) -> mixtures (Cooperative,
Competitive; each an Expert, with its own ``loss`` and ``planner``) -> builders (nmoe, bb,
mbb, mwb). ``losses`` holds the objectives the models' ``loss`` methods call; ``fused`` the
planning snapshot of an NMOE.
"""

from graybox.nn.builders import bb, mbb, mwb, nmoe, seeded
from graybox.nn.expert import Expert
from graybox.nn.fused import FusedNMOE, FusionParts
from graybox.nn.gate import Gate
from graybox.nn.losses import competitive_loss, gate_label_loss, mse_loss, target_scale
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture, Mixture
from graybox.nn.mlp import MLPExpert
from graybox.nn.normalizer import Normalizer
from graybox.nn.white_box import WhiteBoxExpert, perturbed_theta

__all__ = [
    "Expert",
    "WhiteBoxExpert",
    "MLPExpert",
    "Gate",
    "Mixture",
    "CooperativeMixture",
    "CompetitiveMixture",
    "FusedNMOE",
    "FusionParts",
    "Normalizer",
    "perturbed_theta",
    "nmoe",
    "bb",
    "mbb",
    "mwb",
    "seeded",
    "mse_loss",
    "competitive_loss",
    "gate_label_loss",
    "target_scale",
]
