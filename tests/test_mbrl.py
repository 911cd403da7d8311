"""Online model-based RL: MPPI on graybox models, the `graybox mbrl` loop, its files and resume."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch

import graybox.control.online as online
from graybox.cli import main
from graybox.control import TruthDynamics, make_controller
from graybox.control.online import COLUMNS, OnlineConfig, one_step_rmse, run_episode
from graybox.control.run_folder import run_online
from graybox.envs import SystemEnv
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]
REACHER = str(REPO / "models" / "reacher.toml")
TINY = [
    "--episodes",
    "2",
    "--episode-steps",
    "8",
    "--horizon",
    "4",
    "--samples",
    "8",
    "--initial",
    "32",
    "--fit-steps",
    "8",
    "--refit-steps",
    "4",
    "--no-progress",
]


def read_rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


class NaNController:
    """A controller whose MPPI step always returns NaN."""

    def reset(self) -> None:
        pass

    def act(self, x):
        return np.full(2, np.nan)


def test_mbrl_cli_writes_episodes_and_resumes(tmp_path):
    """A tiny run writes one CSV row per episode; a rerun with more episodes adds only the new."""
    out = tmp_path / "run"
    assert main(["mbrl", REACHER, "--model", "bb", "--out", str(out), *TINY]) == 0
    rows = read_rows(out / "episodes.csv")
    assert tuple(rows[0]) == COLUMNS
    assert [(r["system"], r["model"], r["seed"], r["episode"]) for r in rows] == [
        ("reacher", "bb", "0", "0"),
        ("reacher", "bb", "0", "1"),
    ]
    assert all(r["steps"] == "8" and r["failed"] == "0" for r in rows)
    for name in ("buffer.npz", "checkpoint.pt", "learning_curve.png"):
        assert (out / name).is_file()
    more = [a if a != "2" else "3" for a in TINY]
    assert main(["mbrl", REACHER, "--model", "bb", "--out", str(out), *more]) == 0
    again = read_rows(out / "episodes.csv")
    assert again[:2] == rows and [r["episode"] for r in again] == ["0", "1", "2"]
    assert int(again[2]["n_buffer"]) == 32 + 3 * 8


def test_nmoe_run_refits_a_white_box_model(tmp_path):
    """A tiny NMOE run (first fit via MWB, warm-started refits) finishes with finite errors."""
    spec = load_spec(REACHER)
    config = OnlineConfig(
        episodes=1,
        initial_samples=32,
        episode_steps=5,
        horizon=3,
        samples=4,
        fit_steps=4,
        refit_steps=2,
    )
    rows = run_online(spec, "nmoe", tmp_path, config, progress=False)
    assert len(rows) == 1 and np.isfinite(rows[0]["model_rmse"])


def test_nonfinite_mppi_input_fails_the_episode():
    """A non-finite MPPI input ends the episode as failed, before stepping the environment."""
    env = SystemEnv("reacher", max_episode_steps=5)
    result = run_episode(env, NaNController(), seed=0)
    assert result["failed"] and result["steps"] == 0 and len(result["data"]) == 0


def test_run_goes_on_after_a_failed_episode(tmp_path, monkeypatch):
    """Failed episodes are recorded as failed and the loop runs the next episode."""
    monkeypatch.setattr(online, "make_controller", lambda *a, **k: NaNController())
    spec = load_spec(REACHER)
    config = OnlineConfig(
        episodes=2, initial_samples=16, episode_steps=5, fit_steps=2, refit_steps=1
    )
    rows = run_online(spec, "bb", tmp_path, config, progress=False)
    assert [r["failed"] for r in rows] == [1, 1]
    assert np.isnan(rows[0]["model_rmse"])


def test_truth_model_predicts_its_own_episode_exactly():
    """MPPI on the MuJoCo truth gives finite inputs and a one-step error of 0 on its episode."""
    spec = load_spec(REACHER)
    env = SystemEnv(spec, max_episode_steps=4)
    truth = TruthDynamics(spec)
    controller = make_controller(spec, truth, reward=env.reward_fn, seed=0, horizon=3, samples=4)
    result = run_episode(env, controller, seed=0)
    assert not result["failed"] and result["steps"] == 4
    assert one_step_rmse(truth, result["data"]) == 0.0


def test_truth_dynamics_steps_unmodelled_effects_as_the_simulator():
    """The truth MPPI plans with is the simulator's step, unmodelled drive effects included
    (mujoco.rollout alone would leave them out): rows equal Simulator.step exactly."""
    from graybox.data import collect
    from graybox.sim import Simulator

    spec = load_spec(REPO / "models" / "hopper_actuators.toml")
    data = collect(spec, 6, seed=1)
    truth, sim = TruthDynamics(spec), Simulator(spec)
    assert not sim.steps_as_mujoco
    got = truth(torch.as_tensor(data.x), torch.as_tensor(data.u)).numpy()
    for x, u, row in zip(data.x, data.u, got, strict=True):
        sim.set_state(x)
        np.testing.assert_array_equal(row, sim.step(u))
    assert Simulator(load_spec(REPO / "models" / "hopper.toml")).steps_as_mujoco


def test_controller_is_reproducible_and_leaves_torch_rng_alone():
    """Two controllers with one seed give the same input; the global torch RNG is untouched."""
    spec = load_spec(REACHER)
    env = SystemEnv(spec)
    x = env.nominal_state()
    model = lambda x, u: x  # noqa: E731  (a model where nothing moves)
    state = torch.random.get_rng_state()
    u = [make_controller(spec, model, seed=3, horizon=4, samples=8).act(x) for _ in range(2)]
    np.testing.assert_array_equal(u[0], u[1])
    assert torch.equal(torch.random.get_rng_state(), state)
    assert np.all(np.abs(u[0]) <= env.u_limit)


def test_input_scale_bounds_the_planned_inputs():
    """With [mppi] input_scale s, MPPI's inputs stay within s times the actuator limits."""
    import dataclasses

    spec = load_spec("models/hopper.toml")
    assert spec.mppi.input_scale == 0.2
    env = SystemEnv(spec)
    for scale in (0.2, 1.0):
        s = dataclasses.replace(spec, mppi=dataclasses.replace(spec.mppi, input_scale=scale))
        controller = make_controller(s, lambda x, u: x, seed=0, horizon=3, samples=16)
        u = np.array([controller.act(env.nominal_state()) for _ in range(5)])
        np.testing.assert_allclose(controller.u_limit, scale * env.u_limit)
        assert np.all(np.abs(u) <= scale * env.u_limit * (1 + 1e-12))
        assert np.abs(u).max() > 0


def test_dynamics_see_physical_inputs_within_the_scaled_limits():
    """MPPI hands the dynamics u = input_scale * limit * a, a in [-1, 1]: physical units, the
    scaled bound reached by the clamped samples."""
    spec = load_spec("models/hopper.toml")
    env = SystemEnv(spec)
    seen = []

    def model(x, u):
        seen.append(u.abs().amax(0))
        return x

    make_controller(spec, model, seed=0, horizon=3, samples=64).act(env.nominal_state())
    peak = torch.stack(seen).amax(0).numpy()
    bound = spec.mppi.input_scale * env.u_limit
    # the noise (std 0.32 of the bound) reaches past half of it: physical u, not normalized a
    assert np.all(peak <= bound * (1 + 1e-12)) and np.all(peak > 0.5 * bound)


def test_fall_cost_is_added_below_the_height_and_beyond_the_pitch():
    """The running cost adds FALL_COST for a planned state the environment ends as fallen."""
    from graybox.control.mppi import FALL_COST, running_cost
    from graybox.envs.system_env import fall_limits

    env = SystemEnv("hopper")
    fall = fall_limits(env.system, env.sim.state_names)
    assert fall == ((1, 0.5), (2, 0.4), None)  # rootz >= 0.5 m, |rooty| <= 0.4 rad
    cost = running_cost(env.reward_fn, None, fall)
    x = torch.tensor(np.stack([env.nominal_state()] * 3))
    x[1, 1] = 0.4  # below the height
    x[2, 2] = -0.5  # pitched over
    c = cost(x, torch.zeros(3, 3, dtype=torch.float64))
    base = -env.reward_fn.torch(x)
    np.testing.assert_allclose((c - base).numpy(), [0.0, FALL_COST, FALL_COST])


@pytest.mark.parametrize("args", [["--model", "foo"], ["--model", "bb", "--episodes", "0"]])
def test_bad_arguments_exit_2(tmp_path, capsys, args):
    """An unknown --model or a count below 1 is a one-line error with exit code 2."""
    assert main(["mbrl", REACHER, "--out", str(tmp_path / "run"), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("graybox mbrl: error:") and "\n" not in err


def test_spec_without_mppi_exits_2(tmp_path, capsys):
    """A spec without an [mppi] table is a one-line error with exit code 2."""
    text = Path(REACHER).read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    head, tail = text.split("[mppi]")
    spec = tmp_path / "no_mppi.toml"
    spec.write_text(head + tail[tail.index("[reward]") :])
    assert main(["mbrl", str(spec), "--model", "bb", "--out", str(tmp_path / "run"), *TINY]) == 2
    assert "mppi" in capsys.readouterr().err


def test_running_cost_penalizes_speeds_beyond_the_bound_and_nonfinite_states():
    from graybox.control.mppi import NONFINITE_COST, SPEED_PENALTY, running_cost, speed_limits
    from graybox.sim import Simulator

    spec = load_spec("models/reacher.toml")
    env = SystemEnv(spec)
    v_max = speed_limits(spec, Simulator(spec, effects=False).state_names)
    np.testing.assert_allclose(v_max, [10.0, 10.0])  # 2 x the sampling range of +-5 rad/s
    cost = running_cost(env.reward_fn, v_max)
    x = torch.tensor(
        [[0.3, 0.2, 1.0, -9.9], [0.3, 0.2, 20.0, 0.0], [0.3, 0.2, np.nan, 0.0]], dtype=torch.float64
    )
    c = cost(x, torch.zeros(3, 2, dtype=torch.float64))
    reward = env.reward_fn.torch(x[:2])
    assert c[0] == pytest.approx(-float(reward[0]))  # inside the bound: the reward alone
    assert c[1] == pytest.approx(-float(reward[1]) + SPEED_PENALTY * 1.0)  # 2x the bound
    assert c[2] == NONFINITE_COST
    fast = x[1:2].clone()
    fast[0, 2] = 1e6  # a finite but absurd speed still costs less than a blow-up
    assert cost(fast, torch.zeros(1, 2, dtype=torch.float64))[0] < NONFINITE_COST


def test_batched_truth_matches_the_simulator_row_by_row():
    """The mujoco.rollout path equals Simulator.step per row (Hopper, contacts in the batch)."""
    from graybox.data import collect

    spec = load_spec("models/hopper.toml")
    data = collect(spec, 64, seed=3)
    truth = TruthDynamics(spec)
    x, u = torch.tensor(data.x), torch.tensor(data.u)
    x[5, 0] = np.nan  # a non-finite row gives NaN and leaves the others alone
    batched = truth(x, u)
    assert torch.isnan(batched[5]).all()
    keep = torch.arange(64) != 5
    np.testing.assert_array_equal(batched[keep].numpy(), data.x_next[keep.numpy()])


def test_resuming_with_other_settings_is_refused(tmp_path, capsys):
    """A run folder is never resumed under other settings: exit 2 naming what differs."""
    out = tmp_path / "run"
    assert main(["mbrl", REACHER, "--model", "bb", "--out", str(out), *TINY]) == 0
    capsys.readouterr()
    other = [a if a != "--horizon" else "--samples" for a in TINY]  # T back to the spec's
    assert main(["mbrl", REACHER, "--model", "bb", "--out", str(out), *other]) == 2
    err = capsys.readouterr().err
    assert "holds another run" in err and "horizon" in err and err.count("\n") == 1
