"""The model-kind registry: a new kind is one registration, and then every entry point has it
(sysid, its report and saved model, load, the sweep's planner, MBRL); specs configure it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch
from torch import nn

from graybox import kinds
from graybox.cli import main
from graybox.data import load_npz
from graybox.errors import GrayboxError, SpecError
from graybox.kinds import BuildContext, ModelKind, kind_options, registered
from graybox.nn import Expert
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]
CART = str(REPO / "models" / "cart_elastic_wall.toml")


class Drift(Expert):
    """x_next = x + scale * d: a constant step d, learned (a deliberately tiny model)."""

    def __init__(self, nx: int, nu: int, scale: float):
        super().__init__()
        self.nx, self.nu, self.scale = nx, nu, scale
        self.d = nn.Parameter(torch.zeros(nx, dtype=torch.float64))

    def forward(self, x, u):
        self.check_inputs(x, u)
        return x + self.scale * self.d


def build_drift(ctx: BuildContext) -> Expert:
    return Drift(ctx.nx, ctx.nu, ctx.options["scale"])


DRIFT = ModelKind(
    name="drift",
    label="Drift",
    uses_white_box=False,
    build=build_drift,
    options={"scale": 1.0},
    default=False,
)


def test_a_registered_kind_runs_through_sysid_and_load(tmp_path, capsys):
    """graybox sysid --models drift fits, reports and saves the new kind; load rebuilds it."""
    from graybox.sysid.load import load

    out = tmp_path / "run"
    with registered(DRIFT):
        code = main(
            [
                "sysid",
                CART,
                "--models",
                "drift,bb",
                "--n-train",
                "64",
                "--n-test",
                "64",
                "--epochs",
                "3",
                "--no-progress",
                "--no-plots",
                "--out",
                str(out),
            ]
        )
        assert code == 0, capsys.readouterr().err
        report = json.loads((out / "report.json").read_text())
        assert list(report["models"]) == ["drift", "bb"]
        assert report["models"]["drift"]["n_params"] == 2
        model = load(out, "drift")
        assert isinstance(model.module, Drift)
        test = load_npz(out / "data" / "test.npz")
        rmse = float(((model(test.x, test.u) - test.x_next) ** 2).mean() ** 0.5)
        assert rmse == pytest.approx(report["models"]["drift"]["test_rmse"], rel=1e-12)
    assert "drift" not in kinds.names()  # registered() removes it again


def test_a_kind_reads_its_options_from_the_spec(tmp_path):
    """[networks.<kind>] sets a registered kind's options; an unknown option names its key."""
    text = Path(CART).read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    path = tmp_path / "cart.toml"
    path.write_text(text.replace("[mppi]", "drift = { scale = 3 }\n\n[mppi]", 1))
    with registered(DRIFT):
        spec = load_spec(path)
        assert kind_options(spec, "drift")["scale"] == 3.0
        assert kinds.assemble(spec).build("drift", _normalizer()).scale == 3.0
        path.write_text(text.replace("[mppi]", "drift = { scael = 3 }\n\n[mppi]", 1))
        with pytest.raises(SpecError, match="networks.drift.scael"):
            kind_options(load_spec(path), "drift")
    with pytest.raises(SpecError, match="not a model kind"):  # without the registration
        kinds.assemble(load_spec(path))


def test_default_and_applicable_kinds():
    """A non-default kind is not fitted unless named; a kind that cannot model a spec is an
    error naming the reason when it is named."""
    spec = load_spec(CART)
    refusing = ModelKind(
        name="fixedbase",
        label="FB",
        uses_white_box=False,
        build=build_drift,
        applies=lambda s: "needs no contact modes" if len(s.modes) > 1 else None,
    )
    with registered(DRIFT), registered(refusing):
        assert "drift" not in kinds.default_kinds(spec)
        assert "fixedbase" not in kinds.default_kinds(spec)
        assert "fixedbase" in kinds.default_kinds(load_spec(REPO / "models" / "reacher.toml"))
        with pytest.raises(GrayboxError, match="fixedbase.*needs no contact modes"):
            kinds.check_kinds(["fixedbase"], spec)
        with pytest.raises(GrayboxError, match="already registered"):
            kinds.register(DRIFT)


def test_the_registry_orders_warm_started_kinds_after_what_they_reuse():
    """NMOE reuses the run's MWB: MWB is fitted first when both are requested."""
    assert kinds.fit_order(("nmoe", "bb", "mwb")) == ("mwb", "nmoe", "bb")
    assert kinds.fit_order(("bb", "nmoe")) == ("bb", "nmoe")


def _normalizer():
    from graybox.nn import Normalizer

    return Normalizer(2, 1)
