"""MBRL learning options (issue 12): the multi-step loss, refits within an episode, initial data
from the task's start states, and their settings' validation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from graybox.cli import main
from graybox.control.episode import RandomInputs, random_episodes, run_episode
from graybox.control.online import OnlineConfig, check_run
from graybox.envs import SystemEnv
from graybox.errors import SpecError, UsageError
from graybox.fit import FitConfig
from graybox.fit.rollout import rollout_loss, window_starts
from graybox.fit.trainer import Trainer
from graybox.nn.expert import Expert
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]
REACHER = REPO / "models" / "reacher.toml"


class Linear(Expert):
    """x_next = A x + B u with trainable A, B (no normalizer: unit error scale)."""

    def __init__(self, a: torch.Tensor, b: torch.Tensor):
        super().__init__()
        self.a = torch.nn.Parameter(a.clone())
        self.b = torch.nn.Parameter(b.clone())

    def forward(self, x, u):
        return x @ self.a.T + u @ self.b.T


def trajectory(a, b, n, rng, breaks=()):
    """Transitions of x' = A x + B u in order, restarting at random states at ``breaks``."""
    xs, us, xn = [], [], []
    x = rng.standard_normal(a.shape[0])
    for i in range(n):
        if i in breaks:
            x = rng.standard_normal(a.shape[0])
        u = rng.standard_normal(b.shape[1])
        x1 = a @ x + b @ u
        xs.append(x), us.append(u), xn.append(x1)
        x = x1
    return (torch.tensor(np.array(v)) for v in (xs, us, xn))


def roll(*args) -> float:
    with torch.no_grad():
        return float(rollout_loss(*args))


def test_window_starts_follow_consecutive_transitions_only():
    rng = np.random.default_rng(0)
    a, b = 0.9 * np.eye(2), np.ones((2, 1))
    x, u, xn = trajectory(a, b, 10, rng, breaks=(4,))
    assert window_starts(x, xn, 3).tolist() == [0, 1, 4, 5, 6, 7]
    allowed = torch.ones(10, dtype=torch.bool)
    allowed[6] = False
    assert window_starts(x, xn, 3, allowed).tolist() == [0, 1, 7]
    assert window_starts(x, xn, 1).numel() == 0
    shuffled = torch.randperm(10, generator=torch.Generator().manual_seed(0))
    assert window_starts(x[shuffled], xn[shuffled], 5).numel() <= 1


def test_rollout_loss_is_zero_for_the_true_model_and_matches_a_hand_rollout():
    rng = np.random.default_rng(1)
    a, b = np.array([[1.0, 0.1], [-0.2, 0.95]]), np.array([[0.0], [0.1]])
    x, u, xn = trajectory(a, b, 12, rng)
    starts = window_starts(x, xn, 4)
    true = Linear(torch.tensor(a), torch.tensor(b))
    assert roll(true, x, u, xn, starts, 4) < 1e-24
    wrong = Linear(torch.tensor(a) * 1.05, torch.tensor(b))
    by_hand = 0.0
    for i in starts.tolist():
        s = x[i]
        for k in range(4):
            s = wrong(s[None], u[i + k][None])[0].detach()
            if k:
                by_hand += float(((s - xn[i + k]) / (k + 1)).pow(2).sum()) / len(starts)
    got = roll(wrong, x, u, xn, starts, 4)
    assert got == pytest.approx(by_hand / 3, rel=1e-12)


def test_trainer_rollout_windows_stay_in_the_training_split_and_the_loss_trains():
    rng = np.random.default_rng(2)
    a, b = np.array([[1.0, 0.1], [-0.2, 0.95]]), np.array([[0.0], [0.1]])
    x, u, xn = trajectory(a, b, 200, rng, breaks=(50, 120))
    model = Linear(torch.eye(2, dtype=torch.float64), torch.zeros(2, 1, dtype=torch.float64))
    config = FitConfig(epochs=5, rollout_horizon=5, lr=1e-2, lr_schedule=None, seed=0)
    trainer = Trainer(model, (x, u, xn), config)
    train = set(trainer.train_idx.tolist())
    assert len(trainer.windows) > 0
    for i in trainer.windows.tolist():
        assert all(i + k in train for k in range(5))
    state = trainer.start()
    before = roll(model, x, u, xn, trainer.windows, 5)
    for _ in range(5):
        trainer.epoch(state)
    assert roll(model, x, u, xn, trainer.windows, 5) < 0.5 * before
    one_step = Trainer(model, (x, u, xn), FitConfig(epochs=1, seed=0))
    assert len(one_step.windows) == 0


@pytest.mark.parametrize("kwargs", [{"rollout_horizon": 0}, {"rollout_weight": -1.0}])
def test_fit_config_refuses_bad_rollout_settings(kwargs):
    with pytest.raises(ValueError, match="rollout"):
        FitConfig(**kwargs)


class CountingController:
    """A policy that records set_dynamics calls and the buffer sizes it was refit on."""

    def __init__(self, nu):
        self.nu, self.set = nu, []

    def reset(self):
        pass

    def act(self, x):
        return np.zeros(self.nu)

    def set_dynamics(self, dynamics):
        self.set.append(dynamics)


def test_run_episode_refits_within_the_episode_every_n_steps():
    spec = load_spec(REACHER)
    env = SystemEnv(spec, max_episode_steps=10)
    controller, seen = CountingController(2), []

    def refit(partial):
        seen.append(len(partial))
        return f"model after {len(partial)}"

    result = run_episode(env, controller, seed=0, refit=refit, refit_every=4)
    assert result["steps"] == 10
    assert seen == [4, 8]
    assert controller.set == ["model after 4", "model after 8"]
    run_episode(env, controller, seed=0, refit=refit, refit_every=0)
    assert seen == [4, 8]


def test_random_episodes_start_where_the_task_starts_within_the_input_scale():
    spec = load_spec(REPO / "models" / "hopper.toml")
    data = random_episodes(spec, 40, seed=3, episode_steps=15)
    assert len(data) == 40 and data.meta["sampler"] == "env_random"
    limit = spec.mppi.input_scale * np.array([a.limit for a in spec.actuators])
    assert np.all(np.abs(data.u) <= limit + 1e-12)
    env = SystemEnv(spec, max_episode_steps=15)
    starts = [0] + [i + 1 for i in range(39) if not np.array_equal(data.x_next[i], data.x[i + 1])]
    assert len(starts) >= 3  # episodes of at most 15 steps
    for i in starts:
        assert np.abs(data.x[i] - env.reset(seed=0)[0]).max() < 0.05  # start state +- noise
    policy = RandomInputs(np.array([1.0, 2.0]), seed=0)
    assert np.all(np.abs(policy.act(None)) <= [1.0, 2.0])


def test_bad_learning_options_are_refused_with_the_field_named(tmp_path):
    spec = load_spec(REACHER)
    with pytest.raises(UsageError, match="initial_sampler"):
        check_run(spec, "bb", OnlineConfig(initial_sampler="grid"))
    with pytest.raises(UsageError, match="refit_every"):
        check_run(spec, "bb", OnlineConfig(refit_every=-1))
    text = REACHER.read_text().replace("refit_steps = 500", "refit_steps = 500\nrefit_every = -2")
    (tmp_path / "models").mkdir()
    (tmp_path / "urdf").symlink_to(REPO / "urdf")
    bad = tmp_path / "models" / "reacher.toml"
    bad.write_text(text)
    with pytest.raises(SpecError, match="study.refit_every"):
        load_spec(bad)
    bad.write_text(REACHER.read_text().replace("refit_steps = 500", 'initial_sampler = "grid"'))
    with pytest.raises(SpecError, match="initial_sampler"):
        load_spec(bad)
    out = str(tmp_path / "run")
    assert main(["mbrl", str(REACHER), "--model", "bb", "--out", out, "--refit-every", "-1"]) == 2


def test_mbrl_with_every_learning_option_runs_and_records_them(tmp_path):
    out = tmp_path / "run"
    args = ["mbrl", str(REACHER), "--model", "nmoe", "--out", str(out), "--episodes", "1"]
    args += ["--episode-steps", "8", "--horizon", "4", "--samples", "8", "--initial", "24"]
    args += ["--fit-steps", "4", "--refit-steps", "2", "--no-progress"]
    args += ["--initial-sampler", "env", "--refit-every", "3", "--rollout-horizon", "3"]
    assert main(args) == 0
    settings = torch.load(out / "checkpoint.pt", weights_only=False)["settings"]
    assert settings["initial_sampler"] == "env"
    assert settings["refit_every"] == 3 and settings["rollout_horizon"] == 3
    assert main(args[:-6] + ["--refit-every", "2"]) == 2  # other settings: refused


def test_a_kind_that_cannot_model_the_system_is_refused_and_skipped(tmp_path):
    hopper = load_spec(REPO / "models" / "hopper.toml")
    with pytest.raises(UsageError, match="ls cannot model hopper"):
        check_run(hopper, "ls", OnlineConfig())
    from graybox.bench.summary import applicable

    specs = {"hopper": hopper, "reacher": load_spec(REACHER)}
    lines = []
    mine = applicable(["ls", "truth"], specs, lines.append, always=("truth",))
    assert mine == {"hopper": ["truth"], "reacher": ["ls", "truth"]}
    assert lines == ["hopper: ls cannot model it: skipped"]


def test_onpolicy_dataset_holds_consecutive_mppi_transitions_on_the_truth():
    from graybox.control.onpolicy import onpolicy_dataset

    spec = load_spec(REACHER)
    data = onpolicy_dataset(spec, 2, seed=0, episode_steps=5, horizon=3, samples=4)
    assert len(data) == 10 and data.meta["sampler"] == "onpolicy"
    assert data.meta["mode_contacts"] == [list(m.contacts) for m in spec.modes]
    assert len(window_starts(torch.tensor(data.x), torch.tensor(data.x_next), 5)) == 2


def test_the_mbrl_study_leaves_out_systems_marked_mbrl_false():
    """bench mbrl's default systems have a reward and [study] mbrl = true: solo12's standing
    task ([study] mbrl = false) is left out, the four paper systems are in."""
    from graybox.bench.mbrl import mbrl_systems

    systems = mbrl_systems()
    assert "solo12" not in systems and load_spec(REPO / "models" / "solo12.toml").reward.terms
    assert {"reacher", "cart_elastic_wall", "hopper", "half_cheetah"} <= set(systems)
