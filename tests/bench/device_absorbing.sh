#!/usr/bin/env bash
# Runs on the GPU machine from the repository root, over gpu-carry/ (tests/bench/build_gpu_carry.sh):
#   TESTS=1 QUEUE="NAME:SCENE:DP:END:ABSORB[:TIMEOUT] ..." bash tests/bench/device_absorbing.sh
# 1. with TESTS=1, the GPU tests (the absorbing piston's CPU/GPU parity among them);
# 2. each queued run on CUDA, ABSORB true or false for the piston's motion.wave.absorption, into
#    $OUT/NAME (gauges.csv, summary.json; no checkpoint). The empty flume gets ten gauges from 6 to
#    54 m for the steady train (tests/bench/steady_train.py). Everything comes back as one
#    $OUT/runs.tar.gz (the device returns at most 8 files).
# Issue 37's queues (2026-12-25, one H200): "empty_on:flume_empty:0.05:72:true empty_off:flume_empty:0.05:72:false"
#   (143 and 135 s), then "empty_on:flume_empty:0.05:60:true empty_on_0033:flume_empty:0.033:48:true" and
#   "A_on_0033:breakwater_A:0.033:48:true B_on_0033:breakwater_B:0.033:48:true" (about 5.2 s a simulated second each).
set -u
G=$PWD/gpu-carry; export LD_LIBRARY_PATH=$G
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > $OUT/card.txt 2>&1; cat $OUT/card.txt
if [ "${TESTS:-0}" = 1 ]; then
  timeout ${TESTS_TIMEOUT:-200} $G/sphflume_gpu_tests > $OUT/gpu_tests.log 2>&1; echo "gpu tests rc $?" | tee -a $OUT/rc.txt
  grep -E "absorbing piston|FAILED|PASSED" $OUT/gpu_tests.log | tail -8
fi
dense='[{"name":"x06","x":6},{"name":"x12","x":12},{"name":"x18","x":18},{"name":"L1","x":24.6},{"name":"mf1","x":30},{"name":"mf2","x":32.3},{"name":"mf3","x":36.9},{"name":"x42","x":42},{"name":"x48","x":48},{"name":"transmitted","x":54}]'
for job in ${QUEUE:-}; do
  IFS=: read -r name scene dp end absorb limit <<< "$job"
  sets=(--set dp=$dp --set run.end_time=$end --set solids.1.motion.wave.absorption=$absorb)
  [ $scene = flume_empty ] && sets+=(--set "gauges=$dense")
  timeout ${limit:-300} $G/new/sphflume run states/scenes/$scene.json --backend cuda "${sets[@]}" --out $OUT/$name > $OUT/$name.log 2>&1
  echo "$name rc $?" | tee -a $OUT/rc.txt; tail -n 2 $OUT/$name.log
  mv $OUT/$name.log $OUT/$name/run.log 2>/dev/null
  tar -czf $OUT/runs.tar.gz -C $OUT $(cd $OUT && ls -d */ 2>/dev/null)  # after each run: a timeout keeps what is done
done
