"""A run folder's copy of its spec: what a saved model is rebuilt from, kept beside it.

A saved model (``models/<kind>.pt``) holds weights and a *recipe*: how to rebuild the module
they fit. Rebuilt from the spec's original files, a model changes when they change (an
edited spec once moved a loaded model's test RMSE from 0.592 to 0.846) and breaks when they
move. So a sysid run copies them into ``<run>/spec/`` and the recipe names the copy:

- a spec's TOML and its URDF, byte for byte, in their relative layout (below the folder the
  two have in common), so the TOML's relative ``urdf`` path names the copied URDF;
- a URDF-only run's URDF.

Mesh files are not copied: a model reads none (Pinocchio builds the kinematic tree, yourdfpy
reads collision spheres), and the copied URDF keeps the source's mesh references as written.

On load every copied file's SHA-256 is checked against the recipe, and a recipe without a copy
(a run of an older graybox, or a model saved by hand) is checked by the spec's content hash;
a mismatch is refused (:class:`RunFolderMismatch`).
"""

from __future__ import annotations

import hashlib
import os
import tomllib
from pathlib import Path

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError
from graybox.spec.schema import SystemSpec

COPY_DIR = "spec"  # <run>/spec/: the copied files


class RunFolderMismatch(GrayboxError):
    """A saved model's files differ from those it was saved with."""


def sha256(path: Path) -> str:
    """Return the SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def write_copy(spec: SystemSpec, run: Path) -> dict:
    """Copy ``spec``'s files into ``run/spec/``; return the recipe's ``copy`` entry.

    Returns:
        ``{"spec": the TOML's path in the run (None for a URDF-only spec), "urdf": the URDF's
        (None where the TOML names its URDF by an absolute path: that file is then read, and
        guarded by the spec's hash), "sha256": {path in the run: SHA-256}}``; paths relative
        to ``run``, POSIX style.
    """
    toml, urdf = _sources(spec)
    digests = {}
    for name, source in ((toml, spec.path), (urdf, spec.urdf)):
        if name is None:
            continue
        target = Path(run) / name
        target.parent.mkdir(parents=True, exist_ok=True)
        data = Path(source).read_bytes()
        atomic_write(target, lambda fh, data=data: fh.write(data))
        digests[name] = hashlib.sha256(data).hexdigest()
    return {"spec": toml, "urdf": urdf, "sha256": digests}


def _sources(spec: SystemSpec) -> tuple[str | None, str | None]:
    """Return the paths in the run of the spec's TOML and URDF copies (see write_copy)."""
    if not spec.path:
        return None, f"{COPY_DIR}/{Path(spec.urdf).name}"
    toml, urdf = os.path.abspath(spec.path), os.path.normpath(spec.urdf)
    with open(toml, "rb") as fh:
        written = tomllib.load(fh).get("urdf", "")
    if os.path.isabs(written):
        return f"{COPY_DIR}/{Path(toml).name}", None
    root = os.path.commonpath([os.path.dirname(toml), os.path.dirname(urdf)])
    toml_copy, urdf_copy = (
        f"{COPY_DIR}/{Path(os.path.relpath(p, root)).as_posix()}" for p in (toml, urdf)
    )
    return toml_copy, urdf_copy


def locate(recipe: dict, run: Path | None, model: Path) -> tuple[dict, bool]:
    """Return ``recipe`` with its spec (or URDF) path at the run's checked copy, and whether
    every file it names is such a copy.

    A recipe without a copy, or whose run folder lacks it (the ``.pt`` file was moved out of
    its run), is returned as it is (``False``): its original files are then checked by
    :func:`check_hash`.

    Raises:
        RunFolderMismatch: a copied file differs from the one the run saved, or is missing.
    """
    copy = recipe.get("copy")
    if not copy or run is None or not (run / COPY_DIR).is_dir():
        return recipe, False
    for name, digest in copy["sha256"].items():
        path = run / name
        if not path.is_file():
            raise RunFolderMismatch(f"{model}: its run's copy {path} is missing: refusing to load")
        if sha256(path) != digest:
            raise RunFolderMismatch(
                f"{model}: {path} is not the file the run saved (SHA-256 {sha256(path)[:12]}, "
                f"saved {digest[:12]}; edited since?): refusing to load"
            )
    key = "spec" if copy["spec"] else "urdf"
    return {**recipe, key: str(run / copy[key])}, copy["urdf"] is not None


def check_hash(spec: SystemSpec, recipe: dict, model: Path) -> None:
    """Raise RunFolderMismatch unless the rebuilt ``spec`` has the hash the run saved (recipes
    that saved none pass)."""
    saved = recipe.get("spec_hash")
    if saved is not None and spec.hash != saved:
        source = spec.path or spec.urdf
        raise RunFolderMismatch(
            f"{model}: {source} changed since the run (spec hash {spec.hash}, the run's "
            f"{saved}): refusing to load; restore it, or fit again"
        )
