"""``residual = "auto"``: NMOE fitted with each physics-consistent residual, the lower
validation error kept, reported and reloadable."""

from __future__ import annotations

import math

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
    from graybox.sysid import pipeline, variants

    starts = iter([1.0, variants.SCREEN * 1.5])  # actuator, then force: force screened out
    monkeypatch.setattr(variants, "validation_error", lambda model, train, config: next(starts))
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
    assert entry["candidates"]["force"] == {
        "start": variants.SCREEN * 1.5,
        "race": None,
        "fitted": None,
        "screened": True,
    }
    assert any("(force)" in line and "not fitted" in line for line in lines)


def test_a_candidate_far_behind_after_the_race_stops_there(monkeypatch):
    """The race: both variants pass the warm-start screen; the one whose validation error
    after the first 1/RACE of its epochs is above SCREEN x the lowest is not trained
    further, and its race time counts into NMOE's."""
    from graybox.sysid import variants

    monkeypatch.setattr(variants, "validation_error", lambda model, train, config: 1.0)
    calls = _patched_train(
        monkeypatch,
        lambda k, n, r, rep: rep(r, val_error=1e9, seconds=500.0) if (k, n) == ("nmoe", 2) else r,
    )
    _, result, lines = _fit_auto(["mwb", "nmoe"], epochs=8)
    entry = result.report.models["nmoe"].residual
    assert calls["nmoe"] == 3  # two races, one fit
    assert entry["structure"] == "actuator"
    assert entry["candidates"]["force"] == {
        "start": 1.0,
        "race": 1e9,
        "fitted": None,
        "screened": True,
    }
    assert entry["candidates"]["actuator"]["race"] is not None
    assert any("(force)" in line and "stopped there" in line for line in lines)
    assert result.report.models["nmoe"].fit_seconds > 500.0
    assert variants.race_epochs(8) == 2 and variants.race_epochs(1) == 1


def test_the_race_winner_is_fitted_as_if_never_paused(monkeypatch):
    """A variant fitted through the race (its first epochs, a checkpoint, the rest resumed)
    ends bit-identical to the same structure named and fitted in one go."""
    from graybox.sysid import variants

    monkeypatch.setattr(variants, "SCREEN", float("inf"))  # both race and both finish
    spec, raced, _ = _fit_auto(["mwb", "nmoe"], epochs=8)
    chosen = raced.report.models["nmoe"].residual["structure"]
    assert all(
        c["race"] is not None for c in raced.report.models["nmoe"].residual["candidates"].values()
    )
    from graybox.data import collect
    from graybox.sysid.pipeline import identify

    named = with_residual(load_spec(spec_path("reacher")), chosen)
    train, test = collect(named, 48, seed=0), collect(named, 16, seed=1)
    config = FitConfig(epochs=8, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    alone = identify(named, train, test, ["mwb", "nmoe"], config=config, progress=False)
    x, u = torch.as_tensor(test.x), torch.as_tensor(test.u)
    with torch.no_grad():
        assert torch.equal(raced.models["nmoe"](x, u), alone.models["nmoe"](x, u))
    a, b = raced.fits["nmoe"].history, alone.fits["nmoe"].history
    assert [r.val_rmse for r in a] == [r.val_rmse for r in b]
    assert len(a) > variants.race_epochs(len(a))  # the fit went on past its race


def test_a_diverged_race_stops_there(monkeypatch):
    """A variant whose race ends on a non-finite loss is stopped there (its error NaN), not
    resumed into a fit."""
    from graybox.sysid import variants
    from graybox.vocabulary import StopReason

    monkeypatch.setattr(variants, "validation_error", lambda model, train, config: 1.0)
    nan = StopReason.NAN
    calls = _patched_train(
        monkeypatch,
        lambda k, n, r, rep: rep(r, stopped_reason=nan) if (k, n) == ("nmoe", 1) else r,
    )
    _, result, _ = _fit_auto(["mwb", "nmoe"], epochs=8)
    entry = result.report.models["nmoe"].residual
    assert calls["nmoe"] == 3 and entry["structure"] == "force"
    actuator = entry["candidates"]["actuator"]
    assert actuator["screened"] and actuator["fitted"] is None and math.isnan(actuator["race"])


def test_a_resumed_run_takes_its_race_as_decided(monkeypatch, tmp_path):
    """Resumed in the same folder, a run does not race again (its fits have moved past the
    race): it reads the recorded outcome and ends where the first run ended."""
    from graybox.data import collect
    from graybox.sysid import variants
    from graybox.sysid.pipeline import identify

    monkeypatch.setattr(variants, "validation_error", lambda model, train, config: 1.0)
    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=8, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    first = identify(
        spec, train, test, ["mwb", "nmoe"], config=config, progress=False, out=tmp_path
    )
    assert (tmp_path / "checkpoints" / "nmoe" / variants.RECORD).is_file()
    calls = _patched_train(monkeypatch, lambda k, n, r, rep: r)
    again = identify(
        spec, train, test, ["mwb", "nmoe"], config=config, progress=False, out=tmp_path, resume=True
    )
    assert calls["nmoe"] == 2  # the two fits (resumed, already finished); no race
    a, b = (r.report.models["nmoe"].residual for r in (first, again))
    assert a == b
    x, u = torch.as_tensor(test.x), torch.as_tensor(test.u)
    with torch.no_grad():
        assert torch.equal(first.models["nmoe"](x, u), again.models["nmoe"](x, u))


def test_ctrl_c_outside_an_epoch_loop_ends_the_run_as_interrupted(monkeypatch):
    """A KeyboardInterrupt between epochs' loops (here: as a fit starts) stops the run as
    interrupted instead of escaping as a traceback."""
    from graybox.kinds.assemble import Assembly

    real = Assembly.train

    def train(self, kind, model, ws, **kw):
        if kind == "nmoe" and ws.config.epochs > 1 and kw.get("resume"):  # a fit after the race
            raise KeyboardInterrupt
        return real(self, kind, model, ws, **kw)

    monkeypatch.setattr(Assembly, "train", train)
    monkeypatch.setattr("graybox.sysid.variants.validation_error", lambda m, t, c: 1.0)
    _, result, _ = _fit_auto(["mwb", "nmoe"], epochs=8)
    assert result.interrupted and result.report.interrupted == "nmoe"
    assert "mwb" in result.models and "nmoe" not in result.models


def _patched_train(monkeypatch, change):
    """Make Assembly.train return ``change(kind, n, result)`` for its n-th call of a kind."""
    import dataclasses

    from graybox.kinds.assemble import Assembly

    real, calls = Assembly.train, {}

    def train(self, kind, model, ws, **kw):
        calls[kind] = calls.get(kind, 0) + 1
        return change(kind, calls[kind], real(self, kind, model, ws, **kw), dataclasses.replace)

    monkeypatch.setattr(Assembly, "train", train)
    return calls


def _fit_auto(kinds, epochs=4):
    from graybox.data import collect
    from graybox.sysid.pipeline import identify

    spec = with_residual(load_spec(spec_path("reacher")), "auto")
    train, test = collect(spec, 48, seed=0), collect(spec, 16, seed=1)
    config = FitConfig(epochs=epochs, patience=None, lr=1e-2, seed=0, polish_iterations=0)
    lines: list[str] = []
    result = identify(spec, train, test, kinds, config=config, progress=False, log=lines.append)
    return spec, result, lines


def test_the_runs_mwb_time_is_counted_once(monkeypatch):
    """MWB's fit time enters NMOE's once, however many candidates reuse it."""
    monkeypatch.setattr("graybox.sysid.variants.SCREEN", float("inf"))  # fit both
    _patched_train(monkeypatch, lambda k, n, r, rep: rep(r, seconds=1000.0) if k == "mwb" else r)
    _, result, _ = _fit_auto(["mwb", "nmoe"])
    nmoe = result.report.models["nmoe"]
    assert all(not c["screened"] for c in nmoe.residual["candidates"].values())
    assert 1000.0 < nmoe.fit_seconds < 1900.0


def test_a_diverged_candidate_loses_to_a_finite_one(monkeypatch):
    monkeypatch.setattr("graybox.sysid.variants.SCREEN", float("inf"))
    nan = float("nan")
    # NMOE's trainings: the actuator's race, the force's race, then their fits
    _patched_train(
        monkeypatch, lambda k, n, r, rep: rep(r, val_error=nan) if (k, n) == ("nmoe", 3) else r
    )
    _, result, lines = _fit_auto(["mwb", "nmoe"])
    entry = result.report.models["nmoe"].residual
    assert entry["structure"] == "force"  # the actuator candidate "diverged"
    assert entry["candidates"]["actuator"]["screened"] is False


@pytest.mark.parametrize("call", [2, 4])  # the force network's race, its fit
def test_ctrl_c_in_the_second_candidate_keeps_the_first(monkeypatch, tmp_path, call):
    """Ctrl-C during the force network's race or fit: the actuator one, whose race or fit
    finished, is the model, the run is marked interrupted, and its folder loads (structure
    written, recipe rebuilt)."""
    from graybox.sysid.load import load
    from graybox.sysid.outputs import write_outputs
    from graybox.vocabulary import StopReason

    monkeypatch.setattr("graybox.sysid.variants.SCREEN", float("inf"))
    stop = StopReason.INTERRUPTED
    _patched_train(
        monkeypatch,
        lambda k, n, r, rep: rep(r, stopped_reason=stop) if (k, n) == ("nmoe", call) else r,
    )
    spec, result, _ = _fit_auto(["mwb", "nmoe"])
    assert result.interrupted and result.report.interrupted == "nmoe"
    entry = result.report.models["nmoe"].residual
    assert entry["structure"] == "actuator"
    if call == 2:  # the force network's race never ended: it is no candidate
        assert set(entry["candidates"]) == {"actuator"}
    else:  # its race ended, its fit did not
        force = entry["candidates"]["force"]
        assert force["race"] is not None and force["fitted"] is None and not force["screened"]
    write_outputs(spec, result, tmp_path, plots=False)
    assert load(tmp_path, "nmoe").spec.networks.kinds["nmoe"]["residual"] == "actuator"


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
    # a model file outside its run folder is rebuilt from the original spec, hash-checked
    import shutil

    alone = out.parent / "alone.pt"
    shutil.copy(out / "models" / "nmoe.pt", alone)
    assert torch.allclose(load(alone).module(x, u).detach(), expected, rtol=0, atol=1e-12)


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
    reuses it, and NMOE's time counts that fit once (by the clock: the fit's own record, made
    1000 s here, is not added on top)."""
    import dataclasses

    from graybox.kinds.context import WarmStart

    fits = []
    real = WarmStart.fit

    def fit(ws, model, desc="fit"):
        fits.append(desc)
        return dataclasses.replace(real(ws, model, desc), seconds=1000.0)

    monkeypatch.setattr(WarmStart, "fit", fit)
    monkeypatch.setattr("graybox.sysid.variants.SCREEN", float("inf"))  # fit both
    _, result, _ = _fit_auto(["nmoe"], epochs=6)
    assert fits == ["fit mwb (nmoe's warm start)"]
    assert set(result.report.models["nmoe"].residual["candidates"]) == {"actuator", "force"}
    assert result.report.models["nmoe"].fit_seconds < 1000.0


def test_a_diverged_candidate_is_never_kept():
    import math

    from graybox.sysid.variants import _finite

    assert _finite(math.nan) == math.inf == _finite(None) == _finite(math.inf)
    assert _finite(2.0) == 2.0


def test_a_state_network_that_fell_back_points_to_auto():
    from graybox.sysid.report import _residual_line

    for network in ("off", "reverted"):
        assert "--residual auto" in _residual_line(
            "nmoe", {"structure": "state", "network": network}
        )
        assert "--residual auto" not in _residual_line(
            "nmoe", {"structure": "actuator", "network": network}
        )
    assert "--residual auto" not in _residual_line(
        "nmoe", {"structure": "state", "network": "kept"}
    )
