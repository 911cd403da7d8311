"""The [whitebox] table's variants: each variant's defaults written once, the variant explicit."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

from graybox.errors import SpecError
from graybox.fit import FitConfig, evaluate
from graybox.fit.trainer import Trainer
from graybox.nn.expert import Expert
from graybox.nn.manifold import state_rmse
from graybox.spec import load_spec
from graybox.spec.whitebox_schema import VARIANT_DEFAULTS, WhiteBoxSpec
from graybox.vocabulary import ContactModel, Integrator, WhiteBoxVariant

REPO = Path(__file__).resolve().parents[1]


def _reacher(tmp_path: Path, whitebox: str) -> Path:
    """The Reacher's spec with its [whitebox] table replaced by ``whitebox``."""
    text = (REPO / "models" / "reacher.toml").read_text()
    text = text.replace('"../urdf/reacher.urdf"', f'"{REPO / "urdf" / "reacher.urdf"}"')
    head, rest = text.split("[whitebox]", 1)
    tail = rest[rest.index("\n[networks]") :]
    path = tmp_path / "reacher.toml"
    path.write_text(head + whitebox + "\n" + tail)
    return path


def test_the_dataclass_has_no_hidden_variant_defaults():
    """A WhiteBoxSpec is built from a variant: the bare constructor has no defaults to drift."""
    with pytest.raises(TypeError):
        WhiteBoxSpec()
    assert WhiteBoxSpec.paper() == WhiteBoxSpec.of("paper")


@pytest.mark.parametrize("variant", list(WhiteBoxVariant))
def test_each_variant_starts_from_its_table(variant):
    """WhiteBoxSpec.of(variant) holds exactly that variant's VARIANT_DEFAULTS."""
    spec = WhiteBoxSpec.of(variant)
    for key, value in VARIANT_DEFAULTS[variant].items():
        if value is not None:
            assert getattr(spec, key) == value, key
    assert spec.variant is variant


def test_a_one_key_table_changes_only_that_key(tmp_path):
    """`variant = "paper"` plus one key is the paper's white box with that key changed."""
    spec = load_spec(_reacher(tmp_path, '[whitebox]\nvariant = "paper"\nsubsteps = 4'))
    paper = WhiteBoxSpec.paper()
    assert spec.whitebox.substeps == 4
    assert spec.whitebox.contact_model is ContactModel.PROJECTED == paper.contact_model
    assert spec.whitebox.integrator is Integrator.EULER
    assert spec.whitebox.joint_limits is False and not spec.whitebox.is_paper


def test_a_table_without_variant_is_graybox(tmp_path):
    """A [whitebox] table that names no variant starts from graybox's defaults."""
    spec = load_spec(_reacher(tmp_path, "[whitebox]\nsubsteps = 2"))
    assert spec.whitebox.variant is WhiteBoxVariant.GRAYBOX
    assert spec.whitebox.integrator is Integrator.SEMI_IMPLICIT and spec.whitebox.joint_limits


def test_no_table_is_the_paper(tmp_path):
    """Without a [whitebox] table the white box is exactly the paper's."""
    spec = load_spec(_reacher(tmp_path, ""))
    assert spec.whitebox.is_paper and spec.whitebox.summary()["variant"] == "paper"


def test_an_unknown_variant_names_the_key(tmp_path):
    """`variant = "mine"` is refused naming whitebox.variant and the legal values."""
    with pytest.raises(SpecError, match=r"whitebox\.variant.*paper, graybox"):
        load_spec(_reacher(tmp_path, '[whitebox]\nvariant = "mine"'))


def test_summary_names_the_variant_and_the_settings():
    """The report's whitebox entry says which variant and every setting, for both."""
    for variant in WhiteBoxVariant:
        summary = WhiteBoxSpec.of(variant).summary()
        assert summary["variant"] == variant
        assert {"contact_model", "integrator", "substeps", "joint_limits"} <= set(summary)


def test_state_rmse_ignores_the_quaternion_sign():
    """q and -q are one rotation: the one RMSE aligns the sign before it measures."""
    target = torch.tensor([[0.0, 0.0, 0.0, 1.0, 0.5]], dtype=torch.float64)
    flipped = target.clone()
    flipped[0, :4] *= -1
    assert state_rmse(flipped, target, ((0, 4),)) == 0.0
    assert state_rmse(flipped, target, ()) > 0.8
    assert math.isnan(state_rmse(flipped[:0], target[:0], ((0, 4),)))


class FlippedQuaternion(Expert):
    """Predicts -x: on a unit quaternion, the same rotation as x with the other sign."""

    nx, nu = 4, 1
    unit_blocks = ((0, 4),)

    def __init__(self):
        super().__init__()
        self.unused = torch.nn.Parameter(torch.zeros((), dtype=torch.float64))

    def forward(self, x, u):
        return -x + 0 * self.unused


def test_validation_rmse_is_the_test_rmse():
    """The trainer's validation RMSE and the test metric agree on a flipped quaternion (0)."""
    q = torch.nn.functional.normalize(torch.randn(40, 4, dtype=torch.float64), dim=1)
    u = torch.zeros(40, 1, dtype=torch.float64)
    model = FlippedQuaternion()
    _, val_rmse = Trainer(model, (q, u, q), FitConfig(epochs=1)).monitor()
    assert val_rmse == evaluate(model, q, u, q).rmse == 0.0
