"""Bad input is exit 2 with one line naming it, refused before anything is simulated or written.

The CLI commands run in-process (``graybox.cli.main``), except where a test checks what a
refusal imports: that needs a fresh interpreter.
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from graybox.cli import main
from graybox.data import collect, save_npz
from graybox.spec import load_spec
from graybox.sysid.report import ModelReport, SysidReport, format_table

REPO = Path(__file__).resolve().parents[1]
HOPPER = REPO / "models" / "hopper.toml"
HOPPER_URDF = REPO / "urdf" / "hopper.urdf"
TINY = ["--n-train", "8", "--n-test", "8", "--epochs", "1", "--models", "bb"]
TINY += ["--no-progress", "--no-plots"]
HEAVY = ("torch", "casadi", "pinocchio", "mujoco")


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    """Return (exit code, stdout, stderr) of ``graybox <argv>`` run in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in argv])
    return code, out.getvalue(), err.getvalue()


def assert_refused(code: int, err: str, command: str, *fragments: str) -> None:
    """Assert exit 2 and one line ``graybox <command>: error: ...`` holding ``fragments``."""
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith(f"graybox {command}: error:"), err
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


@pytest.fixture(autouse=True)
def _temporary_cache(tmp_cache_with_extension):
    """Run in a temporary graybox cache (see conftest.tmp_cache_with_extension)."""
    return tmp_cache_with_extension


@pytest.fixture(scope="module")
def hopper_data(tmp_path_factory) -> Path:
    """16 simulated hopper transitions saved with their meta (dt 0.01 s)."""
    path = tmp_path_factory.mktemp("data") / "hopper.npz"
    save_npz(path, collect(load_spec(HOPPER), 16, seed=0))
    return path


def urdf_args(data: Path) -> list[str]:
    """Return the arguments of a hopper run from its URDF and ``data``."""
    return [
        "--urdf",
        HOPPER_URDF,
        "--actuated",
        "thigh_joint,leg_joint,foot_joint",
        "--contacts",
        "toe,heel",
        "--data",
        data,
    ]


@pytest.mark.parametrize(
    "extra, fragment",
    [
        (["--models", ""], "--models is empty"),
        (["--models", " , "], "--models is empty"),
        (["--modes", ""], "--modes is empty"),
        (["--label-weight", "-1"], "--label-weight"),
        (["--label-weight", "nan"], "--label-weight"),
        (["--dt", "nan"], "--dt must be a positive, finite"),
        (["--dt", "inf"], "--dt must be a positive, finite"),
        (["--dt", "0"], "--dt must be a positive, finite"),
        (["--seed", "-1"], "--seed must be >= 0"),
        (["--data", "no_such_file.npz"], "--data no_such_file.npz: no such file"),
        (["--data", ""], "--data is empty"),
        (["--test", "."], "--test .: is a folder"),
    ],
)
def test_sysid_refuses_bad_arguments_before_any_work(tmp_path, extra, fragment):
    """An empty, negative, non-finite or missing argument is exit 2 naming it, and --out is
    not created."""
    out = tmp_path / "run"
    code, _, err = run_cli(["sysid", HOPPER, "--out", out, *TINY, *extra])
    assert_refused(code, err, "sysid", fragment)
    assert not out.exists()


@pytest.mark.parametrize(
    "argv",
    [
        ["sysid", "hopper", "--models", ""],
        ["sysid", "hopper", "--dt", "nan"],
        ["collect", "hopper", "--n", "0", "--out", "x.npz"],
        ["mbrl", "reacher", "--model", "bb", "--out", "x", "--episodes", "0"],
        ["bench", "data-efficiency", "--seeds", "0"],
    ],
)
def test_argument_errors_import_nothing_heavy(tmp_path, argv):
    """A refusal that needs no spec or data imports none of torch, CasADi, Pinocchio or MuJoCo
    (which take seconds), so it answers at once."""
    script = (
        "import sys\n"
        "from graybox.cli import main\n"
        f"code = main({argv!r})\n"
        f"print(code, [m for m in {HEAVY!r} if m in sys.modules])\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert done.stdout.strip() == "2 []", done.stdout + done.stderr


def _spec_with(tmp_path: Path, old: str, new: str) -> Path:
    """Return a copy of the hopper spec with ``old`` replaced by ``new`` (the URDF absolute)."""
    text = HOPPER.read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    assert text.count(old) == 1
    path = tmp_path / "hopper_edited.toml"
    path.write_text(text.replace(old, new))
    return path


@pytest.mark.parametrize(
    "old, new, fragment",
    [
        (
            'joints = ["thigh_joint", "leg_joint", "foot_joint"]',
            'joints = ["thigh_joint", "knee"]',
            "whitebox.limits.joints: 'knee' is not a joint",
        ),
        ('joint = "leg_joint"', 'joint = "knee"', "actuators[1].joint: 'knee' is not a joint"),
        (
            'masses = ["torso", "thigh", "leg", "foot"]',
            'masses = ["torso", "shin"]',
            "parameters.masses: 'shin': not a moving link",
        ),
    ],
)
def test_spec_names_are_checked_before_simulating(tmp_path, old, new, fragment):
    """A spec naming a joint or link its URDF lacks is exit 2 naming the dotted key, and
    leaves no run folder (no data/, models/ or run.json) behind."""
    spec = _spec_with(tmp_path, old, new)
    out = tmp_path / "run"
    code, _, err = run_cli(["sysid", spec, "--out", out, *TINY])
    assert_refused(code, err, "sysid", fragment)
    assert not out.exists()


def test_unknown_sampler_is_refused_before_simulating(tmp_path):
    """--sampler bogus is exit 2 listing the samplers, and creates no run folder."""
    out = tmp_path / "run"
    code, _, err = run_cli(["sysid", HOPPER, "--out", out, *TINY, "--sampler", "bogus"])
    assert_refused(code, err, "sysid", "--sampler", "'bogus'", "uniform", "rollout")
    assert not out.exists()


@pytest.mark.parametrize("dt", ["1.0", "0.1", "0.001"])
def test_dt_disagreeing_with_the_data_is_refused(tmp_path, hopper_data, dt):
    """A --dt that disagrees with the transitions' dt (0.01 s), for a URDF or a spec, is
    exit 2 naming --dt and both values, before --out is created."""
    for argv in (urdf_args(hopper_data), [HOPPER, "--data", hopper_data]):
        out = tmp_path / "run"
        code, _, err = run_cli(["sysid", *argv, "--dt", dt, "--out", out, *TINY])
        assert_refused(code, err, "sysid", f"--dt {float(dt):g} s", "0.01 s")
        assert not out.exists()


def test_dt_agreeing_with_the_data_is_accepted(tmp_path, hopper_data):
    """A --dt equal to the transitions' dt runs (the refusal above is not of every --dt)."""
    out = tmp_path / "run"
    code, _, err = run_cli(["sysid", *urdf_args(hopper_data), "--dt", "0.01", "--out", out, *TINY])
    assert code == 0, err
    assert (out / "report.json").is_file()


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["collect", "hopper", "--n", "4", "--seed", "-1", "--out", "x.npz"], "--seed"),
        (["mbrl", "reacher", "--model", "bb", "--out", "x", "--seed", "-1"], "--seed"),
        (["bench", "data-efficiency", "--models", ""], "--models is empty"),
        (["bench", "data-efficiency", "--sizes", ""], "--sizes is empty"),
        (["bench", "gating", "--parts", ""], "--parts is empty"),
        (["bench", "gating", "--n-train", "0"], "--n-train must be >= 1"),
    ],
)
def test_other_commands_refuse_empty_and_negative_values(tmp_path, monkeypatch, argv, fragment):
    """collect, mbrl and bench refuse a negative seed, an empty list or a zero count with
    exit 2 naming it (not exit 1, nor the default in its place)."""
    monkeypatch.chdir(tmp_path)
    code, _, err = run_cli(argv)
    assert_refused(code, err, argv[0], fragment)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["graybox-cache"]


def _urdf(tmp_path: Path, name: str, links: str, joints: str = "") -> Path:
    path = tmp_path / f"{name}.urdf"
    path.write_text(f'<robot name="{name}">{links}{joints}</robot>')
    return path


def _inertial(mass: float) -> str:
    return (
        f'<inertial><mass value="{mass}"/><origin xyz="0.1 0 0"/><inertia ixx="0.01" '
        'iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
    )


HINGE = (
    '<joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/>'
    '<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
)


@pytest.mark.parametrize(
    "links, joints, fragment",
    [
        ('<link name="base"/><link name="arm"/>', HINGE, "joint 'hinge' moves no mass"),
        (f'<link name="base"/><link name="arm">{_inertial(-1.0)}</link>', HINGE, "link 'arm'"),
        (f'<link name="base">{_inertial(1.0)}</link>', "", "no joints"),
    ],
    ids=["no inertials", "negative mass", "no joints"],
)
def test_verify_refuses_a_robot_without_dynamics(tmp_path, capsys, links, joints, fragment):
    """verify exits 2 naming the link or joint for a URDF without inertials (M = 0), with a
    negative mass, or without joints; it neither passes nor blames the symbolic model."""
    urdf = _urdf(tmp_path, "bad", links, joints)
    code = main(["verify", str(urdf), "--n", "2"])
    assert_refused(code, capsys.readouterr().err, "verify", fragment, "bad.urdf")


def test_verify_fails_a_nan_error_instead_of_passing_it(tmp_path, monkeypatch, capsys):
    """A NaN error (ABA of M = 0 on both sides) fails its check (exit 3), where the running
    maximum used to drop it and print 0.000."""
    import graybox.verify as verify

    monkeypatch.setattr(verify, "check_inertias", lambda robot: None, raising=False)
    urdf = _urdf(tmp_path, "bare", '<link name="base"/><link name="arm"/>', HINGE)
    assert main(["verify", str(urdf), "--n", "2"]) == 3
    lines = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()[2:-1]}
    assert "nan" in lines["aba"] and lines["aba"].endswith("NO")


def _report(modes: tuple[str, ...]) -> SysidReport:
    per_mode = {m: 0.1 * (i + 1) for i, m in enumerate(modes)}
    model = ModelReport(0.5, 0.2, per_mode, 1.0, 10, 3, 2, "max_epochs", (0.3,), gate_accuracy=0.9)
    return SysidReport("robot", "0", 8, 8, 0, "c", modes, {"nmoe": model, "bb": model})


def test_table_heads_each_mode_with_its_whole_name():
    """Per-mode columns are headed by the whole mode name (two modes that share their first
    9 characters stay apart), and every row lines up with the header."""
    modes = ("FL_FOOT+FR_FOOT", "FL_FOOT+HL_FOOT", "free")
    head, *rows = format_table(_report(modes)).splitlines()[1:]
    assert all(f" {m}" in head for m in modes) and "gate acc." in head
    assert {len(r) for r in rows} == {len(head)}
    for m, value in zip(modes, ("0.1", "0.2", "0.3")):  # each value under its mode's name
        end = head.index(m) + len(m)
        assert all(r[:end].endswith(value) for r in rows)


def test_table_of_a_one_mode_robot_has_no_mode_or_gate_columns():
    """A one-mode robot's table has neither a per-mode column nor a gate accuracy."""
    text = format_table(_report(("free",)))
    assert "gate acc." not in text and "per-mode" not in text and "free" not in text
    assert np.isclose(float(text.splitlines()[2].split()[1]), 0.5)


def test_mbrl_says_episode_counts_in_words(tmp_path):
    """One episode is "1 episode", and a resume says how many episodes are done, of how many."""
    out = tmp_path / "run"
    tiny = ["--episode-steps", "3", "--horizon", "2", "--samples", "4", "--initial", "8"]
    argv = ["mbrl", "reacher", "--model", "truth", "--out", out, *tiny, "--no-progress"]
    code, _, err = run_cli([*argv, "--episodes", "1"])
    assert code == 0, err
    assert "truth: 1 episode, last return" in err
    code, _, err = run_cli([*argv, "--episodes", "2"])
    assert code == 0, err
    assert "resuming: 1 of 2 episodes done" in err and "truth: 2 episodes," in err
