"""Issue-4 targets: NMOE vs BB/MBB/MWB per system, median over seeds.

Run: .venv/bin/python benchmarks/sysid_targets.py [--systems ...] [--seeds 0,1,2]
     [--n-train 256] [--n-test 4096] [--models nmoe,bb,mbb,mwb] [--out results/sysid_targets]

Each (system, n_train, seed) run is graybox's default `identify` on uniform samples (test set
seeded separately) and is written as <out>/<system>-n<n_train>-seed<seed>.json; existing
files are reused, so the script resumes. It prints a table of median test RMSEs, gate
accuracies and parameter errors over the seeds found.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import numpy as np

from graybox.data import collect
from graybox.fit import default_fit_config
from graybox.spec import load_spec
from graybox.sysid.files import write_json_atomic
from graybox.sysid.pipeline import identify

REPO = Path(__file__).resolve().parents[1]


def run_one(
    system: str, n_train: int, n_test: int, seed: int, models, out: Path, label_weight: float = 0.0
) -> dict:
    path = out / f"{system}-n{n_train}-seed{seed}.json"
    if path.is_file():
        return json.loads(path.read_text())
    spec = load_spec(REPO / "models" / f"{system}.toml")
    train = collect(spec, n_train, seed=seed)
    test = collect(spec, n_test, seed=10_000 + seed)
    config = dataclasses.replace(default_fit_config(n_train, seed), label_weight=label_weight)
    report = identify(spec, train, test, models, seed=seed, config=config, progress=False).report
    report.label_weight = label_weight
    payload = report.to_dict()
    write_json_atomic(path, payload)
    return payload


def summarize(reports: list[dict]) -> list[str]:
    lines = []
    by_key: dict[tuple, list[dict]] = {}
    for r in reports:
        by_key.setdefault((r["system"], r["n_train"]), []).append(r)
    for (system, n), rs in sorted(by_key.items()):
        kinds = list(rs[0]["models"])
        med = {k: float(np.median([r["models"][k]["test_rmse"] for r in rs])) for k in kinds}
        cells = "  ".join(f"{k} {med[k]:.4g}" for k in kinds)
        lines.append(f"{system:<18} n={n:<5} seeds={len(rs)}  median test RMSE: {cells}")
        for k in ("nmoe", "mwb", "mbb"):
            if k in kinds and "gate_accuracy" in rs[0]["models"][k]:
                acc = np.median([r["models"][k]["gate_accuracy"] for r in rs])
                lines.append(f"{'':<18}   {k} gate accuracy (median) {acc:.3f}")
        if "nmoe" in kinds and "parameters" in rs[0]["models"]["nmoe"]:
            for name in rs[0]["models"]["nmoe"]["parameters"]:
                rows = [r["models"]["nmoe"]["parameters"][name] for r in rs]
                if "relative_error_initial" not in rows[0]:
                    continue
                ini = [row["relative_error_initial"] for row in rows]
                fin = [row["relative_error_identified"] for row in rows]
                closer = sum(f < i for f, i in zip(fin, ini))
                lines.append(
                    f"{'':<18}   nmoe {name:<20} rel. error median {np.median(ini):.1%} "
                    f"-> {np.median(fin):.1%} (closer in {closer}/{len(rows)} seeds)"
                )
    return lines


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default="reacher,cart_elastic_wall,hopper,half_cheetah")
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--n-train", type=int, default=256)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--models", default="nmoe,bb,mbb,mwb")
    parser.add_argument("--out", default=str(REPO / "results" / "sysid_targets"))
    parser.add_argument(
        "--label-weight",
        type=float,
        default=0.0,
        help="supervise h with contact labels (0: off, the paper's setting)",
    )
    parser.add_argument("--summary-only", action="store_true")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if not args.summary_only:
        for system in args.systems.split(","):
            for seed in map(int, args.seeds.split(",")):
                r = run_one(
                    system,
                    args.n_train,
                    args.n_test,
                    seed,
                    args.models.split(","),
                    out,
                    args.label_weight,
                )
                print(
                    system,
                    args.n_train,
                    seed,
                    {k: round(e["test_rmse"], 5) for k, e in r["models"].items()},
                    flush=True,
                )
    reports = [json.loads(p.read_text()) for p in sorted(out.glob(f"*-n{args.n_train}-*.json"))]
    print("\n".join(summarize(reports)))


if __name__ == "__main__":
    main()
