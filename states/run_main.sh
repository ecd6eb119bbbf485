#!/usr/bin/env bash
# The README's main job: setup and build, then the seed's variant B in a compact flume through
# the ParaView pipeline (pvbatch), printing the transmission coefficient Kt and the report.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/states/setup.sh"
/usr/bin/python3 "$root/states/flume_report.py" --quick --variants B --out "$root/out/main"
