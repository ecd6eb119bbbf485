#!/bin/sh
# Runs test_animation.py inside the ParaView GUI (paraview --script) under a virtual X server
# and passes when the script wrote its result file. --dr: no saved settings, so no welcome
# dialog waits for a click.
#   run_gui_test.sh PARAVIEW PLUGIN SOURCE_DIR OUT_DIR
set -u
paraview=$1 plugin=$2 source=$3 out=$4
mkdir -p "$out"
result="$out/result.txt"
rm -f "$result" "$out/checks.txt"
SPHFLUME_PLUGIN=$plugin SPHFLUME_SCENE="$source/states/scenes/still_tank.json" SPHFLUME_GUI_OUT=$out \
SPHFLUME_GUI_RESULT=$result bash "$source/states/xvfb.sh" "$paraview" --dr \
  --script="$source/tests/gui/test_animation.py" --exit >"$out/paraview.log" 2>&1
if [ -s "$result" ]; then
  cat "$result"
  exit 0
fi
echo "FAIL: the GUI script did not finish its checks:"
cat "$out/checks.txt" 2>/dev/null
echo "ParaView's output:"
cat "$out/paraview.log"
exit 1
