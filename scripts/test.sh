#!/usr/bin/env bash
# Install what is missing, build Release with tests, run the whole suite with ctest.
# SANITIZE=1 scripts/test.sh builds with ASan+UBSan into build-asan instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${SANITIZE:-0}" = 1 ]; then
  export BUILD_DIR="${BUILD_DIR:-$root/build-asan}"
  "$root/scripts/build.sh" -DICEBOND_BUILD_TESTS=ON -DICEBOND_SANITIZE=ON -DICEBOND_BUILD_BENCH=OFF
else
  export BUILD_DIR="${BUILD_DIR:-$root/build}"
  "$root/scripts/build.sh" -DICEBOND_BUILD_TESTS=ON
fi
cd "$BUILD_DIR"
ctest --output-on-failure -j "$(nproc)" --timeout 900
