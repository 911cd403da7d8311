"""Resolve a robot source (a URDF path, a bundled URDF's name or an example-robot-data name)
to a URDF file; parse it."""

from __future__ import annotations

import contextlib
import logging
import os
import sys
import sysconfig
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pinocchio as pin

from graybox.errors import URDFError
from graybox.resources import bundled_urdfs
from graybox.vocabulary import RootJoint

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class KnownRobot:
    """An example-robot-data robot: URDF path inside the package and its natural root joint."""

    relpath: str
    root_joint: str | None


# Paths inside example-robot-data 6.0.0's `robots/` folder (see ../shared/NOTES.md).
EXAMPLE_ROBOTS: dict[str, KnownRobot] = {
    "double_pendulum": KnownRobot("double_pendulum_description/urdf/double_pendulum.urdf", None),
    "ur5": KnownRobot("ur_description/urdf/ur5_robot.urdf", None),
    "panda": KnownRobot("panda_description/urdf/panda.urdf", None),
    "solo12": KnownRobot("solo_description/robots/solo12.urdf", RootJoint.FREE_FLYER),
    "go1": KnownRobot("go1_description/urdf/go1.urdf", RootJoint.FREE_FLYER),
    "talos": KnownRobot("talos_data/robots/talos_reduced.urdf", RootJoint.FREE_FLYER),
}


def example_robot_data_dir() -> Path:
    """Return example-robot-data's `robots/` folder inside the installed wheel."""
    for key in ("purelib", "platlib"):
        path = Path(sysconfig.get_paths()[key]) / "cmeel.prefix/share/example-robot-data/robots"
        if path.is_dir():
            return path
    raise URDFError("example-robot-data", "the example-robot-data package is not installed")


def robot_names() -> list[str]:
    """Return the robot names a source may be: graybox's bundled URDFs (``hopper``, ...) and
    example-robot-data's (``solo12``, ...)."""
    return sorted({*bundled_urdfs(), *EXAMPLE_ROBOTS})


def example_robot_file(name: str) -> Path | None:
    """Return example-robot-data's only URDF file named ``<name>.urdf`` (``z1``, ``xarm7``,
    ``a1``, ...), or None (not installed, no such file, or several)."""
    if not name or "/" in name or name.startswith("."):
        return None
    try:
        hits = sorted(example_robot_data_dir().rglob(f"{name}.urdf"))
    except URDFError:
        return None
    return hits[0] if len(hits) == 1 else None


def resolve(source: str | Path) -> tuple[Path, str | None]:
    """Return (URDF path, natural root joint) for a path, a bundled URDF's name (fixed base;
    the planar robots carry their root chain), an example-robot-data name of
    :data:`EXAMPLE_ROBOTS`, or the stem of any other example-robot-data URDF (fixed base unless
    ``--root-joint free_flyer``).

    Raises:
        URDFError: the path does not exist and is not a known robot name.
    """
    text = str(source)
    path = Path(text).expanduser()
    if path.is_file():
        return path.resolve(), None
    if text in EXAMPLE_ROBOTS:
        known = EXAMPLE_ROBOTS[text]
        return example_robot_data_dir() / known.relpath, known.root_joint
    bundled = bundled_urdfs()
    if text in bundled:
        return bundled[text], None
    found = example_robot_file(text)
    if found is not None:
        return found, None
    raise URDFError(
        text,
        f"no such file (nor a robot name: {', '.join(robot_names())}, or the name of an "
        "example-robot-data URDF file such as z1 or xarm7)",
    )


def parse_urdf(
    path: Path, root_joint: pin.JointModel | None = None
) -> tuple[pin.Model | None, str]:
    """Parse a URDF file with Pinocchio (urdfdom); return (model, "") or (None, the reason).

    urdfdom's C++ parser writes its diagnostics straight to file descriptor 2, bypassing
    Python (and breaking graybox's one-line errors). They are captured: on failure the first
    one is the returned one-line reason (else Pinocchio's message); on success they are logged
    as warnings on the "graybox" logger.
    """
    with _captured_fd2() as captured:
        try:
            model = (
                pin.buildModelFromUrdf(str(path), root_joint)
                if root_joint is not None
                else pin.buildModelFromUrdf(str(path))
            )
        except (RuntimeError, ValueError) as exc:
            model, error = None, (str(exc).strip().splitlines() or ["not a valid URDF"])[0]
    messages = _diagnostics("".join(captured))
    if model is None:
        return None, f"not a valid URDF model (urdfdom: {messages[0]})" if messages else error
    for line in messages:
        _log.warning("%s: %s", path, line)
    return model, ""


@contextlib.contextmanager
def _captured_fd2() -> Iterator[list[str]]:
    """Redirect file descriptor 2 into a temporary file; the yielded list gets its text at exit.

    The redirection is process-wide while it lasts (other threads' stderr lands there too).
    """
    captured: list[str] = []
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):  # no stderr to keep clean (a daemon)
        yield captured
        return
    with tempfile.TemporaryFile() as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            captured.append(sink.read().decode(errors="replace"))


def _diagnostics(text: str) -> list[str]:
    """Return urdfdom's messages in captured text, without their "at line N in file.cpp" lines."""
    lines = [line.strip() for line in text.splitlines()]
    return [
        line.removeprefix("Error:").strip()
        for line in lines
        if line and not line.startswith("at line ")
    ]
