#!/usr/bin/env bash
# Runs on the GPU machine (issues 5 and 6): whole flume runs through the command line.
#   bash tests/bench/flume_gpu_device.sh BIN_DIR LABEL:SCENE[:KEY=VALUE,...] ...
# e.g.  A_0025:breakwater_A   empty_005:flume_empty:dp=0.05   long:flume_long:run.end_time=46
# BIN_DIR holds sphflume (built on the dev machine, CUDA on) and libgomp.so.1. Each run's
# summary.json, gauges.csv and log go to $OUT/runs.tar.gz (refreshed after every run, so a
# call that runs out of time still returns the finished ones); a run longer than
# FLUME_TIMEOUT seconds (default 300) gets SIGTERM and writes what it computed. FLUME_ARGS are
# added to every run's command line (e.g. --profile).
set -uo pipefail
bin=$(cd "$1" && pwd); shift
out=${OUT:-$PWD/gpu-out}; mkdir -p "$out/runs"
export LD_LIBRARY_PATH="$bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
scenes=$(cd "$(dirname "$0")/../../states/scenes" && pwd)
for spec in "$@"; do
  IFS=: read -r label scene sets <<< "$spec"
  args=()
  # KEY=VALUE pairs split at the commas outside brackets, so solids.1.box.min=[1.5,0] stays whole.
  item="" depth=0
  for ((c = 0; c < ${#sets}; c++)); do
    ch=${sets:c:1}
    case $ch in
      "[" | "{") depth=$((depth + 1)) ;;
      "]" | "}") depth=$((depth - 1)) ;;
    esac
    if [ "$ch" = "," ] && [ $depth -eq 0 ]; then args+=(--set "$item"); item=""; else item+=$ch; fi
  done
  [ -n "$item" ] && args+=(--set "$item")
  dir="$out/runs/$label"
  mkdir -p "$dir"
  echo "### $label: $scene ${args[*]}"
  start=$(date +%s.%N)
  timeout -s TERM "${FLUME_TIMEOUT:-300}" "$bin/sphflume" run "$scenes/$scene.json" --backend cuda --out "$dir" "${args[@]}" ${FLUME_ARGS:-} \
    > "$dir/log" 2>&1
  rc=$?
  end=$(date +%s.%N)
  grep -v "^t = " "$dir/log" | tail -4
  echo "rc $rc, $(awk "BEGIN{print $end - $start}") s including generation"
  tar -czf "$out/runs.tar.gz" -C "$out" runs
done
