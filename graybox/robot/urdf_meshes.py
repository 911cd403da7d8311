"""Mesh references of a URDF made readable by MuJoCo's URDF import.

MuJoCo opens a URDF's collision meshes itself (it discards the visuals) and knows neither
ROS's ``package://`` URIs nor every mesh format: example-robot-data's URDFs name their meshes
``package://example-robot-data/robots/<robot>/meshes/...``, and MuJoCo stops at the first one
("Error opening file 'package:/example-robot-data/...'").

:func:`resolve_meshes` rewrites each collision ``<mesh filename>`` to the absolute path of
a file that exists. A relative path is taken from the URDF's folder. A ``package://PKG/REST`` URI is
looked for as ``<D>/PKG/REST``, as ``<D>/REST`` where ``D`` is named PKG, and then as
``<D>/<a suffix of REST>`` (a folder and the file at least; the longest first), with ``D``
each folder above the URDF (and above any ``search`` path) first, then above each entry of
``$ROS_PACKAGE_PATH`` and example-robot-data's share folder. So a robot folder copied out of
example-robot-data (``my/z1_description/urdf/z1.urdf``) finds its own
``my/z1_description/meshes``.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

MUJOCO_MESH_SUFFIXES = (".stl", ".obj", ".msh")  # the mesh files MuJoCo reads


@dataclass(frozen=True)
class ResolvedURDF:
    """A URDF's text with its meshes resolved.

    Attributes:
        text: the URDF, every kept mesh an absolute path.
        dropped: the mesh references whose ``<collision>`` element was left out
            (``drop=True`` only): not found, or a format MuJoCo does not read.
        unresolved: references left as written (``drop=False``): not found.
        needed: whether MuJoCo would fail on the file as written (a collision mesh that is
            not a file from the URDF's folder, or one that ``drop`` leaves out).
    """

    text: str
    dropped: tuple[str, ...] = ()
    unresolved: tuple[str, ...] = ()
    needed: bool = False


def resolve_meshes(urdf: str | Path, search: Sequence[str | Path] = (), drop: bool = False):
    """Return the :class:`ResolvedURDF` of the URDF file ``urdf`` (module docstring).

    Args:
        urdf: the URDF file.
        search: more files or folders whose ancestors are searched (a URDF copied away from
            its meshes, e.g. into a run folder, passes the original).
        drop: leave out the collision elements whose mesh is not found or is not a format
            MuJoCo reads (for a caller to whom that geometry is decoration: inertias come
            from ``<inertial>``); otherwise keep them as written.
    """
    path = Path(urdf)
    tree = ET.parse(path)
    roots = [path.resolve().parent, *(_folder(Path(p)) for p in search)]
    dropped, unresolved, needed = [], [], False
    for link in tree.getroot().iter("link"):
        for element in link.findall("collision"):  # MuJoCo discards the visuals unread
            mesh = element.find("geometry/mesh")
            if mesh is None or not mesh.get("filename"):
                continue
            reference = mesh.get("filename")
            needed = needed or not (path.resolve().parent / reference).is_file()
            found = find_mesh(reference, roots)
            readable = found is not None and found.suffix.lower() in MUJOCO_MESH_SUFFIXES
            if found is not None and (readable or not drop):
                mesh.set("filename", str(found))
            elif drop:
                link.remove(element)
                dropped.append(reference)
                needed = True
            else:
                unresolved.append(reference)
    text = ET.tostring(tree.getroot(), encoding="unicode")
    return ResolvedURDF(text, tuple(dropped), tuple(unresolved), needed)


def _folder(path: Path) -> Path:
    path = path.expanduser().resolve()
    return path if path.is_dir() else path.parent


def find_mesh(reference: str, roots: Sequence[Path]) -> Path | None:
    """Return the existing file a mesh reference names (module docstring), or None."""
    if reference.startswith("file://"):
        reference = reference[len("file://") :]
    if "://" not in reference:
        direct = Path(reference)
        for root in [Path("/")] if direct.is_absolute() else roots:
            candidate = root / direct
            if candidate.is_file():
                return candidate.resolve()
        return None
    scheme, _, rest = reference.partition("://")
    if scheme != "package":
        return None
    package, _, inner = rest.partition("/")
    for group in (_ancestors(roots), _ancestors(_global_roots())):  # the user's folders first
        found = _in_folders(package, inner, group)
        if found is not None:
            return found
    return None


def _in_folders(package: str, inner: str, folders: list[Path]) -> Path | None:
    """``<D>/PKG/REST``, ``<D>/REST`` for D named PKG, then the longest suffix of REST."""
    for root in folders:
        if root.name == package and (root / inner).is_file():
            return (root / inner).resolve()
        if (root / package / inner).is_file():
            return (root / package / inner).resolve()
    parts = Path(inner).parts
    for k in range(1, len(parts) - 1):  # a folder and the file at least
        suffix = Path(*parts[k:])
        for root in folders:
            if (root / suffix).is_file():
                return (root / suffix).resolve()
    return None


def _ancestors(roots: Sequence[Path]) -> list[Path]:
    out: list[Path] = []
    for root in roots:
        out += [f for f in [root, *root.parents] if f not in out]
    return out


def _global_roots() -> list[Path]:
    extra = [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    share = _example_robot_data_share()
    return [*extra, *([share] if share else [])]


def _example_robot_data_share() -> Path | None:
    from graybox.errors import URDFError
    from graybox.robot.sources import example_robot_data_dir

    try:
        return example_robot_data_dir().parent.parent  # .../share: holds example-robot-data/
    except URDFError:
        return None
