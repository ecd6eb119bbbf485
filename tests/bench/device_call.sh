#!/usr/bin/env bash
# Runs on the GPU machine, from the repository root, over gpu-carry/ as
# tests/bench/build_gpu_carry.sh leaves it:  TOTAL=480 bash tests/bench/device_call.sh
# (TESTS_TIMEOUT, MEMCHECK_TIMEOUT, BUILDS and RUN_MIN_LEFT shorten the call for a small device budget).
# One device call, in order of value (TOTAL = seconds it may use):
#  1. GPU tests and memcheck of the new build, the old build's tests if they fail;
#  2. flume_long dp 0.1 with --profile: old and new build (an A/B of speed, and H/dp 15 for the wave,
#     the piston of the CPU run of NOTES_WAVES 2026-12-19 (3), to 58 s: L4 and L5 past the train's dispersive front);
#  3. flume_long dp 0.05 with the fastest passing build, --profile, checkpoint; bench_gpu --from it.
set -u
T0=$(date +%s); TOTAL=${TOTAL:-480}
left() { echo $(( TOTAL - ($(date +%s) - T0) )); }
G=$PWD/gpu-carry; export LD_LIBRARY_PATH=$G; mkdir -p /work && ln -sfn "$PWD" /work/main
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > $OUT/card.txt 2>&1; cat $OUT/card.txt
timeout ${TESTS_TIMEOUT:-170} $G/sphflume_gpu_tests > $OUT/gpu_tests.log 2>&1; rc=$?; echo "new gpu tests rc $rc" | tee -a $OUT/rc.txt
tail -25 $OUT/gpu_tests.log
builds=${BUILDS:-old new}
if [ $rc -ne 0 ]; then
  builds="old"
  timeout 150 $G/sphflume_gpu_tests_old > $OUT/gpu_tests_old.log 2>&1; echo "old gpu tests rc $?" | tee -a $OUT/rc.txt
  tail -25 $OUT/gpu_tests_old.log
fi
timeout ${MEMCHECK_TIMEOUT:-100} compute-sanitizer --tool memcheck --error-exitcode 9 $G/sphflume_gpu_sanitize /work/main/states/scenes 10 > $OUT/memcheck.log 2>&1; echo "memcheck rc $?" | tee -a $OUT/rc.txt
tail -4 $OUT/memcheck.log
for b in $builds; do
  L=$(left); [ $L -lt ${RUN_MIN_LEFT:-250} ] && break
  FLUME_TIMEOUT=75 FLUME_ARGS=--profile bash tests/bench/flume_gpu_device.sh $G/$b ${b}_01:flume_long:dp=0.1,solids.1.box.min=[1.5,0],run.end_time=58
done
best=$(cd $OUT/runs && /usr/bin/python3 -c "
import json,glob
r=[(json.load(open(f)).get('particle_steps_per_s',0), f.split('/')[0]) for f in glob.glob('*_01/summary.json')]
r=[x for x in r if json.load(open(x[1]+'/summary.json')).get('status')=='done']
print(max(r)[1][:-3] if r else 'old')" 2>/dev/null); echo "best build at dp 0.1: $best" | tee -a $OUT/rc.txt; echo $best > /tmp/sphflume_best  # for device_study.sh
L=$(left); FT=$(( L - 80 )); [ $FT -gt 270 ] && FT=270
[ $FT -gt 60 ] && FLUME_TIMEOUT=$FT FLUME_ARGS="--profile --checkpoint-every 20" bash tests/bench/flume_gpu_device.sh $G/$best lam_005:flume_long:dp=0.05,run.end_time=58
L=$(left)
if [ $L -gt 45 ] && [ -f $OUT/runs/lam_005/checkpoint ]; then
  timeout $(( L - 15 )) $G/bench_gpu /work/main/states/scenes --from $OUT/runs/lam_005 > $OUT/bench_from.log 2>&1; echo "bench rc $?" | tee -a $OUT/rc.txt
  tail -12 $OUT/bench_from.log
fi
rm -rf $OUT/runs/*/checkpoint*; tar -czf $OUT/runs.tar.gz -C $OUT runs; rm -rf $OUT/runs
echo "== done after $(( $(date +%s) - T0 )) s"
