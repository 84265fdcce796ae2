# Sourced by the workflows' test_tiny.sh scripts (with their arguments): sets icebond (the first argument,
# else $ICEBOND, else build/icebond of this repository, as an absolute path) and snakemake ($SNAKEMAKE,
# else the one on PATH), and fails with a clear message when either is missing. Needs $repo.
icebond="${1:-${ICEBOND:-$repo/build/icebond}}"
icebond="$(cd "$(dirname "$icebond")" && pwd)/$(basename "$icebond")"
snakemake="${SNAKEMAKE:-$(command -v snakemake || true)}"
[ -n "$snakemake" ] || { echo "FAIL: snakemake not found (scripts/deps.sh installs Debian's snakemake)"; exit 1; }
[ -x "$icebond" ] || { echo "FAIL: no IceBond binary at $icebond"; exit 1; }
