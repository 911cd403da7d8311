"""Resolve a robot source (a URDF path or an example-robot-data name) to a URDF file."""

from __future__ import annotations

import sysconfig
from dataclasses import dataclass
from pathlib import Path

from graybox.errors import URDFError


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
    "solo12": KnownRobot("solo_description/robots/solo12.urdf", "free_flyer"),
    "go1": KnownRobot("go1_description/urdf/go1.urdf", "free_flyer"),
    "talos": KnownRobot("talos_data/robots/talos_reduced.urdf", "free_flyer"),
}


def example_robot_data_dir() -> Path:
    """Return example-robot-data's `robots/` folder inside the installed wheel."""
    for key in ("purelib", "platlib"):
        path = Path(sysconfig.get_paths()[key]) / "cmeel.prefix/share/example-robot-data/robots"
        if path.is_dir():
            return path
    raise URDFError("example-robot-data", "the example-robot-data package is not installed")


def resolve(source: str | Path) -> tuple[Path, str | None]:
    """Return (URDF path, natural root joint) for a path or an example-robot-data name.

    Raises:
        URDFError: the path does not exist and is not a known robot name.
    """
    text = str(source)
    if text in EXAMPLE_ROBOTS:
        known = EXAMPLE_ROBOTS[text]
        return example_robot_data_dir() / known.relpath, known.root_joint
    path = Path(text).expanduser()
    if not path.is_file():
        names = ", ".join(sorted(EXAMPLE_ROBOTS))
        raise URDFError(text, f"no such file (nor an example-robot-data name: {names})")
    return path.resolve(), None
