"""Experts and mixtures of experts (torch modules) and their training objectives.

Data path: Normalizer -> experts (WhiteBoxExpert, MLPExpert) -> mixtures (Cooperative,
Competitive; each an Expert) -> builders (nmoe, bb, mbb, mwb) -> losses.
"""

from graybox.nn.builders import bb, mbb, mwb, nmoe, seeded
from graybox.nn.expert import Expert
from graybox.nn.gate import Gate
from graybox.nn.losses import competitive_loss, gate_label_loss, loss, mse_loss, target_scale
from graybox.nn.mixtures import CompetitiveMixture, CooperativeMixture, Mixture
from graybox.nn.mlp import MLPExpert
from graybox.nn.normalizer import Normalizer
from graybox.nn.white_box import WhiteBoxExpert, perturbed_theta

__all__ = [
    "Expert", "WhiteBoxExpert", "MLPExpert", "Gate", "Mixture", "CooperativeMixture",
    "CompetitiveMixture", "Normalizer", "perturbed_theta", "nmoe", "bb", "mbb", "mwb", "seeded",
    "loss", "mse_loss", "competitive_loss", "gate_label_loss", "target_scale",
]
