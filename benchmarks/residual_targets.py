"""The learned half's targets (the residual issue): NMOE with each residual against MWB, BB
and MBB, median over seeds, on 4096-sample uniform test sets (and the on-policy set where the
system has a task).

Run: .venv/bin/python benchmarks/residual_targets.py [--systems hopper_actuators,...]
     [--in-class hopper,...] [--sizes 256,2048] [--seeds 0,1,2]
     [--residuals state,force,actuator,auto] [--n-test 4096] [--out results/residual_targets]

Every (system, size, seed) is one graybox ``identify`` on uniform samples with the kinds
``mwb``, ``nmoe_<residual>`` for each residual (NMOE with that residual, registered by this
script as a kind of its own, so all of them warm-start from the one MWB of the run), ``bb``
and ``mbb``. Reports are written as JSON under ``--out`` and reused, so the script resumes.
It prints the medians and one line per target of the residual issue: holds or FAILS, with
the numbers (``--systems``: truths outside the white box's class; ``--in-class``: inside).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
from pathlib import Path
from types import MappingProxyType

import numpy as np
from sysid_targets import onpolicy  # the same on-policy test sets, one per spec

from graybox.data import collect
from graybox.fit import default_fit_config
from graybox.kinds import check_kinds, get
from graybox.kinds.options import kind_options
from graybox.kinds.registry import ModelKind, registered
from graybox.spec import resolve_spec
from graybox.sysid.files import write_json_atomic
from graybox.sysid.pipeline import identify

OUT_OF_CLASS_AT = {2048: 0.5, 256: 0.8}  # NMOE <= ratio x MWB on an out-of-class truth


def residual_kind(residual: str) -> ModelKind:
    """Return NMOE with ``residual`` as a kind of its own, ``nmoe_<residual>`` (a plug-in of
    this script only), so one run fits every residual on one MWB warm start. ``auto`` keeps
    NMOE's variants: the pipeline builds it once per structure (``ctx.options``' residual)
    and keeps the lower validation error, as ``graybox sysid --residual auto`` does."""
    base = get("nmoe")

    def build(ctx):
        chosen = ctx.options["residual"]  # a variant's structure when ``residual`` is auto
        options = {**kind_options(ctx.spec, "nmoe"), "residual": chosen}
        return base.build(dataclasses.replace(ctx, options=MappingProxyType(options)))

    return ModelKind(
        name=f"nmoe_{residual}",
        label=f"NMOE-{residual}",
        uses_white_box=True,
        build=build,
        options={**base.options, "residual": residual},
        warm_start=base.warm_start,
        reuses=base.reuses,
        choices=base.choices,
        variants=base.variants,
    )


def run_one(system, residuals, n_train, n_test, seed, out: Path) -> dict:
    """Return the report of one identification (from its JSON if it was run before): MWB,
    NMOE with each residual (kinds ``nmoe_<residual>``), BB and MBB."""
    spec = resolve_spec(system)  # a bundled name or a TOML file
    path = out / f"{spec.name}-{spec.hash}-n{n_train}-seed{seed}.json"
    if path.is_file():
        return json.loads(path.read_text())
    train = collect(spec, n_train, seed=seed)
    test = collect(spec, n_test, seed=10_000 + seed)
    tests = {"onpolicy": onpolicy(spec, out)} if spec.reward.terms and ONPOLICY else {}
    config = default_fit_config(n_train, seed)
    plugins = [residual_kind(r) for r in residuals]
    with contextlib.ExitStack() as stack:
        for kind in plugins:
            stack.enter_context(registered(kind))
        kinds = ["mwb", *(k.name for k in plugins), "bb", "mbb"]
        result = identify(
            spec,
            train,
            test,
            check_kinds(kinds),
            seed=seed,
            config=config,
            progress=False,
            tests=tests,
        )
    payload = result.report.to_dict()
    write_json_atomic(path, payload)
    return payload


ONPOLICY = True


def _median(reports: list[dict], kind: str, metric: str = "test_rmse") -> float:
    values = [r["models"][kind][metric] for r in reports if metric in r["models"].get(kind, {})]
    return float(np.median(values)) if values else float("nan")


def _line(ok: bool, text: str) -> str:
    return f"    [{'holds' if ok else 'FAILS'}] {text}"


def table(system: str, n: int, reports: list[dict], residuals) -> list[str]:
    """Return the medians of every kind on each test set, the residual's fate and fit times."""
    kinds = ["mwb", *(f"nmoe_{r}" for r in residuals), "bb", "mbb"]
    lines = [f"{system}  n={n}  seeds={len(reports)}"]
    for metric in ("test_rmse", "test_rmse_onpolicy"):
        if np.isnan(_median(reports, "mwb", metric)):
            continue
        cells = "  ".join(f"{k} {_median(reports, k, metric):.4g}" for k in kinds)
        lines.append(f"  {metric:<19} {cells}")
    for r in residuals:
        k = f"nmoe_{r}"
        kept = sum(x["models"][k].get("residual", {}).get("network") == "kept" for x in reports)
        lines.append(
            f"  {k:<19} /MWB {_median(reports, k) / _median(reports, 'mwb'):.3f}  network kept "
            f"{kept}/{len(reports)}  fit {_median(reports, k, 'fit_seconds'):.1f} s "
            f"(MWB {_median(reports, 'mwb', 'fit_seconds'):.1f} s)"
        )
    return lines


def targets(system, n, reports, residual, out_of_class: bool) -> list[str]:
    """Return the residual issue's target lines for NMOE with ``residual``."""
    k = f"nmoe_{residual}"
    nmoe, mwb = _median(reports, k), _median(reports, "mwb")
    black = min(_median(reports, "bb"), _median(reports, "mbb"))
    lines = [f"  targets of {k}:"]
    lines.append(_line(nmoe <= 0.5 * black, f"<= 0.5 x min(BB, MBB): {nmoe:.4g} vs {black:.4g}"))
    if out_of_class and n in OUT_OF_CLASS_AT:
        ratio = OUT_OF_CLASS_AT[n]
        lines.append(_line(nmoe <= ratio * mwb, f"<= {ratio} x MWB at {n}: {nmoe / mwb:.3f}"))
    elif not out_of_class:
        for metric in ("test_rmse", "test_rmse_onpolicy"):
            a, b = _median(reports, k, metric), _median(reports, "mwb", metric)
            if not np.isnan(b):
                lines.append(_line(a <= b, f"in class, {metric}: <= MWB: {a:.4g} vs {b:.4g}"))
    t_nmoe, t_mwb = _median(reports, k, "fit_seconds"), _median(reports, "mwb", "fit_seconds")
    lines.append(_line(t_nmoe <= 1.5 * t_mwb, f"fit <= 1.5 x MWB's: {t_nmoe / t_mwb:.2f}"))
    return lines


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--systems", default="hopper_actuators,half_cheetah_actuators,ur5_actuators")
    p.add_argument("--in-class", default="", help="systems whose truth the white box can hold")
    p.add_argument("--sizes", default="256,2048")
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--residuals", default="state,force,actuator")
    p.add_argument("--n-test", type=int, default=4096)
    p.add_argument("--out", default="results/residual_targets")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    residuals = [r for r in args.residuals.split(",") if r]
    outside = [s for s in args.systems.split(",") if s]
    inside = [s for s in args.in_class.split(",") if s]
    lines = []
    for system in outside + inside:
        for n in (int(v) for v in args.sizes.split(",")):
            reports = [
                run_one(system, residuals, n, args.n_test, int(s), out)
                for s in args.seeds.split(",")
            ]
            print(f"done {system} n={n}", flush=True)
            lines += table(system, n, reports, residuals)
            for r in residuals:
                lines += targets(system, n, reports, r, system in outside)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
