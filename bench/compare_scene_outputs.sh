#!/usr/bin/env bash
# Byte-identity of every built-in scene's outputs between two IceBond binaries, on 1 and 2 threads.
#
# usage: bench/compare_scene_outputs.sh ICEBOND_A ICEBOND_B [WORK_DIR]
#
# Runs each scene with a small case (seconds each) under both binaries and compares every output
# file byte for byte. The only lines left out are those that measure the machine, not the physics:
# wall time, speed and progress lines (summary keys wall_*, *_per_wall_*, sim_seconds_per_wall_hour,
# elapsed). A refactor that moves code and changes no operation must print "identical" for every
# scene; exit status 1 names the files that differ (diff of the first lines shown).
set -euo pipefail
if (($# < 2)); then
  sed -n '2,10p' "$0" >&2
  exit 2
fi
a="$1" b="$2"
work="${3:-$(mktemp -d /tmp/icebond-compare.XXXXXX)}"
mkdir -p "$work/a" "$work/b"
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "compare_scene_outputs.sh: no executable at $bin" >&2; exit 2; }
done
here="$(cd "$(dirname "$0")/.." && pwd)"
moordyn="$here/floaters/arctic_spar/arctic_spar_mooring.dat"

# scene name, then its --set arguments: small cases that still exercise the scene's loop and outputs
cases=(
  "spar-ice|--set duration=0.08 --set domain-width=30 --set upstream-length=8 --set output-interval=0.01 --vtk-every 4"
  "spar-ice-offset|--set duration=0.05 --set domain-width=30 --set upstream-length=8 --set initial-offset=mean-load --set offset-ice-Fx=1e6"
  "four-point-bending|--set max-travel=0.004 --set pin-speed=0.05 --vtk-every 50"
  "free-decay|--set duration=80"
  "granular-bed|--set particles=3000 --set duration=0.02 --vtk-every 5"
  "impact|"
  "impact-plane|--set mode=sphere-plane"
  "mooring|--set moordyn=$moordyn --set duration=2"
  "mooring-static|"
  "mooring-surge-decay|--set duration=500"
)

# drop the lines that time the machine: wall clock, speeds, progress
normalise() {
  grep -v -E '^(wall|elapsed)|_per_wall_|wall_s|wall_time|sim_seconds_per_wall_hour' "$1" || true
}

status=0
for threads in 1 2; do
  for entry in "${cases[@]}"; do
    name="${entry%%|*}" args="${entry#*|}"
    scene="$name"
    case "$name" in spar-ice-offset) scene=spar-ice ;; impact-plane) scene=impact ;; esac
    for side in a b; do
      bin="$a"; [ "$side" = b ] && bin="$b"
      out="$work/$side/$name-t$threads"
      rm -rf "$out"
      # shellcheck disable=SC2086 # the arguments are words on purpose
      OMP_NUM_THREADS=$threads "$bin" run "$scene" --out "$out" --threads "$threads" -q $args \
        >"$work/$side-$name-t$threads.log" 2>&1 || {
        echo "$name ($threads thread(s)): binary $side failed; see $work/$side-$name-t$threads.log"
        status=1
        continue 2
      }
    done
    differ=()
    while IFS= read -r -d '' f; do
      rel="${f#"$work/a/$name-t$threads/"}"
      other="$work/b/$name-t$threads/$rel"
      if [ ! -f "$other" ]; then
        differ+=("$rel (only in A)")
      elif ! cmp -s "$f" "$other"; then
        case "$rel" in
          *.ini | *.log | *.txt)
            if ! diff -q <(normalise "$f") <(normalise "$other") >/dev/null; then differ+=("$rel"); fi ;;
          *) differ+=("$rel") ;;
        esac
      fi
    done < <(find "$work/a/$name-t$threads" -type f -print0 | sort -z)
    while IFS= read -r -d '' f; do
      rel="${f#"$work/b/$name-t$threads/"}"
      [ -f "$work/a/$name-t$threads/$rel" ] || differ+=("$rel (only in B)")
    done < <(find "$work/b/$name-t$threads" -type f -print0 | sort -z)
    files=$(find "$work/a/$name-t$threads" -type f | wc -l)
    if ((${#differ[@]} == 0)); then
      echo "$name ($threads thread(s)): identical ($files files)"
    else
      status=1
      echo "$name ($threads thread(s)): DIFFERENT: ${differ[*]}"
      first="${differ[0]%% (*}"
      [ -f "$work/b/$name-t$threads/$first" ] && [ -f "$work/a/$name-t$threads/$first" ] &&
        { diff <(normalise "$work/a/$name-t$threads/$first") <(normalise "$work/b/$name-t$threads/$first") || true; } | head -6
    fi
  done
done
echo "outputs in $work"
exit $status
