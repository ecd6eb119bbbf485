#!/usr/bin/env bash
# Runs a command under a private virtual X server:  bash states/xvfb.sh pvbatch SCRIPT.py ...
# Why not plain `xvfb-run -a`: Xvfb resets itself when its last client disconnects, and
# ParaView opens and closes a probe window (its OpenGL check) before the real one, so the
# real one can meet a server in mid-reset: pvbatch aborts with SIGABRT, "bad X server
# connection". Three at a time on two busy cores, 3 rounds: 5 of 9 plain xvfb-run -a runs
# aborted, 6 of 9 on distinct displays, 0 of 9 with -noreset. The display search also starts
# at a number of our own, so that runs started together do not pick the same free display.
exec xvfb-run -a -n $((100 + $$ % 20000)) -s "-noreset -screen 0 1280x1024x24" "$@"
