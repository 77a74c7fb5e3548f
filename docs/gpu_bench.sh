#!/usr/bin/env bash
# The warp backend's bench on a GPU machine, in one call: install the gpu extra (skipped when
# MuJoCo Warp is already importable), name the card, run `reflexctl bench --backend warp` for
# each nworld with the CPU engine of the same machine as the baseline, and write the table
# (bench.txt), the JSON (bench.json) and the card (gpu.txt) to OUT.
#
#   bash docs/gpu_bench.sh [OUT]        (default OUT: $OUT, else gpu_bench/)
#
# Environment: PYTHON (default python3), DEVICE (cuda:0), NWORLD (256,1024,4096,8192),
# DURATION (2 s of the published gait per world), WORKERS (CPU engine processes, default: all
# cores), TARGET (experiments/results/walk_track87). The first run compiles MuJoCo Warp's
# kernels for the card (a few minutes); Warp caches them in ~/.cache/warp.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-${OUT:-gpu_bench}}
PYTHON=${PYTHON:-python3}
DEVICE=${DEVICE:-cuda:0}
NWORLD=${NWORLD:-256,1024,4096,8192}
DURATION=${DURATION:-2}
WORKERS=${WORKERS:-$(nproc)}
TARGET=${TARGET:-experiments/results/walk_track87}
mkdir -p "$OUT"

if ! "$PYTHON" -c "import mujoco_warp, reflexctl" 2>/dev/null; then
    "$PYTHON" -m pip install -q -e ".[gpu]"
fi
{ nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader 2>/dev/null || echo "no nvidia-smi"; } > "$OUT/gpu.txt"
"$PYTHON" -c "import mujoco, mujoco_warp, warp; print('mujoco', mujoco.__version__, 'mujoco_warp', mujoco_warp.__version__, 'warp', warp.__version__)" >> "$OUT/gpu.txt"
cat "$OUT/gpu.txt"

"$PYTHON" -m reflexctl.bench --backend warp --device "$DEVICE" --nworld "$NWORLD" --duration "$DURATION" \
    --workers "$WORKERS" --target "$TARGET" --json > "$OUT/bench.json"
"$PYTHON" - "$OUT" <<'PY'
import json, sys
from pathlib import Path
from reflexctl.bench import format_warp
out = Path(sys.argv[1])
table = format_warp(json.loads((out / "bench.json").read_text())["warp"])
(out / "bench.txt").write_text(table + "\n")
print(table)
PY
