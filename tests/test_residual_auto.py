"""``residual = "auto"``: NMOE fitted with each physics-consistent residual, the lower
validation error kept, reported and reloadable."""

from __future__ import annotations

import pytest
import torch

from graybox.errors import SpecError
from graybox.fit import FitConfig
from graybox.kinds import assemble
from graybox.kinds.nmoe import variants
from graybox.nn import Normalizer
from graybox.spec import load_spec, spec_path, with_residual
from graybox.vocabulary import AUTO_RESIDUALS


def test_auto_names_the_physics_consistent_residuals():
    assert variants({"residual": "auto"}) == tuple({"residual": r.value} for r in AUTO_RESIDUALS)
    assert {r.value for r in AUTO_RESIDUALS} == {"actuator", "force"}
    for named in ("state", "force", "actuator"):
        assert variants({"residual": named}) == ()


def test_auto_is_no_model_of_its_own():
    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    with pytest.raises(SpecError, match="chosen by fitting"):
        assemble(spec, "c", 0).build("nmoe", Normalizer(4, 2))


@pytest.fixture(scope="module")
def auto_run(tmp_path_factory):
    """A reacher run with residual auto (tiny: 64 samples, a few epochs), written out."""
    from graybox.data import collect
    from graybox.sysid.outputs import write_outputs
    from graybox.sysid.pipeline import identify

    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 64, seed=0), collect(spec, 32, seed=1)
    config = FitConfig(epochs=20, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    lines: list[str] = []
    result = identify(
        spec, train, test, ["mwb", "nmoe"], config=config, progress=False, log=lines.append
    )
    out = tmp_path_factory.mktemp("auto_run")
    write_outputs(spec, result, out, plots=False)
    return spec, result, out, lines, test


def test_auto_keeps_the_lower_validation_error(auto_run):
    _, result, _, lines, _ = auto_run
    entry = result.report.models["nmoe"].residual
    scores = entry["candidates"]
    assert set(scores) == {"actuator", "force"}
    assert all(c["start"] is not None and c["start"] >= 0 for c in scores.values())
    fitted = {k: c["fitted"] for k, c in scores.items() if c["fitted"] is not None}
    assert entry["structure"] == min(fitted, key=fitted.get)
    assert result.fits["nmoe"].val_error == pytest.approx(fitted[entry["structure"]])
    assert sum("nmoe (" in line and "validation error" in line for line in lines) == 2
    # NMOE's time holds its MWB warm start once and its candidates' own warm starts and fits
    mwb = result.report.models["mwb"].fit_seconds
    assert result.report.models["nmoe"].fit_seconds > mwb + result.fits["nmoe"].seconds * 0.99


def test_a_candidate_far_behind_after_its_warm_start_is_not_fitted(monkeypatch):
    """The screen: a variant whose warm-started validation error is above SCREEN x the
    lowest is reported with its start and never trained."""
    from graybox.data import collect
    from graybox.kinds.assemble import Assembly
    from graybox.sysid import pipeline

    starts = iter([1.0, pipeline.SCREEN * 1.5])  # actuator, then force: force screened out
    monkeypatch.setattr(pipeline, "validation_error", lambda model, train, config: next(starts))
    trained = []
    real = Assembly.train
    monkeypatch.setattr(
        Assembly,
        "train",
        lambda self, kind, model, ws, **kw: (
            trained.append(kind) or real(self, kind, model, ws, **kw)
        ),
    )
    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=4, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    lines: list[str] = []
    result = pipeline.identify(
        spec, train, test, ["mwb", "nmoe"], config=config, progress=False, log=lines.append
    )
    entry = result.report.models["nmoe"].residual
    assert trained == ["mwb", "nmoe"]  # one NMOE fit: the actuator one
    assert entry["structure"] == "actuator"
    assert entry["candidates"]["force"] == {"start": pipeline.SCREEN * 1.5, "fitted": None}
    assert any("(force)" in line and "not fitted" in line for line in lines)


def test_the_chosen_structure_is_what_the_run_folder_rebuilds(auto_run):
    from graybox.sysid.load import load

    spec, result, out, _, test = auto_run
    chosen = result.report.models["nmoe"].residual["structure"]
    loaded = load(out, "nmoe")
    assert loaded.spec.networks.kinds["nmoe"]["residual"] == chosen
    x, u = torch.as_tensor(test.x), torch.as_tensor(test.u)
    with torch.no_grad():
        expected = result.models["nmoe"](x, u)
    assert torch.allclose(loaded(x, u), expected, rtol=0, atol=1e-12)
    assert load(out, "mwb").spec.hash == spec.hash  # the other kinds keep the run's recipe


def test_auto_needs_a_validation_split():
    from graybox.data import collect
    from graybox.errors import GrayboxError
    from graybox.sysid.pipeline import identify

    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 16, seed=0), collect(spec, 8, seed=1)
    config = FitConfig(epochs=2, val_fraction=0.0, seed=0, polish_iterations=0)
    with pytest.raises(GrayboxError, match="validation split"):
        identify(spec, train, test, ["nmoe"], config=config, progress=False)


def test_without_the_runs_mwb_auto_fits_its_warm_start_once(monkeypatch):
    """NMOE alone (no MWB in the run): the first candidate's warm start fits MWB, the second
    reuses it, and NMOE's time counts that fit once."""
    from graybox.data import collect
    from graybox.kinds.context import WarmStart
    from graybox.sysid.pipeline import identify

    fits = []
    real = WarmStart.fit
    monkeypatch.setattr(
        WarmStart, "fit", lambda ws, m, desc="fit": fits.append(desc) or real(ws, m, desc)
    )
    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=6, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    result = identify(spec, train, test, ["nmoe"], config=config, progress=False)
    assert fits == ["fit mwb (nmoe's warm start)"]
    assert set(result.report.models["nmoe"].residual["candidates"]) == {"actuator", "force"}


def test_a_diverged_candidate_is_never_kept():
    import math

    from graybox.sysid.pipeline import _finite

    assert _finite(math.nan) == math.inf == _finite(None) == _finite(math.inf)
    assert _finite(2.0) == 2.0
