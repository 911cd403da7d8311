"""The fit loop on a small linear system: determinism, NaN stop, checkpoints, resume, Ctrl-C."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from graybox.errors import DataError
from graybox.fit import FitConfig, FitWarning, fit, load_checkpoint
from graybox.nn import Expert, MLPExpert, Normalizer, mbb

CONFIG = FitConfig(epochs=6, batch_size=32, lr=1e-2, patience=None, seed=7)


def linear_data(n=192, seed=0):
    """x_next = x + 0.1 (A x + B u) with a mode label by the sign of x_0."""
    g = torch.Generator().manual_seed(seed)
    x, u = torch.randn(n, 2, generator=g), torch.randn(n, 1, generator=g)
    a, b = torch.tensor([[0.0, 1.0], [-1.0, -0.2]]), torch.tensor([[0.0], [1.0]])
    x_next = x + 0.1 * (x @ a.T + u @ b.T)
    return x, u, x_next, (x[:, 0] > 0).long()


def model(data):
    return mbb(2, 2, 1, Normalizer.fit(*data[:3]), hidden=(8,), gate_hidden=4, seed=0)


def strip_time(history):
    return [dataclasses.replace(r, time=0.0) for r in history]


def test_same_seed_gives_identical_history():
    """Two fits from the same initialisation and seed have identical histories and weights."""
    data = linear_data()
    a, b = model(data), model(data)
    ra = fit(a, data, CONFIG, progress=False)
    rb = fit(b, data, CONFIG, progress=False)
    assert strip_time(ra.history) == strip_time(rb.history)
    assert all(torch.equal(p, q) for p, q in zip(a.parameters(), b.parameters(), strict=True))
    assert ra.stopped_reason == "max_epochs" and len(ra.history) == 6
    assert ra.best_val_loss < ra.initial_val_loss


def test_patience_stops_with_converged():
    """Without validation improvement for `patience` epochs the fit stops as "converged"."""
    data = linear_data()
    config = FitConfig(epochs=50, batch_size=64, lr=1e-9, patience=2, lr_schedule=None, seed=0)
    result = fit(model(data), data, config, progress=False)
    assert result.stopped_reason == "converged" and len(result.history) < 50


class Poisoned(Expert):
    """Wraps an expert; returns NaN from the `after`-th training-mode call on."""

    def __init__(self, inner, after):
        super().__init__()
        self.nx, self.nu, self.inner, self.after, self.calls = inner.nx, inner.nu, inner, after, 0

    def forward(self, x, u):
        y = self.inner(x, u)
        if self.training:
            self.calls += 1
            if self.calls >= self.after:
                return y * float("nan")
        return y


def test_nan_stops_and_restores_best_weights():
    """A non-finite loss stops the fit ("nan", FitWarning) with the best epoch's weights."""
    data = linear_data()
    poisoned = Poisoned(model(data), after=4 * 5 + 2)  # 5 batches/epoch: NaN in epoch 5
    saved = {}
    fit_cb = lambda epoch, record: saved.__setitem__(  # noqa: E731
        epoch, {k: v.clone() for k, v in poisoned.state_dict().items()}
    )
    with pytest.warns(FitWarning, match="non-finite"):
        result = fit(poisoned, data, CONFIG, progress=False, callback=fit_cb)
    assert result.stopped_reason == "nan" and len(result.history) == 4
    best = saved[result.best_epoch]
    assert all(torch.equal(v, best[k]) for k, v in poisoned.state_dict().items())


def test_a_non_finite_epoch_is_not_checkpointed(tmp_path):
    """With the checkpoint throttle skipping epochs, a fit stopped by a non-finite loss
    leaves last.pt at a completed epoch, not the failed one's partial updates."""
    data = linear_data()
    poisoned = Poisoned(model(data), after=4 * 5 + 2)  # NaN in epoch 5
    throttled = dataclasses.replace(CONFIG, checkpoint_seconds=1e9)  # only epoch 1 written
    with pytest.warns(FitWarning, match="non-finite"):
        result = fit(poisoned, data, throttled, progress=False, checkpoint_dir=tmp_path)
    assert result.stopped_reason == "nan"
    assert load_checkpoint(tmp_path / "last.pt")["epoch"] == 1


def test_resume_continues_an_interrupted_run_exactly(tmp_path):
    """Ctrl-C stops with "interrupted" and a checkpoint; resuming replays the uninterrupted run."""
    data = linear_data()
    reference = fit(model(data), data, CONFIG, progress=False)

    def interrupt(epoch, record):
        if epoch == 3:
            raise KeyboardInterrupt

    first = model(data)
    stopped = fit(first, data, CONFIG, progress=False, checkpoint_dir=tmp_path, callback=interrupt)
    assert stopped.stopped_reason == "interrupted" and len(stopped.history) == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["best.pt", "last.pt"]  # no temp left
    state = load_checkpoint(tmp_path / "last.pt")
    assert state["epoch"] == 3 and len(state["history"]) == 3
    best = load_checkpoint(tmp_path / "best.pt")
    assert all(torch.equal(v, best[k]) for k, v in first.state_dict().items())

    resumed = fit(model(data), data, CONFIG, progress=False, checkpoint_dir=tmp_path, resume=True)
    assert resumed.stopped_reason == "max_epochs"
    assert strip_time(resumed.history) == strip_time(reference.history)
    # the resumed fit's time includes the first call's (checkpointed) time
    assert resumed.seconds > state["seconds"] > 0


def test_non_finite_data_is_rejected():
    """Data holding NaN raises DataError naming the first bad row."""
    x, u, x_next, mode = linear_data(n=20)
    x[5, 1] = float("nan")
    with pytest.raises(DataError, match="row 5"):
        fit(model(linear_data(n=20)), (x, u, x_next, mode), CONFIG, progress=False)


def seeded_mlp(x, u, x_next, seed=0) -> MLPExpert:
    """An MLPExpert whose initial weights come from ``seed``, not from torch's global RNG,
    whose state depends on the tests that ran before."""
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        return MLPExpert(2, 1, (8,), normalizer=Normalizer.fit(x, u, x_next))


# 3: a global RNG state from which the unseeded MLP of this test never converged in 400
# epochs (1 of 100 states: the cause of its rare failure in a full `make test`)
@pytest.mark.parametrize("global_seed", [0, 3])
def test_resuming_a_converged_fit_trains_no_more(tmp_path, global_seed):
    """fit(resume=True) on a converged checkpoint returns at once with the same history,
    whatever state earlier tests left torch's global RNG in."""
    with torch.random.fork_rng():
        torch.manual_seed(global_seed)  # what earlier tests may leave: it must not matter
        gen = torch.Generator().manual_seed(0)
        x, u = torch.randn(64, 2, generator=gen), torch.randn(64, 1, generator=gen)
        x_next = x + 0.1 * u
        model = seeded_mlp(x, u, x_next)
        config = FitConfig(epochs=400, patience=3, seed=0, lr=1e-2)
        first = fit(model, (x, u, x_next), config, progress=False, checkpoint_dir=tmp_path)
        assert first.stopped_reason == "converged"
        again = fit(
            model, (x, u, x_next), config, progress=False, checkpoint_dir=tmp_path, resume=True
        )
    assert again.stopped_reason == "converged"
    assert strip_time(again.history) == strip_time(first.history)


class SlowClock:
    """A stand-in for the time module whose perf_counter advances 100 s per call."""

    def __init__(self):
        self.now = 0.0

    def perf_counter(self) -> float:
        self.now += 100.0
        return self.now


@pytest.mark.parametrize("patience", [None, 2])  # ends with max_epochs, or converged
def test_resuming_a_finished_fit_adds_no_time(tmp_path, monkeypatch, patience):
    """Resuming a finished fit reports the first call's seconds (those in last.pt), however
    long the resumed call takes."""
    from graybox.fit import loop

    data = linear_data()
    config = dataclasses.replace(CONFIG, patience=patience, lr=1e-9 if patience else CONFIG.lr)
    first = fit(model(data), data, config, progress=False, checkpoint_dir=tmp_path)
    assert first.seconds == load_checkpoint(tmp_path / "last.pt")["seconds"] > 0
    monkeypatch.setattr(loop, "time", SlowClock())
    again = fit(model(data), data, config, progress=False, checkpoint_dir=tmp_path, resume=True)
    assert again.stopped_reason == first.stopped_reason
    assert again.seconds == first.seconds
