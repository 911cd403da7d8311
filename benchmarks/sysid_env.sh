#!/usr/bin/env bash
# mujoco.sysid's extras (mujoco[sysid]) for benchmarks/vs_mujoco_sysid.py, kept out of the
# project's venv: the packages of the sysid extra that the venv lacks go, without their
# dependencies (numpy, scipy, matplotlib, jinja2, pyyaml come from the venv), into
# build/sysid-extras, which the benchmark appends to sys.path (the venv's packages win).
# Usage: bash benchmarks/sysid_env.sh [PYTHON]   (default .venv/bin/python)
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${1:-.venv/bin/python}"
TARGET=build/sysid-extras
# plotly needs narwhals; imageio[ffmpeg] is only for mujoco.sysid's videos, not installed.
"$PY" -m pip install --quiet --target "$TARGET" --no-deps --upgrade \
    absl-py colorama plotly narwhals tabulate imageio
PYTHONPATH="" "$PY" - "$TARGET" <<'PYEOF'
import sys
sys.path.append(sys.argv[1])
from mujoco import sysid
assert hasattr(sysid, "optimize"), "mujoco.sysid is still empty: an extra is missing"
print(f"mujoco.sysid ready; extras in {sys.argv[1]}")
PYEOF
