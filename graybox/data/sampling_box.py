"""What both start-state samplers read from ``[sampling]``: checked joint ranges and the
input box (:class:`graybox.data.states.StateSampler`,
:class:`graybox.data.floating_states.FloatingSampler`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from graybox.errors import SpecError
from graybox.spec.schema import SystemSpec


def check_ranges(
    spec: SystemSpec,
    table: Mapping[str, tuple[float, float]],
    key: str,
    joints: Sequence[str],
    solved: str | None = None,
) -> None:
    """Refuse a ``sampling.<key>`` table naming a joint the robot lacks, or missing a joint
    (``solved``: a joint the sampler computes, which needs no range).

    Raises:
        SpecError: naming the dotted key.
    """
    unknown = sorted(set(table) - set(joints))
    if unknown:
        raise SpecError(spec.path, f"sampling.{key}.{unknown[0]}", "not a joint")
    needed = [j for j in joints if j not in table and j != solved]
    if needed:
        raise SpecError(spec.path, f"sampling.{key}", f"no range for joint {needed[0]!r}")


def bounds(
    table: Mapping[str, tuple[float, float]], joints: Sequence[str]
) -> tuple[np.ndarray, np.ndarray]:
    """Return the lower and upper ends of each joint's range, in ``joints`` order (a joint
    without a range gets [0, 0]), shapes (n,)."""
    lo = np.array([table.get(j, (0.0, 0.0))[0] for j in joints], dtype=float)
    hi = np.array([table.get(j, (0.0, 0.0))[1] for j in joints], dtype=float)
    return lo, hi


def input_box(spec: SystemSpec) -> tuple[np.ndarray, np.ndarray]:
    """Return the inputs' sampling box, ``sampling.u`` shrunk about its centre by
    ``sampling.input_scale``, shapes (nu,) in actuated-joint order."""
    s = spec.sampling
    lo, hi = bounds(s.u, spec.actuated_joints)
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    return centre - s.input_scale * half, centre + s.input_scale * half
