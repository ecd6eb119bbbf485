#!/usr/bin/env bash
# Builds, on this (GPU-less) machine, what tests/bench/device_call.sh runs on the GPU machine:
#   bash tests/bench/build_gpu_carry.sh [OLD_COMMIT]      (OLD_COMMIT defaults to HEAD~1)
# gpu-carry/ (git-ignored through .git/info/exclude) gets new/ (this working tree) and old/
# (OLD_COMMIT, built in a temporary worktree), each a sphflume with libgomp.so.1, and the working
# tree's GPU tests, sanitizer scene and bench_gpu, plus the old commit's GPU tests. The force
# kernels' neighbour buffer is chosen at run time from h/dp (CudaOptions::neighbourBuffer;
# bench_gpu's SPHFLUME_CUDA_NEIGHBOUR_BUFFER=32 or 64 overrides it). Then: run with carry ["gpu-carry"].
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
old=${1:-HEAD~1}
carry=$root/gpu-carry
grep -qx 'gpu-carry/' "$root/.git/info/exclude" 2>/dev/null || echo 'gpu-carry/' >> "$root/.git/info/exclude"
grep -qx 'build\*/' "$root/.git/info/exclude" || echo 'build*/' >> "$root/.git/info/exclude"
build() {  # SOURCE BUILD_DIR TARGETS...
  local src=$1 dir=$2; shift 2
  mkdir -p "$dir"
  cmake -S "$src" -B "$dir" -G Ninja -DSPHFLUME_PLUGIN=OFF -DSPHFLUME_NATIVE=OFF -DCMAKE_BUILD_TYPE=Release > "$dir/cmake.log"
  ninja -C "$dir" "$@"
}
rm -rf "$carry" && mkdir -p "$carry"/{new,old}
build "$root" "$root/build-gpu" core/sphflume tests/gpu/sphflume_gpu_tests tests/gpu/sphflume_gpu_sanitize tests/bench/bench_gpu
cp "$root/build-gpu/core/sphflume" "$carry/new/"
cp "$root/build-gpu/tests/gpu/sphflume_gpu_tests" "$root/build-gpu/tests/gpu/sphflume_gpu_sanitize" "$root/build-gpu/tests/bench/bench_gpu" "$carry/"
wt=$(mktemp -d)
git -C "$root" worktree add --detach "$wt" "$old" > /dev/null
build "$wt" "$wt/build-gpu" core/sphflume tests/gpu/sphflume_gpu_tests
cp "$wt/build-gpu/core/sphflume" "$carry/old/"
cp "$wt/build-gpu/tests/gpu/sphflume_gpu_tests" "$carry/sphflume_gpu_tests_old"
git -C "$root" worktree remove --force "$wt"
gomp=$(g++ -print-file-name=libgomp.so.1)
for d in "$carry" "$carry"/{new,old}; do cp "$gomp" "$d/"; done
echo "gpu-carry: $(du -sh "$carry" | cut -f1) (new: $(git -C "$root" rev-parse --short HEAD) + working tree, old: $(git -C "$root" rev-parse --short "$old"))"
