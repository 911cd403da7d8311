"""The learned half's targets (the residual issue): NMOE with each residual against MWB, BB
and MBB, median over seeds, on 4096-sample uniform test sets (and the on-policy set where the
system has a task).

Run: .venv/bin/python benchmarks/residual_targets.py [--systems hopper_actuators,...]
     [--sizes 256,2048] [--seeds 0,1,2] [--residuals state,actuator] [--n-test 4096]
     [--out results/residual_targets]

Every (system, residual, size, seed) is graybox's default ``identify`` on uniform samples;
the kinds are ``nmoe`` (with that residual) beside ``mwb`` (its warm start, reused), and,
once per (system, size, seed), ``bb`` and ``mbb``. Reports are written as JSON under
``--out`` and reused, so the script resumes. It prints one line per target: holds or fails,
with the numbers.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import numpy as np

from graybox.data import collect
from graybox.fit import default_fit_config
from graybox.kinds import check_kinds
from graybox.spec import load_spec, spec_path, with_residual
from graybox.sysid.files import write_json_atomic
from graybox.sysid.pipeline import identify

OUT_OF_CLASS_AT = {2048: 0.5, 256: 0.8}  # NMOE <= ratio x MWB on an out-of-class truth


def run_one(system, residual, n_train, n_test, seed, out: Path, black_boxes: bool) -> dict:
    """Return the report of one identification (from its JSON if it was run before)."""
    spec = with_residual(load_spec(spec_path(system)), residual)
    path = out / f"{system}-{spec.hash}-{residual}-n{n_train}-seed{seed}.json"
    if path.is_file():
        return json.loads(path.read_text())
    kinds = ["mwb", "nmoe"] + (["bb", "mbb"] if black_boxes else [])
    train = collect(spec, n_train, seed=seed)
    test = collect(spec, n_test, seed=10_000 + seed)
    config = dataclasses.replace(default_fit_config(n_train, seed))
    report = identify(spec, train, test, check_kinds(kinds), seed=seed, config=config)
    payload = report.report.to_dict()
    write_json_atomic(path, payload)
    return payload


def _median(reports: list[dict], kind: str, metric: str = "test_rmse") -> float:
    values = [r["models"][kind][metric] for r in reports if kind in r["models"]]
    return float(np.median(values)) if values else float("nan")


def _line(ok: bool, text: str) -> str:
    return f"  [{'holds' if ok else 'FAILS'}] {text}"


def summarize(results: dict, out_of_class: set[str]) -> list[str]:
    """Return the table and the target lines of ``results[(system, residual, n)] = reports``."""
    lines = []
    for (system, residual, n), reports in sorted(results.items()):
        nmoe, mwb = _median(reports, "nmoe"), _median(reports, "mwb")
        kept = sum(
            r["models"]["nmoe"].get("residual", {}).get("network") == "kept" for r in reports
        )
        secs = {k: _median(reports, k, "fit_seconds") for k in ("nmoe", "mwb")}
        lines.append(
            f"{system:<24} {residual:<9} n={n:<5} seeds={len(reports)}  NMOE {nmoe:.4g}  "
            f"MWB {mwb:.4g}  NMOE/MWB {nmoe / mwb:.3f}  network kept {kept}/{len(reports)}  "
            f"fit NMOE {secs['nmoe']:.1f} s, MWB {secs['mwb']:.1f} s"
        )
        black = [
            _median(results[(system, r, n)], k)
            for r in _residuals(results)
            for k in ("bb", "mbb")
            if (system, r, n) in results
        ]
        black = [b for b in black if np.isfinite(b)]
        if black:
            lines.append(
                _line(
                    nmoe <= 0.5 * min(black),
                    f"NMOE <= 0.5 x min(BB, MBB): {nmoe:.4g} vs {min(black):.4g}",
                )
            )
        if system in out_of_class and n in OUT_OF_CLASS_AT:
            ratio = OUT_OF_CLASS_AT[n]
            lines.append(
                _line(nmoe <= ratio * mwb, f"NMOE <= {ratio} x MWB at {n}: {nmoe / mwb:.3f}")
            )
        elif system not in out_of_class:
            lines.append(_line(nmoe <= mwb, f"in class: NMOE <= MWB: {nmoe:.4g} vs {mwb:.4g}"))
        lines.append(
            _line(
                secs["nmoe"] <= 1.5 * secs["mwb"],
                f"fit NMOE <= 1.5 x MWB: {secs['nmoe'] / secs['mwb']:.2f}",
            )
        )
    return lines


def _residuals(results: dict) -> list[str]:
    return sorted({r for _, r, _ in results})


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--systems", default="hopper_actuators,half_cheetah_actuators,ur5_actuators")
    p.add_argument("--in-class", default="", help="systems whose truth is in the white box's class")
    p.add_argument("--sizes", default="256,2048")
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--residuals", default="state,actuator")
    p.add_argument("--n-test", type=int, default=4096)
    p.add_argument("--out", default="results/residual_targets")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    systems = [s for s in args.systems.split(",") if s]
    in_class = [s for s in args.in_class.split(",") if s]
    results: dict = {}
    for system in systems + in_class:
        for n in (int(v) for v in args.sizes.split(",")):
            for i, residual in enumerate(args.residuals.split(",")):
                reports = [
                    run_one(system, residual, n, args.n_test, int(s), out, black_boxes=i == 0)
                    for s in args.seeds.split(",")
                ]
                results[(system, residual, n)] = reports
                print(f"done {system} {residual} n={n}", flush=True)
    print("\n".join(summarize(results, set(systems))))


if __name__ == "__main__":
    main()
