#!/usr/bin/env bash
# Checkpoint and resume as a user meets them: a run stopped by SIGTERM and resumed, and a
# finished run extended, give the uninterrupted run's gauges.csv and frames byte for byte;
# damaged, foreign or mismatched checkpoints are exit 2 with the problem named.
set -u
sphflume=$1 scenes=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
# A coarse wave flume (dp 0.3 m, 5 k particles): the piston is moving (its ramp has begun),
# the absorber is on, and one CPU thread keeps the run about 7 s long on this machine. mDBC
# walls with the laminar viscosity, so that the resumed run also restores the ghost nodes and
# the piston's dynamic boundary.
scene=(run "$scenes/flume_short.json" --set dp=0.3 --set "solids.1.box.min=[0.7,0]" --set run.end_time=1.5
       --set run.output_interval=0.3 --set physics.boundary=mdbc --set physics.viscosity=laminar --backend cpu --threads 1 --frames)
same() {  # same DIR_A DIR_B WHAT: gauges.csv, particles.pvd and every frame equal byte for byte
  local f ok=1
  for f in gauges.csv particles.pvd $(cd "$1" && ls frames | sed 's|^|frames/|'); do
    cmp -s "$1/$f" "$2/$f" || { echo "FAIL: $3: $f differs from the uninterrupted run's"; ok=0; fail=1; }
  done
  [ $ok = 1 ] && echo "ok: $3: gauges.csv and $(ls "$1/frames" | wc -l) frames equal the uninterrupted run's"
}
"$sphflume" "${scene[@]}" --out "$tmp/full" >"$tmp/full.log" 2>&1 || { echo "FAIL: the uninterrupted run"; cat "$tmp/full.log"; exit 1; }

# SIGTERM once the run reports progress (a second in), then resume.
"$sphflume" "${scene[@]}" --out "$tmp/stopped" >"$tmp/sig" 2>&1 &
pid=$!
for _ in $(seq 120); do grep -qs "elapsed" "$tmp/sig" && break; sleep 0.25; done
kill -TERM $pid; wait $pid; code=$?
if [ "$code" = 6 ] && [ -f "$tmp/stopped/checkpoint" ] && grep -q "go on with: sphflume resume" "$tmp/sig"; then
  echo "ok: SIGTERM gave exit 6 and a checkpoint at $(grep -o 'checkpoint [^ ]* at t = [0-9.]*' "$tmp/sig" | sed 's/.* at //')"
else
  echo "FAIL: SIGTERM gave exit $code"; cat "$tmp/sig"; fail=1
fi
"$sphflume" resume "$tmp/stopped" >"$tmp/resume.log" 2>&1 || { echo "FAIL: resume"; cat "$tmp/resume.log"; fail=1; }
grep -q "resuming at t = " "$tmp/resume.log" || { echo "FAIL: resume does not say where it resumes"; fail=1; }
same "$tmp/full" "$tmp/stopped" "stopped by SIGTERM and resumed"
grep -q '"status": "done"' "$tmp/stopped/summary.json" || { echo "FAIL: resumed summary not done"; fail=1; }
[ "$(grep '"steps"' "$tmp/full/summary.json")" = "$(grep '"steps"' "$tmp/stopped/summary.json")" ] || { echo "FAIL: step counts differ"; fail=1; }

# Periodic checkpoints, a shorter run extended with --end-time (0.9 s lies on the gauge grid,
# where the uninterrupted run lands too).
"$sphflume" "${scene[@]}" --set run.end_time=0.9 --checkpoint-every 0.4 --out "$tmp/short" >"$tmp/short.log" 2>&1 \
  && "$sphflume" resume "$tmp/short" --end-time 1.5 >"$tmp/extend.log" 2>&1 || { echo "FAIL: extend"; cat "$tmp/short.log" "$tmp/extend.log"; fail=1; }
same "$tmp/full" "$tmp/short" "checkpointed every 0.4 s, then extended from 0.9 s to 1.5 s"
[ ! -e "$tmp/short/checkpoint.tmp" ] || { echo "FAIL: a temporary checkpoint was left behind"; fail=1; }

expect() {  # expect MESSAGE-FRAGMENT DIR [resume options]: exit 2 naming the problem
  local fragment=$1 dir=$2; shift 2
  "$sphflume" resume "$dir" "$@" >"$tmp/out" 2>&1
  local got=$?
  if [ "$got" != 2 ] || ! grep -qF -- "$fragment" "$tmp/out"; then
    echo "FAIL: resume $dir $* gave exit $got (expected 2 and '$fragment'):"; cat "$tmp/out"; fail=1
  else
    echo "ok: exit 2: $(tail -1 "$tmp/out")"
  fi
}
checkpoint=$tmp/short/checkpoint
mkdir "$tmp/bad"
expect "no checkpoint" "$tmp/bad"
expect "past the end time" "$tmp/short" --end-time 0.5
head -c 5000 "$checkpoint" >"$tmp/bad/checkpoint"
expect "is truncated" "$tmp/bad"
cp "$checkpoint" "$tmp/bad/checkpoint"
printf 'X' | dd of="$tmp/bad/checkpoint" bs=1 seek=40000 conv=notrunc status=none
expect "checksum does not match" "$tmp/bad"
cp "$checkpoint" "$tmp/bad/checkpoint"
printf '\xff\xff\xff\xff\xff\xff\xff\xff' | dd of="$tmp/bad/checkpoint" bs=1 seek=12 conv=notrunc status=none  # its length
expect "is truncated" "$tmp/bad"
cp "$tmp/full/gauges.csv" "$tmp/bad/checkpoint"
expect "is not an sph-flume checkpoint" "$tmp/bad"
cp "$checkpoint" "$tmp/bad/checkpoint"
printf '\x63' | dd of="$tmp/bad/checkpoint" bs=1 seek=8 conv=notrunc status=none
expect "has format version 99" "$tmp/bad"
exit $fail
