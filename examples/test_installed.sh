#!/usr/bin/env bash
# Installs IceBond from BUILD_DIR into a fresh prefix, then configures, builds and runs the examples
# against the installed package, out of tree (ctest: examples_installed). The user's coupled scene
# (moored_buoy_in_ice) runs to T once, to T/2 then resumed to T, and interrupted (SIGINT) then resumed:
# the resumed runs' outputs must be byte for byte the uninterrupted run's.
#   examples/test_installed.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/icebond_examples.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for e in pile_in_ice floater_moordyn moored_buoy_in_ice; do
  cmake -S "$here/$e" -B "$work/$e" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/$e.log"
  cmake --build "$work/$e" -j 1 >>"$work/$e.log" || { cat "$work/$e.log"; exit 1; }
done
export OMP_NUM_THREADS=1
"$work/pile_in_ice/pile_in_ice" "$work/pile.csv"
"$work/floater_moordyn/floater_moordyn" "$here/floater_moordyn/three_lines.dat" "$work/floater.csv"
# the installed CLI finds the installed floaters, and checks the user's
"$work/prefix/bin/icebond" floater check arctic-spar | tail -n 1
"$work/prefix/bin/icebond" floater check "$here/moored_buoy_in_ice/buoy.ini" | tail -n 1
test "$(wc -l <"$work/pile.csv")" -gt 5 && test "$(wc -l <"$work/floater.csv")" -gt 100

# the user's scene: uninterrupted to T = 2.4 s; stopped at T/2 (its end, with a checkpoint) and resumed
# to T; interrupted by SIGINT at whatever step follows its first checkpoint, and resumed
buoy="$work/moored_buoy_in_ice/moored_buoy_in_ice"
"$buoy" run "$work/buoy_full" duration=2.4 >"$work/buoy_full.log"
"$buoy" run "$work/buoy_half" duration=1.2 >"$work/buoy_half.log"
grep -q '^complete=true' "$work/buoy_half/summary.ini" && grep -q '^simulated_s=1.2$' "$work/buoy_half/summary.ini"
"$buoy" resume "$work/buoy_half" 2.4 >"$work/buoy_half_resumed.log"
grep -q 'resumed at t = 1.2 s' "$work/buoy_half_resumed.log"
"$buoy" run "$work/buoy_int" duration=2.4 >"$work/buoy_int.log" 2>"$work/buoy_int.err" &
pid=$!
while [ ! -f "$work/buoy_int/checkpoint.bin" ] && kill -0 "$pid" 2>/dev/null; do sleep 0.1; done
kill -INT "$pid" || true
code=0
wait "$pid" || code=$?
test "$code" -eq 130 || { echo "interrupted run: exit $code, not 130"; cat "$work/buoy_int.err"; exit 1; }
grep -q '^complete=false' "$work/buoy_int/summary.ini"
grep -qF "continue with: $buoy resume $work/buoy_int" "$work/buoy_int.err"
"$buoy" resume "$work/buoy_int" >"$work/buoy_int_resumed.log"
# each resumed run wrote the same files as the uninterrupted one, each the same bytes. Left out of cmp:
# scene.ini, whose header notes an extension (its keys are compared), and checkpoint.bin, whose bond-
# constants table, a cache of shared rows that a resume starts afresh, grows by a row of the same
# numbers when the feed adds bonds after the resume (docs/checkpoint.md)
(cd "$work/buoy_full" && find . -type f | sort) >"$work/full.files"
for run in buoy_half buoy_int; do
  diff "$work/full.files" <(cd "$work/$run" && find . -type f | sort)
  while read -r f; do
    case "$f" in ./scene.ini | ./checkpoint.bin) continue ;; esac
    cmp "$work/buoy_full/$f" "$work/$run/$f"
  done <"$work/full.files"
  diff <(grep -v '^#' "$work/buoy_full/scene.ini") <(grep -v '^#' "$work/$run/scene.ini")
done
# a second run into a folder that holds one is refused, naming this program's resume
if "$buoy" run "$work/buoy_full" 2>"$work/refused.err"; then echo "a run over a run was not refused"; exit 1; fi
grep -qF "continue it with \`$buoy resume $work/buoy_full\`" "$work/refused.err"
# an unknown key is refused, named, before any output
if "$buoy" run "$work/buoy_bad" no-such-key=1 2>"$work/bad.err"; then echo "an unknown key was not refused"; exit 1; fi
grep -q "no-such-key" "$work/bad.err" && test ! -e "$work/buoy_bad"
# and the run did what it is for: ice on the buoy, bonds broken, columns fed, snapshots written
summary="$work/buoy_full/summary.ini"
grep -q '^complete=true' "$summary"
awk -F= '$1 == "max_ice_Fx_N" && $2 > 1e4 {ok = 1} END {exit !ok}' "$summary"
awk -F= '$1 == "broken_bonds" && $2 > 0 {ok = 1} END {exit !ok}' "$summary"
awk -F= '$1 == "fed_particles" && $2 > 0 {ok = 1} END {exit !ok}' "$summary"
test "$(wc -l <"$work/buoy_full/timeseries.csv")" -eq 242 && test -s "$work/buoy_full/scene.pvd"
echo "moored_buoy_in_ice: resumed at T/2 and after SIGINT at t = $(grep -o 'at t = [0-9.]*' "$work/buoy_int.err" | cut -d' ' -f4) s," \
  "bitwise the uninterrupted run ($(grep -c . "$work/full.files") files)"
echo "examples built and run against the installed package in $work/prefix"
