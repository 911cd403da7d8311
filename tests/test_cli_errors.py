"""The CLI's error promise: one line on stderr, and an exit code that says what went wrong."""

from __future__ import annotations

import pytest
from conftest import URDF

from graybox.cli import main
from graybox.errors import URDFError

BAD_URDFS = {
    "joint without child or limits": '<robot name="x"><link name="a"/>'
    '<joint name="j" type="revolute"><parent link="a"/></joint></robot>',
    "not XML": "this is not a robot\n",
}


@pytest.fixture(autouse=True)
def _temporary_cache(tmp_cache_with_extension):
    """Run in a temporary graybox cache (see conftest.tmp_cache_with_extension)."""
    return tmp_cache_with_extension


@pytest.mark.parametrize(
    "argv, prefix",
    [
        ([], "graybox: error:"),
        (["frobnicate"], "graybox: error:"),
        (["collect", "models/cart_elastic_wall.toml"], "graybox collect: error:"),
        (["verify", "--n", "many", "x.urdf"], "graybox verify: error:"),
    ],
)
def test_usage_errors_are_one_line_with_exit_2(argv, prefix, capsys):
    """argparse's usage errors print one line (no usage block) and return exit code 2."""
    assert main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(prefix) and captured.out == ""


def test_help_still_exits_0(capsys):
    """--help prints the usage and returns 0 (only errors are shortened)."""
    assert main(["collect", "--help"]) == 0
    assert "--overwrite" in capsys.readouterr().out


@pytest.mark.parametrize("text", BAD_URDFS.values(), ids=BAD_URDFS)
def test_verify_of_a_malformed_urdf_writes_exactly_one_line(text, tmp_path, capfd):
    """urdfdom's own writes to file descriptor 2 are captured: one line reaches stderr."""
    bad = tmp_path / "bad.urdf"
    bad.write_text(text)
    assert main(["verify", str(bad)]) == 2
    out, err = capfd.readouterr()
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("graybox verify: error: cannot load URDF")
    assert "urdfdom: " in lines[0] and out == ""


def test_from_urdf_folds_urdfdom_reason_into_the_error(tmp_path, capfd):
    """Robot.from_urdf raises URDFError with urdfdom's reason and writes nothing to fd 2."""
    from graybox.robot import Robot

    bad = tmp_path / "bad.urdf"
    bad.write_text(BAD_URDFS["joint without child or limits"])
    with pytest.raises(URDFError, match="does not specify limits") as info:
        Robot.from_urdf(bad)
    assert "\n" not in str(info.value)
    assert capfd.readouterr().err == ""


def test_verify_tolerance_failure_exits_3(monkeypatch, capsys):
    """A check above its tolerance is exit code 3, not 1 (internal error); within it, 0."""
    import graybox.verify as verify

    argv = ["verify", str(URDF / "reacher.urdf"), "--n", "2"]
    assert main(argv) == 0
    monkeypatch.setitem(verify.TOLERANCES, "aba", 0.0)
    assert main(argv) == 3
    out = capsys.readouterr().out
    assert "1 check(s) exceed tolerance" in out


def test_internal_errors_are_one_line_with_exit_1(monkeypatch, capsys):
    """An unexpected exception prints one line (no traceback) and exits 1; --debug re-raises."""
    import graybox.verify as verify

    def boom(*args, **kwargs):
        raise RuntimeError("kaput\nsecond line")

    monkeypatch.setattr(verify, "verify_robot", boom)
    assert main(["verify", "double_pendulum", "--n", "1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "RuntimeError: kaput" in err[0] and "--debug" in err[0]
    with pytest.raises(RuntimeError):
        main(["--debug", "verify", "double_pendulum", "--n", "1"])


def test_threads_below_one_are_one_line_with_exit_2(capsys):
    """``graybox --threads 0 ...`` is refused before the command runs."""
    assert main(["--threads", "0", "report", "no-such-run"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "threads must be an integer >= 1" in lines[0]


def test_threads_set_graybox_s_thread_count(capsys):
    """``graybox --threads 3 ...`` sets graybox's thread count for the command."""
    from graybox.cli import _subcommand
    from graybox.torchop import threads

    try:
        main(["--threads", "3", "report", "no-such-run"])
        assert threads.get_threads() == 3
    finally:
        threads.set_threads(None)
    assert _subcommand(["--threads", "3", "report", "x"]) == "report"  # not "3"
    assert _subcommand(["--debug", "--threads=3", "sysid"]) == "sysid"
