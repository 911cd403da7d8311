"""The files of a sysid run: report.json, saved models and identified.urdf (the I/O edge).

Every write is atomic (:func:`graybox.atomic.atomic_write`).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import torch

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError


def write_json_atomic(path: Path, payload: dict) -> None:
    """Write ``payload`` as JSON to ``path`` atomically."""
    text = json.dumps(_plain(payload), indent=2, sort_keys=False) + "\n"
    atomic_write(path, lambda fh: fh.write(text), text=True)


def _plain(obj):
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        return float(obj) if math.isfinite(float(obj)) else None
    if isinstance(obj, np.integer):
        return int(obj)
    return obj


def save_model(path: Path, kind: str, model: torch.nn.Module, recipe: dict) -> None:
    """Save a fitted model (state_dict plus how to rebuild it) atomically."""
    from graybox._version import __version__
    from graybox.fit import save_atomic

    save_atomic(
        {
            "format": 1,
            "graybox_version": __version__,
            "kind": kind,
            "recipe": recipe,
            "nx": model.nx,
            "nu": model.nu,
            "state_dict": model.state_dict(),
        },
        path,
    )


def run_recipe(spec, run: Path) -> dict:
    """Copy what rebuilds ``spec``'s models into ``run/spec/`` and return the recipe that
    names the copy (see :mod:`graybox.sysid.spec_copy`), for :func:`save_model`."""
    from graybox.sysid.load import recipe
    from graybox.sysid.spec_copy import write_copy

    return {**recipe(spec), "copy": write_copy(spec, run)}


def write_identified_urdf(
    src: str, dst: Path, params, physical: np.ndarray, dynamics: dict | None = None
) -> None:
    """Write the URDF with identified masses and lengths through yourdfpy.

    ``dynamics`` maps a joint to its ``(damping, friction)``, written as the joint's
    ``<dynamics damping="..." friction="..."/>`` (the white box's drive terms).

    A parameter names a Pinocchio body: its link plus every link fused to it by fixed joints.
    A mass ratio r scales the mass and inertia tensor of each of those links; a length ratio s
    scales the origins of the joints leaving them (moving and fixed), their inertial origins,
    and their inertia tensors by s^2: the same maps as the white box
    (graybox.robot.parameters).

    Mesh references keep the source's meaning without naming this machine: URIs
    (``package://...``) and absolute paths as written, relative paths re-based from the
    source's folder to ``dst``'s (yourdfpy's default handler would write absolute paths).
    """
    import yourdfpy

    try:
        urdf = yourdfpy.URDF.load(
            src,
            filename_handler=_mesh_reference(Path(src).parent, Path(dst).parent),
            load_meshes=False,
            build_scene_graph=False,
            build_collision_scene_graph=False,
            load_collision_meshes=False,
        )
    except Exception as exc:  # yourdfpy raises many kinds
        raise GrayboxError(f"cannot read {src} with yourdfpy: {exc}") from exc
    robot = urdf.robot
    links = {link.name: link for link in robot.links}
    for name, kind, nominal, value in zip(params.names, params.kinds, params.nominal, physical):
        if kind not in ("mass", "length"):
            continue
        body = _fused_links(robot, name.split(":", 1)[1])
        ratio = float(value / nominal)
        for link_name in body:
            inertial = links[link_name].inertial
            if inertial is None:
                continue
            if kind == "mass":
                inertial.mass = float(inertial.mass) * ratio
                inertial.inertia = np.asarray(inertial.inertia) * ratio
            else:
                if inertial.origin is not None:
                    inertial.origin = _scaled_origin(inertial.origin, ratio)
                inertial.inertia = np.asarray(inertial.inertia) * ratio**2
        if kind == "length":
            for joint in robot.joints:
                if joint.parent in body and joint.origin is not None:
                    joint.origin = _scaled_origin(joint.origin, ratio)
    for joint in robot.joints:
        if dynamics and joint.name in dynamics:
            damping, friction = dynamics[joint.name]
            joint.dynamics = yourdfpy.Dynamics(damping=float(damping), friction=float(friction))
    from lxml import etree

    xml = etree.tostring(
        urdf.write_xml(), xml_declaration=True, pretty_print=True, encoding="UTF-8"
    )
    atomic_write(dst, lambda fh: fh.write(xml))


def _mesh_reference(src_dir: Path, dst_dir: Path):
    """Return yourdfpy's filename handler for :func:`write_identified_urdf`'s mesh paths."""

    def handle(filename: str) -> str:
        if "://" in filename or Path(filename).is_absolute():
            return filename
        return os.path.relpath(Path(src_dir).resolve() / filename, Path(dst_dir).resolve())

    return handle


def _fused_links(robot, link: str) -> set[str]:
    """Return ``link`` and every link attached to it through fixed joints (one body)."""
    body, frontier = {link}, [link]
    while frontier:
        parent = frontier.pop()
        for joint in robot.joints:
            if joint.parent == parent and joint.type == "fixed" and joint.child not in body:
                body.add(joint.child)
                frontier.append(joint.child)
    return body


def _scaled_origin(origin, ratio: float) -> np.ndarray:
    out = np.array(origin, dtype=float)
    out[:3, 3] *= ratio
    return out
