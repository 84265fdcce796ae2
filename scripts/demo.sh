#!/usr/bin/env bash
# The main job: build IceBond and run the default scene into ${OUT:-out/demo}.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" -DICEBOND_BUILD_TESTS=OFF -DICEBOND_BUILD_BENCH=OFF
out="${OUT:-$root/out/demo}"
# (--overwrite: the demo replaces an earlier demo in the same folder)
"${BUILD_DIR:-$root/build}/icebond" run "${SCENE:-spar-ice}" --out "$out" --overwrite "$@"
echo "[demo] outputs in $out"
