#!/usr/bin/env bash
# Runs on the GPU machine (issue 3): GPU tests, compute-sanitizer, benchmark.
#   bash tests/bench/bench_gpu_device.sh BIN_DIR [what...]   what: tests sanitize bench (default all)
# BIN_DIR holds bench_gpu, sphflume_gpu_tests, sphflume_gpu_sanitize built on the dev machine
# (static CUDA and C++ runtimes) and libgomp.so.1. Logs go to $OUT (or ./gpu-out).
set -uo pipefail
bin=$(cd "$1" && pwd); shift
what=${*:-tests sanitize bench}
out=${OUT:-$PWD/gpu-out}; mkdir -p "$out"
export LD_LIBRARY_PATH="$bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# The binaries look for the scenes at the dev machine's path.
if [ ! -d /work/main/states/scenes ]; then mkdir -p /work && ln -sfn "$PWD" /work/main; fi
scenes=/work/main/states/scenes
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.max.sm --format=csv | tee "$out/gpu.txt"
for w in $what; do
  case $w in
    tests)
      timeout 200 "$bin/sphflume_gpu_tests" 2>&1 | tee "$out/tests.log" | grep -E "^\[|max \||cpu |Z_exp|steps:|FAIL|Failure|Expected|Which" ;;
    sanitize)
      for tool in memcheck racecheck; do
        timeout 150 compute-sanitizer --tool $tool --error-exitcode 9 "$bin/sphflume_gpu_sanitize" "$scenes" 10 > "$out/sanitize_$tool.log" 2>&1
        echo "compute-sanitizer --tool $tool: exit $?"; tail -3 "$out/sanitize_$tool.log"
      done ;;
    bench*)
      sizes=${BENCH_SIZES:-0.25 1 4 16}
      timeout 400 "$bin/bench_gpu" "$scenes" $sizes 2>&1 | tee "$out/bench.md" ;;
    ncu)
      # One first-evaluation launch at 1 M particles under Nsight Compute (what bounds it).
      timeout 150 ncu --kernel-name regex:interactKernel --launch-skip 40 --launch-count 1 --section SpeedOfLight \
        --section MemoryWorkloadAnalysis --section WarpStateStats --section Occupancy --section LaunchStats \
        --section ComputeWorkloadAnalysis "$bin/bench_gpu" "$scenes" 1 > "$out/ncu.txt" 2>&1
      grep -E "interactKernel|Throughput|Pipe|Hit Rate|Occupancy|Stall|Issue|Warp Cycles|Registers|Shared Memory Config|L1/TEX|Duration|Bank" "$out/ncu.txt" | head -60 ;;
    variants)
      # A/B of the levers on 1 M and 4 M particles (same machine, same call).
      for v in "default:" "every-step-sort:SPHFLUME_CUDA_SORT_EVERY_STEP=1"; do
        echo "### ${v%%:*}"; env ${v#*:} timeout 120 "$bin/bench_gpu" "$scenes" 1 4 2>&1 | grep "^|" | grep -v "from t" | tail -4
      done | tee "$out/variants.md"
      for b in "$bin"/bench_gpu_*; do [ -x "$b" ] || continue; echo "### $(basename "$b")"; timeout 120 "$b" "$scenes" 1 4 | grep "^|" | grep -v "from t" | tail -4; done | tee -a "$out/variants.md" ;;
  esac
done
