"""Identifiability targets (issue 19, items 1-2): the UR5 at 2048 samples with a known truth.

Run: .venv/bin/python benchmarks/identifiability.py [--n-train 2048] [--n-test 4096]
     [--seed 0] [--out results/identifiability]

The arm is models/ur5.toml with the first link's mass trainable as well (``mass:shoulder_link``,
which the spec leaves out because it trades with the pan drive's armature: the structurally
tied pair the target asks to be flagged). One graybox ``identify`` fits MWB, LS (its default:
the physically consistent solve) and plain LS (``ls_plain``, LS with ``consistent = false``
as a kind of this script only) on uniform samples; a second fits LS both ways on
models/ur5_actuators.toml (effects outside the class), which decided LS's default; a third
fits MWB and LS on the arm without MuJoCo's frictionloss (a diagnostic of the damping's
coverage). Reports are
written as JSON under ``--out`` and reused. It prints, per model, each joint's true damping
(the simulator's), the identified value ± std and whether the truth lies within ±2 std; the
flags on mass:shoulder_link / armature:shoulder_pan_joint; the uncertainty's seconds
against the fit's; and one line per target: holds or FAILS.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
from pathlib import Path

import numpy as np

from graybox.cache import content_hash
from graybox.data import collect
from graybox.fit import default_fit_config
from graybox.kinds import ls
from graybox.kinds.ls_consistent import pseudo_inertia
from graybox.kinds.registry import ModelKind, registered
from graybox.spec import load_spec, spec_path
from graybox.sysid.files import write_json_atomic
from graybox.sysid.pipeline import identify

REPO = Path(__file__).resolve().parents[1]
TIED = ("mass:shoulder_link", "armature:shoulder_pan_joint")
INSIDE_AT_LEAST = 4  # of 6 joints: true damping within identified ± 2 std
COST_AT_MOST = 0.2  # uncertainty seconds / fit seconds
MAX_LISTED = 8  # a longer list of unidentifiable parameters is printed as its count

PLAIN = ModelKind(
    name="ls_plain",
    label="LS-plain",
    uses_white_box=False,
    build=ls.build,
    train=lambda model, ws: ls.fit_least_squares(model, ws, consistent=False),
    applies=ls.applies,
)


def tied_spec(system: str, dry_friction: bool = True):
    """Return the system's spec with mass:shoulder_link trainable too (its own hash); without
    ``dry_friction``, the simulator's joints have no frictionloss (a diagnostic: the white
    box's smoothed Coulomb term no longer meets MuJoCo's soft friction constraint)."""
    spec = load_spec(spec_path(system))
    masses = ("shoulder_link", *spec.parameters.masses)
    spec = dataclasses.replace(
        spec,
        parameters=dataclasses.replace(spec.parameters, masses=masses),
        hash=content_hash(spec.hash, "masses+shoulder_link", length=16),
    )
    if dry_friction:
        return spec
    effects = dataclasses.replace(
        spec.effects, frictionloss=dict.fromkeys(spec.actuated_joints, 0.0)
    )
    return dataclasses.replace(
        spec, effects=effects, hash=content_hash(spec.hash, "frictionloss=0", length=16)
    )


def run(system, kinds, n_train, n_test, seed, out: Path, dry_friction: bool = True) -> dict:
    """Return the report of one identification (from its JSON if it was run before)."""
    spec = tied_spec(system, dry_friction)
    path = out / f"{system}-{spec.hash}-{'-'.join(kinds)}-n{n_train}-seed{seed}.json"
    if path.is_file():
        return json.loads(path.read_text())
    train = collect(spec, n_train, seed=seed)
    test = collect(spec, n_test, seed=10_000 + seed)
    with registered(PLAIN) if "ls_plain" in kinds else contextlib.nullcontext():
        report = identify(
            spec, train, test, kinds, seed=seed, config=default_fit_config(n_train, seed)
        ).report
    payload = report.to_dict()
    write_json_atomic(path, payload)
    return payload


def damping_lines(kind: str, entry: dict) -> tuple[list[str], int]:
    """Per joint: true damping, identified ± std, inside ±2 std; and how many are inside."""
    lines, inside = [], 0
    for name, row in entry["parameters"].items():
        if not name.startswith("damping:"):
            continue
        std, true, value = row.get("std"), row["true"], row["identified"]
        ok = std is not None and true is not None and abs(value - true) <= 2 * std
        inside += ok
        spread = f"{value:8.4f} ± {std:.2g}" if std is not None else f"{value:8.4f} (not ident.)"
        lines.append(
            f"  {kind:<14} {name:<30} true {true:6.3f}  identified {spread:<20} "
            f"|error| / std {abs(value - true) / std if std else float('nan'):6.2f}  "
            f"{'inside' if ok else 'OUTSIDE'} ±2 std"
        )
    return lines, inside


def flag_lines(kind: str, entry: dict) -> tuple[list[str], bool]:
    """Whether the tied pair (or, for LS, the first link's columns) is flagged, and where."""
    ident = entry["identifiability"]
    names = list(entry["parameters"])
    first = [n for n in names if n in TIED or n.startswith("pi:shoulder_link:")]
    flagged = [n for n in first if n in ident["unidentifiable"]]
    together = any(all(n in c["loadings"] for n in TIED) for c in ident["combinations"])
    unknown = ident["unidentifiable"]
    listed = ", ".join(unknown) if len(unknown) <= MAX_LISTED else f"{len(unknown)} parameters"
    lines = [
        f"  {kind:<14} rank {ident['rank']}/{len(names)}, condition number "
        f"{ident['condition_number']:.3g}; not identifiable: {listed}"
    ]
    for c in ident["combinations"]:
        if next(iter(c["loadings"])) in first:  # led by the first link or the pan armature
            terms = " ".join(f"{w:+.2f} {n}" for n, w in c["loadings"].items())
            lines.append(f"  {kind:<14} combination (s = {c['singular_value']:.2g}): {terms}")
    both = all(n in flagged for n in TIED if n in names)
    ok = both and (together or not all(n in names for n in TIED))
    lines.append(f"  {kind:<14} first link / pan armature flagged: {', '.join(flagged) or 'none'}")
    if entry.get("base_parameters"):
        base = entry["base_parameters"]
        pan = [
            p["combination"]
            for p in base["parameters"]
            if "armature:shoulder_pan" in p["combination"]
        ]
        lines.append(
            f"  {kind:<14} base parameters: {base['rank']} of {base['n_columns']} columns; "
            f"the pan armature's: {'; '.join(pan)[:160] or 'none'}"
        )
    return lines, ok


def invalid_bodies(entry: dict) -> int:
    """Return how many identified bodies have a pseudo-inertia that is not positive
    semidefinite (below -1e-9 of its largest eigenvalue)."""
    values = {n: r["identified"] for n, r in entry["parameters"].items() if n.startswith("pi:")}
    bodies = sorted({n.split(":")[1] for n in values})
    count = 0
    for body in bodies:
        eig = np.linalg.eigvalsh(
            pseudo_inertia(np.array([values[f"pi:{body}:{k}"] for k in range(10)]))
        )
        count += eig.min() < -1e-9 * eig.max()
    return count


def summary(reports: dict[str, dict]) -> list[str]:
    """The table and the target lines of the runs."""
    lines = []
    main = reports["ur5"]
    lines.append(
        f"ur5 (+ mass:shoulder_link), {main['n_train']} training samples, seed {main['seed']}"
    )
    lines.append("damping per joint (truth: the simulator's):")
    verdicts = []
    for kind, entry in main["models"].items():
        rows, inside = damping_lines(kind, entry)
        lines += rows
        lines.append(f"  {kind:<14} inside ±2 std on {inside}/6 joints")
        if kind == "mwb":
            verdicts.append(("mwb: true damping inside ±2 std on >= 4 of 6 joints", inside >= 4))
    lines.append("identifiability:")
    for kind, entry in main["models"].items():
        rows, ok = flag_lines(kind, entry)
        lines += rows
        if kind == "mwb":
            verdicts.append(("mwb: mass:shoulder_link and armature:shoulder_pan_joint flagged", ok))
    lines.append("cost (uncertainty and identifiability against the fit):")
    for kind, entry in main["models"].items():
        ratio = entry["uncertainty_seconds"] / entry["fit_seconds"]
        lines.append(
            f"  {kind:<14} uncertainty {entry['uncertainty_seconds']:.2f} s, fit "
            f"{entry['fit_seconds']:.2f} s, ratio {ratio:.3f}"
        )
        if kind == "mwb":
            verdicts.append((f"mwb: uncertainty <= {COST_AT_MOST:.0%} of the fit's time", ratio))
    lines.append("distance of each fit to its Gauss–Newton optimum (largest step, in std):")
    for system, report in reports.items():
        for kind, entry in report["models"].items():
            lines.append(f"  {system:<26} {kind:<14} {entry['distance_to_optimum']:.3g}")
    lines.append("dry friction (MuJoCo's frictionloss, a soft constraint) identified vs true:")
    for kind, entry in main["models"].items():
        rows = [r for n, r in entry["parameters"].items() if n.startswith("friction:")]
        found = ", ".join(f"{r['identified']:.3f}" for r in rows)
        lines.append(f"  {kind:<14} true {rows[0]['true']:.3f}; identified {found}")
    diagnostic = reports.get("ur5 without frictionloss")
    if diagnostic is not None:
        lines.append("diagnostic, the same arm without frictionloss in the simulator:")
        for kind, entry in diagnostic["models"].items():
            rows, inside = damping_lines(kind, entry)
            lines += rows
            lines.append(f"  {kind:<14} inside ±2 std on {inside}/6 joints")
    lines.append("LS plain vs consistent (which should be LS's default):")
    for system, report in reports.items():
        for k in ("ls_plain", "ls"):
            if k in report["models"]:
                m = report["models"][k]
                lines.append(
                    f"  {system:<26} {k:<14} test RMSE {m['test_rmse']:.5g}  fit "
                    f"{m['fit_seconds']:.2f} s  invalid bodies {invalid_bodies(m)}"
                )
    for what, value in verdicts:
        ok = value <= COST_AT_MOST if isinstance(value, float) else value
        extra = f" ({value:.3f})" if isinstance(value, float) else ""
        lines.append(f"target {what}: {'holds' if ok else 'FAILS'}{extra}")
    return lines


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-train", type=int, default=2048)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=str(REPO / "results" / "identifiability"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    reports = {
        "ur5": run("ur5", ["mwb", "ls", "ls_plain"], args.n_train, args.n_test, args.seed, out),
        "ur5_actuators": run(
            "ur5_actuators", ["ls", "ls_plain"], args.n_train, args.n_test, args.seed, out
        ),
        "ur5 without frictionloss": run(
            "ur5", ["mwb", "ls"], args.n_train, args.n_test, args.seed, out, dry_friction=False
        ),
    }
    text = "\n".join(summary(reports))
    print(text)
    (out / "summary.txt").write_text(text + "\n")


if __name__ == "__main__":
    main()
