"""Outputs of a sysid run: report.json, the stdout table, identified.urdf and saved models.

``report.json`` schema (see also the README):

    {"system": str, "graybox_version": str, "n_train": int, "n_test": int, "seed": int,
     "backend": "c" | "torch", "modes": [mode names], "dropped_nonfinite": int,
     "interrupted": kind (only if Ctrl-C stopped a fit),
     "models": {kind: {"test_rmse": float, "test_rmse_normalized": float,
                       "test_rmse_per_mode": {mode: float}, "fit_seconds": float,
                       "n_params": int, "epochs": int, "best_epoch": int,
                       "stopped_reason": str, "val_rmse": [float per epoch],
                       "gate_accuracy": float (mixtures, with labels),
                       "white_box_share": {mode expert: mean g}, (nmoe)
                       "white_box_share_per_mode": {mode: mean g on its samples}, (nmoe)
                       "parameters": {name: {nominal, initial, identified, true, ...}}}}}
"""

from __future__ import annotations

import json
import math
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


def format_table(report: dict) -> str:
    """Return the per-model results as an aligned text table."""
    modes = report["modes"]
    head = f"{'model':<6} {'test RMSE':>10} {'params':>8} {'fit [s]':>8} {'epochs':>6}  " + \
        " ".join(f"{m[:9]:>9}" for m in modes) + "  gate acc."
    lines = [f"{report['system']}: {report['n_train']} training samples, "
             f"{report['n_test']} test samples, seed {report['seed']} (per-mode: test RMSE)", head]
    for kind, e in report["models"].items():
        per_mode = " ".join(f"{e['test_rmse_per_mode'].get(m, float('nan')):>9.4g}" for m in modes)
        gate = f"{e['gate_accuracy']:.3f}" if "gate_accuracy" in e else "-"
        lines.append(f"{kind:<6} {e['test_rmse']:>10.4g} {e['n_params']:>8} "
                     f"{e['fit_seconds']:>8.1f} {e['epochs']:>6}  {per_mode}  {gate:>9}")
    for kind, e in report["models"].items():
        for name, row in e.get("parameters", {}).items():
            true = row["true"]
            extra = (f"  true {true:.4g}  rel. error {row['relative_error_initial']:.1%} -> "
                     f"{row['relative_error_identified']:.1%}"
                     if true is not None and "relative_error_initial" in row else "")
            lines.append(f"  {kind} {name:<22} initial {row['initial']:.4g} -> identified "
                         f"{row['identified']:.4g}{extra}")
    return "\n".join(lines)


def save_model(path: Path, kind: str, model: torch.nn.Module, recipe: dict) -> None:
    """Save a fitted model (state_dict plus how to rebuild it) atomically."""
    from graybox._version import __version__
    from graybox.fit import save_atomic

    save_atomic({"format": 1, "graybox_version": __version__, "kind": kind, "recipe": recipe,
                 "nx": model.nx, "nu": model.nu, "state_dict": model.state_dict()}, path)


def write_identified_urdf(src: str, dst: Path, params, physical: np.ndarray) -> None:
    """Write the URDF with identified masses and lengths through yourdfpy.

    A parameter names a Pinocchio body: its link plus every link fused to it by fixed joints.
    A mass ratio r scales the mass and inertia tensor of each of those links; a length ratio s
    scales the origins of the joints leaving them (moving and fixed), their inertial origins,
    and their inertia tensors by s^2: the same maps as the white box
    (graybox.robot.parameters).
    """
    import yourdfpy

    try:
        urdf = yourdfpy.URDF.load(src, load_meshes=False, build_scene_graph=False,
                                  build_collision_scene_graph=False, load_collision_meshes=False)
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
    from lxml import etree

    xml = etree.tostring(urdf.write_xml(), xml_declaration=True, pretty_print=True,
                         encoding="UTF-8")
    atomic_write(dst, lambda fh: fh.write(xml))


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
