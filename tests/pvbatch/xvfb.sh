#!/usr/bin/env bash
# Runs a command under a private virtual X server. xvfb-run -a alone races when several
# xvfb-runs start at once (they pick the same free display); start the search at a display
# number of our own. A server that never becomes reachable ("bad X server connection", seen
# about once in six runs here) is the only failure retried, on another display; every other
# exit status is the command's own.
set -o pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=1
for attempt in 1 2 3; do
  xvfb-run -a -n $((100 + ($$ + 7919 * attempt) % 20000)) -s "-screen 0 1280x1024x24" "$@" 2>&1 | tee "$log"
  status=$?
  grep -q "bad X server connection" "$log" || exit $status
  echo "xvfb.sh: the virtual X server was not reachable (attempt $attempt of 3)" >&2
done
exit $status
