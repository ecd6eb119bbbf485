#!/usr/bin/env bash
# Runs on the GPU machine after tests/bench/device_call.sh (issues 10 and 12), over gpu-carry/:
#   TOTAL=540 bash tests/bench/device_study.sh            (a first call)
#   TOTAL=540 RESUME=1 bash tests/bench/device_study.sh   (a later call on the same warm machine)
# The seed's study with the flume scheme (mDBC, laminar nu 1e-6): flume_empty, breakwater_A and
# breakwater_B at dp 0.05, then flume_empty at dp 0.025 (issue 10's H at x = 54 m) with a
# checkpoint every 5 s; what the call's time does not finish stays in /tmp/sphflume_study on
# the device, and RESUME=1 continues it. The build is the one device_call.sh found fastest
# among those that passed (/tmp/sphflume_best), new32 otherwise. Read the runs (runs.tar.gz)
# with states/convergence_report.py and tests/bench/flume_gpu_report.py.
set -u
T0=$(date +%s); TOTAL=${TOTAL:-540}
left() { echo $(( TOTAL - ($(date +%s) - T0) )); }
G=$PWD/gpu-carry; export LD_LIBRARY_PATH=$G
B=$G/$(cat /tmp/sphflume_best 2>/dev/null || echo new32); echo "build $B" | tee $OUT/rc.txt
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > $OUT/card.txt 2>&1; cat $OUT/card.txt
FLUME_SCHEME=physics.boundary=mdbc,physics.viscosity=laminar,physics.nu=1e-6
KEEP=/tmp/sphflume_study; mkdir -p $KEEP $OUT/runs
if [ "${RESUME:-0}" = 1 ]; then
  for d in $KEEP/*/; do
    [ -f $d/checkpoint ] || continue
    L=$(left); [ $L -lt 60 ] && break
    echo "### resume $d"
    timeout -s TERM $(( L - 30 )) $B/sphflume resume $d --backend cuda --checkpoint-every 5 --profile >> $d/log 2>&1
    echo "resume $(basename $d) rc $?" | tee -a $OUT/rc.txt; grep -v "^t = " $d/log | tail -3
  done
else
  for s in flume_empty breakwater_A breakwater_B; do
    L=$(left); [ $L -lt 200 ] && break
    FLUME_TIMEOUT=140 FLUME_ARGS=--profile bash tests/bench/flume_gpu_device.sh $B ${s}_m005:$s:dp=0.05,$FLUME_SCHEME
  done
  L=$(left)
  if [ $L -gt 90 ]; then
    d=$KEEP/flume_empty_m0025; mkdir -p $d
    echo "### flume_empty_m0025 for $(( L - 40 )) s"
    timeout -s TERM $(( L - 40 )) $B/sphflume run /work/main/states/scenes/flume_empty.json --backend cuda --out $d \
      --set dp=0.025 --set physics.boundary=mdbc --set physics.viscosity=laminar --set physics.nu=1e-6 \
      --checkpoint-every 5 --profile > $d/log 2>&1
    echo "flume_empty_m0025 rc $?" | tee -a $OUT/rc.txt; grep -v "^t = " $d/log | tail -3
  fi
fi
for d in $KEEP/*/; do  # the long runs come back without their checkpoint (it stays here for RESUME)
  mkdir -p $OUT/runs/$(basename $d); find $d -maxdepth 1 -type f ! -name 'checkpoint*' -exec cp {} $OUT/runs/$(basename $d)/ \;
done
rm -f $OUT/runs.tar.gz; tar -czf $OUT/study.tar.gz -C $OUT runs; rm -rf $OUT/runs
echo "== done after $(( $(date +%s) - T0 )) s"
