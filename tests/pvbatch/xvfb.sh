#!/bin/sh
# Runs a command under a private virtual X server. xvfb-run -a alone races when several
# xvfb-runs start at once (they pick the same free display); start the search at a display
# number of our own.
exec xvfb-run -a -n $((100 + $$ % 20000)) -s "-screen 0 1280x1024x24" "$@"
