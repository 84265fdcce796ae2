#!/usr/bin/env bash
# The main job: build IceBond and run the default scene into ${OUT:-out/demo}.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" -DICEBOND_BUILD_TESTS=OFF -DICEBOND_BUILD_BENCH=OFF
out="${OUT:-$root/out/demo}"
"${BUILD_DIR:-$root/build}/icebond" run "${SCENE:-spar-ice}" --out "$out" "$@"
echo "[demo] outputs in $out"
