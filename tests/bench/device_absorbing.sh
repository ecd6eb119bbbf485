#!/usr/bin/env bash
# Runs on the GPU machine from the repository root, over gpu-carry/ (tests/bench/build_gpu_carry.sh):
#   bash tests/bench/device_absorbing.sh
# 1. the GPU tests (the absorbing piston's CPU/GPU parity among them);
# 2. flume_empty at dp 0.05 to 72 s with the absorbing piston and without (the steady train of
#    issue 37: zero up-crossing H over >= 8 waves at ten gauges from 6 to 54 m).
# Then on this machine: python3 tests/bench/steady_train.py OUT/empty_on OUT/empty_off
set -u
G=$PWD/gpu-carry; export LD_LIBRARY_PATH=$G
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > $OUT/card.txt 2>&1; cat $OUT/card.txt
timeout ${TESTS_TIMEOUT:-200} $G/sphflume_gpu_tests > $OUT/gpu_tests.log 2>&1; echo "gpu tests rc $?" | tee -a $OUT/rc.txt
grep -E "absorbing piston|FAILED|PASSED" $OUT/gpu_tests.log | tail -8
gauges='[{"name":"x06","x":6},{"name":"x12","x":12},{"name":"x18","x":18},{"name":"L1","x":24.6},{"name":"mf1","x":30},{"name":"mf2","x":32.3},{"name":"mf3","x":36.9},{"name":"x42","x":42},{"name":"x48","x":48},{"name":"x54","x":54}]'
for run in on off; do
  absorb=$([ $run = on ] && echo true || echo false)
  timeout ${RUN_TIMEOUT:-190} $G/new/sphflume run states/scenes/flume_empty.json --backend cuda --set dp=0.05 --set run.end_time=72 \
    --set "gauges=$gauges" --set solids.1.motion.wave.absorption=$absorb --out $OUT/empty_$run > $OUT/empty_$run.log 2>&1
  echo "empty_$run rc $?" | tee -a $OUT/rc.txt; tail -2 $OUT/empty_$run.log
done
