"""Trajectory logs: read, resampled, differentiated and delayed into transitions, checked
against MuJoCo (graybox's simulator), Pinocchio and closed forms; bad logs give one line."""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest

from graybox.cli import main
from graybox.data import collect, save_npz
from graybox.data import log_prepare as P
from graybox.data.derivatives import (
    VelocityEstimator,
    accelerations,
    choose_window,
    derivative,
    velocities,
)
from graybox.data.log import LogColumns, Trajectory, read_log, write_log
from graybox.data.log_load import LogOptions, load_transitions
from graybox.data.log_simulate import corrupt, fine_spec, simulate_log
from graybox.errors import DataError
from graybox.sim import Simulator
from graybox.spec import resolve_spec

REACHER = resolve_spec("reacher")
SIM = Simulator(REACHER)
NAMES, INPUTS = SIM.state_names, SIM.input_names
COLUMNS = LogColumns.of(NAMES, INPUTS)
DT = REACHER.simulation.dt


def load(path, **options):
    """Return load_transitions of the reacher's log ``path``."""
    return load_transitions(path, NAMES, INPUTS, LogOptions(**options))


def step_error(data) -> float:
    """Largest |simulator(x, u) - x_next| over the transitions."""
    worst = 0.0
    for x, u, x_next in zip(data.x, data.u, data.x_next):
        SIM.set_state(x)
        worst = max(worst, float(np.abs(SIM.step(u) - x_next).max()))
    return worst


@pytest.mark.parametrize("suffix", [".csv", ".npz"])
def test_clean_log_reproduces_the_simulator(tmp_path, suffix):
    """A clean log with velocities, as CSV or NPZ, gives exactly the simulator's transitions."""
    path = tmp_path / f"clean{suffix}"
    write_log(path, simulate_log(REACHER, 3, 30, seed=0), COLUMNS)
    data = load(path, dt=DT)
    assert len(data) == 3 * 30 and data.meta["input_delay_steps"] == 0
    assert data.meta["state_names"] == list(NAMES) and data.meta["dt"] == DT
    assert step_error(data) < 1e-12


def test_delayed_log_reproduces_the_simulator_with_its_delay(tmp_path):
    """With delay 2, (x_k, u_{k-2}) -> x_{k+1} are the simulator's transitions."""
    path = tmp_path / "d2.csv"
    write_log(path, simulate_log(REACHER, 2, 30, seed=1, delay=2), COLUMNS)
    assert step_error(load(path, input_delay=2)) < 1e-12
    assert step_error(load(path, input_delay=0)) > 1e-3


def test_jittered_timestamps_are_resampled_onto_the_grid():
    """Rows off the grid by whole MuJoCo steps (up to 4 ms of 10): the held inputs are the
    commands exactly, and cubic positions are 10 times closer to the on-grid truth than the
    rows are, and closer than linear interpolation."""
    fine = {"oversample": 5, "seed": 2}
    truth = simulate_log(REACHER, 5, 100, **fine)
    jittered = simulate_log(REACHER, 5, 100, jitter=0.003, **fine)  # same draws, other times
    raw = np.concatenate([(j.q - t.q).ravel() for j, t in zip(jittered, truth)])
    rms = {"rows": float(np.sqrt(np.mean(raw**2)))}
    for method in P.PositionInterpolation:
        errors = []
        for j, t in zip(jittered, truth):
            on_grid = P.resample(j, DT, positions=method)
            n = min(len(on_grid), len(t))
            np.testing.assert_array_equal(on_grid.u[:n], t.u[:n])
            errors.append((on_grid.q[:n] - t.q[:n]).ravel())
        rms[method] = float(np.sqrt(np.mean(np.concatenate(errors) ** 2)))
    assert rms["cubic"] < 0.1 * rms["rows"] and rms["cubic"] < rms["linear"]


def test_gaps_split_episodes():
    """A dropout longer than MAX_GAP_PERIODS periods splits an episode; no transition
    crosses it."""
    tr = simulate_log(REACHER, 1, 40, seed=3)[0]
    keep = np.r_[0:20, 30:41]
    pieces = P.split_gaps(tr.part(keep), DT)
    assert [len(p) for p in pieces] == [20, 11]
    x, _, x_next = P.transitions(pieces, 0)
    assert len(x) == 19 + 10 and step_error_arrays(x, tr.u[keep][np.r_[0:19, 20:30]], x_next)


def step_error_arrays(x, u, x_next) -> bool:
    """Whether every (x, u) steps to x_next in the simulator (1e-12)."""
    for a, b, c in zip(x, u, x_next):
        SIM.set_state(a)
        if np.abs(SIM.step(b) - c).max() > 1e-12:
            return False
    return True


def test_savgol_velocities_of_a_quantized_log():
    """16-bit encoders plus noise: Savitzky–Golay velocities with the cross-validated window
    are within 10 % (RMS) of the velocities' spread at dt 0.01 s, and beat central
    differences at 500 Hz with 1e-3 rad noise."""
    for spec, noise, versus_central in (
        (REACHER, 2e-4, False),
        (fine_spec(REACHER, 5), 1e-3, True),
    ):
        dt = spec.simulation.dt
        truth = simulate_log(spec, 4, 300, seed=4)
        noisy = corrupt(truth, seed=5, noise=noise)
        window = choose_window([tr.q for tr in noisy])
        err = {m: [] for m in ("savgol", "central")}
        for tr, nz in zip(truth, noisy):
            err["savgol"].append(velocities(nz.q, dt, window=window) - tr.v)
            err["central"].append(velocities(nz.q, dt, method="central") - tr.v)
        rms = {m: float(np.sqrt(np.mean(np.concatenate(e) ** 2))) for m, e in err.items()}
        spread = float(np.concatenate([tr.v for tr in truth]).std())
        assert rms["savgol"] < 0.1 * spread
        if versus_central:
            assert rms["savgol"] < rms["central"]


def test_window_grows_with_noise(rng):
    """The cross-validated window is longer for noisier samples of the same motion."""
    t = np.arange(2000) * 1e-3
    q = np.sin(2 * np.pi * 10.0 * t)[:, None]
    windows = [choose_window([q + rng.normal(0, s, q.shape)]) for s in (1e-6, 1e-4, 1e-2)]
    assert windows[0] < windows[1] < windows[2]


@pytest.mark.parametrize("method", list(VelocityEstimator))
def test_derivatives_of_a_smooth_signal(method):
    """Each estimator's first and second derivatives of sin(ωt) match the closed form."""
    dt, w = 1e-3, 3.0
    t = np.arange(1500) * dt
    q = np.stack([np.sin(w * t), np.cos(w * t)], axis=1)
    v = derivative(q, dt, method=method, window=7)
    a = accelerations(q, dt, method=method, window=7)
    inner = slice(10, -10)
    np.testing.assert_allclose(
        v[inner], w * np.stack([np.cos(w * t), -np.sin(w * t)], 1)[inner], atol=1e-4
    )
    np.testing.assert_allclose(a[inner], -(w**2) * q[inner], atol=2e-3)


def test_floating_base_twist_matches_pinocchio(rng):
    """A free-flyer moving with a constant body twist (pin.integrate): the estimated twist,
    in graybox's base-frame convention, is that twist."""
    pin = pytest.importorskip("pinocchio")
    model = pin.Model()
    model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    twist = rng.normal(0, 1.0, 6)
    dt = 1e-3
    q = [pin.neutral(model)]
    for _ in range(400):
        q.append(pin.integrate(model, q[-1], twist * dt))
    v = velocities(np.array(q), dt, floating=True)
    np.testing.assert_allclose(v[5:-5], np.tile(twist, (len(q) - 10, 1)), atol=1e-6)


@pytest.mark.parametrize("delay", [0, 1])
def test_auto_finds_the_input_delay(tmp_path, delay):
    """A quantized, noisy log without velocities: `auto` finds the simulated delay."""
    path = tmp_path / "noisy.csv"
    truth = simulate_log(REACHER, 6, 150, seed=6, delay=delay)
    write_log(path, corrupt(truth, seed=7, noise=2e-4, input_noise=0.01), COLUMNS)
    data = load(path, input_delay="auto")
    assert data.meta["input_delay_steps"] == delay
    assert data.meta["log"]["velocities"] == "savgol"
    assert "v:joint0" not in path.read_text().splitlines()[0]


def test_several_files_and_transition_npz(tmp_path):
    """Several logs are one dataset; NPZ transitions (today's format) load as before."""
    a, b = tmp_path / "a.csv", tmp_path / "b.npz"
    write_log(a, simulate_log(REACHER, 1, 20, seed=8), COLUMNS)
    write_log(b, simulate_log(REACHER, 2, 10, seed=9), COLUMNS)
    assert len(load(f"{a},{b}")) == 20 + 2 * 10
    npz = tmp_path / "transitions.npz"
    data = collect(REACHER, 12, seed=0)
    save_npz(npz, data)
    again = load(str(npz))
    np.testing.assert_array_equal(again.x_next, data.x_next)
    assert again.meta["spec_hash"] == data.meta["spec_hash"]


def run_cli(argv):
    """Return (exit code, stdout, stderr) of ``graybox <argv>`` in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def write_csv(path: Path, header: str, rows: list[str]) -> Path:
    """Write a CSV log by hand."""
    path.write_text(header + "\n" + "\n".join(rows) + "\n")
    return path


HEADER = "t,q:joint0,q:joint1,u:joint0,u:joint1"
GOOD = [f"{0.01 * k:.2f},0.1,0.2,0.0,0.0" for k in range(5)]
BAD_LOGS = {
    "missing column": (
        "t,q:joint0,u:joint0,u:joint1",
        [f"{0.01 * k:.2f},0.1,0,0" for k in range(5)],
        ["missing columns: q:joint1"],
    ),
    "unknown column": (  # the system's prefixes: a typo, not a column to ignore
        HEADER + ",temp,v:jiont0",
        [r + ",1,2" for r in GOOD],
        ["unknown columns: v:jiont0"],
    ),
    "non-numeric cell": (
        HEADER,
        GOOD[:2] + ["0.02,abc,0.2,0,0"] + GOOD[3:],
        ["row 3", "'q:joint0'", "'abc'"],
    ),
    "single-row episode": (
        HEADER + ",episode",
        [r + ",0" for r in GOOD] + ["0.05,0,0,0,0,1"],
        ["episode 1", "one row", "row 6"],
    ),
    "NaN rows": (
        HEADER,
        GOOD[:1] + ["0.01,nan,0.2,0,0", "0.02,,0.2,0,0"] + GOOD[3:],
        ["2 row(s)", "2, 3", "--drop-nonfinite"],
    ),
    "time goes back": (
        HEADER,
        GOOD[:3] + ["0.01,0,0,0,0"] + GOOD[4:],
        ["row 4", "does not increase"],
    ),
    "period disagrees": (
        HEADER,
        [f"{0.02 * k:.2f},0,0,0,0" for k in range(5)],
        ["period", "0.02", "reacher's dt"],
    ),
}


def test_a_robots_other_columns_are_ignored_with_a_line(tmp_path):
    """A robot's log carries more than graybox reads (currents, temperatures, a status word):
    such columns are not parsed, whatever they hold, and one line names them."""
    import argparse

    from graybox.cli.sysid_logs import load_data

    plain = write_csv(tmp_path / "plain.csv", HEADER, GOOD * 1)
    rows = [r + f",{k},ok,nan" for k, r in enumerate(GOOD)]
    extra = write_csv(tmp_path / "extra.csv", HEADER + ",current:joint0,status,temp", rows)
    args = argparse.Namespace(dt=None, input_delay="0", velocity="savgol", drop_nonfinite=False)
    a, _ = load_data(args, REACHER, str(plain))
    b, _ = load_data(args, REACHER, str(extra))
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.u, b.u)
    assert b.meta["log"]["ignored_columns"] == ["current:joint0", "status", "temp"]


@pytest.mark.parametrize("name", BAD_LOGS)
def test_bad_logs_give_one_line_and_exit_2(tmp_path, name):
    """Each bad log exits 2 with one line naming the column or row."""
    header, rows, fragments = BAD_LOGS[name]
    path = write_csv(tmp_path / "bad.csv", header, rows)
    argv = ["sysid", "reacher", "--data", str(path), "--out", str(tmp_path / "o"), "--no-progress"]
    code, _, err = run_cli(argv)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "Traceback" not in err, err
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def test_nonfinite_rows_dropped_on_request(tmp_path):
    """--drop-nonfinite's library option drops NaN rows of a log and counts them."""
    header, rows, _ = BAD_LOGS["NaN rows"]
    path = write_csv(tmp_path / "nan.csv", header, rows)
    episodes, dropped = read_log(path, COLUMNS, drop_nonfinite=True)
    assert dropped == 2 and [list(tr.rows) for tr in episodes] == [[1, 4, 5]]
    with pytest.raises(DataError, match="2 row"):
        read_log(path, COLUMNS)


def test_sysid_fits_from_logs_with_auto_delay(tmp_path):
    """`graybox sysid reacher --data LOG --test LOG --input-delay auto` fits, finding delay 1,
    and plots the held-out episode's open-loop rollout (heldout_trajectory.png)."""
    train, test = tmp_path / "train.csv", tmp_path / "test.csv"
    write_log(train, corrupt(simulate_log(REACHER, 4, 100, seed=10, delay=1), seed=11), COLUMNS)
    write_log(test, simulate_log(REACHER, 1, 60, seed=12, delay=1), COLUMNS)
    argv = ["sysid", "reacher", "--data", str(train), "--test", str(test), "--models", "bb"]
    argv += ["--epochs", "1", "--n-train", "64", "--input-delay", "auto", "--rollout-horizon", "5"]
    code, _, err = run_cli([*argv, "--out", str(tmp_path / "o"), "--no-progress"])
    assert code == 0, err
    assert "input delay 1 period(s) (auto" in err and (tmp_path / "o" / "report.json").is_file()
    assert "61 rows in 1 episode piece(s) -> 59 transitions" in err  # the test log, delay 1
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["input_delay_steps"] == 1
    run_json = json.loads((tmp_path / "o" / "run.json").read_text())
    assert run_json["rollout_horizon"] == 5  # the multi-step loss was on
    rollout = report["models"]["bb"]["rollout_rmse"]  # the held-out trajectory, open loop
    assert set(rollout) == {"1", "10", "50"}
    assert rollout["1"] == pytest.approx(report["models"]["bb"]["test_rmse"], rel=1e-9)
    assert rollout["50"] > rollout["1"]  # errors compound along the trajectory
    assert (tmp_path / "o" / "heldout_trajectory.png").stat().st_size > 0
    assert "heldout_trajectory.png" in (tmp_path / "o" / "report.html").read_text()


def test_cli_velocity_choices_are_the_vocabulary():
    """The CLI's --velocity choices are VelocityEstimator's values and the refit's name, and
    auto's range is MAX_AUTO_DELAY's."""
    from graybox.cli.sysid_logs import MODEL, VELOCITY_ESTIMATORS
    from graybox.sysid import velocities

    assert VELOCITY_ESTIMATORS == tuple(m.value for m in VelocityEstimator)
    assert MODEL == velocities.MODEL  # the log's "velocities" entry once refitted
    assert P.MAX_AUTO_DELAY == 4  # the --input-delay help says 0..4


def test_trajectory_copies_its_arrays():
    """A Trajectory holds copies: changing the caller's arrays does not change it."""
    q = np.zeros((3, 2))
    tr = Trajectory(np.arange(3.0), q, np.zeros((3, 2)), None, np.arange(1, 4), "x")
    q[0, 0] = 1.0
    assert tr.q[0, 0] == 0.0


@pytest.mark.parametrize("order", [1, 2])
def test_savgol_matches_scipy(rng, order):
    """derivative's Savitzky–Golay (ends from cached weights) equals scipy's mode="interp"."""
    import scipy.signal

    y = rng.normal(size=(40, 3))
    for window in (5, 9):
        ours = derivative(y, 0.01, order=order, window=window)
        ref = scipy.signal.savgol_filter(y, window, 3, deriv=order, delta=0.01, axis=0)
        np.testing.assert_allclose(ours, ref, rtol=1e-10, atol=1e-9 * np.abs(ref).max())


def test_select_delay_on_a_linear_system_with_short_episodes(rng):
    """x_{k+1} = A x_k + B u_{k-2}: the proxy picks 2, episodes shorter than the delays
    tried included."""
    a, b = np.array([[1.0, 0.01], [-0.1, 0.98]]), np.array([[0.0], [0.05]])
    episodes = []
    for n in (3, 2, 150, 200):
        u = rng.uniform(-1, 1, (n, 1))
        x = np.zeros((n, 2))
        for k in range(n - 1):
            x[k + 1] = a @ x[k] + b @ (u[k - 2] if k >= 2 else np.zeros(1))
        episodes.append(Trajectory(DT * np.arange(n), x[:, :1], u, x[:, 1:], np.arange(n), "s"))
    assert P.select_delay(episodes).steps == 2


def test_floating_base_log_reproduces_the_simulator(tmp_path):
    """A floating base's log (pose columns q:root_joint:x ... qw): with its velocities it
    gives the simulator's transitions; without, the estimated base twist is close."""
    spec = resolve_spec("solo12")
    sim = Simulator(spec)
    columns = LogColumns.of(sim.state_names, sim.input_names)
    assert columns.floating and columns.q[3] == "q:root_joint:qx"
    episodes = simulate_log(spec, 2, 30, seed=13)
    write_log(tmp_path / "solo.csv", episodes, columns)
    data = load_transitions(tmp_path / "solo.csv", sim.state_names, sim.input_names)
    for x, u, x_next in zip(data.x, data.u, data.x_next):
        sim.set_state(x)
        assert np.abs(sim.step(u) - x_next).max() < 1e-9
    write_log(tmp_path / "solo_q.csv", corrupt(episodes, seed=14, floating=True), columns)
    estimated = load_transitions(tmp_path / "solo_q.csv", sim.state_names, sim.input_names)
    base = slice(sim.nq, sim.nq + 6)
    err = np.sqrt(np.mean((estimated.x[:, base] - data.x[:, base]) ** 2))
    assert err < 0.25 * data.x[:, base].std()


def test_model_velocities_are_closer_to_the_truth_than_savgol(tmp_path):
    """`--velocity model` on a quantized, position-only reacher log (a fresh torque every
    period, so Savitzky–Golay smooths over each period's kink): the training transitions'
    velocities are the white box's output-error fit, several times closer to the simulator's
    than the Savitzky–Golay ones; a test log keeps its own (logged) velocities."""
    import argparse

    from graybox.cli.sysid_logs import load_data

    episodes = simulate_log(REACHER, 2, 80, seed=20)
    train, test = tmp_path / "train.csv", tmp_path / "test.csv"
    write_log(train, corrupt(episodes, seed=21), COLUMNS)
    write_log(test, simulate_log(REACHER, 1, 30, seed=22), COLUMNS)
    write_log(tmp_path / "clean.csv", episodes, COLUMNS)
    truth = load(tmp_path / "clean.csv")
    errors = {}
    for how in ("savgol", "model"):
        args = argparse.Namespace(
            dt=None, input_delay="0", velocity=how, drop_nonfinite=False, backend="c"
        )
        data, _ = load_data(args, REACHER, str(train))
        errors[how] = np.sqrt(np.mean((data.x[:, 2:] - truth.x[:, 2:]) ** 2))
        np.testing.assert_array_equal(data.x[:, :2], load(train).x[:, :2])  # positions kept
        assert data.meta["log"]["velocities"] == how
    assert errors["model"] < 0.3 * errors["savgol"], errors
    argv = ["sysid", "reacher", "--data", str(train), "--test", str(test), "--models", "mwb"]
    argv += ["--epochs", "1", "--velocity", "model", "--out", str(tmp_path / "o"), "--no-progress"]
    code, _, err = run_cli(argv)
    assert code == 0, err
    assert "output-error velocities on 32 windows (160 rows)" in err
    assert "31 rows in 1 episode piece(s) -> 30 transitions at dt 0.01 s; velocities logged" in err


def test_model_velocities_need_one_white_box_step(tmp_path, capsys):
    """The paper's white box has a step per contact mode: `--velocity model` is refused
    (a UsageError, exit 2 at the CLI); `auto` (the default) reads the log with Savitzky–Golay's
    velocities and says why."""
    import argparse

    from graybox.cli.sysid_logs import load_data
    from graybox.errors import UsageError
    from graybox.spec import with_whitebox

    cart = with_whitebox(resolve_spec("cart_elastic_wall"), "paper")
    sim = Simulator(cart)
    log = tmp_path / "cart.csv"
    columns = LogColumns.of(sim.state_names, sim.input_names)
    write_log(log, corrupt(simulate_log(cart, 1, 30, seed=3), seed=4), columns)
    args = argparse.Namespace(dt=None, input_delay="0", velocity="model", drop_nonfinite=False)
    with pytest.raises(UsageError, match="one white-box step for every contact mode"):
        load_data(args, cart, str(log))
    args.velocity = "auto"
    data, _ = load_data(args, cart, str(log))
    assert data.meta["log"]["velocities"] == "savgol"
    assert "Savitzky–Golay velocities (--velocity auto)" in capsys.readouterr().err


def test_auto_velocities_refit_within_the_budget(tmp_path, capsys, monkeypatch):
    """`--velocity auto` (the CLI's default) refits a position-only log by the white box's
    output-error fit; `savgol` does not; over AUTO_BUDGET auto keeps Savitzky–Golay's and says
    why (docs/noisy_log.md measures the default)."""
    import argparse

    import graybox.cli.sysid_logs as logs

    log = tmp_path / "train.csv"
    write_log(log, corrupt(simulate_log(REACHER, 2, 80, seed=20), seed=21), COLUMNS)
    args = argparse.Namespace(dt=None, input_delay="0", velocity="auto", drop_nonfinite=False)
    data, _ = logs.load_data(args, REACHER, str(log))
    assert data.meta["log"]["velocities"] == "model"
    assert "output-error velocities on 32 windows" in capsys.readouterr().err
    args.velocity = "savgol"
    data, _ = logs.load_data(args, REACHER, str(log))
    assert data.meta["log"]["velocities"] == "savgol"
    assert "output-error" not in capsys.readouterr().err
    monkeypatch.setattr(logs, "AUTO_BUDGET", 0.0)
    args.velocity = "auto"
    data, _ = logs.load_data(args, REACHER, str(log))
    assert data.meta["log"]["velocities"] == "savgol"
    assert "over the budget of 0 s (--velocity model runs it)" in capsys.readouterr().err


@pytest.mark.parametrize("system", ["ur5", "solo12"])
def test_state_names_without_mujoco_are_the_simulators(system):
    """A log is read with the state names of the URDF's joints in Pinocchio's order, which
    are the MuJoCo simulator's (a fixed base and a floating one), no MuJoCo model built."""
    from graybox.sim.simulator import spec_state_names

    spec = resolve_spec(system)
    assert spec_state_names(spec) == Simulator(spec, effects=False).state_names


def test_urdf_with_package_meshes_reads_logs(tmp_path):
    """`graybox sysid --urdf ur5` (example-robot-data's URDF, meshes as package:// paths that
    MuJoCo cannot open) fits from a position-only log; it used to fail building MuJoCo's
    model only to name the log's columns."""
    ur5 = resolve_spec("ur5")
    sim = Simulator(ur5)
    log = tmp_path / "arm.csv"
    columns = LogColumns.of(sim.state_names, sim.input_names)
    write_log(log, corrupt(simulate_log(ur5, 2, 30, seed=7), seed=8), columns)
    argv = ["sysid", "--urdf", "ur5", "--actuated", ",".join(sim.input_names), "--data", str(log)]
    argv += ["--models", "ls", "--velocity", "savgol", "--out", str(tmp_path / "o")]
    code, _, err = run_cli([*argv, "--no-progress", "--no-plots"])
    assert code == 0, err
    assert "62 rows in 2 episode piece(s) -> 60 transitions" in err
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert np.isfinite(report["models"]["ls"]["test_rmse"])


def test_the_refit_integrates_finer_than_the_white_box(tmp_path):
    """A truth simulated at 0.5 ms (20 MuJoCo steps a period; the reacher's white box takes 5):
    velocities refitted with 4x the white box's substeps (the default) are ten times closer to
    the simulator's than those refitted at the white box's own steps."""
    import dataclasses

    from graybox.sysid.velocities import FINER, refit_velocities

    assert FINER == 4
    fine = dataclasses.replace(REACHER.simulation, substeps=20)
    truth = dataclasses.replace(REACHER, simulation=fine)
    episodes = simulate_log(truth, 2, 60, seed=30, oversample=20)
    write_log(tmp_path / "clean.csv", episodes, COLUMNS)
    write_log(tmp_path / "train.csv", corrupt(episodes, seed=31), COLUMNS)
    exact, data = load(tmp_path / "clean.csv"), load(tmp_path / "train.csv")
    errors = {}
    for finer in (1, 4):
        fitted, record = refit_velocities(REACHER, data, finer=finer)
        assert record.converged and fitted.meta["log"]["velocities"] == "model"
        errors[finer] = np.sqrt(np.mean((fitted.x[:, 2:] - exact.x[:, 2:]) ** 2))
    assert errors[4] < 0.1 * errors[1], errors  # measured: 0.0010 against 0.169


def test_logged_efforts_beyond_the_urdfs_limit_get_a_line(capsys):
    """A drive that saturates applies less than a log of the commanded effort says (no white
    box fits that): a --urdf spec has no effort limit of its own, so the URDF's is checked."""
    from graybox.cli.sysid_logs import _warn_saturation
    from graybox.data import Dataset
    from graybox.data.ops import effort_excess
    from graybox.spec.from_urdf import spec_from_urdf

    joints = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint"]
    joints += ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    spec = spec_from_urdf("ur5", [], actuated=joints, dt=0.01)
    u = np.zeros((10, 6))
    u[:4, 3] = [40.0, -30.0, 27.0, -29.0]  # wrist_1's URDF limit: 28 N m (3 rows of 10 beyond)
    u[:, 0] = 149.0  # within 150
    assert effort_excess(u, joints, [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]) == [
        ("wrist_1_joint", 28.0, 0.3, 40.0)
    ]
    assert effort_excess(u, joints, [np.inf] * 6) == []
    x = np.zeros((10, 12))
    _warn_saturation(spec, Dataset(x, u, x), "arm.csv")
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith(
        "arm.csv: efforts beyond the effort limits: u:wrist_1_joint on 30.0% of the rows "
        "(largest 40 > 28); a drive that saturates"
    )
    assert err[0].endswith("or let the white box saturate (--saturate)")
    saturating = spec_from_urdf("ur5", [], actuated=joints, dt=0.01, saturate=True)
    _warn_saturation(saturating, Dataset(x, u, x), "arm.csv")
    assert (
        capsys.readouterr()
        .err.strip()
        .endswith("the white box's drives saturate there (effort limits)")
    )


def _kinova_log(path, wrap: bool, seed: int = 0, n: int = 60, torque: float = 0.5) -> list[str]:
    """MuJoCo's kinova (three continuous joints: 1, 4, 6), random torques, the continuous
    joints' angles logged as a robot reports them (wrapped into [-pi, pi) with ``wrap``)."""
    import re

    import mujoco

    from graybox.robot.sources import example_robot_data_dir

    urdf = example_robot_data_dir() / "kinova_description" / "robots" / "kinova.urdf"
    text = re.sub(
        r"<visual>.*?</visual>|<collision>.*?</collision>", "", urdf.read_text(), flags=re.S
    )
    spec = mujoco.MjSpec.from_string(text)
    joints = [j.name for j in spec.joints]
    for j in joints:
        spec.add_actuator(name=j, target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT).set_to_motor()
    spec.option.timestep = 0.002
    m = spec.compile()
    d = mujoco.MjData(m)
    rng = np.random.default_rng(seed)
    d.qpos[:] = [3.0, 3.0, 1.5, 2.5, 3.0, 3.1]  # continuous joints 1, 4, 6 near +-pi
    d.qvel[:] = [0.5, 0.0, 0.0, 0.5, 0.0, 0.5]
    rows = []
    for k in range(n):
        u = rng.normal(0.0, torque, m.nu)
        q = d.qpos.copy()
        if wrap:  # the continuous joints' angles
            q[[0, 3, 5]] = (q[[0, 3, 5]] + np.pi) % (2 * np.pi) - np.pi
        rows.append([k * 0.01, *q, *d.qvel, *u])
        d.ctrl[:] = u
        mujoco.mj_step(m, d, nstep=5)
    header = ["t", *(f"{c}:{j}" for c in "qvu" for j in joints)]
    np.savetxt(path, np.array(rows), delimiter=",", header=",".join(header), comments="")
    return joints


def test_a_logged_continuous_joint_is_unwrapped_and_given_as_cos_sin(tmp_path):
    """Kinova's joints 1, 4 and 6 are continuous: Pinocchio's q holds their (cos, sin), a log
    their angle, which robots report wrapped at +-pi. Both logs give the same transitions,
    and the nominal white box steps them as MuJoCo did (the oracle: an angle read as a cosine
    would be off by O(1)); `graybox sysid --urdf` fits them (LS)."""
    import argparse

    from graybox.cli.sysid_logs import load_data
    from graybox.kinds.white_box import spec_steps
    from graybox.robot.sources import example_robot_data_dir
    from graybox.spec.from_urdf import spec_from_urdf

    urdf = str(example_robot_data_dir() / "kinova_description" / "robots" / "kinova.urdf")
    args = argparse.Namespace(dt=None, input_delay="0", velocity="savgol", drop_nonfinite=False)
    loaded = {}
    for wrap in (False, True):
        joints = _kinova_log(tmp_path / f"k{wrap}.csv", wrap, n=40, torque=0.02)
        spec = spec_from_urdf(urdf, [], actuated=joints, dt=0.01)
        loaded[wrap], _ = load_data(args, spec, str(tmp_path / f"k{wrap}.csv"))
    data = loaded[True]
    assert data.x.shape == (39, 15)
    np.testing.assert_allclose(data.x, loaded[False].x, atol=1e-12)
    np.testing.assert_allclose(data.x_next, loaded[False].x_next, atol=1e-12)
    assert data.meta["state_names"][:3] == [
        f"q:{joints[0]}:cos",
        f"q:{joints[0]}:sin",
        f"q:{joints[1]}",
    ]
    _, params, (step,) = spec_steps(spec)
    small = {"armature": 1e-9, "damping": 1e-9, "friction": 1e-9}
    theta = params.to_theta(
        [small.get(n.split(":")[0], params.nominal[i]) for i, n in enumerate(params.names)]
    )
    pred = np.stack([np.asarray(step(x, u, theta)).ravel()[:15] for x, u in zip(data.x, data.u)])
    assert np.abs(pred - data.x_next).max() < 1e-3  # measured 2.2e-7 (q), 4.0e-5 (v)
    argv = ["sysid", "--urdf", urdf, "--actuated", ",".join(joints), "--models", "ls"]
    argv += ["--data", str(tmp_path / "kTrue.csv"), "--out", str(tmp_path / "o")]
    code, _, err = run_cli([*argv, "--no-progress", "--no-plots"])
    assert code == 0, err


def test_n_train_of_a_log_takes_whole_windows():
    """--n-train on trajectories takes whole windows of consecutive transitions (the last cut
    to make n), so the chosen rows stay trajectories; on independent samples it takes the
    random rows it always has."""
    import torch

    from graybox.data import ops as D
    from graybox.data.chain import WINDOW, linked_share
    from graybox.data.dataset import Dataset

    rng = np.random.default_rng(0)
    states = rng.normal(size=(1001, 2)).cumsum(0)
    log = Dataset(states[:-1], rng.normal(size=(1000, 1)), states[1:])
    lines = []
    taken = D.take(log, 100, seed=3, log=lines.append)
    assert len(taken) == 100 and "windows of up to 32 consecutive transitions" in lines[0]
    assert linked_share(torch.as_tensor(taken.x), torch.as_tensor(taken.x_next)) >= 0.96
    rows = np.flatnonzero(np.isin(log.x[:, 0], taken.x[:, 0]))
    assert len(rows) == 100 and np.sum(np.diff(rows) > 1) <= 100 // WINDOW + 1
    assert np.array_equal(D.take(log, 100, seed=3).x, taken.x)
    samples = Dataset(rng.normal(size=(50, 2)), rng.normal(size=(50, 1)), rng.normal(size=(50, 2)))
    idx = np.sort(np.random.default_rng(5).choice(50, size=10, replace=False))
    assert np.array_equal(D.take(samples, 10, seed=5).x, samples.x[idx])
