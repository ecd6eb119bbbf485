#!/usr/bin/env bash
# Installs sph-flume's build and run dependencies from Debian's packages (as root), then
# configures and builds into build/. Safe to run again: it only installs what is missing
# and rebuilds what changed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
packages=(cmake g++ ninja-build libeigen3-dev libopenmpi-dev nlohmann-json3-dev libgtest-dev
          libdouble-conversion-dev liblzma-dev libexpat1-dev zlib1g-dev
          paraview paraview-dev python3-paraview python3-matplotlib xvfb)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "$(nproc)"
