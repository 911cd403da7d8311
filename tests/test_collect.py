"""Data collection: mode coverage, determinism, physical start states, NPZ files, CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import graybox.data.dataset as dataset_module
from graybox.cli import main
from graybox.data import Dataset, StateSampler, collect, load_npz, save_npz
from graybox.errors import DataError, UsageError
from graybox.sim import Simulator
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]


def spec_of(name: str):
    """Load models/<name>.toml."""
    return load_spec(REPO / "models" / f"{name}.toml")


@pytest.mark.parametrize("name", ["hopper", "half_cheetah"])
def test_every_mode_holds_two_percent(name):
    """At 2^12 uniform samples each of the four contact modes holds at least 2 %."""
    data = collect(spec_of(name), 4096, seed=0)
    counts = np.bincount(data.mode + 1, minlength=5)[1:]
    assert counts.min() >= 0.02 * 4096, dict(zip(data.meta["mode_names"], counts, strict=True))


def test_cart_has_both_modes():
    """Uniform cart samples include wall and free transitions."""
    data = collect(spec_of("cart_elastic_wall"), 512, seed=0)
    assert 0.05 < np.mean(data.mode == 0) < 0.95 and np.all(data.mode >= 0)


@pytest.mark.parametrize("sampler", ["uniform", "rollout"])
def test_collection_is_deterministic(sampler):
    """The same seed gives identical datasets; another seed gives different ones."""
    spec = spec_of("hopper")
    a = collect(spec, 64, seed=3, sampler=sampler)
    b = collect(spec, 64, seed=3, sampler=sampler)
    c = collect(spec, 64, seed=4, sampler=sampler)
    for key in ("x", "u", "x_next", "mode"):
        np.testing.assert_array_equal(getattr(a, key), getattr(b, key))
    assert not np.array_equal(a.x, c.x)


@pytest.mark.parametrize("name", ["hopper", "half_cheetah"])
def test_start_states_do_not_penetrate_deeply(name, rng):
    """Sampled legged start states put no contact point deeper than sampling.penetration."""
    spec = spec_of(name)
    sim = Simulator(spec)
    sampler = StateSampler(sim)
    deepest = np.inf
    for _ in range(300):
        sim.set_state(sampler.sample_state(rng))
        deepest = min(deepest, (sim.frame_positions()[:, 2] - 0.005).min())
    assert deepest >= -spec.sampling.penetration[1] - 1e-9


def test_inputs_within_limits():
    """Sampled inputs stay within the actuator limits."""
    spec = spec_of("half_cheetah")
    data = collect(spec, 256, seed=1)
    limits = np.array([a.limit for a in spec.actuators])
    assert np.all(np.abs(data.u) <= limits)


def test_rollout_states_chain():
    """Rollout samples chain: x[i+1] == x_next[i] except at restarts, and all are finite."""
    data = collect(spec_of("cart_elastic_wall"), 300, seed=0, sampler="rollout")
    assert np.all(np.isfinite(data.x_next))
    chained = np.all(data.x[1:] == data.x_next[:-1], axis=1)
    assert chained.mean() > 0.9


def test_bad_arguments_raise_usage_error():
    """n < 1 and unknown samplers raise UsageError."""
    spec = spec_of("reacher")
    with pytest.raises(UsageError):
        collect(spec, 0, seed=0)
    with pytest.raises(UsageError, match="sobol"):
        collect(spec, 5, seed=0, sampler="sobol")


def test_npz_round_trip(tmp_path):
    """save_npz then load_npz returns the same arrays and meta."""
    data = collect(spec_of("reacher"), 32, seed=0)
    save_npz(tmp_path / "r.npz", data)
    back = load_npz(tmp_path / "r.npz")
    for key in ("x", "u", "x_next", "mode"):
        np.testing.assert_array_equal(getattr(back, key), getattr(data, key))
    assert back.meta == data.meta and back.meta["spec_hash"] == spec_of("reacher").hash
    assert back.meta["state_names"][0] == "q:joint0" and back.meta["dt"] == 0.01


def test_load_user_npz_without_mode(tmp_path):
    """A user's NPZ with only x, u, x_next loads with mode None and empty meta."""
    np.savez(tmp_path / "u.npz", x=np.zeros((3, 4)), u=np.zeros((3, 2)), x_next=np.ones((3, 4)))
    data = load_npz(tmp_path / "u.npz")
    assert data.mode is None and data.meta == {} and len(data) == 3


def test_load_npz_rejects_bad_files(tmp_path):
    """Missing arrays or mismatched shapes are DataErrors."""
    np.savez(tmp_path / "a.npz", x=np.zeros((3, 4)), u=np.zeros((3, 2)))
    with pytest.raises(DataError, match="x_next"):
        load_npz(tmp_path / "a.npz")
    np.savez(tmp_path / "b.npz", x=np.zeros((3, 4)), u=np.zeros((2, 2)), x_next=np.zeros((3, 4)))
    with pytest.raises(DataError):
        load_npz(tmp_path / "b.npz")


def test_interrupted_save_leaves_no_file(tmp_path, monkeypatch):
    """An exception while writing leaves neither the target nor a temporary file."""

    def boom(*args, **kwargs):
        raise KeyboardInterrupt

    data = Dataset(np.zeros((2, 2)), np.zeros((2, 1)), np.zeros((2, 2)))
    monkeypatch.setattr(dataset_module.np, "savez", boom)
    with pytest.raises(KeyboardInterrupt):
        save_npz(tmp_path / "d.npz", data)
    assert list(tmp_path.iterdir()) == []


def test_dataset_copies_inputs():
    """Dataset copies its arrays, so later edits of the caller's arrays do not leak in."""
    x = np.zeros((2, 2))
    data = Dataset(x, np.zeros((2, 1)), np.zeros((2, 2)))
    x[0, 0] = 1.0
    assert data.x[0, 0] == 0.0


def test_cli_collect_writes_file(tmp_path, capsys):
    """graybox collect writes an NPZ whose meta names system, sampler and seed."""
    out = tmp_path / "h.npz"
    rc = main(
        [
            "collect",
            str(REPO / "models/hopper.toml"),
            "--n",
            "16",
            "--seed",
            "2",
            "--out",
            str(out),
            "--sampler",
            "rollout",
        ]
    )
    assert rc == 0
    meta = load_npz(out).meta
    assert (meta["system"], meta["sampler"], meta["seed"]) == ("hopper", "rollout", 2)
    assert json.dumps(meta)


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--n", "0"], "--n"),
        (["--n", "-3"], "--n"),
        (["--n", "4", "--sampler", "sobol"], "sobol"),
        (["--n", "4", "--out-missing"], "not a writable folder"),
        (["--n", "4", "--out-file-parent"], "not a writable folder"),
    ],
)
def test_cli_bad_input_is_one_line_exit_2(args, needle, tmp_path, capsys):
    """Bad --n, unknown sampler, unwritable --out: one-line error and exit code 2."""
    out = str(tmp_path / "x.npz")
    if "--out-missing" in args:
        args, out = args[:-1], str(tmp_path / "missing" / "x.npz")
    if "--out-file-parent" in args:
        (tmp_path / "file").write_text("")
        args, out = args[:-1], str(tmp_path / "file" / "x.npz")
    rc = main(["collect", str(REPO / "models/reacher.toml"), *args, "--out", out])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and needle in err and len(err.splitlines()) == 1
    assert not Path(out).exists()


def test_cli_missing_contact_frame(tmp_path, capsys):
    """A spec whose URDF lacks a contact frame fails with exit 2, listing the frames."""
    urdf = (REPO / "urdf" / "hopper.urdf").read_text().replace('"heel"', '"heel_renamed"')
    (tmp_path / "hopper.urdf").write_text(urdf)
    text = (REPO / "models" / "hopper.toml").read_text()
    (tmp_path / "hopper.toml").write_text(text.replace("../urdf/hopper.urdf", "hopper.urdf"))
    rc = main(
        ["collect", str(tmp_path / "hopper.toml"), "--n", "4", "--out", str(tmp_path / "x.npz")]
    )
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "'heel'" in err and "heel_renamed" in err and "toe" in err
