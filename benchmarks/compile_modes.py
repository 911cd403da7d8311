"""Cold build cost of a quadruped's white box (issue 13): time and peak memory to generate and
compile every op a model of solo12 with four feet needs, from an empty cache.

Run: .venv/bin/python benchmarks/compile_modes.py [--robot solo12] [--configs ...]

Each configuration is built in a fresh subprocess with an empty GRAYBOX_CACHE (so nothing is
reused and peak memory is that process's and its compiler's):

- ``paper-eager``: the paper's white box as graybox built it before: one projected op per
  contact mode (16 for 4 feet) and the merged op the models evaluate (every mode, common
  subexpressions eliminated);
- ``paper``: the same white box as built now: only the merged op (per-mode ops are lazy and
  a multi-mode model never calls them);
- ``compliant-unrolled``: graybox's compliant white box (one op for every mode), its 5
  substeps unrolled into one SX expression (the pre-loop code: unroll_limit=inf);
- ``compliant``: the same with the substeps as a loop calling one substep function (the
  default above Physics.unroll_limit operations).

Prints one row per configuration: operations, seconds (symbolic, C generation and compile),
peak RSS of the build process and of the C compiler, and the cold-build ratio against
``paper-eager`` (the previous build).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from graybox.cache import cache_root

FEET = ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT")
CHILD = r"""
import json, resource, sys, time
from graybox.kinds.white_box import spec_steps
from graybox.nn.step_bank import combined_step
from graybox.robot import Robot
from graybox.spec.from_urdf import spec_from_urdf
from graybox.spec.variants import with_whitebox
from graybox.torchop import to_torch
robot_name, config = sys.argv[1], sys.argv[2]
unroll_limit = float("inf") if config == "compliant-unrolled" else None
actuated = Robot.from_urdf(robot_name).joint_names[1:]
t0 = time.perf_counter()
spec = spec_from_urdf(robot_name, FEET, actuated, 0.01)
if config.startswith("paper"):
    spec = with_whitebox(spec, "paper")
robot, params, steps = spec_steps(spec, unroll_limit=unroll_limit)
merged = combined_step(steps) if len(steps) > 1 else steps[0]
t_sym = time.perf_counter() - t0
if config == "paper-eager":  # the previous build: every mode's op, then the merged one
    ops = [to_torch(f, "c") for f in (*steps, merged)]
else:  # what a model builds now: the op it evaluates (per-mode ops are lazy)
    ops = [to_torch(merged, "c")]
t_total = time.perf_counter() - t0
sx = merged if merged.is_a("SXFunction") else merged.expand()
count = sx.n_instructions()
print(json.dumps({"config": config, "ops": len(ops), "sx_ops": count, "symbolic_s": t_sym,
                  "total_s": t_total,
                  "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "cc_rss_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024}))
""".replace("FEET", repr(FEET))


def build(robot: str, config: str) -> dict:
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "GRAYBOX_CACHE": cache}
        # the extension is compiled once per pin/casadi version, not per robot: share it
        (Path(cache) / "native").symlink_to(cache_root() / "native", target_is_directory=True)
        res = subprocess.run(
            [sys.executable, "-c", CHILD, robot, config], env=env, capture_output=True, text=True
        )
    if res.returncode != 0:
        raise SystemExit(f"{config} failed:\n{res.stderr[-2000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="solo12")
    parser.add_argument("--configs", default="paper-eager,paper,compliant-unrolled,compliant")
    args = parser.parse_args(argv)
    rows = [build(args.robot, c) for c in args.configs.split(",")]
    ref = next((r for r in rows if r["config"] == "paper-eager"), rows[0])
    print(
        f"{'config':<20} {'ops':>4} {'SX ops (evaluated)':>19} {'symbolic [s]':>13} "
        f"{'cold build [s]':>15} {'peak RSS [MB]':>14} {'cc RSS [MB]':>12} {'vs eager':>9}"
    )
    for r in rows:
        print(
            f"{r['config']:<20} {r['ops']:>4} {r['sx_ops']:>19} {r['symbolic_s']:>13.1f} "
            f"{r['total_s']:>15.1f} {r['rss_mb']:>14.0f} {r['cc_rss_mb']:>12.0f} "
            f"{r['total_s'] / ref['total_s']:>9.2f}"
        )


if __name__ == "__main__":
    main()
