"""Identification targets (issues 4 and 11): every model kind per system at 256 samples, median
over seeds, on the uniform test set and on a test set of on-policy states.

Run: .venv/bin/python benchmarks/sysid_targets.py [--systems ...] [--seeds 0,1,2]
     [--n-train 256] [--n-test 4096] [--models nmoe,bb,mbb,mwb,ls] [--whitebox spec|paper]
     [--reference-n 4096] [--out results/sysid_targets]

Each (system, n_train, seed) run is graybox's default ``identify`` on uniform samples (test set
seeded separately) and is written as ``<out>/<system>-<spec hash>-n<n_train>-seed<seed>.json``;
existing files of the same spec are reused, so the script resumes. The on-policy test set
(MPPI on the MuJoCo truth with the spec's [study] T and K, ONPOLICY_EPISODES episodes) is
collected once per system into
``<out>/test_sets``. ``--reference-n`` also fits BB on that many samples (the strong
data-efficiency claim: NMOE at 256 against BB at 4096). Prints the medians, the gate
accuracies, the parameters' errors and one line per issue-11 target: holds or fails.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import numpy as np

from graybox.data import collect, load_npz, save_npz
from graybox.fit import default_fit_config
from graybox.kinds import check_kinds, get
from graybox.spec import load_spec, with_whitebox
from graybox.sysid.files import write_json_atomic
from graybox.sysid.pipeline import identify

REPO = Path(__file__).resolve().parents[1]
ONPOLICY_EPISODES = 4
LEGGED = ("hopper", "half_cheetah")


def onpolicy(spec, out: Path):
    """Return the system's on-policy test set, collected once."""
    from graybox.control.onpolicy import onpolicy_dataset

    path = out / "test_sets" / f"{spec.name}-{spec.hash}-onpolicy.npz"
    if path.is_file():
        return load_npz(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    st = spec.study
    data = onpolicy_dataset(
        spec,
        ONPOLICY_EPISODES,
        seed=2_000_003,
        episode_steps=st.episode_steps,
        horizon=st.horizon,
        samples=st.samples,
    )
    save_npz(path, data)
    return data


def run_one(
    system: str,
    n_train: int,
    n_test: int,
    seed: int,
    models,
    out: Path,
    whitebox: str,
    label_weight: float = 0.0,
) -> dict:
    spec = _spec(system, whitebox)
    path = out / f"{system}-{spec.hash}-n{n_train}-seed{seed}.json"
    if path.is_file():
        return json.loads(path.read_text())
    kinds = [k for k in models if get(k).applies(spec) is None]
    train = collect(spec, n_train, seed=seed)
    test = collect(spec, n_test, seed=10_000 + seed)
    tests = {"onpolicy": onpolicy(spec, out)} if spec.reward.terms else {}
    config = dataclasses.replace(default_fit_config(n_train, seed), label_weight=label_weight)
    report = identify(
        spec, train, test, check_kinds(kinds), seed=seed, config=config, progress=False, tests=tests
    ).report
    report.label_weight = label_weight
    payload = report.to_dict()
    write_json_atomic(path, payload)
    return payload


def _spec(system: str, whitebox: str):
    return with_whitebox(load_spec(REPO / "models" / f"{system}.toml"), whitebox)


def _reports(out: Path, system: str, whitebox: str, n: int) -> list[dict]:
    """The reports of the system's current spec (the hash in the name drops stale runs)."""
    spec_hash = _spec(system, whitebox).hash
    return [
        json.loads(p.read_text()) for p in sorted(out.glob(f"{system}-{spec_hash}-n{n}-seed*.json"))
    ]


def summarize(reports: list[dict]) -> list[str]:
    lines = []
    by_key: dict[tuple, list[dict]] = {}
    for r in reports:
        by_key.setdefault((r["system"], r["n_train"]), []).append(r)
    for (system, n), rs in sorted(by_key.items()):
        kinds = list(rs[0]["models"])
        for metric in ("test_rmse", "test_rmse_onpolicy"):
            if metric not in rs[0]["models"][kinds[0]]:
                continue
            med = {k: float(np.median([r["models"][k][metric] for r in rs])) for k in kinds}
            cells = "  ".join(f"{k} {med[k]:.4g}" for k in kinds)
            lines.append(f"{system:<18} n={n:<5} seeds={len(rs)}  {metric}: {cells}")
        for k in kinds:
            if "gate_accuracy" in rs[0]["models"][k]:
                acc = np.median([r["models"][k]["gate_accuracy"] for r in rs])
                lines.append(f"{'':<18}   {k} gate accuracy (median) {acc:.3f}")
        lines += _parameters(rs)
    return lines


def _parameters(rs: list[dict]) -> list[str]:
    lines = []
    if "nmoe" not in rs[0]["models"] or "parameters" not in rs[0]["models"]["nmoe"]:
        return lines
    for name in rs[0]["models"]["nmoe"]["parameters"]:
        rows = [r["models"]["nmoe"]["parameters"][name] for r in rs]
        if "relative_error_initial" not in rows[0]:
            continue
        ini = [row["relative_error_initial"] for row in rows]
        fin = [row["relative_error_identified"] for row in rows]
        closer = sum(f < i for f, i in zip(fin, ini))
        lines.append(
            f"{'':<18}   nmoe {name:<26} rel. error median {np.median(ini):.1%} -> "
            f"{np.median(fin):.1%} (closer in {closer}/{len(rows)} seeds)"
        )
    return lines


def targets(out: Path, n: int, reference_n: int, whitebox: str) -> list[str]:
    """The issue-11 target lines from the reports found under ``out``."""
    lines = []
    for system in LEGGED:
        rs = _reports(out, system, whitebox, n)
        ref = _reports(out, system, whitebox, reference_n)
        if not rs:
            continue
        med = {
            k: float(np.median([r["models"][k]["test_rmse"] for r in rs])) for k in rs[0]["models"]
        }
        nmoe = med.get("nmoe")
        black = min(med.get("bb", np.inf), med.get("mbb", np.inf))
        lines.append(_verdict(f"{system}: nmoe <= 0.5 x min(bb, mbb)", nmoe, 0.5 * black))
        lines.append(_verdict(f"{system}: nmoe <= mwb", nmoe, med.get("mwb", np.nan)))
        if ref and "bb" in ref[0]["models"]:
            bb_ref = float(np.median([r["models"]["bb"]["test_rmse"] for r in ref]))
            lines.append(_verdict(f"{system}: nmoe at {n} <= bb at {reference_n}", nmoe, bb_ref))
        acc = float(np.median([r["models"]["nmoe"]["gate_accuracy"] for r in rs]))
        lines.append(_verdict(f"{system}: nmoe gate accuracy >= 0.9", -acc, -0.9))
    return lines


def _verdict(what: str, value: float, bound: float) -> str:
    ok = value <= bound
    return f"target {what}: {'holds' if ok else 'FAILS'} ({abs(value):.4g} vs {abs(bound):.4g})"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default="reacher,cart_elastic_wall,hopper,half_cheetah")
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--n-train", type=int, default=256)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--models", default="nmoe,bb,mbb,mwb,ls")
    parser.add_argument("--whitebox", default="spec", choices=["spec", "paper"])
    parser.add_argument(
        "--reference-n",
        type=int,
        default=4096,
        help="also fit BB on this many samples (legged systems; 0: no)",
    )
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
    seeds = list(map(int, args.seeds.split(",")))
    if not args.summary_only:
        for system in args.systems.split(","):
            for seed in seeds:
                r = run_one(
                    system,
                    args.n_train,
                    args.n_test,
                    seed,
                    args.models.split(","),
                    out,
                    args.whitebox,
                    args.label_weight,
                )
                print(
                    system,
                    args.n_train,
                    seed,
                    {k: round(e["test_rmse"], 5) for k, e in r["models"].items()},
                    flush=True,
                )
                if args.reference_n and system in LEGGED:
                    run_one(system, args.reference_n, args.n_test, seed, ["bb"], out, args.whitebox)
    systems = args.systems.split(",")
    reports = [r for s in systems for r in _reports(out, s, args.whitebox, args.n_train)]
    print("\n".join(summarize(reports)))
    print("\n".join(targets(out, args.n_train, args.reference_n, args.whitebox)))


if __name__ == "__main__":
    main()
