"""Shared fixtures: robots are loaded (and their symbolic functions built) once per session."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
URDF = REPO / "urdf"


@cache
def load_robot(source: str):
    """Return a session-cached Robot for an example-robot-data name or a project URDF stem."""
    from graybox.robot import Robot

    path = URDF / f"{source}.urdf"
    return Robot.from_urdf(path if path.is_file() else source)


@pytest.fixture
def rng():
    """A seeded generator, fresh for each test."""
    return np.random.default_rng(1234)
