#!/usr/bin/env bash
# The README's main job: setup, build, then run the default scene on the CPU and report.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/states/setup.sh"
out="$root/out/dam_break"
"$root/build/core/sphflume" run "$root/states/scenes/dam_break.json" --out "$out"
echo "summary: $out/summary.json"
echo "gauges:  $out/gauges.csv"
