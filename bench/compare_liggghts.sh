#!/usr/bin/env bash
# Runs the granular-bed case in IceBond and in LIGGGHTS 3.8 (Debian package `liggghts`) on 1 and
# 2 cores, alternating the two codes, REPS times, and prints every pair of particle-steps-per-second
# figures and, per core count, the medians and their ratio. Alternating runs see the same machine
# load, so the ratio is a fairer figure than either absolute on a shared VM.
# The contact laws: IceBond runs its default Hertz-Mindlin (beta from restitution-model = exact-hertz,
# normal force repulsive only, the damped tangential force capped); LIGGGHTS runs `pair_style gran model
# hertz tangential history` with its defaults (closed-form beta, limitForce off: the damped normal force
# may pull; the spring force alone capped, no damping while sliding). The bed they time is at rest, so
# the damping branch hardly enters the cost; IceBond's `restitution-model = liggghts` is the LIGGGHTS
# law itself (docs/contact.md, which compares oblique impacts with LIGGGHTS).
# usage: bench/compare_liggghts.sh [particles=30000] [steps=2000] [reps=3]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
n="${1:-30000}"; steps="${2:-2000}"; reps="${3:-3}"
export BUILD_DIR="${BUILD_DIR:-$root/build-bench}"
"$root/scripts/build.sh" -DICEBOND_BUILD_TESTS=OFF >/dev/null
dpkg-query -W -f='${Status}' liggghts 2>/dev/null | grep -q "install ok installed" || \
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/bench/liggghts/in.granular_bed" "$work/"
/usr/bin/python3 "$root/bench/liggghts/make_granular_bed_data.py" "$n" "$work/granular_bed.data"
echo "contact laws: IceBond Hertz-Mindlin, exact-hertz beta, repulsive normal force; LIGGGHTS hertz/history, defaults (limitForce off)"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(date -u +%F)"
for r in $(seq "$reps"); do
  for t in 1 2; do
    ice=$("$BUILD_DIR/icebond" bench granular-bed --particles "$n" --steps "$steps" --threads "$t" | tail -1)
    (cd "$work" && if [ "$t" = 1 ]; then liggghts -in in.granular_bed -var steps "$steps" -log log.$t; \
       else mpirun --allow-run-as-root --oversubscribe -np "$t" liggghts -in in.granular_bed -var steps "$steps" -log log.$t; fi) >/dev/null
    loop=$(grep "Loop time" "$work/log.$t" | tail -1)
    secs=$(echo "$loop" | sed -n 's/.*Loop time of \([0-9.eE+-]*\) on .*/\1/p')
    atoms=$(echo "$loop" | sed -n 's/.* with \([0-9]*\) atoms.*/\1/p')
    lig=$(/usr/bin/python3 -c "print(f'{$atoms*$steps/$secs:.4g}')")
    echo "run=$r threads/procs=$t  IceBond ${ice#particle_steps_per_s=}  LIGGGHTS $lig  (particle-steps/s)" | tee -a "$work/results"
  done
done
/usr/bin/python3 - "$work/results" <<'PY'
import re, statistics, sys
rows = [re.findall(r"threads/procs=(\d+)\s+IceBond (\S+)\s+LIGGGHTS (\S+)", l)[0] for l in open(sys.argv[1])]
for t in sorted({r[0] for r in rows}):
    ice = statistics.median(float(r[1]) for r in rows if r[0] == t)
    lig = statistics.median(float(r[2]) for r in rows if r[0] == t)
    print(f"median threads/procs={t}  IceBond {ice:.3g}  LIGGGHTS {lig:.3g}  ratio {ice / lig:.2f}")
PY
