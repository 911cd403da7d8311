"""The top-level Python API: lazy names, model kinds from a spec, fit/evaluate/load."""

from __future__ import annotations

import graybox


def test_lazy_names_resolve():
    """Every advertised top-level name resolves to what it names: a lazy name to the callable
    of that name in its module (``graybox.fit``: the package, callable as its ``fit``), a
    label to the registered kind with that label; ``__all__`` lists every kind's label."""
    from importlib import import_module
    from importlib.metadata import version

    from graybox import errors, kinds

    labels = {kinds.get(n).label.upper(): n for n in kinds.names()}
    assert set(labels) <= set(graybox.__all__)
    assert graybox.__version__ == version("graybox") and graybox.GrayboxError is errors.GrayboxError
    for name in set(graybox.__all__) - {"__version__", "GrayboxError"}:
        value = getattr(graybox, name)
        if name in labels:
            assert value.kind == labels[name], name
            continue
        module = import_module(graybox._LAZY[name])
        assert value is getattr(module, name) or value is module, name  # graybox.fit: both
        assert callable(value) and value.__name__.split(".")[-1] == name, name


def test_model_kinds_from_spec_fit_and_evaluate():
    """NMOE.from_spec builds a model that graybox.fit trains and graybox.evaluate scores."""
    spec = graybox.load_spec("models/cart_elastic_wall.toml")
    train = graybox.collect(spec, 64, seed=0)
    test = graybox.collect(spec, 64, seed=1)
    model = graybox.NMOE.from_spec(spec, train, seed=0)
    assert model.nx == 2 and model.nu == 1
    import torch

    tensors = [torch.tensor(a) for a in (train.x, train.u, train.x_next, train.mode)]
    before = graybox.evaluate(model, *[torch.tensor(a) for a in (test.x, test.u, test.x_next)])
    result = graybox.fit(model, tensors, graybox.FitConfig(epochs=5, seed=0), progress=False)
    after = graybox.evaluate(model, *[torch.tensor(a) for a in (test.x, test.u, test.x_next)])
    assert len(result.history) == 5
    assert after.rmse < before.rmse
    assert graybox.BB.from_spec(spec, train).nx == 2
    assert graybox.kind("mwb").from_spec("cart_elastic_wall", train).nx == 2  # by name


def test_every_registered_kind_is_an_attribute():
    """graybox.<LABEL> exists for every registered kind; an unknown label is an AttributeError."""
    import pytest

    from graybox import kinds

    for name in kinds.names():
        assert getattr(graybox, kinds.get(name).label.upper()).kind == name
    with pytest.raises(AttributeError):
        graybox.GP  # noqa: B018
