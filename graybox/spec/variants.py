"""Named variants of a spec: the same system with another white box.

``whitebox="paper"`` is the paper's configuration (Ahn & Sentis 2021): the per-mode
contact-projected rigid body, one explicit Euler step, no drives, no joint limits, gates on
(x, u) alone. ``"spec"`` is the spec as written (graybox's default white box for the bundled
systems). A variant has its own content hash, so its results never mix with the spec's.
"""

from __future__ import annotations

import dataclasses

from graybox.cache import content_hash
from graybox.errors import UsageError
from graybox.spec.schema import SystemSpec
from graybox.spec.whitebox_schema import WhiteBoxSpec

WHITEBOX_VARIANTS = ("spec", "paper")


def with_whitebox(spec: SystemSpec, variant: str) -> SystemSpec:
    """Return ``spec`` with the named white box (see the module docstring)."""
    if variant not in WHITEBOX_VARIANTS:
        raise UsageError(
            f"unknown white box {variant!r}; choose one of {', '.join(WHITEBOX_VARIANTS)}"
        )
    if variant == "spec" or spec.whitebox.is_paper:
        return spec
    return dataclasses.replace(
        spec,
        whitebox=WhiteBoxSpec.paper(),
        hash=content_hash(spec.hash, "whitebox=paper", length=16),
    )
