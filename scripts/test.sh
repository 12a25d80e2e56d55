#!/usr/bin/env bash
# Second command of the README (and what .ci/run calls): the whole test suite, twice:
#  1. the Release build in build/ (what users run),
#  2. an AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# ctest runs several OpenMP test programs at once: threads that spin while they wait for a barrier
# would take the cores from the others (measured 8x slower DEM steps on 2 shared cores).
export OMP_WAIT_POLICY=passive

scripts/build.sh
ctest --test-dir build --output-on-failure -j "$jobs"

# -O1: quick to compile, fast enough to run; assertions stay on (no NDEBUG).
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1" -DRILEY_SANITIZE=ON \
  -DRILEY_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-sanitize -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
echo "test: all tests passed (Release and sanitizers)"
