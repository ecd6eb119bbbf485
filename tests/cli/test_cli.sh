#!/usr/bin/env bash
# sphflume's exit codes and messages, as a user meets them.
set -u
sphflume=$1 scenes=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE MESSAGE-FRAGMENT -- command...
  local code=$1 fragment=$2; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$code" ] || ! grep -qF -- "$fragment" "$tmp/out" "$tmp/err"; then
    echo "FAIL: '$*' gave exit $got (expected $code), output:"; cat "$tmp/out" "$tmp/err"; fail=1
  else
    echo "ok: exit $code for $*"
  fi
}
expect 2 "usage:" -- "$sphflume"
expect 0 "usage:" -- "$sphflume" --help
expect 2 "--threads needs a number, got 'many'" -- "$sphflume" run "$scenes/dam_break.json" --threads many --out "$tmp/t"
expect 2 "--threads needs a whole number of threads 0..4096" -- "$sphflume" run "$scenes/dam_break.json" --threads 99999999999 --out "$tmp/t"
expect 2 "unknown command 'fly'" -- "$sphflume" fly "$scenes/dam_break.json"
expect 2 "cannot be opened" -- "$sphflume" check /no/such.json
expect 2 "did you mean 'kernel'" -- "$sphflume" check "$scenes/dam_break.json" --set physics.kernal=cubic
expect 2 "--backend must be cpu, cuda or auto" -- "$sphflume" run "$scenes/dam_break.json" --backend gpu --out "$tmp/x"
expect 0 "particles 2231" -- "$sphflume" check "$scenes/dam_break.json"
if ! "$sphflume" run "$scenes/dam_break.json" --backend cuda --set run.end_time=0.001 --set run.output_interval=0.001 --out "$tmp/c" >"$tmp/out" 2>&1; then
  grep -q "backend unavailable" "$tmp/out" || { echo "FAIL: cuda without GPU"; cat "$tmp/out"; fail=1; }
fi
# Deliberately unstable: the speed of sound far too low. Exit 4, message naming the cause,
# and the samples up to the stop are written.
expect 4 "run stopped at t =" -- "$sphflume" run "$scenes/dam_break.json" --set physics.c0_coefficient=1 --set physics.alpha=0 --out "$tmp/u"
grep -q '"status": "unstable"' "$tmp/u/summary.json" || { echo "FAIL: no unstable summary"; fail=1; }
[ "$(wc -l <"$tmp/u/gauges.csv")" -gt 2 ] || { echo "FAIL: samples before the stop were lost"; fail=1; }
# A short real run writes the summary and the gauge table.
expect 0 "results in" -- "$sphflume" run "$scenes/dam_break.json" --backend cpu --set run.end_time=0.02 --out "$tmp/r"
for key in backend device particles fluid_particles steps sim_time wall_s particle_steps_per_s volume_initial volume_final; do
  grep -q "\"$key\"" "$tmp/r/summary.json" || { echo "FAIL: summary lacks $key"; fail=1; }
done
# Every run ends with the fluid audit (fluid_audit.hpp): on stderr, and intact in the summary.
grep -q "fluid audit at t = .*: 0 missing, 0 outside the domain, 0 inside a solid" "$tmp/err" || { echo "FAIL: no fluid audit on stderr"; cat "$tmp/err"; fail=1; }
python3 -c "import json, sys; a = json.load(open(sys.argv[1]))['fluid_audit']; sys.exit(0 if a['intact'] is True and a['inside_by_solid'] == {} and a['inside_at'] == [] else 1)" "$tmp/r/summary.json" \
  || { echo "FAIL: summary's fluid_audit is not intact"; cat "$tmp/r/summary.json"; fail=1; }
head -1 "$tmp/r/gauges.csv" | grep -qx "time,column_level,front_level,bed_pressure_column" || { echo "FAIL: gauges.csv header"; fail=1; }
# Plate forces from the face probes: at t = 0 the water stands still, so the upstream face of
# breakwater_B_quick's first row carries rho g times the depth integral over its wet plates,
# 25 751 N/m (plates 3-3.5, 4-4.5, 5-5.5 m under 6 m of water), and both faces the same. The
# lattice's rounding and the one-sided Shepard sums at the plate corners move the probes'
# integral by +0.8 % at dp 0.125; 1.5 % bounds it. A window of one instant holds no whole
# wave, so there is no significant peak (F_1/3) and its wave count is 0.
"$sphflume" run "$scenes/breakwater_B_quick.json" --threads 1 --set run.end_time=0.02 --out "$tmp/bw" >/dev/null 2>&1
expect 0 '"B_row2"' -- "$sphflume" analyze "$tmp/bw/gauges.csv" --scene "$scenes/breakwater_B_quick.json" --plate-forces --to 0.001
/usr/bin/python3 - "$tmp/out" <<'PY' || fail=1
import json, sys
f = json.load(open(sys.argv[1]))["plate_forces"]["B_row1"]
up, net = f["upstream"]["mean"], f["net"]["mean"]
ok = abs(up / 25751.25 - 1) < 0.015 and abs(net) < 1e-3 * up
no_peak = "significant_peak" not in f["net"] and f["net"]["peak_waves"] == 0
print(("ok" if ok else "FAIL") + ": still water's upstream force %.0f N/m (hydrostatic 25751), net %.1f" % (up, net))
print(("ok" if no_peak else "FAIL") + ": no significant peak without whole waves (%s)" % f["net"])
ok = ok and no_peak
sys.exit(0 if ok else 1)
PY
expect 2 "needs --scene" -- "$sphflume" analyze "$tmp/bw/gauges.csv" --plate-forces
expect 2 "--to (1.000000 s) must be after --from (5.000000 s)" -- "$sphflume" analyze "$tmp/bw/gauges.csv" --from 5 --to 1
expect 2 "--from needs a number, got '5s'" -- "$sphflume" analyze "$tmp/bw/gauges.csv" --from 5s
expect 2 "has no breakwater with face probes" -- "$sphflume" analyze "$tmp/bw/gauges.csv" --scene "$scenes/flume_empty.json" --plate-forces
# SIGTERM (a batch system's time limit) ends the run with what it computed written out.
# The run is far longer than the test waits, and the signal goes only once it reports progress,
# so a fast machine cannot finish before the signal and a slow one cannot be hit before it starts.
"$sphflume" run "$scenes/dam_break.json" --set run.end_time=60 --out "$tmp/s" >"$tmp/sig" 2>&1 &
pid=$!
for _ in $(seq 120); do grep -q "elapsed" "$tmp/sig" && break; sleep 0.5; done
kill -TERM $pid; wait $pid; code=$?
[ "$code" = 6 ] && grep -q '"status": "interrupted"' "$tmp/s/summary.json" && [ "$(wc -l <"$tmp/s/gauges.csv")" -gt 1 ] \
  && echo "ok: exit 6 and results after SIGTERM" || { echo "FAIL: SIGTERM gave exit $code"; cat "$tmp/sig"; fail=1; }
expect 5 "cannot create output folder" -- "$sphflume" run "$scenes/dam_break.json" --set run.end_time=0.01 --out /proc/nope

# Every other way a run can end has its own exit code, message and summary status, and keeps
# the samples so far. has_outcome DIR STATUS MIN_LINES: the summary's status and the samples.
has_outcome() {
  grep -q "\"status\": \"$2\"" "$1/summary.json" || { echo "FAIL: $1/summary.json lacks status '$2'"; cat "$1/summary.json"; fail=1; }
  [ "$(wc -l <"$1/gauges.csv")" -ge "$3" ] || { echo "FAIL: $1 lost the samples so far"; fail=1; }
}
# A frame that cannot be written (its name taken by a folder): exit 5, summary and samples written.
mkdir -p "$tmp/fw/frames/particles_00001.vtk"
expect 5 "cannot write frame" -- "$sphflume" run "$scenes/dam_break.json" --frames --set run.end_time=0.02 --set run.output_interval=0.01 --out "$tmp/fw"
has_outcome "$tmp/fw" "output failed" 3
# A summary that cannot be written: exit 5, the samples still written.
mkdir -p "$tmp/sw/summary.json"
expect 5 "cannot write $tmp/sw/summary.json" -- "$sphflume" run "$scenes/dam_break.json" --set run.end_time=0.01 --out "$tmp/sw"
[ "$(wc -l <"$tmp/sw/gauges.csv")" -gt 2 ] || { echo "FAIL: samples lost when the summary could not be written"; fail=1; }
# Host memory that runs out for real (a 150 MB address-space limit against a scene that needs
# about 270 MB): exit 7 with the size needed, whether it runs out in generation or in the run.
(ulimit -v 150000; expect 7 "need about 271 MiB" -- timeout 120 "$sphflume" run "$scenes/dam_break.json" --threads 1 --set dp=0.0003 \
  --set run.end_time=0.0001 --out "$tmp/hm"; exit $fail) || fail=1
grep -q '"status": "out of memory"' "$tmp/hm/summary.json" || { echo "FAIL: no out-of-memory summary"; fail=1; }
# Failures injected at the first progress report past 0.02 s of a long run (4 samples or more).
injected() {  # injected KIND CODE STATUS MESSAGE-FRAGMENT
  expect "$2" "$4" -- env SPHFLUME_INJECT_FAULT="$1" "$sphflume" run "$scenes/dam_break.json" --set run.end_time=60 --out "$tmp/i_$1"
  has_outcome "$tmp/i_$1" "$3" 3
}
injected backend 8 "backend failed" "the backend failed during the run: injected: CUDA backend"
injected device_memory 7 "out of memory" "out of device memory for 1000 particles"
injected host_memory 7 "out of memory" "out of memory on the CPU: the scene's about 2.23e+03 particles need about"
injected logic 9 "internal error" "internal error (a bug in sphflume"
injected output 5 "output failed" "injected: cannot write frame"
# --profile: the phase split per step in summary.json and on stderr; the evaluations take time.
expect 0 "sphflume: profile, ms per step over" -- "$sphflume" run "$scenes/dam_break.json" --threads 1 --set run.end_time=0.01 --profile --out "$tmp/prof"
/usr/bin/python3 - "$tmp/prof/summary.json" <<'PY' || fail=1
import json, sys
p = json.load(open(sys.argv[1]))["profile"]
ok = p["steps"] > 0 and p["eval1_ms"] > 0 and p["eval2_ms"] > 0 and p["sorts_per_step"] == 1.0
print("profile:", p) if ok else print("FAIL: profile", p)
sys.exit(0 if ok else 1)
PY
exit $fail
