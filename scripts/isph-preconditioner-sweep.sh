#!/usr/bin/env bash
# The ISPH preconditioner measurement of docs/performance.md: the cost of a step of the two ISPH
# cases of the validation report with each preconditioner setting (isph.preconditioner,
# isph.ilut_drop_tolerance, isph.ilut_fill_factor), run with `seiche run`:
#   cavity:    the Re = 100 lid-driven cavity with the validation's ISPH keys (Wendland C2 at
#              h = 1.5 dp, Lind shifting, the Lennard-Jones wall guard) at L/dp = 100, to t = 0.1 s;
#   dam break: the Lobovsky dam break with the validation's ISPH keys at H/dp = 30, to t = 0.3 s.
# Prints, per setting, the wall time, the steps, and the mean and largest BiCGSTAB iterations of
# the pressure solve (probes/solver.csv). About 6 min on 2 threads.
# Usage: scripts/isph-preconditioner-sweep.sh [threads]
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
bin=$PWD/build/release/bin/seiche
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for case in cavity dam; do
  end=$([ "$case" = cavity ] && echo 0.1 || echo 0.3)
  echo "== $case (to t = $end s, $threads threads)"
  printf "%-22s %8s %6s %10s %9s\n" "preconditioner" "wall (s)" "steps" "iter mean" "iter max"
  for setting in 1e-4,10 1e-3,5 1e-3,2 1e-2,2 1e-2,1 jacobi; do
    name="$case-${setting/,/_}"
    scripts/isph_case.py "$case" "$out/$name.toml" --guard --preconditioner "$setting"
    s=$(date +%s.%N)
    "$bin" run "$out/$name.toml" -o "$out/$name" --threads "$threads" --end-time "$end" -q > "$out/$name.log" 2>&1 \
      || { echo "$setting: failed: $(grep -m1 error "$out/$name.log" | cut -c1-120)"; continue; }
    e=$(date +%s.%N)
    label=$([ "$setting" = jacobi ] && echo "jacobi" || echo "ilut ${setting/,/ / }")
    awk -F, -v l="$label" -v w="$(echo "$e - $s" | bc)" 'NR > 1 { s += $4; n++; if ($4 > m) m = $4 }
      END { printf "%-22s %8.1f %6d %10.1f %9d\n", l, w, n, s / n, m }' "$out/$name/probes/solver.csv"
  done
done
