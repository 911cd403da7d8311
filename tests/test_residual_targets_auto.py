"""``benchmarks/residual_targets.py --residuals auto``: its plug-in kind ``nmoe_auto`` keeps
NMOE's variants, so the pipeline chooses the structure as ``graybox sysid --residual auto``."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from graybox.fit import FitConfig
from graybox.kinds.registry import registered
from graybox.spec import load_spec, spec_path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from residual_targets import residual_kind  # noqa: E402


def test_the_scripts_auto_kind_fits_each_structure_and_keeps_the_lower():
    from graybox.data import collect
    from graybox.sysid.pipeline import identify

    spec = load_spec(spec_path("reacher"))
    train, test = collect(spec, 64, seed=0), collect(spec, 32, seed=1)
    config = FitConfig(epochs=8, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    kinds = [residual_kind("auto"), residual_kind("force")]
    with registered(kinds[0]), registered(kinds[1]):
        result = identify(
            spec, train, test, ["mwb", "nmoe_auto", "nmoe_force"], config=config, progress=False
        )
    entry = result.report.models["nmoe_auto"].residual
    assert set(entry["candidates"]) == {"actuator", "force"}
    fitted = {k: c["fitted"] for k, c in entry["candidates"].items() if c["fitted"] is not None}
    assert entry["structure"] == min(fitted, key=fitted.get)
    # the force candidate is the same fit as the script's fixed nmoe_force (same warm start)
    force = result.report.models["nmoe_force"]
    assert "force" in fitted  # on this reacher the actuator start is screened out
    assert fitted["force"] == pytest.approx(result.fits["nmoe_force"].val_error, rel=1e-12)
    assert force.residual["structure"] == "force"
