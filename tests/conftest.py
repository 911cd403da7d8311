"""Shared fixtures: robots are loaded (and their symbolic functions built) once per session."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest

from graybox.cache import cache_root

REPO = Path(__file__).resolve().parents[1]
URDF = REPO / "urdf"
_USER_NATIVE = cache_root() / "native"  # the user's extension builds (see tmp_cache_with_extension)


@cache
def load_robot(source: str):
    """Return a session-cached Robot for an example-robot-data name or a project URDF stem
    (graybox's own lookup: a name before a bundled file, so solo12 is the floating original)."""
    from graybox.robot import Robot

    return Robot.from_urdf(source)


@pytest.fixture
def rng():
    """A seeded generator, fresh for each test."""
    return np.random.default_rng(1234)


@pytest.fixture
def tmp_cache(tmp_path, monkeypatch):
    """An empty, temporary graybox cache (``GRAYBOX_CACHE``): for tests that build or damage
    cached libraries. Nothing in it is shared, not even the Pinocchio extension."""
    root = tmp_path / "graybox-cache"
    root.mkdir()
    monkeypatch.setenv("GRAYBOX_CACHE", str(root))
    return root


@pytest.fixture
def tmp_cache_with_extension(tmp_cache):
    """A temporary graybox cache that shares only the Pinocchio extension with the user's cache.

    Compiled kernels (``ops/``) land in the temporary folder, so a test may damage them
    without touching the user's cache. The extension (``native/``: about 3 minutes and 80 MB
    per pin/casadi version) is not rebuilt per test: ``native/`` is a symlink to the user's
    ``native/`` folder, resolved when this module was imported (before any test changed
    ``GRAYBOX_CACHE``). graybox checks that library against its manifest before loading it,
    and builds it there only if it is missing or damaged, as any graybox run would.
    """
    _USER_NATIVE.mkdir(parents=True, exist_ok=True)
    (tmp_cache / "native").symlink_to(_USER_NATIVE, target_is_directory=True)
    return tmp_cache


def pendulum_samples(n: int):
    """Return (ParameterSet with the masses, its c op, x, u, x_next) of ``n`` uniform samples
    (seed 0) of the double pendulum's nominal 10 ms step, and the torch generator that drew
    them (for any noise a test adds)."""
    import math

    import torch

    from graybox.torchop import to_torch

    robot = load_robot("double_pendulum")
    ps = robot.parameters(masses=True)
    op = to_torch(robot.step(0.01, robot.joint_names, params=ps), backend="c")
    g = torch.Generator().manual_seed(0)
    q = (2 * torch.rand(n, 2, generator=g, dtype=torch.float64) - 1) * math.pi
    v = (2 * torch.rand(n, 2, generator=g, dtype=torch.float64) - 1) * 2
    u = 2 * torch.rand(n, 2, generator=g, dtype=torch.float64) - 1
    x = torch.cat([q, v], 1)
    with torch.no_grad():
        x_next = op(x, u, torch.tensor(ps.theta_nominal))
    return ps, op, x, u, x_next, g
