"""Named variants of a spec: the same system with another white box, or another residual.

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
from graybox.vocabulary import Residual, choices

WHITEBOX_VARIANTS = ("spec", "paper")
RESIDUALS = ("spec", *choices(Residual))  # "spec": the spec's [networks.nmoe] residual
RESIDUAL_KIND = "nmoe"  # the kind whose ``residual`` option --residual sets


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


def residual_of(spec: SystemSpec) -> str:
    """Return the residual the spec gives NMOE (its ``[networks.nmoe] residual``, "state"
    when unsaid, the paper's)."""
    return str(spec.networks.kinds.get(RESIDUAL_KIND, {}).get("residual", Residual.STATE))


def with_residual(spec: SystemSpec, residual: str) -> SystemSpec:
    """Return ``spec`` whose NMOE uses ``residual`` ("spec": the spec's own, unchanged)."""
    if residual not in RESIDUALS:
        raise UsageError(f"unknown residual {residual!r}; choose one of {', '.join(RESIDUALS)}")
    if residual == "spec" or residual == residual_of(spec):
        return spec
    kinds = dict(spec.networks.kinds)
    kinds[RESIDUAL_KIND] = {**kinds.get(RESIDUAL_KIND, {}), "residual": residual}
    networks = dataclasses.replace(spec.networks, kinds=kinds)
    return dataclasses.replace(
        spec, networks=networks, hash=content_hash(spec.hash, f"residual={residual}", length=16)
    )
