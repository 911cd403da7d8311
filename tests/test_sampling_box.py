"""The samplers' shared reading of ``[sampling]``: checked ranges and the input box."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from graybox.data.sampling_box import bounds, check_ranges, input_box
from graybox.errors import SpecError
from graybox.sim import Simulator
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]


def test_check_ranges_names_the_unknown_or_missing_joint():
    """An unknown joint names its dotted key, a missing one its table; a solved joint needs
    no range."""
    spec = load_spec(REPO / "models" / "reacher.toml")
    joints = ("a", "b")
    with pytest.raises(SpecError) as err:
        check_ranges(spec, {"a": (0, 1), "c": (0, 1)}, "q", joints)
    assert err.value.key == "sampling.q.c"
    with pytest.raises(SpecError, match="no range for joint 'b'") as err:
        check_ranges(spec, {"a": (0, 1)}, "v", joints)
    assert err.value.key == "sampling.v"
    check_ranges(spec, {"a": (0, 1)}, "q", joints, solved="b")


def test_input_box_shrinks_sampling_u_about_its_centre():
    """The box is centre ± input_scale · half-width of each actuated joint's sampling.u."""
    spec = load_spec(REPO / "models" / "hopper.toml")
    lo, hi = input_box(spec)
    s = spec.sampling
    for i, joint in enumerate(spec.actuated_joints):
        a, b = s.u[joint]
        c, h = 0.5 * (a + b), 0.5 * (b - a)
        assert (lo[i], hi[i]) == pytest.approx((c - s.input_scale * h, c + s.input_scale * h))
    assert bounds({}, ("x",))[0].tolist() == [0.0]


def test_frame_radii_are_each_contact_body_s_largest_sphere():
    """Simulator.frame_radii gives the largest first geom size of each contact frame's body,
    as MuJoCo's model holds it (0 where a body has no geom)."""
    sim = Simulator(load_spec(REPO / "models" / "hopper.toml"))
    m = sim.model
    for body, r in zip(sim.frame_bodies, sim.frame_radii()):
        geoms = np.flatnonzero(m.geom_bodyid == body)
        assert r == (m.geom_size[geoms, 0].max() if geoms.size else 0.0)
    assert len(sim.frame_radii()) == len(sim.spec.contact_frames)
