"""graybox.vocabulary: every option with a few legal values is one StrEnum, and the parsers,
CLI choices and refusals that use it list exactly its values."""

from __future__ import annotations

import argparse
import inspect
import re
import subprocess
import sys
from pathlib import Path

import pytest

from graybox.cli import build_parser
from graybox.errors import GrayboxError, SpecError
from graybox.fit.config import FitResult
from graybox.spec import load_spec
from graybox.spec.from_urdf import root_joint_of
from graybox.vocabulary import (
    Backend,
    InitialSampler,
    RootJoint,
    Sampler,
    StopReason,
    choices,
    parse_root_joint,
)

REPO = Path(__file__).resolve().parents[1]
HOPPER = REPO / "models" / "hopper.toml"
LEGAL_ROOTS = ", ".join(choices(RootJoint))


def _option(command: str, flag: str) -> argparse.Action:
    """Return the argparse action of ``graybox <command> ... <flag>`` (the first found)."""
    parser = build_parser(command)
    for action in _all_actions(parser):
        if flag in action.option_strings:
            return action
    raise AssertionError(f"no {flag} on graybox {command}")


def _all_actions(parser: argparse.ArgumentParser):
    """Yield every action of ``parser`` and its nested subparsers."""
    for action in parser._actions:
        yield action
        if isinstance(action, argparse._SubParsersAction):
            for child in action.choices.values():
                yield from _all_actions(child)


@pytest.mark.parametrize(
    "command, flag, enum",
    [
        ("sysid", "--root-joint", RootJoint),
        ("verify", "--root-joint", RootJoint),
        ("sysid", "--backend", Backend),
        ("sysid", "--sampler", Sampler),
        ("collect", "--sampler", Sampler),
        ("mbrl", "--initial-sampler", InitialSampler),
        ("bench", "--initial-sampler", InitialSampler),
    ],
)
def test_cli_choices_are_the_vocabulary(command, flag, enum):
    """Each enumerated CLI option offers exactly its enum's values, with a legal default."""
    action = _option(command, flag)
    assert tuple(action.choices) == choices(enum)
    assert action.default is None or action.default in choices(enum)


def test_every_root_joint_refusal_lists_the_same_values(tmp_path):
    """A spec, --root-joint and Robot.from_urdf refuse an unknown root joint with one text,
    naming what was given and listing every RootJoint value."""
    from graybox.robot import Robot

    spec = tmp_path / "hopper.toml"
    text = HOPPER.read_text().replace('"../urdf/', f'"{REPO}/urdf/')
    spec.write_text(f'root_joint = "floating"\n{text}')
    with pytest.raises(SpecError, match="root_joint"):
        load_spec(spec)
    texts = []
    for attempt in (
        lambda: load_spec(spec),
        lambda: root_joint_of("floating", None),
        lambda: Robot.from_urdf("double_pendulum", root_joint="floating"),
    ):
        with pytest.raises(GrayboxError) as info:
            attempt()
        texts.append(str(info.value))
    for message in texts:
        assert f"expected one of {LEGAL_ROOTS}, got 'floating'" in message, message


@pytest.mark.parametrize("value", choices(RootJoint))
def test_every_root_joint_value_is_accepted_everywhere(tmp_path, value):
    """Each RootJoint value is accepted by a spec (a file: "auto" is fixed), --root-joint and
    Robot.from_urdf, and all three resolve it to the same Pinocchio root."""
    from graybox.robot import Robot

    expected = parse_root_joint(value, "root_joint")
    assert expected in (None, RootJoint.FREE_FLYER)
    assert root_joint_of(value, None) == expected
    robot = Robot.from_urdf(str(REPO / "urdf" / "hopper.urdf"), root_joint=value)
    assert (robot.nq != robot.nv) == (expected == RootJoint.FREE_FLYER)  # a quaternion
    if value != RootJoint.FREE_FLYER:  # the hopper's sampling is not a floating base's
        spec = tmp_path / "hopper.toml"
        text = HOPPER.read_text().replace('"../urdf/', f'"{REPO}/urdf/')
        spec.write_text(f'root_joint = "{value}"\n{text}')
        assert load_spec(spec).root_joint is None


def test_fit_result_documents_every_stop_reason():
    """FitResult's docstring names every StopReason, LS's "least_squares" included."""
    doc = inspect.getdoc(FitResult)
    for reason in choices(StopReason):
        assert f'"{reason}"' in doc, reason


def test_ls_stop_reason_is_a_stop_reason():
    """The LS kind's fit ends with a StopReason member, not a free string."""
    source = (REPO / "graybox" / "kinds" / "ls.py").read_text()
    reasons = re.findall(r"stopped_reason=([^,\n]+)", source)
    assert reasons == ["StopReason.LEAST_SQUARES"]


def test_vocabulary_imports_only_the_standard_library():
    """graybox.vocabulary (imported by every CLI module) imports nothing outside the standard
    library and graybox's light package root, so the CLI's parser stays light."""
    script = (
        "import sys\nbefore = set(sys.modules)\nimport graybox.vocabulary\n"
        "new = set(sys.modules) - before\n"
        "print(sorted({m.split('.')[0] for m in new} - sys.stdlib_module_names))"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.stdout.strip() == "['graybox']", done.stdout + done.stderr
