#!/usr/bin/env bash
# The README's test command: setup, build, then every test (unit, physics, CLI, pvbatch).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/states/setup.sh"
cd "$root/build"
ctest --output-on-failure --timeout 1500
