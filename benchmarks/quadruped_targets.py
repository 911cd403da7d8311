"""Quadruped targets (issue 13): solo12 from logs without mode labels, through the CLI.

Run: .venv/bin/python benchmarks/quadruped_targets.py [--seeds 0,1,2] [--n-train 2048]
     [--n-test 4096] [--models nmoe,bb,mbb,mwb] [--out results/quadruped_targets]

Per seed: ``graybox collect``-equivalent MuJoCo transitions of ``models/solo12.toml`` (uniform
sampler), the training file saved **without** its mode labels (a log), the test file with
them (for the gate accuracy), then ``graybox sysid solo12 --data train.npz --test test.npz``.
The reference: the URDF's nominal rigid body run in the MuJoCo-labelled mode (the paper's
projected per-mode white box, URDF values, the oracle gate), and graybox's compliant white box
at the URDF's values (no labels needed). Prints the test RMSEs, the medians and one line per
target: holds or FAILS.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import numpy as np
import torch

from graybox.cli import main as graybox
from graybox.data import Dataset, collect, load_npz, save_npz
from graybox.spec import load_spec, with_whitebox

REPO = Path(__file__).resolve().parents[1]
SPEC = REPO / "models" / "solo12.toml"


def nominal_errors(spec, test: Dataset) -> dict[str, float]:
    """Test RMSE of the URDF's nominal white boxes: the paper's in the labelled mode (torch
    backend: no C compile of 16 mode ops) and graybox's compliant one."""
    from graybox.kinds.white_box import spec_steps
    from graybox.nn.manifold import align_signs
    from graybox.torchop import to_torch

    x, u, y = (torch.tensor(a) for a in (test.x, test.u, test.x_next))
    out = {}
    paper = with_whitebox(spec, "paper")
    robot, params, steps = spec_steps(paper)
    theta = torch.tensor(params.theta_nominal)
    pred = torch.full_like(y, float("nan"))
    for m, step in enumerate(steps):
        rows = torch.from_numpy(test.mode == m)
        if rows.any():
            with torch.no_grad():
                pred[rows] = to_torch(step, "torch")(x[rows], u[rows], theta)
    labelled = torch.from_numpy(test.mode >= 0)
    err = align_signs(pred[labelled], y[labelled], robot.unit_blocks) - y[labelled]
    out["nominal_labelled_mode"] = float(err.pow(2).mean().sqrt())
    robot, params, (step,) = spec_steps(spec)
    with torch.no_grad():
        pred = to_torch(step, "c")(x, u, torch.tensor(params.theta_nominal))[:, : y.shape[1]]
    out["nominal_compliant"] = float(
        (align_signs(pred, y, robot.unit_blocks) - y).pow(2).mean().sqrt()
    )
    out["hold"] = float((x - y).pow(2).mean().sqrt())
    return out


def run_seed(seed: int, n_train: int, n_test: int, models: str, out: Path) -> dict:
    folder = out / f"seed{seed}"
    report = folder / "run" / "report.json"
    if report.is_file() and (folder / "nominal.json").is_file():
        return {
            **json.loads(report.read_text()),
            "nominal": json.loads((folder / "nominal.json").read_text()),
        }
    spec = load_spec(SPEC)
    folder.mkdir(parents=True, exist_ok=True)
    train, test = collect(spec, n_train, seed=seed), collect(spec, n_test, seed=10_000 + seed)
    log = dataclasses.replace(train, mode=None)  # a log: no contact labels
    save_npz(folder / "train.npz", log)
    save_npz(folder / "test.npz", test)
    args = [
        "sysid",
        str(SPEC),
        "--data",
        str(folder / "train.npz"),
        "--test",
        str(folder / "test.npz"),
    ]
    args += ["--models", models, "--seed", str(seed), "--out", str(folder / "run"), "--overwrite"]
    args += ["--no-progress", "--no-plots"]
    if graybox(args) != 0:
        raise SystemExit(f"seed {seed}: graybox sysid failed")
    nominal = nominal_errors(spec, load_npz(folder / "test.npz"))
    (folder / "nominal.json").write_text(json.dumps(nominal, indent=1))
    return {**json.loads(report.read_text()), "nominal": nominal}


def _verdict(what: str, ok: bool, detail: str) -> str:
    return f"target {what}: {'holds' if ok else 'FAILS'} ({detail})"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--n-train", type=int, default=2048)
    parser.add_argument("--n-test", type=int, default=4096)
    parser.add_argument("--models", default="nmoe,bb,mbb,mwb")
    parser.add_argument("--out", default=str(REPO / "results" / "quadruped_targets"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    reports = []
    for seed in map(int, args.seeds.split(",")):
        r = run_seed(seed, args.n_train, args.n_test, args.models, out)
        reports.append(r)
        rmse = {k: round(m["test_rmse"], 4) for k, m in r["models"].items()}
        print(
            f"seed {seed}: {rmse}  nominal: { ({k: round(v, 4) for k, v in r['nominal'].items()}) }"
        )
    med = {
        k: float(np.median([r["models"][k]["test_rmse"] for r in reports]))
        for k in reports[0]["models"]
    }
    nom = {k: float(np.median([r["nominal"][k] for r in reports])) for k in reports[0]["nominal"]}
    acc = float(np.median([r["models"]["nmoe"]["gate_accuracy"] for r in reports]))
    fit = {k: float(np.median([r["models"][k]["fit_seconds"] for r in reports])) for k in med}
    print(
        "median test RMSE:",
        {k: f"{v:.4g}" for k, v in med.items()},
        {k: f"{v:.4g}" for k, v in nom.items()},
    )
    print("median fit seconds:", {k: f"{v:.0f}" for k, v in fit.items()})
    n = med["nmoe"]
    print(_verdict("nmoe <= 0.8 x bb", n <= 0.8 * med["bb"], f"{n:.4g} vs {0.8 * med['bb']:.4g}"))
    print(
        _verdict(
            "nmoe < nominal URDF model in the labelled mode",
            n < nom["nominal_labelled_mode"],
            f"{n:.4g} vs {nom['nominal_labelled_mode']:.4g}",
        )
    )
    print(_verdict("nmoe gate accuracy >= 0.8", acc >= 0.8, f"{acc:.3f}"))


if __name__ == "__main__":
    main()
